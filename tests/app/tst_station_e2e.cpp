// End to end: the station's real wiring (Station = SimProcess + TcpLink + MainWindow) against the
// real kestrel-onboard --sim. The console must show the server's HELLO and TEL lines, the message
// log at least one start-up message from source "Server". Then the operator's path: Take off
// (button action) and a confirmed map click make the simulated vehicle climb and arrive there.
#include <QStandardPaths>
#include <QStatusBar>
#include <QTest>

#include "kestrel/station/link/command_sender.h"
#include "kestrel/station/pilot/station_controls.h"
#include "kestrel/station/station.h"
#include "kestrel/widgets/map_view.h"
#include "kestrel/widgets/message_log_view.h"
#include "kestrel/widgets/rllc_console.h"

using namespace kestrel::station;

class TestStationE2e : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void connectsToRealDaemon() {
        Station station;
        QString sim_error;
        connect(&station, &Station::simFailed, this, [&](const QString& r) { sim_error = r; });
        station.window().show();
        QVERIFY(QTest::qWaitForWindowExposed(&station.window()));
        auto* console = station.window().console();
        console->setShowTelemetry(true);
        SimConfig config;
        config.onboard_path = QStringLiteral(KESTREL_ONBOARD_PATH);
        station.startSim(config);
        QTRY_VERIFY_WITH_TIMEOUT(
            !sim_error.isEmpty() || console->visibleText().contains(QStringLiteral(" RX TEL ")),
            20000);
        QVERIFY2(sim_error.isEmpty(), qPrintable(sim_error));
        QVERIFY(console->visibleText().contains(QStringLiteral(" RX HELLO RLLC/1")));
        QCOMPARE(station.link().status().state, LinkStatus::State::Connected);
        QVERIFY(station.link().status().role == kestrel::rllc::Role::Pilot);

        auto* model = station.window().messageLog()->model();
        auto server_messages = [model] {
            int n = 0;
            for (int r = 0; r < model->rowCount(); ++r)
                n += model->entry(r).source == "Server";
            return n;
        };
        QTRY_VERIFY_WITH_TIMEOUT(server_messages() >= 1, 5000);

        station.sim().stop();
        QVERIFY(!station.sim().running());
    }

    void takeOffAndMapClickFlyTheSimulatedVehicle() {
        Station station;
        QString sim_error;
        connect(&station, &Station::simFailed, this, [&](const QString& r) { sim_error = r; });
        MainWindow& w = station.window();
        w.resize(1400, 900);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        kestrel::rllc::Telemetry tel;
        bool have_tel = false;
        connect(&station.link(), &Link::telemetryReceived, this,
                [&](const kestrel::rllc::Telemetry& t) {
                    tel = t;
                    have_tel = true;
                });
        QStringList refusals;
        connect(&w.sender(), &CommandSender::refused, this,
                [&](const QString& c, const QString& code, const QString& reason) {
                    refusals << QStringLiteral("%1: %2 %3").arg(c, code, reason);
                });
        bool good_to_go = false;
        connect(&station.link(), &Link::messageReceived, this,
                [&](kestrel::rllc::Level, const QString&, const QString& text) {
                    if (text.contains(QStringLiteral("Good-to-Go")) &&
                        !text.contains(QStringLiteral("Not Good-to-Go")))
                        good_to_go = true;
                });
        SimConfig config;
        config.onboard_path = QStringLiteral(KESTREL_ONBOARD_PATH);
        station.startSim(config);
        QTRY_VERIFY_WITH_TIMEOUT(!sim_error.isEmpty() || have_tel, 20000);
        QVERIFY2(sim_error.isEmpty(), qPrintable(sim_error));
        // Like an operator, wait for the pre-flight checklist's "Good-to-Go" (every sensor
        // healthy, SLAM initialised): before that the daemon rightly refuses TAKEOFF
        // ("state preflight ...").
        QTRY_VERIFY_WITH_TIMEOUT(good_to_go, 30000);
        QTRY_VERIFY_WITH_TIMEOUT(tel.extra.get("height_src").value_or("none") != "none", 20000);

        w.controls().action(StationControls::TakeOff)->trigger();  // 1.00 m
        QTRY_VERIFY_WITH_TIMEOUT(!refusals.isEmpty() || tel.z > 0.8, 30000);
        QVERIFY2(refusals.isEmpty(), qPrintable(refusals.join(QLatin1Char('\n'))));
        QTRY_VERIFY_WITH_TIMEOUT(tel.mode != "takeoff", 20000);
        // The take-off's target: 1.00 m above the floor as the vehicle estimated it at take-off
        // (groundZ + 1, a few cm off 1.00 in the world frame).
        const double takeoff_tz = tel.tz;
        QVERIFY2(std::abs(takeoff_tz - 1.0) < 0.1, qPrintable(QString::number(takeoff_tz)));

        // Click 1.5 m ahead and 0.5 m to the left of the start, confirm, and the vehicle goes.
        auto* map = w.map();
        map->setFollowVehicle(false);
        map->setZoom(60);
        map->centreOn(QPointF(0, 0));
        const QPointF screen = map->view().worldToScreen(QPointF(1.5, 0.5));
        QTest::mouseClick(map, Qt::LeftButton, {}, screen.toPoint());
        QVERIFY(map->pendingWaypoint().has_value());
        const QPointF goal = *map->pendingWaypoint();
        map->confirmWaypoint();
        QTRY_VERIFY_WITH_TIMEOUT(
            !refusals.isEmpty() || std::hypot(tel.x - goal.x(), tel.y - goal.y()) < 0.25, 40000);
        QVERIFY2(refusals.isEmpty(), qPrintable(refusals.join(QLatin1Char('\n'))));
        QVERIFY2(
            std::abs(tel.tz - takeoff_tz) < 0.002,  // the click kept the target height
            qPrintable(QStringLiteral("target z %1, take-off's %2").arg(tel.tz).arg(takeoff_tz)));

        // A refusal by the real daemon shows why: status bar and a log entry from RLLC.
        w.sender().send(QStringLiteral("GOTO 500 0 1"));
        QTRY_VERIFY_WITH_TIMEOUT(!refusals.isEmpty(), 5000);
        QVERIFY2(refusals.first().startsWith(QStringLiteral("GOTO 500 0 1: range ")),
                 qPrintable(refusals.first()));
        const auto* model = w.messageLog()->model();
        bool logged = false;
        for (int r = 0; r < model->rowCount(); ++r)
            logged |=
                model->entry(r).source == QLatin1String("RLLC") &&
                model->entry(r).text.startsWith(QStringLiteral("GOTO 500 0 1 refused (range)"));
        QVERIFY(logged);
        QVERIFY(w.statusBar()->currentMessage().contains(QStringLiteral("refused (range)")));
        station.sim().stop();
    }
};

QTEST_MAIN(TestStationE2e)
#include "tst_station_e2e.moc"
