// Replaying any flight in the station's window (issue 23 §1): a log without an RLLC session
// replays from its recorded streams (TEL to the instruments, scans and the rebuilt map to the map,
// messages at their recorded times); replay mode turns every control off, sends and attempts
// nothing and counts no warning; a station-flown log still replays its session.
#include <QAction>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QMenu>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <numbers>

#include "kestrel/protocol/blackbox/log_writer.h"
#include "kestrel/protocol/message.h"
#include "kestrel/protocol/stream_codec.h"
#include "kestrel/protocol/telemetry.h"
#include "kestrel/station/link/replay_link.h"
#include "kestrel/station/main_window.h"
#include "kestrel/station/pilot/gamepad_pilot.h"
#include "kestrel/station/pilot/station_controls.h"
#include "kestrel/station/pilot/telemetry_panel.h"
#include "kestrel/widgets/connection_indicator.h"
#include "kestrel/widgets/height_slider.h"
#include "kestrel/widgets/map_view.h"
#include "kestrel/widgets/message_log_model.h"
#include "kestrel/widgets/message_log_view.h"
#include "kestrel/widgets/rllc_console.h"

namespace bb = kestrel::protocol::blackbox;
using namespace kestrel::station;
using kestrel::widgets::MessageLevel;

namespace {

constexpr double kStartUnix = 1797267912.25;  // 2026-12-14T17:05:12.250Z

// A headless mission's log, 3 s: take-off at 0.5 s, climbing to 1 m by 2.5 s (estimate, setpoint,
// truth at 100 Hz), 40 Hz sweeps of 360 beams seeing a 2 m ring, a message at 0.5 s and a warning
// at 2.0 s. No RLLC rows at all. `rllc`: rows to add (a session) before the streams.
QString writeLog(const QTemporaryDir& dir, const QString& name,
                 const std::vector<bb::RllcRecord>& rllc = {}) {
    const std::string path = dir.filePath(name).toStdString();
    bb::FlightHeader h;
    h.start_wall_time = "2026-12-14T17:05:12.250Z";
    h.start_unix = kStartUnix;
    h.daemon_version = "test";
    h.scenario = "unit";
    h.lidar_mount = {0.0, 0.0, 0.1, 0.0};
    std::string error;
    auto w = bb::LogWriter::create(path, h, bb::WriterOptions{bb::SyncMode::Normal}, &error);
    if (!w) qFatal("%s", error.c_str());
    for (const auto& r : rllc)
        w->append(r);
    w->append(bb::EventRecord{0.0, "state", "flight_state", "landed"});
    w->append(bb::EventRecord{0.5, "state", "flight_state", "landed -> takeoff"});
    w->append(bb::EventRecord{2.5, "state", "flight_state", "takeoff -> hold"});
    for (int k = 0; k <= 300; ++k) {
        const double t = 0.01 * k;
        const double z = std::clamp((t - 0.5) / 2.0, 0.0, 1.0);
        w->append(bb::EstimatorRecord{t, 0, 0, z, 0, 0, 0, 0, 0, 0});
        w->append(bb::SetpointRecord{t, 0, 0, t >= 0.5 ? 1.0 : 0.0, 0, 0, 0, 0});
        bb::TruthRecord tr;
        tr.t = t, tr.z = z, tr.battery_percent = 95;
        w->append(tr);
        w->append(bb::CommandRecord{t, 0, 0, 0, 0.5, t >= 0.5});
        if (k % 25 == 0) {
            std::vector<float> ranges(360, 2.0f);
            w->append(bb::LidarRecord{t, -std::numbers::pi, 2 * std::numbers::pi / 360, ranges});
        }
        if (k == 50) w->append(bb::MessageRecord{t, "info", "Control", "take-off to 1.00 m"});
        if (k == 200) w->append(bb::MessageRecord{t, "warning", "Safety", "battery low"});
    }
    w->commit();
    w->close(3.0);
    return QString::fromStdString(path);
}

QDateTime recorded(double t) {
    return QDateTime::fromMSecsSinceEpoch(std::llround((kStartUnix + t) * 1000.0));
}

struct Window {
    // English: the texts below are compared (another test may have saved another language).
    explicit Window(ReplayLink& link) : window(link, nullptr, noGamepad()) {
        window.setLanguage(QStringLiteral("en"));
    }
    static MainWindowOptions noGamepad() {
        MainWindowOptions o;
        o.gamepad = false;
        return o;
    }
    MainWindow window;
};

}  // namespace

class TestReplayStreams : public QObject {
    Q_OBJECT
  private slots:
    void aHeadlessLogReplaysThroughTheLiveWindow() {
        QTemporaryDir dir;
        ReplayLink link;
        QString error;
        QVERIFY2(link.load(writeLog(dir, QStringLiteral("kestrel-20261214-170512.kbb")),
                           std::nullopt, &error),
                 qPrintable(error));
        QVERIFY(link.source() == ReplayLink::Source::Streams);
        QCOMPARE(link.synthesised().tel, std::size_t(76));  // 3 s at 25 Hz
        QCOMPARE(link.synthesised().scans, std::size_t(13));
        Window w(link);
        MainWindow& window = w.window;
        QSignalSpy tel(&link, &Link::telemetryReceived);
        QSignalSpy scans(&link, &Link::scanReceived);
        QSignalSpy maps(&link, &Link::mapReceived);
        link.open();
        link.seek(link.timeline().end());
        QCOMPARE(tel.count(), 76);
        QCOMPARE(scans.count(), 13);
        QVERIFY(maps.count() > 0);

        // TEL reached the instruments.
        QCOMPARE(window.heightSlider()->height(), 1.0);
        QCOMPARE(window.heightSlider()->target().value_or(-1), 1.0);
        QCOMPARE(window.telemetry()->valueText(QStringLiteral("mode")), QStringLiteral("hold"));
        // The scan and the map rebuilt from the scans reached the map: a 2 m ring around the
        // vehicle, every point of it ≈ 2 m out.
        QCOMPARE(window.map()->scan().size(), std::size_t(360));
        for (const QPointF& p : window.map()->scan())
            QVERIFY(std::abs(std::hypot(p.x(), p.y()) - 2.0) < 0.01);
        QVERIFY2(window.map()->layer().size() > 100,
                 qPrintable(QString::number(window.map()->layer().size())));

        // The recorded messages, each at its recorded time (the log's start + t).
        const auto* model = window.messageLog()->model();
        int found = 0;
        for (int row = 0; row < model->rowCount(); ++row) {
            const auto& e = model->entry(row);
            if (e.source == QLatin1String("Control")) {
                QCOMPARE(e.text, QStringLiteral("take-off to 1.00 m"));
                QCOMPARE(e.time, recorded(0.5));
                ++found;
            } else if (e.source == QLatin1String("Safety")) {
                QCOMPARE(e.level, MessageLevel::Warning);
                QCOMPARE(e.time, recorded(2.0));
                ++found;
            }
        }
        QCOMPARE(found, 2);
        QCOMPARE(model->count(MessageLevel::Warning), 1);  // the recorded one, nothing of ours
        QCOMPARE(model->count(MessageLevel::Error), 0);
        // The console shows the replayed lines at their times too.
        QVERIFY(window.console()->visibleText().contains(
            recorded(2.0).toString(QStringLiteral("hh:mm:ss.zzz"))));

        // The link-state area and the title say what this is.
        QCOMPARE(window.indicator()->state(), kestrel::widgets::ConnectionIndicator::State::Replay);
        QCOMPARE(window.indicator()->text(), QStringLiteral("Replay: kestrel-20261214-170512.kbb"));
        QVERIFY(!window.indicator()->text().contains(QStringLiteral("pilot")));
        QVERIFY(window.windowTitle().contains(QStringLiteral("replay of")));
        QCOMPARE(link.sendAttempts(), std::size_t(0));
    }

    void replayModeTurnsEveryControlOffAndSendsNothing() {
        QTemporaryDir dir;
        ReplayLink link;
        QVERIFY(link.load(writeLog(dir, QStringLiteral("a.kbb")), std::nullopt, nullptr));
        Window w(link);
        MainWindow& window = w.window;
        window.show();
        link.open();
        link.seek(1.0);

        for (int i = 0; i < StationControls::ActionCount; ++i) {
            QAction* a = window.controls().action(static_cast<StationControls::Id>(i));
            QVERIFY2(!a->isEnabled(), qPrintable(a->text()));
        }
        for (QAction* a : window.vehicleMenu()->actions())
            QVERIFY2(a->isSeparator() || !a->isEnabled(), qPrintable(a->text()));
        QVERIFY(!window.console()->commandLine()->isEnabled());
        QVERIFY(!window.map()->waypointsEnabled());
        QVERIFY(!window.heightSlider()->spinBox()->isEnabled());
        QVERIFY(!window.heightSlider()->confirmButton()->isEnabled());

        // Every way a command could start: buttons/actions, their keys, a map click twice (the
        // confirmation), the height slider, a console line, the gamepad's sticks and the pilot's
        // own entry points, the Devices panel's polling.
        for (int i = 0; i < StationControls::ActionCount; ++i)
            window.controls().action(static_cast<StationControls::Id>(i))->trigger();
        QTest::keyClick(&window, Qt::Key_T);
        QTest::keyClick(&window, Qt::Key_F12);
        QTest::keyClick(&window, Qt::Key_F12);
        const QPoint centre = window.map()->rect().center();
        QTest::mouseClick(window.map(), Qt::LeftButton, {}, centre);
        QVERIFY(!window.map()->pendingWaypoint());
        QTest::mouseClick(window.map(), Qt::LeftButton, {}, centre);
        window.heightSlider()->propose(1.5);
        window.heightSlider()->confirm();
        emit window.console()->commandEntered(QStringLiteral("TAKEOFF 1.0"));
        window.controls().goToPoint(1.0, 2.0);
        window.controls().goToHeight(1.5);
        StickState sticks;
        sticks.left_y = 1.0;
        window.pilot().setSticks(sticks);
        window.devicesDock()->show();
        QTest::qWait(1200);  // a STATUS poll would be due; the gamepad stream would have ticked
        sticks = {};
        window.pilot().setSticks(sticks);  // centred: a live station sends HOLD here
        link.seek(3.0);

        QCOMPARE(link.sendAttempts(), std::size_t(0));
        const auto* model = window.messageLog()->model();
        QCOMPARE(model->count(MessageLevel::Warning), 1);  // the recorded battery warning only
        QCOMPARE(model->count(MessageLevel::Error), 0);
        QVERIFY(!window.console()->visibleText().contains(QStringLiteral("not sent")));
    }

    void aStationFlownLogStillReplaysItsSession() {
        QTemporaryDir dir;
        std::vector<bb::RllcRecord> rllc;
        auto out = [&](double t, const std::string& line) {
            rllc.push_back(bb::RllcRecord{t, 1, "out", line});
        };
        out(0.0, "HELLO RLLC/1 kestrel-onboard test");
        out(0.0, "OK pilot");
        rllc.push_back(bb::RllcRecord{0.01, 1, "in", "STREAM map on"});
        out(0.02, "OK STREAM");
        for (int k = 0; k <= 10; ++k) {
            kestrel::rllc::Telemetry tel;
            tel.t = 0.2 * k;
            tel.z = 0.1 * k;
            tel.mode = "goto";
            out(0.2 * k, kestrel::rllc::formatLine(kestrel::rllc::toMessage(tel)));
            if (k == 5)  // in socket order, as the tap records them
                out(1.0, kestrel::rllc::formatLine(
                             kestrel::rllc::toMessages({{1.0f, 2.0f, 0.5f}}, 0)[0]));
            if (k == 7) out(1.5, "MSG warning Safety recorded in the session");
        }
        ReplayLink link;
        QString error;
        QVERIFY2(link.load(writeLog(dir, QStringLiteral("b.kbb"), rllc), std::nullopt, &error),
                 qPrintable(error));
        QVERIFY(link.source() == ReplayLink::Source::Session);
        QCOMPARE(link.session(), std::int64_t(1));
        Window w(link);
        MainWindow& window = w.window;
        QSignalSpy tel(&link, &Link::telemetryReceived);
        link.open();
        QVERIFY(link.status().role == kestrel::rllc::Role::Pilot);  // the session's, as before
        link.seek(link.timeline().end());
        QCOMPARE(tel.count(), 11);  // the session's TEL, not lines made from the streams
        QCOMPARE(window.heightSlider()->height(), 1.0);
        QCOMPARE(window.map()->layer().size(), std::size_t(1));  // the recorded MAP line
        QCOMPARE(window.indicator()->text(), QStringLiteral("Replay: b.kbb"));
        const auto* model = window.messageLog()->model();
        bool found = false;
        for (int row = 0; row < model->rowCount(); ++row) {
            const auto& e = model->entry(row);
            if (e.text != QLatin1String("recorded in the session")) continue;
            QCOMPARE(e.time, recorded(1.5));
            found = true;
        }
        QVERIFY(found);
        QCOMPARE(model->count(MessageLevel::Warning), 1);  // no MAPSYNC/STREAM "not sent"
        QCOMPARE(link.sendAttempts(), std::size_t(0));
        QVERIFY(!window.controls().action(StationControls::TakeOff)->isEnabled());

        // Asked for the streams (a session that ended early shows only its part): all 3 s.
        ReplayLink streams;
        QVERIFY(streams.load(dir.filePath(QStringLiteral("b.kbb")), ReplayLink::kStreamsSession,
                             nullptr));
        QVERIFY(streams.source() == ReplayLink::Source::Streams);
        QCOMPARE(streams.synthesised().tel, std::size_t(76));
        QVERIFY(std::abs(streams.timeline().end() - 3.0) < 1e-9);
    }

    void aLogWhoseOnlySessionSawNoTelemetryReplaysItsStreams() {
        // A script that downloaded logs: its lines are no view of the flight.
        QTemporaryDir dir;
        std::vector<bb::RllcRecord> rllc{{0.0, 4, "out", "OK observer"},
                                         {0.1, 4, "out", "OK LOG list 0"}};
        ReplayLink link;
        QVERIFY(link.load(writeLog(dir, QStringLiteral("c.kbb"), rllc), std::nullopt, nullptr));
        QVERIFY(link.source() == ReplayLink::Source::Streams);
        QCOMPARE(link.sessions().size(), std::size_t(1));
        // Asked for by number, the session is played all the same.
        QVERIFY(link.load(dir.filePath(QStringLiteral("c.kbb")), 4, nullptr));
        QVERIFY(link.source() == ReplayLink::Source::Session);
        QString error;
        QVERIFY(!link.load(dir.filePath(QStringLiteral("c.kbb")), 9, &error));
        QVERIFY(error.contains(QStringLiteral("no session 9")));
    }

    void aLogWithNothingToPlayIsRefused() {
        QTemporaryDir dir;
        const std::string path = dir.filePath(QStringLiteral("empty.kbb")).toStdString();
        std::string why;
        auto w = bb::LogWriter::create(path, bb::FlightHeader{}, {}, &why);
        QVERIFY(w);
        w->append(bb::ImuRecord{0.1, 0, 0, 0, 0, 0, 9.8, 0, 0, 0});  // nothing a station shows
        w->close(0.1);
        ReplayLink link;
        QString error;
        QVERIFY(!link.load(QString::fromStdString(path), std::nullopt, &error));
        QVERIFY2(error.contains(QStringLiteral("neither")), qPrintable(error));
    }
};

QTEST_MAIN(TestReplayStreams)
#include "tst_replay_streams.moc"
