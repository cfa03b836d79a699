// Replay: ReplayTimeline/ReplayClock (pure) and ReplayLink on a written log (play, pause, speed,
// seek with rebuild, step, jump to a message), and determinism against the real daemon: the MAP
// updates and TEL a live station received equal those its session's replay feeds.
#include <QProcess>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include "kestrel/protocol/blackbox/log_writer.h"
#include "kestrel/protocol/key_file.h"
#include "kestrel/protocol/message.h"
#include "kestrel/protocol/telemetry.h"
#include "kestrel/station/link/replay_link.h"
#include "kestrel/station/link/tcp_link.h"

namespace bb = kestrel::protocol::blackbox;
using kestrel::station::LinkStatus;
using kestrel::station::ReplayClock;
using kestrel::station::ReplayLink;
using kestrel::station::ReplayTimeline;

class TestReplay : public QObject {
    Q_OBJECT
  private slots:
    void clockClampsSpeedAndPositionAndStopsAtTheEnd();
    void timelineTakesOneSessionsOutgoingLinesInOrder();
    void linkPlaysSeeksStepsAndJumpsToMessages();
    void replayFeedsTheStationWhatItReceivedLive();
    void aHeadlessMissionReplaysFromItsStreams();
};

namespace {

std::string tel(double t, double z) {
    kestrel::rllc::Telemetry tel;
    tel.t = t;
    tel.z = z;
    return kestrel::rllc::formatLine(kestrel::rllc::toMessage(tel));
}

// A log with two sessions: 1 = pilot (TEL every 0.1 s for 2 s, two MSGs), 2 = observer.
QString writeLog(const QTemporaryDir& dir) {
    const std::string path = dir.filePath("kestrel-20261214-170512.kbb").toStdString();
    std::string error;
    auto w = bb::LogWriter::create(path, {"", 0, "test", "", 0, ""}, {}, &error);
    if (!w) qFatal("%s", error.c_str());
    auto out = [&](double t, std::int64_t s, const std::string& line) {
        w->append(bb::RllcRecord{t, s, "out", line});
    };
    out(0.0, 1, "HELLO RLLC/1 kestrel-onboard test");
    out(0.0, 1, "OK pilot");
    w->append(bb::RllcRecord{0.01, 1, "in", "STREAM map on"});
    out(0.0, 2, "OK observer");
    for (int k = 0; k <= 20; ++k) {
        out(0.1 * k, 1, tel(0.1 * k, 0.05 * k));
        if (k == 5) out(0.5, 1, "MSG info Control Take-off");
        if (k == 15) out(1.5, 1, "MSG warning Safety Low battery");
        out(0.1 * k, 2, tel(0.1 * k, 0.05 * k));
    }
    w->commit();
    w->close(2.0);
    return QString::fromStdString(path);
}

}  // namespace

void TestReplay::clockClampsSpeedAndPositionAndStopsAtTheEnd() {
    ReplayClock c(1.0, 3.0);
    QCOMPARE(c.position(), 1.0);
    QCOMPARE(c.setSpeed(50), 10.0);
    QCOMPARE(c.setSpeed(0.01), 0.1);
    QCOMPARE(c.setSpeed(2), 2.0);
    QCOMPARE(c.advance(1.0), 1.0);  // paused: no motion
    c.play();
    QCOMPARE(c.advance(0.25), 1.5);
    QCOMPARE(c.seek(-4), 1.0);
    QCOMPARE(c.seek(9), 3.0);
    QVERIFY(!c.playing());  // the end pauses
    c.seek(2.5);
    c.play();
    QCOMPARE(c.advance(5.0), 3.0);
    QVERIFY(!c.playing());
}

void TestReplay::timelineTakesOneSessionsOutgoingLinesInOrder() {
    std::vector<bb::RllcRecord> r{{0.0, 1, "out", "OK pilot"},    {0.2, 1, "out", "TEL t=0.2"},
                                  {0.1, 1, "in", "PING x"},       {0.15, 1, "out", "MSG info A b"},
                                  {0.0, 2, "out", "OK observer"}, {0.3, 1, "out", "TEL t=0.3"}};
    const auto sessions = ReplayTimeline::sessions(r);
    QCOMPARE(sessions.size(), std::size_t(2));
    QCOMPARE(sessions[0].lines_out, std::size_t(4));
    QVERIFY(sessions[0].role == kestrel::rllc::Role::Pilot);
    QVERIFY(sessions[1].role == kestrel::rllc::Role::Observer);
    const auto tl = ReplayTimeline::fromRecords(r, 1);
    QCOMPARE(tl.size(), std::size_t(4));
    QCOMPARE(tl.at(2).text, std::string("MSG info A b"));
    QCOMPARE(tl.at(2).t, 0.2);  // written after a 0.2 s line: never due before it
    QCOMPARE(tl.messages().size(), std::size_t(1));
    QCOMPARE(tl.upperBound(0.2), std::size_t(3));
    QCOMPARE(tl.upperBound(-1), std::size_t(0));
}

void TestReplay::linkPlaysSeeksStepsAndJumpsToMessages() {
    QTemporaryDir dir;
    const QString path = writeLog(dir);
    ReplayLink link;
    QString error;
    QVERIFY(!link.load(dir.filePath("missing.kbb"), std::nullopt, &error));
    QVERIFY(!error.isEmpty());
    QVERIFY(!link.load(path, 7, &error));
    QVERIFY2(link.load(path, std::nullopt, &error), qPrintable(error));
    QCOMPARE(link.session(), std::int64_t(1));  // the pilot's
    QCOMPARE(link.sessions().size(), std::size_t(2));

    QSignalSpy tel(&link, &ReplayLink::telemetryReceived);
    QSignalSpy msgs(&link, &ReplayLink::messageReceived);
    QSignalSpy status(&link, &ReplayLink::statusChanged);
    link.open();
    QCOMPARE(link.status().state, LinkStatus::State::Connected);
    QVERIFY(link.status().role == kestrel::rllc::Role::Pilot);
    QCOMPARE(tel.count(), 1);  // the t = 0 line
    QVERIFY(!link.send(QStringLiteral("TAKEOFF 1")));

    link.step();
    QCOMPARE(tel.count(), 2);
    QCOMPARE(link.position(), 0.1);

    link.seek(1.0);  // forward: the lines in between, no rebuild
    QCOMPARE(tel.count(), 11);
    QCOMPARE(msgs.count(), 1);
    const int statuses = status.count();
    link.seek(0.35);  // backwards: Disconnected, Connected, lines from the start again
    QCOMPARE(status.count(), statuses + 2);
    QCOMPARE(tel.count(), 11 + 4);  // t = 0, 0.1, 0.2, 0.3
    QVERIFY(qAbs(tel.last().first().value<kestrel::rllc::Telemetry>().t - 0.3) < 1e-6);

    QVERIFY(link.jumpToMessage(1));
    QCOMPARE(link.position(), 1.5);
    QCOMPARE(msgs.last().at(2).toString(), QStringLiteral("Low battery"));
    QVERIFY(!link.jumpToMessage(2));

    // Play at 10×: the remaining 0.5 s of flight in ≈ 50 ms of wall time, then it pauses.
    QCOMPARE(link.setSpeed(20), 10.0);
    link.play();
    QTRY_VERIFY_WITH_TIMEOUT(!link.playing(), 5000);
    QCOMPARE(link.position(), 2.0);
    QCOMPARE(tel.last().first().value<kestrel::rllc::Telemetry>().t, 2.0);
    link.seek(0.0);
    link.setSpeed(1);
    link.play();
    QTest::qWait(120);
    link.pause();
    const double paused_at = link.position();
    QVERIFY(paused_at > 0.0 && paused_at < 1.0);
    QTest::qWait(100);
    QCOMPARE(link.position(), paused_at);
}

void TestReplay::replayFeedsTheStationWhatItReceivedLive() {
    QTemporaryDir dir;
    const std::string key = kestrel::rllc::makeRandomKey();
    const QString key_file = dir.filePath(QStringLiteral("rllc.key"));
    QVERIFY(kestrel::rllc::writeKeyFile(key_file.toStdString(), key).ok);
    const QString logs = dir.filePath(QStringLiteral("onboard"));
    QProcess daemon;
    daemon.start(QStringLiteral(KESTREL_ONBOARD_PATH),
                 {"--listen", "127.0.0.1:0", "--key-file", key_file, "--blackbox", logs, "--sim",
                  "arena", "--speed", "4"});
    QVERIFY(daemon.waitForStarted(5000));
    quint16 port = 0;
    for (int i = 0; i < 200 && port == 0; ++i) {
        daemon.waitForReadyRead(100);
        const auto m = QRegularExpression(QStringLiteral("listening 127\\.0\\.0\\.1:(\\d+)"))
                           .match(QString::fromUtf8(daemon.peek(4096)));
        if (m.hasMatch()) port = static_cast<quint16>(m.captured(1).toUInt());
    }
    QVERIFY(port != 0);

    // Live: the station's link with the map stream on, until some map has come in.
    std::vector<kestrel::rllc::MapUpdate> live_maps;
    int live_tel = 0;
    {
        kestrel::station::TcpLink link;
        connect(&link, &kestrel::station::Link::mapReceived,
                [&](const kestrel::rllc::MapUpdate& u) { live_maps.push_back(u); });
        connect(&link, &kestrel::station::Link::telemetryReceived,
                [&](const kestrel::rllc::Telemetry&) { ++live_tel; });
        link.open({QStringLiteral("127.0.0.1"), port, QString::fromStdString(key)});
        QTRY_VERIFY_WITH_TIMEOUT(link.status().state == LinkStatus::State::Connected, 10000);
        QVERIFY(link.send(QStringLiteral("STREAM map on")));
        QTRY_VERIFY_WITH_TIMEOUT(live_maps.size() >= 3 && live_tel > 20, 20000);
        daemon.terminate();  // the daemon ends the recording; the link then loses the daemon
        QVERIFY(daemon.waitForFinished(10000));
        QTRY_VERIFY_WITH_TIMEOUT(link.status().state != LinkStatus::State::Connected, 5000);
        link.close();
    }

    QString log_path;
    for (const QString& f : QDir(logs).entryList({QStringLiteral("*.kbb")}))
        log_path = QDir(logs).filePath(f);
    QVERIFY(!log_path.isEmpty());
    ReplayLink replay;
    QString error;
    QVERIFY2(replay.load(log_path, std::nullopt, &error), qPrintable(error));
    std::vector<kestrel::rllc::MapUpdate> replayed_maps;
    int replayed_tel = 0;
    connect(&replay, &kestrel::station::Link::mapReceived,
            [&](const kestrel::rllc::MapUpdate& u) { replayed_maps.push_back(u); });
    connect(&replay, &kestrel::station::Link::telemetryReceived,
            [&](const kestrel::rllc::Telemetry&) { ++replayed_tel; });
    replay.open();
    replay.seek(replay.timeline().end());
    QCOMPARE(replayed_tel, live_tel);
    QCOMPARE(replayed_maps.size(), live_maps.size());
    for (std::size_t i = 0; i < live_maps.size(); ++i) {
        QCOMPARE(replayed_maps[i].seq, live_maps[i].seq);
        QVERIFY(replayed_maps[i].points == live_maps[i].points);
    }
}

// A mission flown without a station (`--mission … --headless`) records no RLLC line: its replay
// is made of its streams — TEL for the whole flight, the scans and a map rebuilt from them, the
// daemon's messages.
void TestReplay::aHeadlessMissionReplaysFromItsStreams() {
    QTemporaryDir dir;
    const QString logs = dir.filePath(QStringLiteral("onboard"));
    QProcess daemon;
    daemon.setProcessChannelMode(QProcess::MergedChannels);
    daemon.start(QStringLiteral(KESTREL_ONBOARD_PATH),
                 {"--sim", "arena", "--mission", KESTREL_HOP_MISSION, "--headless", "--speed",
                  "max", "--seed", "1", "--blackbox", logs});
    QVERIFY(daemon.waitForStarted(5000));
    QVERIFY(daemon.waitForFinished(50000));
    QVERIFY2(daemon.exitCode() == 0, daemon.readAll().constData());
    // The flight's log is the largest (the daemon may have opened the next, empty one).
    QStringList flights;
    for (const QString& f :
         QDir(logs).entryList({QStringLiteral("*.kbb")}, QDir::Files, QDir::Size))
        flights << QDir(logs).filePath(f);
    QVERIFY(!flights.isEmpty());

    ReplayLink replay;
    QString error;
    QVERIFY2(replay.load(flights.first(), std::nullopt, &error), qPrintable(error));
    QVERIFY(replay.source() == ReplayLink::Source::Streams);
    QVERIFY(replay.sessions().empty());
    int tel = 0, scans = 0, messages = 0;
    std::size_t map_points = 0;
    double max_z = 0, last_t = -1;
    bool in_order = true;
    connect(&replay, &kestrel::station::Link::telemetryReceived,
            [&](const kestrel::rllc::Telemetry& t) {
                ++tel;
                max_z = std::max(max_z, t.z);
                in_order = in_order && t.t >= last_t;
                last_t = t.t;
            });
    connect(&replay, &kestrel::station::Link::scanReceived,
            [&](const kestrel::rllc::ScanLine&) { ++scans; });
    connect(&replay, &kestrel::station::Link::mapReceived,
            [&](const kestrel::rllc::MapUpdate& u) { map_points += u.points.size(); });
    connect(&replay, &kestrel::station::Link::messageReceived,
            [&](kestrel::rllc::Level, const QString&, const QString&) { ++messages; });
    QSignalSpy problems(&replay, &kestrel::station::Link::problem);
    replay.open();
    replay.seek(replay.timeline().end());
    // The hop climbs to 1 m: its TEL show it, 25 a second of flight, in time order.
    const double duration = replay.timeline().end() - replay.timeline().start();
    QVERIFY2(tel >= static_cast<int>(24 * duration), qPrintable(QString::number(tel)));
    QVERIFY(in_order);
    QVERIFY2(max_z > 0.9, qPrintable(QString::number(max_z)));
    QVERIFY(scans >= static_cast<int>(9 * duration));
    QVERIFY2(map_points > 1000, qPrintable(QString::number(map_points)));
    QVERIFY(messages > 0);
    QCOMPARE(problems.count(), 0);  // every made line decodes
    QCOMPARE(replay.sendAttempts(), std::size_t(0));
}

QTEST_MAIN(TestReplay)
#include "tst_replay.moc"
