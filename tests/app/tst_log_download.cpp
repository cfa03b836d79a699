// LogDownload and the log chooser: the station lists the daemon's black-box logs (LOGFILE with
// and without the recorder's facts), preselects the last flight's log and fetches one or several
// over RLLC LOG — against the real kestrel-onboard --sim (list, download, verify, open, resume
// after an interruption) and a scripted daemon (several logs, a log deleted between list and
// get, checksum mismatch, other commands interleaved, the chooser dialog offscreen).
#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTimer>
#include <QTreeWidget>
#include <QtTest>

#include <map>

#include "kestrel/protocol/blackbox/log_reader.h"
#include "kestrel/protocol/key_file.h"
#include "kestrel/station/link/tcp_link.h"
#include "kestrel/station/logs/log_catalog.h"
#include "kestrel/station/logs/log_chooser_dialog.h"
#include "kestrel/station/logs/log_download.h"
#include "recording_link.h"

using kestrel::station::LogChooserDialog;
using kestrel::station::LogDownload;
using kestrel::station::RemoteLog;

class TestLogDownload : public QObject {
    Q_OBJECT
  private slots:
    void parsesOldAndNewLogFileLinesIntoLogs();
    void preselectsTheMostRecentLogThatHoldsAFlight();
    void listPhaseEmitsTheParsedListAndThePreselection();
    void downloadsSeveralLogsInOneGoWithOverallProgress();
    void noNamesDownloadsTheLastFlightNotTheNewestLog();
    void aLogDeletedBetweenListAndGetFailsWithItsName();
    void chooserDialogChecksTheLastFlightAndDownloadsTheChecked();
    void downloadsVerifiesAndResumesFromTheRealDaemon();
    void checksumMismatchRemovesTheLocalCopyAndFails();
    void repliesToOtherCommandsAreNotTakenForOurs();
};

namespace {

QByteArray readAll(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

// Waits for finished or failed; returns the main paths, or {} with the failure in `error`.
QStringList await(LogDownload& d, QString* error, int timeout_ms = 30000) {
    QSignalSpy done(&d, &LogDownload::finished), bad(&d, &LogDownload::failed);
    for (int waited = 0; done.isEmpty() && bad.isEmpty() && waited < timeout_ms; waited += 50)
        QTest::qWait(50);
    if (!bad.isEmpty()) *error = bad.first().first().toString();
    if (done.isEmpty() && bad.isEmpty()) *error = QStringLiteral("timed out");
    return done.isEmpty() ? QStringList() : done.first().first().toStringList();
}

// Waits for listed or failed; the list, or nullopt with the failure in `error`.
std::optional<std::vector<RemoteLog>> awaitList(LogDownload& d, QString* error) {
    std::optional<std::vector<RemoteLog>> got;
    const auto c = QObject::connect(&d, &LogDownload::listed,
                                    [&](const std::vector<RemoteLog>& logs) { got = logs; });
    QSignalSpy bad(&d, &LogDownload::failed);
    for (int waited = 0; !got && bad.isEmpty() && waited < 30000; waited += 20)
        QTest::qWait(20);
    QObject::disconnect(c);
    if (!bad.isEmpty()) *error = bad.first().first().toString();
    return got;
}

kestrel::rllc::Message parsed(const std::string& line) {
    auto r = kestrel::rllc::parseLine(line);
    if (!r.message) qWarning("%s: %s", line.c_str(), r.error.text.c_str());
    return r.message.value_or(kestrel::rllc::Message{});
}

std::vector<RemoteLog> catalog(const std::vector<std::string>& lines, std::string* error) {
    std::vector<RemoteLog> logs;
    for (const auto& l : lines)
        if (!kestrel::station::addLogFile(logs, parsed(l), error)) break;
    return logs;
}

}  // namespace

void TestLogDownload::downloadsVerifiesAndResumesFromTheRealDaemon() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const std::string key = kestrel::rllc::makeRandomKey();
    const QString key_file = dir.filePath(QStringLiteral("rllc.key"));
    QVERIFY(kestrel::rllc::writeKeyFile(key_file.toStdString(), key).ok);
    QProcess daemon;
    daemon.setProcessChannelMode(QProcess::SeparateChannels);
    daemon.start(QStringLiteral(KESTREL_ONBOARD_PATH),
                 {"--listen", "127.0.0.1:0", "--key-file", key_file, "--blackbox",
                  dir.filePath("onboard"), "--sim", "arena", "--speed", "4"});
    QVERIFY(daemon.waitForStarted(5000));
    quint16 port = 0;
    for (int i = 0; i < 200 && port == 0; ++i) {
        daemon.waitForReadyRead(100);
        const auto m = QRegularExpression(QStringLiteral("listening 127\\.0\\.0\\.1:(\\d+)"))
                           .match(QString::fromUtf8(daemon.peek(4096)));
        if (m.hasMatch()) port = static_cast<quint16>(m.captured(1).toUInt());
    }
    QVERIFY2(port != 0, daemon.readAllStandardError().constData());

    kestrel::station::TcpLink link;
    link.open({QStringLiteral("127.0.0.1"), port, QString::fromStdString(key)});
    QTRY_VERIFY_WITH_TIMEOUT(link.status().state == kestrel::station::LinkStatus::State::Connected,
                             10000);
    QTest::qWait(1500);  // some flight time in the log

    const QString local = dir.filePath(QStringLiteral("station"));
    LogDownload download(link);
    // The list: the one log, being recorded, on the ground (the daemon's own facts).
    QVERIFY(download.list());
    QString error;
    const auto logs = awaitList(download, &error);
    QVERIFY2(logs, qPrintable(error));
    QCOMPARE(logs->size(), std::size_t(1));
    const RemoteLog& only = logs->front();
    QVERIFY(only.complete() && only.recording);
    QCOMPARE(only.flight, std::optional<bool>(false));
    QCOMPARE(only.index, std::int64_t(1));
    QVERIFY(only.duration_s > 0);
    QVERIFY(!download.preselected());  // no flight: nothing to offer first
    QVERIFY(download.download(local));
    QString none_error;
    QVERIFY(await(download, &none_error).isEmpty());  // names empty and no flight: refused
    QVERIFY2(none_error.contains(QStringLiteral("known to hold a flight")), qPrintable(none_error));

    const QString name = QString::fromStdString(only.name);
    QSignalSpy progress(&download, &LogDownload::progress);
    QVERIFY(download.download(local, {name}));
    QVERIFY(!download.download(local, {name}));  // busy
    const QStringList paths = await(download, &error);
    QCOMPARE(paths.size(), 1);
    const QString path = paths.front();
    QVERIFY2(!path.isEmpty(), qPrintable(error));
    QVERIFY(progress.count() >= 2);
    const QString wal = path + QStringLiteral("-wal");
    const QByteArray first = readAll(wal);
    QVERIFY(first.size() > 10000);
    std::string reader_error;
    auto log = kestrel::protocol::blackbox::LogReader::open(path.toStdString(), &reader_error);
    QVERIFY2(log, reader_error.c_str());
    QVERIFY(log->summary(kestrel::protocol::blackbox::Stream::Imu).count > 50);

    // Interrupted: half of the -wal file is left. The next download resumes from it and ends
    // with the (grown) log, whose beginning is what was fetched before.
    {
        QFile f(wal);
        QVERIFY(f.resize(first.size() / 2));
    }
    QTest::qWait(500);
    QVERIFY(download.download(local, {name}));
    const QStringList again = await(download, &error);
    QVERIFY2(again == QStringList{path}, qPrintable(error));
    const QByteArray second = readAll(wal);
    QVERIFY(second.size() > first.size());
    QVERIFY(second.startsWith(first));
    log = kestrel::protocol::blackbox::LogReader::open(path.toStdString(), &reader_error);
    QVERIFY2(log, reader_error.c_str());

    link.close();
    daemon.terminate();
    QVERIFY(daemon.waitForFinished(10000));
}

namespace {

// A scripted daemon: LOG list lists `files` (daemon order = name order here) with their facts;
// get answers their bytes (ERR range for a file that is gone, as the daemon does); sum their
// SHA-256 (or `sum` when set). `after_list` runs after each LOG list reply.
struct FakeDaemon {
    struct File {
        QByteArray bytes;
        QString state = QStringLiteral("done");
        QString facts;  // "" = an old-format line
    };
    RecordingLink link;
    std::map<QString, File> files;
    QString sum;
    std::function<void()> after_list;

    static QString hex(const QByteArray& b) {
        return QString::fromLatin1(QCryptographicHash::hash(b, QCryptographicHash::Sha256).toHex());
    }
    // Both files of log `name`, 3000 and 5000 bytes of `fill`.
    void addLog(const QString& name, char fill, const QString& facts,
                const QString& state = QStringLiteral("done")) {
        files[name + ".kbb"] = {QByteArray(3000, fill), state, facts};
        files[name + ".kbb-wal"] = {QByteArray(5000, fill), state, facts};
    }
    FakeDaemon() {
        link.setConnected(true);
        link.responder = [this](const QString& line) -> QString {
            QStringList replies;
            const QStringList w = line.split(' ');
            bool listed = false;
            if (w[0] == "PING") {
                replies << "PONG " + w.value(1);
            } else if (line == "LOG list") {
                for (const auto& [name, f] : files)
                    replies << QStringLiteral("LOGFILE %1 %2 %3%4")
                                   .arg(name)
                                   .arg(f.bytes.size())
                                   .arg(f.state, f.facts.isEmpty() ? QString() : " " + f.facts);
                replies << QStringLiteral("OK LOG list %1").arg(files.size());
                listed = true;
            } else if (w[0] == "LOG" && (w[1] == "get" || w[1] == "sum") && !files.count(w[2])) {
                replies << "ERR range no log file " + w[2] + ": No such file or directory";
            } else if (w[0] == "LOG" && w[1] == "get") {
                const qint64 off = w[3].toLongLong(), n = w[4].toLongLong();
                const File& f = files.at(w[2]);
                const QByteArray part = f.bytes.mid(off, n);
                if (!part.isEmpty())
                    replies << "LOGDATA " + w[2] + " " + w[3] + " " + part.toBase64();
                replies << QStringLiteral("OK LOG get %1 %2 %3 size=%4 state=%5")
                               .arg(w[2], w[3])
                               .arg(part.size())
                               .arg(f.bytes.size())
                               .arg(f.state);
            } else if (w[0] == "LOG" && w[1] == "sum") {
                const QByteArray& b = files.at(w[2]).bytes;
                replies << QStringLiteral("OK LOG sum %1 %2 sha256=%3")
                               .arg(w[2], w[4],
                                    sum.isEmpty() ? hex(b.left(w[4].toLongLong())) : sum);
            } else {
                replies << "ERR unknown " + w[0];
            }
            // Delivered after send() returns, like a socket would.
            QTimer::singleShot(0, &link, [this, replies, listed] {
                for (const QString& r : replies)
                    link.inject(r);
                if (listed && after_list) after_list();
            });
            return {};
        };
    }
};

// After a flight, its landing and the 10 s tail, the daemon lists: an earlier run's log (no
// facts), a ground log, the flight's log (done) and the next flight's pre-flight log (recording).
const QString kEarlier = QStringLiteral("kestrel-20261214-160000");
const QString kGround = QStringLiteral("kestrel-20261214-170000");
const QString kFlight = QStringLiteral("kestrel-20261214-171000");
const QString kNext = QStringLiteral("kestrel-20261214-171500");
const QString kGroundFacts = QStringLiteral(
    "index=1 start_unix=1797267600.000 duration_s=600.0 flight=no takeoffs=0 airborne_s=0.0");
const QString kFlightFacts = QStringLiteral(
    "index=2 start_unix=1797268200.000 duration_s=284.2 flight=yes takeoffs=1 takeoff_t=12.4 "
    "airborne_s=261.8");
const QString kNextFacts = QStringLiteral(
    "index=3 start_unix=1797268484.200 duration_s=11.3 flight=no takeoffs=0 airborne_s=0.0 "
    "in_flight=no");

void afterALanding(FakeDaemon& d) {
    d.addLog(kEarlier, 'e', {});
    d.addLog(kGround, 'g', kGroundFacts);
    d.addLog(kFlight, 'f', kFlightFacts);
    d.addLog(kNext, 'n', kNextFacts, QStringLiteral("recording"));
}

}  // namespace

void TestLogDownload::parsesOldAndNewLogFileLinesIntoLogs() {
    std::string error;
    const auto logs = catalog(
        {"LOGFILE kestrel-20261214-160000.kbb 1024 done",  // an older daemon: no facts
         "LOGFILE kestrel-20261214-160000.kbb-wal 90000 done",
         "LOGFILE kestrel-20261214-171000.kbb 1024 recording index=2 start_unix=1797268200.250 "
         "duration_s=84.2 flight=yes takeoffs=2 takeoff_t=12.4 airborne_s=61.8 in_flight=yes "
         "colour=red",  // a key this station does not know: ignored
         "LOGFILE kestrel-20261214-171000.kbb-wal 5000 recording index=2 "
         "start_unix=1797268200.250 duration_s=84.2 flight=yes takeoffs=2 takeoff_t=12.4 "
         "airborne_s=61.8 in_flight=yes"},
        &error);
    QVERIFY2(error.empty(), error.c_str());
    QCOMPARE(logs.size(), std::size_t(2));
    const RemoteLog& old = logs[0];
    QCOMPARE(old.name, std::string("kestrel-20261214-160000"));
    QVERIFY(old.complete() && !old.recording && !old.factsKnown());
    QCOMPARE(old.size(), std::uint64_t(91024));
    QVERIFY(std::isnan(old.start_unix) && std::isnan(old.duration_s));
    const RemoteLog& now = logs[1];
    QVERIFY(now.complete() && now.recording);
    QCOMPARE(now.flight, std::optional<bool>(true));
    QCOMPARE(now.in_flight, std::optional<bool>(true));
    QCOMPARE(now.index, std::int64_t(2));
    QCOMPARE(now.takeoffs, 2);
    QCOMPARE(now.start_unix, 1797268200.25);
    QCOMPARE(now.duration_s, 84.2);
    QCOMPARE(now.takeoff_t, 12.4);
    QCOMPARE(now.airborne_s, 61.8);
    QCOMPARE(now.main_size, std::uint64_t(1024));
    QCOMPARE(now.wal_size, std::uint64_t(5000));
    QVERIFY(LogChooserDialog::flightText(now).contains(QStringLiteral("in flight now")));
    QVERIFY(LogChooserDialog::flightText(old).contains(QStringLiteral("not known")));
    QCOMPARE(LogChooserDialog::durationText(now), QStringLiteral("1 min 24 s so far"));

    // Malformed lines: a precise error, nothing added.
    for (const std::string& bad :
         {std::string("LOGFILE kestrel-20261214-160000.kbb 1024 lost"),
          std::string("LOGFILE notes.txt 10 done"),
          std::string("LOGFILE kestrel-20261214-160000.kbb 10 done flight=maybe"),
          std::string("LOGFILE kestrel-20261214-160000.kbb 10 done index=2"),
          std::string("LOGFILE kestrel-20261214-160000.kbb 10 done flight=yes takeoff_t=soon")}) {
        std::vector<RemoteLog> none;
        std::string why;
        QVERIFY2(!kestrel::station::addLogFile(none, parsed(bad), &why), bad.c_str());
        QVERIFY(none.empty());
        QVERIFY2(why.rfind("malformed LOGFILE line (", 0) == 0, why.c_str());
    }
}

void TestLogDownload::preselectsTheMostRecentLogThatHoldsAFlight() {
    using kestrel::station::preselectLog;
    std::string error;
    auto pick = [&](const std::vector<std::string>& lines) {
        const auto logs = catalog(lines, &error);
        const auto i = preselectLog(logs);
        return i ? logs[*i].name : std::string("none");
    };
    auto files = [](const std::string& name, const std::string& state, const std::string& facts) {
        const std::string tail = facts.empty() ? "" : " " + facts;
        return std::vector<std::string>{"LOGFILE " + name + ".kbb 1024 " + state + tail,
                                        "LOGFILE " + name + ".kbb-wal 9000 " + state + tail};
    };
    auto join = [](std::initializer_list<std::vector<std::string>> parts) {
        std::vector<std::string> out;
        for (const auto& p : parts)
            out.insert(out.end(), p.begin(), p.end());
        return out;
    };
    const std::string flown =
        "index=1 start_unix=100.000 duration_s=90.0 flight=yes takeoffs=1 "
        "takeoff_t=5.0 airborne_s=70.0";
    const std::string ground =
        "index=2 start_unix=190.000 duration_s=11.0 flight=no takeoffs=0 "
        "airborne_s=0.0";
    // After the landing + 10 s: the flight's log, not the newer pre-flight log.
    QCOMPARE(pick(join({files("kestrel-20261214-170000", "done", flown),
                        files("kestrel-20261214-170130", "recording", ground + " in_flight=no")})),
             std::string("kestrel-20261214-170000"));
    // Airborne: the log being recorded holds the flight.
    QCOMPARE(pick(join({files("kestrel-20261214-170000", "done", flown),
                        files("kestrel-20261214-170130", "recording",
                              "index=2 start_unix=190.000 duration_s=40.0 flight=yes takeoffs=1 "
                              "takeoff_t=30.0 airborne_s=10.0 in_flight=yes")})),
             std::string("kestrel-20261214-170130"));
    // Of two flights the later; an older daemon's lines (no facts) and ground logs are never it.
    QCOMPARE(pick(join({files("kestrel-20261214-160000", "done", ""),
                        files("kestrel-20261214-170000", "done", flown),
                        files("kestrel-20261214-170130", "done",
                              "index=2 start_unix=190.000 duration_s=60.0 flight=yes takeoffs=1 "
                              "takeoff_t=3.0 airborne_s=40.0"),
                        files("kestrel-20261214-170300", "recording", ground)})),
             std::string("kestrel-20261214-170130"));
    QCOMPARE(pick(join({files("kestrel-20261214-160000", "done", ""),
                        files("kestrel-20261214-170130", "recording", ground)})),
             std::string("none"));
    // A finished log is one file (BLACKBOX.md §1.3): offered alone. The log being recorded is
    // two files: without its -wal it cannot be downloaded, so it is not offered.
    QCOMPARE(pick({"LOGFILE kestrel-20261214-170000.kbb 1024 done " + flown}),
             std::string("kestrel-20261214-170000"));
    QCOMPARE(pick({"LOGFILE kestrel-20261214-170130.kbb 1024 recording "
                   "index=2 start_unix=190.000 duration_s=40.0 flight=yes takeoffs=1 "
                   "takeoff_t=30.0 airborne_s=10.0 in_flight=yes"}),
             std::string("none"));
    QVERIFY2(error.empty(), error.c_str());
}

void TestLogDownload::listPhaseEmitsTheParsedListAndThePreselection() {
    FakeDaemon d;
    afterALanding(d);
    LogDownload download(d.link);
    QVERIFY(download.list());
    QVERIFY(!download.list());  // busy
    QString error;
    const auto logs = awaitList(download, &error);
    QVERIFY2(logs, qPrintable(error));
    QCOMPARE(logs->size(), std::size_t(4));
    QCOMPARE(QString::fromStdString((*logs)[0].name), kEarlier);
    QVERIFY(!(*logs)[0].factsKnown());
    QCOMPARE((*logs)[3].recording, true);
    QVERIFY(download.preselected());
    QCOMPARE(QString::fromStdString(download.logs()[*download.preselected()].name), kFlight);
    QVERIFY(!download.busy());
    QVERIFY(d.link.sentVerb(QStringLiteral("LOG")) == QStringList{QStringLiteral("LOG list")});
}

void TestLogDownload::downloadsSeveralLogsInOneGoWithOverallProgress() {
    QTemporaryDir dir;
    FakeDaemon d;
    afterALanding(d);
    LogDownload download(d.link);
    QSignalSpy finished_one(&download, &LogDownload::logFinished);
    QSignalSpy overall(&download, &LogDownload::overallProgress);
    QVERIFY(download.download(dir.path(), {kEarlier, kFlight}));
    QString error;
    const QStringList paths = await(download, &error);
    QVERIFY2(paths.size() == 2, qPrintable(error));
    QCOMPARE(paths[0], dir.filePath(kEarlier + ".kbb"));
    QCOMPARE(paths[1], dir.filePath(kFlight + ".kbb"));
    QCOMPARE(finished_one.count(), 2);
    for (const QString& name : {kEarlier, kFlight})
        for (const QString& suffix : {QStringLiteral(".kbb"), QStringLiteral(".kbb-wal")})
            QCOMPARE(readAll(dir.filePath(name + suffix)), d.files.at(name + suffix).bytes);
    QVERIFY(!QFile::exists(dir.filePath(kGround + ".kbb")));  // only the chosen ones
    QVERIFY(overall.count() >= 4);
    QCOMPARE(overall.last().at(0).toLongLong(), qint64(16000));  // 2 logs × (3000 + 5000)
    QCOMPARE(overall.last().at(1).toLongLong(), qint64(16000));
    for (int i = 1; i < overall.count(); ++i)
        QVERIFY(overall.at(i).at(0).toLongLong() >= overall.at(i - 1).at(0).toLongLong());
}

void TestLogDownload::noNamesDownloadsTheLastFlightNotTheNewestLog() {
    QTemporaryDir dir;
    FakeDaemon d;
    afterALanding(d);
    LogDownload download(d.link);
    QVERIFY(download.download(dir.path()));
    QString error;
    const QStringList paths = await(download, &error);
    QVERIFY2(paths == QStringList{dir.filePath(kFlight + ".kbb")}, qPrintable(error));
    QVERIFY(!QFile::exists(dir.filePath(kNext + ".kbb")));
}

void TestLogDownload::aLogDeletedBetweenListAndGetFailsWithItsName() {
    QTemporaryDir dir;
    {
        // Gone before the download's own list: refused before anything is fetched.
        FakeDaemon d;
        afterALanding(d);
        LogDownload download(d.link);
        QVERIFY(download.list());
        QString error;
        QVERIFY(awaitList(download, &error));
        d.files.erase(kGround + ".kbb");
        d.files.erase(kGround + ".kbb-wal");
        QVERIFY(download.download(dir.path(), {kFlight, kGround}));
        QVERIFY(await(download, &error).isEmpty());
        QVERIFY2(error.contains(QStringLiteral("no longer lists the log ") + kGround),
                 qPrintable(error));
        QVERIFY(d.link.sentVerb(QStringLiteral("LOG")).filter(QStringLiteral("get")).isEmpty());
    }
    {
        // Deleted on the vehicle right after the list the download made: the daemon's ERR for
        // the get, with the file's name, and the logs before it stay complete.
        FakeDaemon d;
        afterALanding(d);
        d.after_list = [&] {
            d.files.erase(kGround + ".kbb");
            d.files.erase(kGround + ".kbb-wal");
        };
        LogDownload download(d.link);
        QSignalSpy finished_one(&download, &LogDownload::logFinished);
        QVERIFY(download.download(dir.path(), {kFlight, kGround}));
        QString error;
        QVERIFY(await(download, &error).isEmpty());
        QVERIFY2(error.contains(kGround + ".kbb can no longer be fetched from the vehicle"),
                 qPrintable(error));
        QVERIFY2(error.contains(QStringLiteral("no log file")), qPrintable(error));
        QCOMPARE(finished_one.count(), 1);
        QCOMPARE(readAll(dir.filePath(kFlight + ".kbb-wal")),
                 d.files.at(kFlight + ".kbb-wal").bytes);
    }
}

void TestLogDownload::chooserDialogChecksTheLastFlightAndDownloadsTheChecked() {
    QTemporaryDir dir;
    FakeDaemon d;
    afterALanding(d);
    LogDownload download(d.link);
    LogChooserDialog dialog(download, dir.path());
    dialog.show();
    QTRY_COMPARE_WITH_TIMEOUT(dialog.table()->topLevelItemCount(), 4, 5000);
    QTreeWidget* t = dialog.table();
    // Newest first; the flight's log (not the newer pre-flight one) is checked.
    QCOMPARE(t->topLevelItem(0)->text(LogChooserDialog::Name), kNext);
    QCOMPARE(t->topLevelItem(1)->text(LogChooserDialog::Name), kFlight);
    QCOMPARE(dialog.checkedLogs(), QStringList{kFlight});
    QCOMPARE(t->currentItem(), t->topLevelItem(1));
    QCOMPARE(t->topLevelItem(0)->text(LogChooserDialog::State), QStringLiteral("recording"));
    QCOMPARE(t->topLevelItem(1)->text(LogChooserDialog::State), QStringLiteral("done"));
    QCOMPARE(t->topLevelItem(1)->text(LogChooserDialog::Flight),
             QStringLiteral("flight: take-off at 12.4 s, 4 min 22 s airborne"));
    QCOMPARE(t->topLevelItem(1)->text(LogChooserDialog::Duration), QStringLiteral("4 min 44 s"));
    QCOMPARE(t->topLevelItem(2)->text(LogChooserDialog::Flight),
             QStringLiteral("no flight (on the ground only)"));
    QVERIFY(t->topLevelItem(3)->text(LogChooserDialog::Flight).contains("not known"));
    QCOMPARE(t->topLevelItem(3)->text(LogChooserDialog::Start), QStringLiteral("not known"));
    QVERIFY(!t->topLevelItem(1)->text(LogChooserDialog::Start).contains("not known"));
    QVERIFY(dialog.statusText().contains(QStringLiteral("most recent flight")));

    // The operator adds the earlier run's log and downloads both.
    dialog.setChecked(kEarlier, true);
    QCOMPARE(dialog.checkedLogs(), (QStringList{kEarlier, kFlight}));
    QSignalSpy done(&download, &LogDownload::finished);
    QVERIFY(dialog.downloadChecked());
    QTRY_COMPARE_WITH_TIMEOUT(done.count(), 1, 10000);
    QCOMPARE(done.first().first().toStringList(),
             (QStringList{dir.filePath(kEarlier + ".kbb"), dir.filePath(kFlight + ".kbb")}));
    QVERIFY(dialog.statusText().startsWith(QStringLiteral("Downloaded and verified")));

    // Nothing checked: refused with a reason, nothing sent.
    dialog.setChecked(kEarlier, false);
    dialog.setChecked(kFlight, false);
    const int sent = d.link.sent.size();
    QVERIFY(!dialog.downloadChecked());
    QVERIFY(dialog.statusText().contains(QStringLiteral("at least one")));
    QCOMPARE(d.link.sent.size(), sent);
}

void TestLogDownload::checksumMismatchRemovesTheLocalCopyAndFails() {
    QTemporaryDir dir;
    FakeDaemon d;
    d.addLog(kFlight, 'k', kFlightFacts);
    d.sum = QString(64, QLatin1Char('0'));
    LogDownload download(d.link);
    QVERIFY(download.download(dir.path(), {kFlight}));
    QString error;
    QVERIFY(await(download, &error).isEmpty());
    QVERIFY2(error.contains(QStringLiteral("checksum mismatch")), qPrintable(error));
    QVERIFY(!QFile::exists(dir.filePath(kFlight + ".kbb")));

    d.sum.clear();  // the real digest from now on
    QVERIFY(download.download(dir.path(), {kFlight}));
    const QStringList paths = await(download, &error);
    QVERIFY2(paths.size() == 1, qPrintable(error));
    QCOMPARE(readAll(paths[0]), d.files.at(kFlight + ".kbb").bytes);
    QCOMPARE(readAll(paths[0] + "-wal"), d.files.at(kFlight + ".kbb-wal").bytes);
}

void TestLogDownload::repliesToOtherCommandsAreNotTakenForOurs() {
    QTemporaryDir dir;
    FakeDaemon d;
    d.addLog(kFlight, 'k', kFlightFacts);
    LogDownload download(d.link);
    // A command sent before the download: its ERR arrives after the download has started.
    d.link.send(QStringLiteral("FROB 1"));
    QVERIFY(download.download(dir.path()));
    // Other commands while it runs, each answered with ERR in between the download's replies.
    QTimer other;
    connect(&other, &QTimer::timeout, &d.link, [&] { d.link.send(QStringLiteral("FROB 2")); });
    other.start(1);
    QString error;
    const QStringList paths = await(download, &error);
    other.stop();
    QVERIFY2(paths.size() == 1, qPrintable(error));
    QCOMPARE(readAll(paths[0] + "-wal"), d.files.at(kFlight + ".kbb-wal").bytes);
    QVERIFY(d.link.sentVerb(QStringLiteral("FROB")).size() > 1);
}

QTEST_MAIN(TestLogDownload)
#include "tst_log_download.moc"
