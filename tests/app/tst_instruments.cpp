// The upper half of MainWindow: instruments fed from TEL (horizon pitch converted from the
// simulator's nose-down-positive convention), warning lights lit by log entries and filtering the
// log on click, map click → PLAN at the current target height (then FOLLOW or a confirmation:
// tst_route_planner), height slider → GOTO / take-off height. Against a RecordingLink double,
// offscreen.
#include <QStandardPaths>
#include <QTabBar>
#include <QTableView>
#include <QTest>
#include <cmath>
#include <numbers>

#include "kestrel/station/link/rllc_commands.h"
#include "kestrel/station/main_window.h"
#include "kestrel/station/pilot/horizon_attitude.h"
#include "kestrel/station/pilot/pie_eye_telemetry.h"
#include "kestrel/station/pilot/station_controls.h"
#include "kestrel/widgets/artificial_horizon.h"
#include "kestrel/widgets/height_slider.h"
#include "kestrel/widgets/map_view.h"
#include "kestrel/widgets/message_log_view.h"
#include "kestrel/widgets/warning_lights.h"
#include "recording_link.h"

using namespace kestrel::station;
using kestrel::widgets::MessageLevel;

namespace {
kestrel::rllc::Telemetry flying() {
    kestrel::rllc::Telemetry t;
    t.x = 1.0;
    t.y = -0.5;
    t.z = 1.1;
    t.roll = 5;
    t.pitch = 10;  // simulator: nose DOWN by 10°
    t.yaw = 30;
    t.tx = 1.0;
    t.ty = -0.5;
    t.tz = 1.2;
    t.mode = "hold";
    return t;
}
}  // namespace

class TestInstruments : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void pitchConvention() {
        const HorizonAttitude a = horizonAttitude(flying());
        QCOMPARE(a.roll_deg, 5.0);
        QCOMPARE(a.pitch_deg, -10.0);  // aviation: nose down is negative
        QCOMPARE(a.yaw_deg, 30.0);
    }

    void pieEyeFromTelemetry() {
        using kestrel::widgets::MapView;
        kestrel::rllc::Telemetry t = flying();
        t.extra.set("pie_slices", "0120000000000000000000000000000");
        t.extra.set("pie_src", "sssssssssssssssuussssssssssssmm");
        t.extra.set("pie_mode", "push");
        t.extra.set("pie_push", "-90.0");
        PieEyeTelemetry p = pieEyeTelemetry(t);
        QCOMPARE(p.levels.size(), size_t{31});
        QCOMPARE(p.levels[2], 2);
        QCOMPARE(p.sources.size(), size_t{31});
        QVERIFY(p.sources[15] == MapView::PieSource::Unknown);
        QVERIFY(p.sources[30] == MapView::PieSource::Map);
        QVERIFY(p.sources[0] == MapView::PieSource::Scan);
        QVERIFY(p.action == MapView::PieAction::Push);
        QVERIFY(p.push_rad && std::abs(*p.push_rad + std::numbers::pi / 2) < 1e-9);
        // Malformed keys are dropped whole; a push bearing without a push is no push.
        t.extra.set("pie_src", "sssx");
        t.extra.set("pie_mode", "stop");
        p = pieEyeTelemetry(t);
        QVERIFY(p.sources.empty());
        QVERIFY(p.action == MapView::PieAction::Stop);
        QVERIFY(!p.push_rad);
        // Fed to the window: the map shows the answer.
        RecordingLink link;
        MainWindow w(link, nullptr, {.gamepad = false});
        link.setConnected(true);
        emit link.telemetryReceived(t);
        QVERIFY(w.map()->pieEyeAction() == MapView::PieAction::Stop);
    }

    void telemetryFeedsInstruments() {
        RecordingLink link;
        MainWindow w(link, nullptr, {.gamepad = false});
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        link.setConnected(true);
        emit link.telemetryReceived(flying());
        QCOMPARE(w.horizon()->roll(), 5.0);
        QCOMPARE(w.horizon()->pitch(), -10.0);
        QCOMPARE(w.horizon()->yaw(), 30.0);
        QCOMPARE(w.heightSlider()->height(), 1.1);
        QCOMPARE(w.heightSlider()->target().value_or(-1), 1.2);
        QVERIFY(!w.map()->trail().empty());
        QCOMPARE(w.map()->trail().back(), QPointF(1.0, -0.5));
    }

    void lightsFollowTheLogAndFilterIt() {
        RecordingLink link;
        MainWindow w(link, nullptr, {.gamepad = false});
        link.setConnected(true);
        emit link.messageReceived(kestrel::rllc::Level::Info, QStringLiteral("Server"),
                                  QStringLiteral("started"));
        emit link.messageReceived(kestrel::rllc::Level::Error, QStringLiteral("Lidar"),
                                  QStringLiteral("timeout"));
        emit link.messageReceived(kestrel::rllc::Level::Warning, QStringLiteral("Safety"),
                                  QStringLiteral("battery low"));
        w.report(kestrel::rllc::Level::Error, QStringLiteral("RLLC"), QStringLiteral("refused"));
        QCOMPARE(w.lights()->count(MessageLevel::Info), 0);
        QCOMPARE(w.lights()->count(MessageLevel::Warning), 1);
        QCOMPARE(w.lights()->count(MessageLevel::Error), 2);
        QVERIFY(w.lights()->flashing(MessageLevel::Error));
        // A click on the Error light: the Errors tab, both error rows highlighted.
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QTest::mouseClick(w.lights(), Qt::LeftButton, {},
                          w.lights()->lightRect(MessageLevel::Error).center());
        QCOMPARE(w.messageLog()->currentTab(),
                 kestrel::widgets::messageTabIndex(QStringLiteral("errors")));
        QCOMPARE(w.messageLog()->filter()->rowCount(), 2);
        QCOMPARE(w.messageLog()->table()->selectionModel()->selectedRows().size(), 2);
        QVERIFY(!w.lights()->flashing(MessageLevel::Error));  // acknowledged by the click
    }

    void mapClickPlansAtTargetHeight() {
        RecordingLink link;
        MainWindow w(link, nullptr, {.gamepad = false});
        w.resize(1400, 900);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        link.setConnected(true);
        emit link.telemetryReceived(flying());
        auto* map = w.map();
        map->setFollowVehicle(false);
        map->setZoom(80);
        map->centreOn(QPointF(0, 0));
        map->setNorthUp(false);  // heading-up: the view turns with the vehicle's yaw
        const QPointF screen = map->view().worldToScreen(QPointF(2.0, 1.0));
        QTest::mouseClick(map, Qt::LeftButton, {}, screen.toPoint());
        QVERIFY(map->pendingWaypoint().has_value());
        QVERIFY(link.sent.isEmpty());  // not before the confirmation
        const QPointF p = *map->pendingWaypoint();
        QVERIFY(std::abs(p.x() - 2.0) < 0.02 && std::abs(p.y() - 1.0) < 0.02);
        map->confirmWaypoint();
        QCOMPARE(link.sent, QStringList{commands::plan(p.x(), p.y(), 1.2)});
    }

    void heightSliderConfirm() {
        RecordingLink link;
        MainWindow w(link, nullptr, {.gamepad = false});
        link.setConnected(true);
        // Landed: the confirmed height becomes the take-off height, nothing is sent yet.
        kestrel::rllc::Telemetry landed = flying();
        landed.mode = "landed";
        landed.z = landed.tz = 0;
        emit link.telemetryReceived(landed);
        w.heightSlider()->propose(1.5);
        w.heightSlider()->confirm();
        QVERIFY(link.sent.isEmpty());
        w.controls().action(StationControls::TakeOff)->trigger();
        QCOMPARE(link.sent, QStringList{QStringLiteral("TAKEOFF 1.50")});
        // Airborne: GOTO tx ty h.
        link.sent.clear();
        emit link.telemetryReceived(flying());
        w.heightSlider()->propose(2.0);
        w.heightSlider()->confirm();
        QCOMPARE(link.sent, QStringList{QStringLiteral("GOTO 1.000 -0.500 2.000")});
    }
};

QTEST_MAIN(TestInstruments)
#include "tst_instruments.moc"
