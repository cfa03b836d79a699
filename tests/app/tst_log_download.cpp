// LogDownload: the station fetches a black-box log over RLLC LOG — against the real
// kestrel-onboard --sim (download, verify, open, resume after an interruption) and a test double
// (checksum mismatch, refusal, other commands interleaved).
#include <QDir>
#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>

#include "kestrel/protocol/blackbox/log_reader.h"
#include "kestrel/protocol/key_file.h"
#include "kestrel/station/log_download.h"
#include "kestrel/station/tcp_link.h"
#include "recording_link.h"

using kestrel::station::LogDownload;

class TestLogDownload : public QObject {
    Q_OBJECT
  private slots:
    void downloadsVerifiesAndResumesFromTheRealDaemon();
    void checksumMismatchRemovesTheLocalCopyAndFails();
    void repliesToOtherCommandsAreNotTakenForOurs();
};

namespace {

QByteArray readAll(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

// Waits for finished or failed; returns the main path, or "" with the failure in `error`.
QString await(LogDownload& d, QString* error, int timeout_ms = 30000) {
    QSignalSpy done(&d, &LogDownload::finished), bad(&d, &LogDownload::failed);
    for (int waited = 0; done.isEmpty() && bad.isEmpty() && waited < timeout_ms; waited += 50)
        QTest::qWait(50);
    if (!bad.isEmpty()) *error = bad.first().first().toString();
    if (done.isEmpty() && bad.isEmpty()) *error = QStringLiteral("timed out");
    return done.isEmpty() ? QString() : done.first().first().toString();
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
    QSignalSpy progress(&download, &LogDownload::progress);
    QVERIFY(download.start(local));
    QVERIFY(!download.start(local));  // busy
    QString error;
    const QString path = await(download, &error);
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
    QVERIFY(download.start(local));
    const QString again = await(download, &error);
    QVERIFY2(again == path, qPrintable(error));
    const QByteArray second = readAll(wal);
    QVERIFY(second.size() > first.size());
    QVERIFY(second.startsWith(first));
    log = kestrel::protocol::blackbox::LogReader::open(path.toStdString(), &reader_error);
    QVERIFY2(log, reader_error.c_str());

    link.close();
    daemon.terminate();
    QVERIFY(daemon.waitForFinished(10000));
}

// A scripted daemon: LOG list → one log of 3000 bytes; get → the bytes; sum → `sum`.
struct FakeDaemon {
    RecordingLink link;
    QByteArray content = QByteArray(3000, 'k');
    QString sum;
    QStringList extra_replies;  // sent (in order) before each LOG reply, for other commands
    FakeDaemon() {
        link.setConnected(true);
        link.responder = [this](const QString& line) -> QString {
            QStringList replies;
            const QStringList w = line.split(' ');
            if (w[0] == "PING") {
                replies << "PONG " + w.value(1);
            } else if (line == "LOG list") {
                replies << "LOGFILE kestrel-20261214-170512.kbb 3000 done"
                        << "LOGFILE kestrel-20261214-170512.kbb-wal 3000 done"
                        << "OK LOG list 2";
            } else if (w[0] == "LOG" && w[1] == "get") {
                const qint64 off = w[3].toLongLong(), n = w[4].toLongLong();
                const QByteArray part = content.mid(off, n);
                replies << "LOGDATA " + w[2] + " " + w[3] + " " + part.toBase64();
                replies << QStringLiteral("OK LOG get %1 %2 %3 size=3000 state=done")
                               .arg(w[2], w[3])
                               .arg(part.size());
            } else if (w[0] == "LOG" && w[1] == "sum") {
                replies << QStringLiteral("OK LOG sum %1 0 %2 sha256=%3").arg(w[2], w[4], sum);
            } else {
                replies << "ERR unknown " + w[0];
            }
            // Delivered after send() returns, like a socket would.
            QTimer::singleShot(0, &link, [this, replies] {
                for (const QString& r : replies)
                    link.inject(r);
            });
            return {};
        };
    }
};

void TestLogDownload::checksumMismatchRemovesTheLocalCopyAndFails() {
    QTemporaryDir dir;
    FakeDaemon d;
    d.sum = QString(64, QLatin1Char('0'));
    LogDownload download(d.link);
    QVERIFY(download.start(dir.path()));
    QString error;
    QVERIFY(await(download, &error).isEmpty());
    QVERIFY2(error.contains(QStringLiteral("checksum mismatch")), qPrintable(error));
    QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("kestrel-20261214-170512.kbb"))));

    d.sum = QString::fromLatin1(
        QCryptographicHash::hash(d.content, QCryptographicHash::Sha256).toHex());
    QVERIFY(download.start(dir.path()));
    const QString path = await(download, &error);
    QVERIFY2(!path.isEmpty(), qPrintable(error));
    QCOMPARE(readAll(path), d.content);
    QCOMPARE(readAll(path + "-wal"), d.content);
}

void TestLogDownload::repliesToOtherCommandsAreNotTakenForOurs() {
    QTemporaryDir dir;
    FakeDaemon d;
    d.sum = QString::fromLatin1(
        QCryptographicHash::hash(d.content, QCryptographicHash::Sha256).toHex());
    LogDownload download(d.link);
    // A command sent before the download: its ERR arrives after the download has started.
    d.link.send(QStringLiteral("FROB 1"));
    QVERIFY(download.start(dir.path()));
    // Other commands while it runs, each answered with ERR in between the download's replies.
    QTimer other;
    connect(&other, &QTimer::timeout, &d.link, [&] { d.link.send(QStringLiteral("FROB 2")); });
    other.start(1);
    QString error;
    const QString path = await(download, &error);
    other.stop();
    QVERIFY2(!path.isEmpty(), qPrintable(error));
    QCOMPARE(readAll(path + "-wal"), d.content);
    QVERIFY(d.link.sentVerb(QStringLiteral("FROB")).size() > 1);
}

QTEST_MAIN(TestLogDownload)
#include "tst_log_download.moc"
