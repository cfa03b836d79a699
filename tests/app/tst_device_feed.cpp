// DeviceFeed: decoding real STAT lines (devices, the actuator, components that are no device, an
// unknown sensor, malformed lines, missing optional keys), polling only while active and
// connected and one poll at a time, full vs partial replies, staleness, a refused STATUS, and in
// the main window: the Devices dock starts the polling and the periodic exchange stays out of the
// RLLC console while the operator's own STATUS shows. Against a RecordingLink, offscreen.
#include <QDockWidget>
#include <QMenu>
#include <QSettings>
#include <QStandardPaths>
#include <QTest>

#include "kestrel/station/link/command_sender.h"
#include "kestrel/station/main_window.h"
#include "kestrel/station/pilot/device_feed.h"
#include "kestrel/widgets/device_table_model.h"
#include "kestrel/widgets/devices_view.h"
#include "kestrel/widgets/message_log_view.h"
#include "kestrel/widgets/rllc_console.h"
#include "recording_link.h"

using namespace kestrel;
using namespace kestrel::station;
using widgets::DeviceFreshness;
using widgets::DeviceTableModel;

namespace {

const QString kImu = QStringLiteral(
    "STAT imu state=ok rate_hz=100.0 link=ok driver=xbus endpoint=/dev/ttyUSB0 model=MTi-G-710 "
    "firmware=1.8.2 serial=037003F2 samples=5120 errors=0 "
    "last=roll_1.2_pitch_-0.4_yaw_90.1_deg,_az_9.81_m/s2");
const QString kLidar = QStringLiteral(
    "STAT lidar state=degraded rate_hz=9.8 link=stalled driver=scip2 "
    "endpoint=tcp:192.168.0.10:10940 model=UST-10LX firmware=- serial=H1234567 samples=980 "
    "errors=3 last=1080_beams,_1052_returns last_error=timeout_after_250_ms");
// A minimal report: no model, firmware, serial, last or last_error.
const QString kSonar = QStringLiteral(
    "STAT sonar state=ok rate_hz=15.0 link=connecting driver=srf02 endpoint=/dev/ttyACM1 "
    "samples=0 errors=0");

int countStatus(const RecordingLink& link) {
    return static_cast<int>(link.sentVerb(QStringLiteral("STATUS")).size());
}

int noReplyEntries(const MainWindow& w, const QString& command) {
    int n = 0;
    const auto* model = w.messageLog()->model();
    for (int r = 0; r < model->rowCount(); ++r)
        if (model->entry(r).text.startsWith(command + QStringLiteral(": no reply"))) ++n;
    return n;
}

struct Clock {
    qint64 ms = 0;
    std::function<qint64()> fn() {
        return [this] { return ms; };
    }
};

}  // namespace

class TestDeviceFeed : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }
    // A window starts in the remembered language; a failed run must not leave German behind.
    void init() { QSettings().setValue(QStringLiteral("ui/language"), QStringLiteral("en")); }

    void parsesDeviceLines() {
        const auto imu = parseStat(kImu);
        QVERIFY(imu);
        QCOMPARE(imu->kind, StatReport::Kind::Device);
        const widgets::DeviceInfo& d = imu->device;
        QCOMPARE(d.component, QStringLiteral("imu"));
        QCOMPARE(d.state, QStringLiteral("ok"));
        QCOMPARE(d.link, QStringLiteral("ok"));
        QCOMPARE(d.driver, QStringLiteral("xbus"));
        QCOMPARE(d.endpoint, QStringLiteral("/dev/ttyUSB0"));
        QCOMPARE(d.model, QStringLiteral("MTi-G-710"));
        QCOMPARE(d.firmware, QStringLiteral("1.8.2"));
        QCOMPARE(d.serial, QStringLiteral("037003F2"));
        QCOMPARE(d.rate_hz, std::optional<double>(100.0));
        QCOMPARE(d.samples, std::optional<qint64>(5120));
        QCOMPARE(d.errors, std::optional<qint64>(0));
        // '_' was a space; a '-' inside a value stays.
        QCOMPARE(d.last, QStringLiteral("roll 1.2 pitch -0.4 yaw 90.1 deg, az 9.81 m/s2"));
        QCOMPARE(d.last_error, QString());

        const auto lidar = parseStat(kLidar);
        QVERIFY(lidar);
        QCOMPARE(lidar->device.endpoint, QStringLiteral("tcp:192.168.0.10:10940"));
        QCOMPARE(lidar->device.firmware, QString());  // '-' means empty
        QCOMPARE(lidar->device.last, QStringLiteral("1080 beams, 1052 returns"));
        QCOMPARE(lidar->device.last_error, QStringLiteral("timeout after 250 ms"));
        QCOMPARE(lidar->device.errors, std::optional<qint64>(3));

        const auto sonar = parseStat(kSonar);
        QVERIFY(sonar);
        QCOMPARE(sonar->kind, StatReport::Kind::Device);
        QCOMPARE(sonar->device.model, QString());
        QCOMPARE(sonar->device.serial, QString());
        QCOMPARE(sonar->device.last, QString());
        QCOMPARE(sonar->device.samples, std::optional<qint64>(0));

        const auto no_lock = parseStat(QStringLiteral("STAT sonar state=degraded last=no_lock"));
        QVERIFY(no_lock);
        QCOMPARE(no_lock->device.last, QStringLiteral("no lock"));
        QVERIFY(!no_lock->device.rate_hz);  // missing, not 0
        QVERIFY(!no_lock->device.errors);

        // A number that does not parse is left unset, the rest of the line kept.
        const auto bad_number =
            parseStat(QStringLiteral("STAT imu state=ok rate_hz=fast samples=-3 link=ok"));
        QVERIFY(bad_number);
        QVERIFY(!bad_number->device.rate_hz);
        QVERIFY(!bad_number->device.samples);
        QCOMPARE(bad_number->device.link, QStringLiteral("ok"));
    }

    void otherComponentsAndMalformedLines() {
        const auto actuator = parseStat(
            QStringLiteral("STAT actuator state=degraded name=mavlink detail=no_heartbeat"));
        QVERIFY(actuator);
        QCOMPARE(actuator->kind, StatReport::Kind::Actuator);
        QCOMPARE(actuator->actuator.name, QStringLiteral("mavlink"));
        QCOMPARE(actuator->actuator.detail, QStringLiteral("no heartbeat"));
        // The daemon's other components are no devices.
        const auto slam = parseStat(QStringLiteral("STAT slam state=ok rate_hz=10.0 scans=4"));
        QVERIFY(slam);
        QCOMPARE(slam->kind, StatReport::Kind::Other);
        const auto unknown = parseStat(QStringLiteral("STAT flux_capacitor state=ok level=3"));
        QVERIFY(unknown);
        QCOMPARE(unknown->kind, StatReport::Kind::Other);
        // A sensor this station has no name for, but with a driver and a link: a device.
        const auto gps =
            parseStat(QStringLiteral("STAT gps state=ok link=ok driver=nmea endpoint=/dev/ttyS1"));
        QVERIFY(gps);
        QCOMPARE(gps->kind, StatReport::Kind::Device);
        QCOMPARE(gps->device.driver, QStringLiteral("nmea"));

        QVERIFY(!parseStat(QStringLiteral("STAT imu state=ok rate_hz")));    // no '='
        QVERIFY(!parseStat(QStringLiteral("STAT imu state=ok state=off")));  // key twice
        QVERIFY(!parseStat(QStringLiteral("STAT imu  state=ok")));           // double space
        QVERIFY(!parseStat(QStringLiteral("STAT")));
        QVERIFY(!parseStat(QString()));
        QVERIFY(!parseStat(QStringLiteral("OK STATUS 3")));
        QVERIFY(!parseStat(QStringLiteral("TEL t=1 x=0")));
        QCOMPARE(statText(QStringLiteral("-")), QString());
        QCOMPARE(statText(QStringLiteral("a_b")), QStringLiteral("a b"));
    }

    void pollsOnlyWhileActiveAndConnected() {
        RecordingLink link;
        CommandSender sender(link);
        DeviceTableModel model;
        Clock clock;
        DeviceFeed feed(link, sender, model, {1000, 3000, clock.fn()});
        feed.tick();
        QCOMPARE(countStatus(link), 0);  // inactive, disconnected
        feed.setActive(true);
        feed.tick();
        QCOMPARE(countStatus(link), 0);  // active, but not connected
        QCOMPARE(model.freshness(), DeviceFreshness::Disconnected);

        link.setConnected(true);
        QCOMPARE(countStatus(link), 1);  // at once on connecting
        QCOMPARE(link.sent.last(), QStringLiteral("STATUS"));
        QCOMPARE(model.freshness(), DeviceFreshness::Waiting);
        clock.ms = 1000;
        feed.tick();
        QCOMPARE(countStatus(link), 1);  // its poll is unanswered: no second one

        // The answer, in the daemon's order; the panel's order is lidar, imu, sonar.
        link.inject(QStringLiteral("STAT server state=ok rate_hz=20.0 clients=1"));
        link.inject(kSonar);
        link.inject(kImu);
        link.inject(kLidar);
        link.inject(QStringLiteral("STAT actuator state=ok name=mavlink"));
        QCOMPARE(model.rowCount(), 0);  // applied at OK STATUS, as one report
        link.inject(QStringLiteral("OK STATUS 5"));
        QCOMPARE(model.rowCount(), 3);
        QCOMPARE(model.device(0).component, QStringLiteral("lidar"));
        QCOMPARE(model.device(1).component, QStringLiteral("imu"));
        QCOMPARE(model.device(2).component, QStringLiteral("sonar"));
        QVERIFY(model.actuator());
        QCOMPARE(model.actuator()->name, QStringLiteral("mavlink"));
        QCOMPARE(model.freshness(), DeviceFreshness::Live);

        clock.ms = 2000;
        feed.tick();
        QCOMPARE(countStatus(link), 2);
        link.inject(QStringLiteral("OK STATUS 0"));

        feed.setActive(false);  // the panel closed
        clock.ms = 3000;
        feed.tick();
        QCOMPARE(countStatus(link), 2);
        QVERIFY(!feed.polling());
        feed.setActive(true);
        QCOMPARE(countStatus(link), 3);  // reopened: at once
        link.inject(QStringLiteral("OK STATUS 0"));

        link.setConnected(false);
        clock.ms = 5000;
        feed.tick();
        QCOMPARE(countStatus(link), 3);
        QCOMPARE(model.freshness(), DeviceFreshness::Disconnected);
    }

    void timerPollsAboutOnceAnInterval() {
        RecordingLink link;
        CommandSender sender(link);
        DeviceTableModel model;
        link.responder = [](const QString& line) {
            return line == QLatin1String("STATUS") ? QStringLiteral("OK STATUS 0") : QString();
        };
        DeviceFeed feed(link, sender, model, {20, 3000, {}});
        feed.setActive(true);
        QTest::qWait(100);
        QCOMPARE(countStatus(link), 0);  // not connected: the timer does not even run
        QVERIFY(!feed.polling());
        link.setConnected(true);
        QTRY_VERIFY_WITH_TIMEOUT(countStatus(link) >= 4, 2000);
        QCOMPARE(model.freshness(), DeviceFreshness::Live);
        QCOMPARE(model.rowCount(), 0);  // the simulator in process: no devices
        link.setConnected(false);
        const int sent = countStatus(link);
        QTest::qWait(100);
        QCOMPARE(countStatus(link), sent);
    }

    void fullRepliesReplacePartialOnesMerge() {
        RecordingLink link;
        CommandSender sender(link);
        DeviceTableModel model;
        Clock clock;
        DeviceFeed feed(link, sender, model, {1000, 3000, clock.fn()});
        feed.setActive(true);
        link.setConnected(true);
        link.inject(kImu);
        link.inject(kLidar);
        link.inject(QStringLiteral("OK STATUS 2"));
        QCOMPARE(model.rowCount(), 2);

        // The operator asks for one component: that row changes, the other stays.
        sender.send(QStringLiteral("STATUS imu"));
        link.inject(QString(kImu).replace(QStringLiteral("errors=0"), QStringLiteral("errors=7")));
        link.inject(QStringLiteral("OK STATUS 1"));
        QCOMPARE(model.rowCount(), 2);
        QCOMPARE(model.device(1).errors, std::optional<qint64>(7));
        QVERIFY(!feed.isOwnTraffic(QStringLiteral("OK STATUS 1")));  // the operator's

        // The next full report without the LiDAR: it is gone.
        clock.ms = 1000;
        feed.tick();
        QCOMPARE(countStatus(link), 3);  // the first poll, the operator's, this one
        QCOMPARE(link.sent.last(), QStringLiteral("STATUS"));
        link.inject(kImu);
        QVERIFY(feed.isOwnTraffic(kImu));
        link.inject(QStringLiteral("OK STATUS 1"));
        QVERIFY(feed.isOwnTraffic(QStringLiteral("OK STATUS 1")));
        QCOMPARE(model.rowCount(), 1);
        QCOMPARE(model.device(0).component, QStringLiteral("imu"));
    }

    void malformedLinesAreIgnored() {
        RecordingLink link;
        CommandSender sender(link);
        DeviceTableModel model;
        Clock clock;
        DeviceFeed feed(link, sender, model, {1000, 3000, clock.fn()});
        feed.setActive(true);
        link.setConnected(true);
        link.inject(kImu);
        link.inject(QStringLiteral("STAT lidar state=ok rate_hz"));
        QVERIFY(!feed.isOwnTraffic(QStringLiteral("STAT lidar state=ok rate_hz")));  // shown
        link.inject(QStringLiteral("STAT"));
        link.inject(kSonar);
        link.inject(QStringLiteral("OK STATUS 4"));
        QCOMPARE(feed.ignoredLines(), 2);
        QCOMPARE(model.rowCount(), 2);
        QCOMPARE(model.device(0).component, QStringLiteral("imu"));
        QCOMPARE(model.device(1).component, QStringLiteral("sonar"));
        QCOMPARE(model.freshness(), DeviceFreshness::Live);
    }

    void staleAfterThreeSecondsAndGreyWhenDisconnected() {
        RecordingLink link;
        CommandSender sender(link);
        DeviceTableModel model;
        Clock clock;
        DeviceFeed feed(link, sender, model, {1000, 3000, clock.fn()});
        feed.setActive(true);
        link.setConnected(true);
        clock.ms = 3001;
        feed.tick();  // nothing came since connecting
        QCOMPARE(model.freshness(), DeviceFreshness::Stale);
        link.inject(kImu);
        link.inject(QStringLiteral("OK STATUS 1"));
        QCOMPARE(model.freshness(), DeviceFreshness::Live);
        clock.ms = 3001 + 3000;
        feed.tick();
        QCOMPARE(model.freshness(), DeviceFreshness::Live);  // 3 s: still within the limit
        QCOMPARE(countStatus(link), 2);  // and polled again, the answer does not come
        clock.ms = 3001 + 3500;
        feed.tick();
        QCOMPARE(model.freshness(), DeviceFreshness::Stale);
        QCOMPARE(model.ageMs(), qint64(3500));
        QCOMPARE(model.data(model.index(0, DeviceTableModel::Link), Qt::ForegroundRole)
                     .value<QColor>()
                     .rgba(),
                 widgets::kDeviceGreyColour);

        link.setConnected(false);
        QCOMPARE(model.freshness(), DeviceFreshness::Disconnected);
        QCOMPARE(model.rowCount(), 1);  // kept, greyed, until the next report
        link.setConnected(true);
        QCOMPARE(model.freshness(), DeviceFreshness::Waiting);
        QCOMPARE(model.rowCount(), 1);
    }

    void refusedStatusStopsPollingUntilReconnect() {
        RecordingLink link;
        CommandSender sender(link);
        DeviceTableModel model;
        Clock clock;
        link.responder = [](const QString& line) {
            return line == QLatin1String("STATUS")
                       ? QStringLiteral("ERR unsupported STATUS is not implemented")
                       : QString();
        };
        DeviceFeed feed(link, sender, model, {1000, 3000, clock.fn()});
        feed.setActive(true);
        link.setConnected(true);
        QCOMPARE(countStatus(link), 1);
        QVERIFY(!feed.polling());
        QVERIFY2(model.note().contains(QStringLiteral("unsupported")), qPrintable(model.note()));
        clock.ms = 5000;
        feed.tick();
        QCOMPARE(countStatus(link), 1);
        link.setConnected(false);
        link.setConnected(true);
        QCOMPARE(countStatus(link), 2);  // a new session asks again
    }

    void mainWindowDockPollsAndKeepsTheConsoleQuiet() {
        RecordingLink link;
        MainWindowOptions options;
        options.gamepad = false;
        MainWindow w(link, nullptr, options);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        link.setConnected(true);
        QVERIFY(w.devicesDock()->isHidden());
        QCOMPARE(countStatus(link), 0);  // hidden at start: nothing polled
        QVERIFY(w.viewMenu()->actions().contains(w.devicesDock()->toggleViewAction()));

        w.devicesDock()->toggleViewAction()->trigger();
        QTRY_VERIFY(w.deviceFeed().active());
        QCOMPARE(countStatus(link), 1);
        link.inject(kImu);
        link.inject(QStringLiteral("OK STATUS 1"));
        QCOMPARE(w.devices()->model().rowCount(), 1);
        QCOMPARE(w.devices()->model().freshness(), DeviceFreshness::Live);
        const QString console = w.console()->visibleText();
        QVERIFY2(!console.contains(QStringLiteral("STATUS")), qPrintable(console));
        QVERIFY2(!console.contains(QStringLiteral("STAT imu")), qPrintable(console));

        // The operator's own STATUS, typed in the console, and its answer do show.
        emit w.console()->commandEntered(QStringLiteral("STATUS"));
        link.inject(kSonar);
        link.inject(QStringLiteral("OK STATUS 1"));
        const QString typed = w.console()->visibleText();
        QVERIFY2(typed.contains(QStringLiteral("STATUS")), qPrintable(typed));
        QVERIFY2(typed.contains(QStringLiteral("STAT sonar")), qPrintable(typed));
        QVERIFY2(typed.contains(QStringLiteral("OK STATUS 1")), qPrintable(typed));
        QCOMPARE(w.devices()->model().rowCount(), 1);  // a full report: the sonar alone now
        QCOMPARE(w.devices()->model().device(0).component, QStringLiteral("sonar"));

        w.devicesDock()->toggleViewAction()->trigger();
        QTRY_VERIFY(!w.deviceFeed().active());
    }

    void dockAndTableFollowTheLanguage() {
        RecordingLink link;
        MainWindowOptions options;
        options.gamepad = false;
        MainWindow w(link, nullptr, options);
        QCOMPARE(w.devicesDock()->windowTitle(), QStringLiteral("Devices"));
        QVERIFY(w.setLanguage(QStringLiteral("de")));
        QCOMPARE(w.devicesDock()->windowTitle(), QStringLiteral("Geräte"));
        QCOMPARE(w.devicesDock()->toggleViewAction()->text(), QStringLiteral("Geräte"));
        QCOMPARE(w.devices()->model().headerData(DeviceTableModel::Driver, Qt::Horizontal),
                 QVariant(QStringLiteral("Treiber")));
        // The view retranslates on its LanguageChange event, which Qt posts.
        QTRY_COMPARE(w.devices()->statusText(), QStringLiteral("Nicht verbunden"));
        QVERIFY(w.setLanguage(QStringLiteral("en")));  // remembered: leave English behind
        QTRY_COMPARE(w.devices()->statusText(), QStringLiteral("Not connected"));
    }

    void droppedLinkLogsNoReplyOnlyForTheOperatorsCommands() {
        RecordingLink link;
        MainWindowOptions options;
        options.gamepad = false;
        MainWindow w(link, nullptr, options);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        link.setConnected(true);
        w.devicesDock()->toggleViewAction()->trigger();
        QTRY_COMPARE(countStatus(link), 1);  // the panel's poll, unanswered
        emit w.console()->commandEntered(QStringLiteral("STATUS imu"));  // the operator's
        link.setConnected(false);  // the link drops before either answer
        QCOMPARE(noReplyEntries(w, QStringLiteral("STATUS imu")), 1);
        QCOMPARE(noReplyEntries(w, QStringLiteral("STATUS")), 0);  // not the panel's poll
    }
};

QTEST_MAIN(TestDeviceFeed)
#include "tst_device_feed.moc"
