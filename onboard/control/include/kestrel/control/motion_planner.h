// Motion planner (thesis §5.3.5): turns waypoints, yaw targets and velocity requests into a
// smooth setpoint — position, velocity and acceleration (the controller's feed-forward) — at any
// time t, so the loops never see a step.
//
// Moves: a 3D move runs the seed's ramp profile (ramp_profile.h) along the straight line to the
// target. A new waypoint mid-move starts from the CURRENT setpoint and its velocity: the velocity
// along the new line is the profile's initial speed, the part across it is braked at A_rd (the
// line is aimed so that start + braking offset + line = target). The setpoint therefore never
// jumps and never snaps back to the take-off point (the seed's gantry bug): the only way to move
// it without a ramp is holdAt(), which the caller uses on purpose (PieEye "clear").
// Yaw: a separate ramp profile on the heading (own Vmax and ramp times).
// Velocity mode (VEL): the setpoint velocity slews towards the request at velocity_accel and the
// position integrates it; an axis requested at zero slows down and holds where it stops.
// Frames: world (samples.h); yaw in rad, anticlockwise from world +x. Time: s, monotonic,
// injected by the caller. Pure, not thread-safe.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

#include "kestrel/control/ramp_profile.h"

namespace kestrel::control {

struct MotionPlannerConfig {
    RampLimits linear{0.5, 5.0, 5.0};  // m/s, s, s: the seed's Vmax 0.5 m/s, 5 s ramps
    RampLimits yaw{0.35, 1.0, 1.0};    // rad/s (20°/s), s, s
    double velocity_accel = 0.5;       // m/s², VEL mode slew (gamepad)
    double velocity_max = 1.0;         // m/s, VEL mode speed limit
    double yaw_rate_accel = 1.0;       // rad/s², VEL mode yaw-rate slew
    double yaw_rate_max = 0.6;         // rad/s, VEL mode yaw-rate limit
};

std::optional<std::string> validate(const MotionPlannerConfig& c);

struct Setpoint {
    double t = 0;
    Eigen::Vector3d position{0, 0, 0};      // m, world
    Eigen::Vector3d velocity{0, 0, 0};      // m/s
    Eigen::Vector3d acceleration{0, 0, 0};  // m/s², feed-forward
    double yaw = 0;                         // rad
    double yaw_rate = 0;                    // rad/s
    bool moving = false;                    // a move or a yaw move is still running
};

class MotionPlanner {
  public:
    explicit MotionPlanner(const MotionPlannerConfig& config = {});

    // Setpoint at rest at `position`, `yaw` (start-up, take-off, PieEye clear).
    void holdAt(double t, const Eigen::Vector3d& position, double yaw);
    // Brakes from the current setpoint at A_rd and holds where it stops (HOLD).
    void hold(double t);
    // Ramped move from the current setpoint to `target` (GOTO, MOVE).
    void goTo(double t, const Eigen::Vector3d& target);
    // Ramped yaw move to `yaw` (absolute, shortest way round: YAW) or by `delta` (ROTATE).
    void yawTo(double t, double yaw);
    void rotateBy(double t, double delta);
    // VEL: velocity (world, m/s) and yaw rate (rad/s) requested; call again to change it.
    void velocity(double t, const Eigen::Vector3d& v, double yaw_rate);

    // Advances to t (t must not go backwards; earlier t returns the last setpoint) and returns
    // the setpoint there.
    Setpoint update(double t);
    const Setpoint& current() const { return sp_; }
    std::optional<Eigen::Vector3d> target() const { return target_; }
    bool inVelocityMode() const { return velocity_mode_; }
    const MotionPlannerConfig& config() const { return config_; }

  private:
    struct LinearMove {
        double t0 = 0;
        Eigen::Vector3d p0{0, 0, 0};
        Eigen::Vector3d dir{1, 0, 0};
        RampProfile along;
        Eigen::Vector3d cross_v0{0, 0, 0};  // velocity across the line, braked at A_rd
        double cross_decel = 0;
    };
    struct YawMove {
        double t0 = 0;
        double yaw0 = 0;
        RampProfile profile;
    };
    void startLinear(double t, const Eigen::Vector3d& target);
    void startYaw(double t, double delta);
    void evalLinear(double t);
    void evalYaw(double t);

    MotionPlannerConfig config_;
    Setpoint sp_;
    std::optional<LinearMove> move_;
    std::optional<YawMove> yaw_move_;
    std::optional<Eigen::Vector3d> target_;
    bool velocity_mode_ = false;
    Eigen::Vector3d vel_request_{0, 0, 0};
    double yaw_rate_request_ = 0;
};

}  // namespace kestrel::control
