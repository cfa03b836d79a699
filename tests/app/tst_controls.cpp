// Controls: the exact RLLC lines of every button, shortcut, map click and height confirm; the
// two-step emergency stop; refusals (ERR) and unsent commands shown in status bar and message log.
// Against a RecordingLink double, offscreen.
#include <QAction>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTableWidget>
#include <QTest>
#include <QToolButton>

#include "kestrel/station/help_dialogs.h"
#include "kestrel/station/link/command_sender.h"
#include "kestrel/station/link/rllc_commands.h"
#include "kestrel/station/main_window.h"
#include "kestrel/station/pilot/control_panel.h"
#include "kestrel/station/pilot/estop_guard.h"
#include "kestrel/station/pilot/gamepad_pilot.h"
#include "kestrel/station/pilot/station_controls.h"
#include "kestrel/widgets/message_log_view.h"
#include "recording_link.h"

using namespace kestrel::station;
using kestrel::widgets::MessageLevel;

namespace {

int logEntries(const MainWindow& w, const QString& source, const QString& needle) {
    int n = 0;
    const auto* model = w.messageLog()->model();
    for (int r = 0; r < model->rowCount(); ++r) {
        const auto& e = model->entry(r);
        if (e.source == source && e.text.contains(needle)) ++n;
    }
    return n;
}

kestrel::rllc::Telemetry tel(double tx, double ty, double tz) {
    kestrel::rllc::Telemetry t;
    t.mode = "hold";
    t.x = tx;
    t.y = ty;
    t.z = tz;
    t.tx = tx;
    t.ty = ty;
    t.tz = tz;
    return t;
}

}  // namespace

class TestControls : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void commandFormats() {
        QCOMPARE(commands::takeoff(1.0), QStringLiteral("TAKEOFF 1.00"));
        QCOMPARE(commands::goTo(2, -1.5, 1.2), QStringLiteral("GOTO 2.000 -1.500 1.200"));
        QCOMPARE(commands::move(0, 0, -0.25), QStringLiteral("MOVE 0.000 0.000 -0.250"));
        QCOMPARE(commands::rotate(-90), QStringLiteral("ROTATE -90.0"));
        QCOMPARE(commands::vel(0.3, -0.0001, 0, 12.34), QStringLiteral("VEL 0.30 0.00 0.00 12.3"));
        QCOMPARE(commands::estop(), QStringLiteral("ESTOP CONFIRM"));
        QCOMPARE(commands::number(-0.0004, 3), QStringLiteral("0.000"));
    }

    void buttonsSendTheirLines() {
        RecordingLink link;
        MainWindow w(link, nullptr, {.gamepad = false});
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        link.setConnected(true);
        const std::pair<StationControls::Id, const char*> expected[] = {
            {StationControls::TakeOff, "TAKEOFF 1.00"},
            {StationControls::Land, "LAND"},
            {StationControls::Hold, "HOLD"},
            {StationControls::RotateLeft, "ROTATE 90.0"},
            {StationControls::RotateRight, "ROTATE -90.0"},
            {StationControls::HeightUp, "MOVE 0.000 0.000 0.250"},
            {StationControls::HeightDown, "MOVE 0.000 0.000 -0.250"},
        };
        for (const auto& [id, line] : expected) {
            link.sent.clear();
            QTest::mouseClick(w.controlPanel()->button(id), Qt::LeftButton);
            QCOMPARE(link.sent, QStringList{QString::fromLatin1(line)});
        }
        // Take-off uses the height chosen on the height slider.
        link.sent.clear();
        w.controls().setTakeoffHeight(1.75);
        QTest::mouseClick(w.controlPanel()->button(StationControls::TakeOff), Qt::LeftButton);
        QCOMPARE(link.sent, QStringList{QStringLiteral("TAKEOFF 1.75")});
        // Velocity mode is a station mode: toggling sends nothing by itself.
        link.sent.clear();
        QVERIFY(w.controls().velocityMode());
        QTest::mouseClick(w.controlPanel()->button(StationControls::VelocityMode), Qt::LeftButton);
        QVERIFY(!w.controls().velocityMode());
        QVERIFY(!w.pilot().velocityMode());
        QVERIFY(link.sent.isEmpty());
    }

    void shortcutsSendTheirLines() {
        RecordingLink link;
        MainWindow w(link, nullptr, {.gamepad = false});
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        w.activateWindow();
        w.controlPanel()->setFocus();
        link.setConnected(true);
        const std::pair<Qt::Key, const char*> expected[] = {
            {Qt::Key_T, "TAKEOFF 1.00"},
            {Qt::Key_L, "LAND"},
            {Qt::Key_H, "HOLD"},
            {Qt::Key_Q, "ROTATE 90.0"},
            {Qt::Key_E, "ROTATE -90.0"},
            {Qt::Key_PageUp, "MOVE 0.000 0.000 0.250"},
            {Qt::Key_PageDown, "MOVE 0.000 0.000 -0.250"},
        };
        for (const auto& [key, line] : expected) {
            link.sent.clear();
            QTest::keyClick(&w, key);
            QCOMPARE(link.sent, QStringList{QString::fromLatin1(line)});
        }
        // Every control has a shortcut.
        for (int i = 0; i < StationControls::ActionCount; ++i)
            QVERIFY(
                !w.controls().action(static_cast<StationControls::Id>(i))->shortcut().isEmpty());
    }

    void shortcutsDialogListsTheLiveShortcuts() {
        RecordingLink link;
        MainWindow w(link, nullptr, {.gamepad = false});
        const auto rows = shortcutList(&w);
        const auto has = [&rows](const QString& text, const QString& key) {
            for (const auto& [t, k] : rows)
                if (t == text && k == key) return true;
            return false;
        };
        QVERIFY(has(QStringLiteral("Take off"), QStringLiteral("T")));
        QVERIFY(has(QStringLiteral("Emergency stop"), QStringLiteral("F12")));
        QVERIFY(has(QStringLiteral("Height +0.25 m"), QStringLiteral("PgUp")));
        QVERIFY(has(QStringLiteral("Keyboard shortcuts"), QStringLiteral("F1")));
        ShortcutsDialog dialog(&w);
        QCOMPARE(dialog.table()->rowCount(), static_cast<int>(rows.size()));
        QVERIFY(rows.size() >= StationControls::ActionCount + 2);
        // The gamepad picture draws something besides its background.
        GamepadLayoutPicture picture;
        picture.resize(640, 360);
        const QImage image = picture.grab().toImage();
        const QRgb background = image.pixel(2, 2);
        int drawn = 0;
        for (int y = 0; y < image.height(); y += 4)
            for (int x = 0; x < image.width(); x += 4)
                drawn += image.pixel(x, y) != background;
        QVERIFY(drawn > 500);
        QCOMPARE(GamepadLayoutPicture::mapping().size(), 9);
    }

    void emergencyStopNeedsTwoPresses() {
        RecordingLink link;
        MainWindow w(link, nullptr, {.gamepad = false});
        link.setConnected(true);
        QAction* estop = w.controls().action(StationControls::EmergencyStop);
        const QString idle_text = estop->text();
        estop->trigger();
        QVERIFY(link.sent.isEmpty());  // a single press sends nothing
        QVERIFY(w.controls().estop().armed());
        QVERIFY(estop->text() != idle_text);  // "CONFIRM emergency stop"
        estop->trigger();
        QCOMPARE(link.sent, QStringList{QStringLiteral("ESTOP CONFIRM")});
        QVERIFY(!w.controls().estop().armed());
        QCOMPARE(estop->text(), idle_text);
    }

    void emergencyStopTimesOut() {
        EstopGuard guard(std::chrono::milliseconds(150));
        QSignalSpy triggered(&guard, &EstopGuard::triggered);
        QSignalSpy disarmed(&guard, &EstopGuard::disarmed);
        guard.press();
        QVERIFY(guard.armed());
        QTRY_COMPARE_WITH_TIMEOUT(disarmed.count(), 1, 2000);
        QCOMPARE(disarmed.first().first().toBool(), true);
        QVERIFY(!guard.armed());
        guard.press();  // arms again: the earlier press does not count
        QCOMPARE(triggered.count(), 0);
        guard.cancel();
        QCOMPARE(disarmed.count(), 2);
        QCOMPARE(triggered.count(), 0);

        QWidget window;
        StationControls controls(&window, std::chrono::milliseconds(150));
        QSignalSpy lines(&controls, &StationControls::command);
        controls.action(StationControls::EmergencyStop)->trigger();
        QTRY_VERIFY_WITH_TIMEOUT(!controls.estop().armed(), 2000);
        controls.action(StationControls::EmergencyStop)->trigger();  // arms only
        QCOMPARE(lines.count(), 0);
    }

    void mapClickPlansAndHeightConfirmGoes() {
        RecordingLink link;
        MainWindow w(link, nullptr, {.gamepad = false});
        link.setConnected(true);
        QSignalSpy notices(&w.controls(), &StationControls::notice);
        w.controls().goToPoint(1, 2);  // no TEL yet: the target height is unknown
        QVERIFY(link.sent.isEmpty());
        QCOMPARE(notices.count(), 1);
        emit link.telemetryReceived(tel(0.5, -0.25, 1.2));
        w.controls().goToPoint(1.5, -2);
        w.controls().goToHeight(2.0);
        // The map click is planned first (route_planner_feed.h); the height change is a GOTO.
        QCOMPARE(link.sent, (QStringList{QStringLiteral("PLAN 1.500 -2.000 1.200"),
                                         QStringLiteral("GOTO 0.500 -0.250 2.000")}));
    }

    void refusalsShowWhy() {
        RecordingLink link;
        MainWindow w(link, nullptr, {.gamepad = false});
        link.responder = [](const QString& line) {
            const QString verb = verbOf(line);
            return QStringLiteral("ERR unsupported %1 is not implemented by this server").arg(verb);
        };
        link.setConnected(true);
        QSignalSpy refused(&w.sender(), &CommandSender::refused);
        w.controls().action(StationControls::TakeOff)->trigger();
        QCOMPARE(refused.count(), 1);
        QCOMPARE(refused.first().at(0).toString(), QStringLiteral("TAKEOFF 1.00"));
        QCOMPARE(refused.first().at(1).toString(), QStringLiteral("unsupported"));
        QVERIFY(w.statusBar()->currentMessage().contains(
            QStringLiteral("TAKEOFF is not implemented by this server")));
        QCOMPARE(logEntries(w, QStringLiteral("RLLC"),
                            QStringLiteral("TAKEOFF is not implemented by this server")),
                 1);
        // The RLLC tab holds it.
        const int rllc = kestrel::widgets::messageTabIndex(QStringLiteral("rllc"));
        QCOMPARE(w.messageLog()->tabCount(rllc), 1);
        // A stream of identical refusals is counted, not logged again and again.
        for (int i = 0; i < 10; ++i)
            w.sender().send(commands::vel(0.1, 0, 0, 0));
        QCOMPARE(logEntries(w, QStringLiteral("RLLC"), QStringLiteral("VEL is not implemented")),
                 1);
        QVERIFY(w.statusBar()->currentMessage().contains(QStringLiteral("9")));
        // OK replies are not refusals.
        link.responder = [](const QString& line) { return QStringLiteral("OK ") + verbOf(line); };
        QSignalSpy accepted(&w.sender(), &CommandSender::accepted);
        w.controls().action(StationControls::Land)->trigger();
        QCOMPARE(accepted.count(), 1);
        QCOMPARE(w.sender().pending(), 0);
    }

    void repliesPairInOrderAcrossPushedLines() {
        RecordingLink link;
        CommandSender sender(link);
        link.setConnected(true);
        QSignalSpy refused(&sender, &CommandSender::refused);
        QSignalSpy accepted(&sender, &CommandSender::accepted);
        QSignalSpy no_reply(&sender, &CommandSender::noReply);
        sender.send(QStringLiteral("STATUS"));
        sender.send(QStringLiteral("GOTO 99 0 1"));
        sender.send(QStringLiteral("PING 1"));
        link.inject(QStringLiteral("STAT server state=ok"));
        link.inject(
            QStringLiteral("TEL t=1 x=0 y=0 z=0 roll=0 pitch=0 yaw=0 tx=0 ty=0 tz=0 "
                           "mode=landed battery=99"));
        link.inject(QStringLiteral("OK STATUS 1"));
        link.inject(QStringLiteral("ERR range x=99.000 is outside the geofence"));
        QCOMPARE(accepted.count(), 1);
        QCOMPARE(refused.count(), 1);
        QCOMPARE(refused.first().at(0).toString(), QStringLiteral("GOTO 99 0 1"));
        QCOMPARE(refused.first().at(2).toString(),
                 QStringLiteral("x=99.000 is outside the geofence"));
        link.setConnected(false);  // PING 1 never answered
        QCOMPARE(no_reply.count(), 1);
        QVERIFY(!sender.send(QStringLiteral("HOLD")));
    }

    void notConnectedIsShown() {
        RecordingLink link;
        MainWindow w(link, nullptr, {.gamepad = false});
        w.controls().action(StationControls::Hold)->trigger();
        QVERIFY(link.sent.isEmpty());
        QVERIFY(w.statusBar()->currentMessage().contains(QStringLiteral("HOLD not sent")));
        QCOMPARE(logEntries(w, QStringLiteral("RLLC"), QStringLiteral("HOLD not sent")), 1);
    }
};

QTEST_MAIN(TestControls)
#include "tst_controls.moc"
