// GamepadPilot: turns shaped stick positions into RLLC lines (protocol/RLLC.md §5.2). No SDL here:
// Gamepad (gamepad.h) feeds it, tests can too.
//
// Velocity mode (the default):
//   left stick  up/down    → vx  forward/back   (body frame), ±max_lateral_mps
//   left stick  right/left → vy  right/left     (vy is positive LEFT, so right gives vy < 0)
//   right stick up/down    → vz  climb/descend, ±max_climb_mps
//   right stick right/left → yaw rate clockwise/anticlockwise (positive = anticlockwise),
//   ±max_yaw_rate_dps
// While any stick is out of its deadzone it streams `VEL vx vy vz yawrate` every 1/stream_hz s
// (25 Hz; the vehicle holds when VEL stops for 200 ms, RLLC.md §5.2), the first line at once.
// When every stick is centred again it stops and sends `HOLD` once.
// Position mode: the sticks send nothing (the vehicle keeps its GOTO/MOVE target); entering it
// while streaming sends `HOLD` once. detached(): stops streaming and sends `HOLD` once.
// GUI thread only (a QTimer paces the stream).
#pragma once

#include <QObject>
#include <QTimer>

namespace kestrel::station {

// Shaped stick positions in [-1, 1]: x positive right, y positive UP (SDL's y is down-positive;
// Gamepad inverts it).
struct StickState {
    double left_x = 0, left_y = 0, right_x = 0, right_y = 0;
    bool centred() const { return left_x == 0 && left_y == 0 && right_x == 0 && right_y == 0; }
    bool operator==(const StickState&) const = default;
};

struct GamepadLimits {
    double max_lateral_mps = 0.5;  // m/s at full deflection
    double max_climb_mps = 0.3;    // m/s
    double max_yaw_rate_dps = 45;  // deg/s
    int stream_hz = 25;            // VEL lines per second while deflected
};

class GamepadPilot : public QObject {
    Q_OBJECT
  public:
    explicit GamepadPilot(GamepadLimits limits = {}, QObject* parent = nullptr);

    void setSticks(const StickState& sticks);
    void setVelocityMode(bool velocity);
    bool velocityMode() const { return velocity_mode_; }
    void detached();
    bool streaming() const { return stream_.isActive(); }
    const GamepadLimits& limits() const { return limits_; }

    QString velocityLine() const;  // the VEL line for the current sticks

  signals:
    void command(const QString& line);

  private:
    void tick();
    void stop();

    GamepadLimits limits_;
    StickState sticks_;
    bool velocity_mode_ = true;
    QTimer stream_;
};

}  // namespace kestrel::station
