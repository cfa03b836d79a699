// StationControls: the operator's vehicle commands as QActions (buttons, menu entries and
// keyboard shortcuts share them) and the logic that turns them into RLLC lines (rllc_commands.h),
// emitted by command(). It never assumes a command succeeded: the vehicle's OK/ERR comes back
// through CommandSender, and TEL shows what the vehicle does.
//
//   action            shortcut   line
//   Take off          T          TAKEOFF <takeoffHeight()>  (the height slider's target, 1.0 m
//   default) Land              L          LAND Hold              H          HOLD Rotate left 90° Q
//   ROTATE 90.0   (anticlockwise) Rotate right 90°  E          ROTATE -90.0 Height +0.25 m    PgUp
//   MOVE 0.000 0.000 0.250 Height -0.25 m    PgDown     MOVE 0.000 0.000 -0.250 Velocity control  V
//   (station mode: the gamepad's sticks stream VEL; off = position
//                                 control, sticks ignored; switching off while streaming → HOLD)
//   Emergency stop    F12 twice  ESTOP CONFIRM — first press arms (3 s), the second confirms
// Plus goToPoint() (map click: routeRequested(x, y, <current target height>), which
// RoutePlannerFeed turns into PLAN, then FOLLOW or a confirmation) and goToHeight() (height
// slider: GOTO tx ty h). The current target comes from setTelemetry(); before the first TEL both
// refuse with a notice() instead of guessing a target. GUI thread only.
#pragma once

#include <QObject>

#include <array>
#include <chrono>
#include <optional>

#include "kestrel/protocol/telemetry.h"
#include "kestrel/station/pilot/estop_guard.h"

class QAction;
class QWidget;

namespace kestrel::station {

class StationControls : public QObject {
    Q_OBJECT
  public:
    enum Id {
        TakeOff,
        Land,
        Hold,
        RotateLeft,
        RotateRight,
        HeightUp,
        HeightDown,
        VelocityMode,
        EmergencyStop,
        ActionCount
    };

    static constexpr double kDefaultTakeoffHeight = 1.0;  // m
    static constexpr double kHeightStep = 0.25;           // m
    static constexpr double kRotateStep = 90.0;           // deg

    // The actions are added to `window` so their shortcuts work anywhere in it.
    explicit StationControls(QWidget* window,
                             std::chrono::milliseconds estop_window = std::chrono::seconds(3));

    QAction* action(Id id) const { return actions_[static_cast<std::size_t>(id)]; }
    EstopGuard& estop() { return estop_; }

    void setTelemetry(const rllc::Telemetry& tel);
    void clearTelemetry();
    void setTakeoffHeight(double h_m) { takeoff_height_ = h_m; }
    double takeoffHeight() const { return takeoff_height_; }
    bool velocityMode() const;
    void setVelocityMode(bool velocity);

    void goToPoint(double x_m, double y_m);  // routeRequested(x, y, <target height>)
    void goToHeight(double h_m);             // GOTO tx ty h

    void retranslateUi();

  signals:
    void command(const QString& line);
    void velocityModeChanged(bool velocity);
    // A map click: fly to (x, y, z) m, world frame, by a planned route (route_planner_feed.h).
    void routeRequested(double x_m, double y_m, double z_m);
    // Something the operator must know that is not a vehicle reply (e.g. "press again").
    void notice(const QString& text);

  private:
    void trigger(Id id);

    std::array<QAction*, ActionCount> actions_{};
    EstopGuard estop_;
    std::optional<rllc::Telemetry> tel_;
    double takeoff_height_ = kDefaultTakeoffHeight;
};

}  // namespace kestrel::station
