// End to end: the station's real wiring (Station = SimProcess + TcpLink + MainWindow) against the
// real kestrel-onboard --sim. The console must show the server's HELLO and TEL lines, the message
// log at least one start-up message from source "Server".
#include <QStandardPaths>
#include <QTest>

#include "kestrel/station/station.h"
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
};

QTEST_MAIN(TestStationE2e)
#include "tst_station_e2e.moc"
