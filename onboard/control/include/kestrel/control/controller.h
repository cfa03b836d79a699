// The position/attitude/thrust controller, in two modes (issue 5 §4).
//
// Mode `thesis` (the seed's structure, thesis §5.3.3):
//   height PID (height error → throttle around the nominal hover; D on the vertical speed, not on
//     the differentiated 10 Hz sonar) → throttle, capped;
//   positional P(I+I²)D of eq. 5.1 per world axis: u = Kp·Vel + Kd·Acc + Ki·Pos + Kii·∫Pos, the
//     errors against the planner's velocity, acceleration and position → target tilt, capped;
//   angular PID on the orientation sensor: channel = target + PID(target − measured) for roll and
//     pitch (the analogue channel's error is what the seed's loop corrected), yaw-rate channel =
//     PID(heading error).
//   The seed published no gain values; the defaults reproduce its "slow and safe" over-damped
//   behaviour on the simulator: in the ideal model s³ + g'Kp s² + g'Ki s + g'Kii all poles are
//   real (1.41, 0.20, 0.029 rad/s); a 1 m step takes ~8.6 s to 90 % (README.md).
// Mode `kestrel` (default): cascade position P → velocity PID → acceleration → attitude/thrust:
//   v_cmd = v_sp + Kp_pos·(p_sp − p);  a_cmd = a_sp + PID_vel(v_cmd − v) (clamped, anti-windup);
//   thrust vector t = a_cmd + g·ẑ → roll/pitch from its direction at the current heading (tilt
//   capped), throttle = hover · |t| / g (tilt compensation comes with it), hover from the
//   HoverEstimator; yaw rate = yaw_rate_sp + Kp_yaw·(heading error). Gains in README.md.
// Every loop's P, I, D terms and output are in ControlTerms (STATUS, telemetry, black box).
// Frames: world (samples.h); angles rad; throttle 0..1. Pure, not thread-safe.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

#include "kestrel/control/hover_estimator.h"
#include "kestrel/control/motion_planner.h"
#include "kestrel/control/pid.h"
#include "kestrel/sensors/vehicle_command.h"

namespace kestrel::control {

enum class ControllerMode { Kestrel, Thesis };
const char* controllerModeName(ControllerMode m);
std::optional<ControllerMode> parseControllerMode(const std::string& name);  // kestrel|thesis

struct ThesisGains {
    // Positional P(I+I²)D, eq. 5.1: rad per (m/s), rad per (m/s²), rad per m, rad per (m·s).
    double kp_vel = 0.2, kd_acc = 0.02, ki_pos = 0.04, kii_pos = 0.001;
    double ii_limit = 0.05;                                      // rad, |Kii·∫Pos| limit
    double max_angle = 0.12;                                     // rad, target tilt cap (~7°)
    PidConfig angle{0.3, 0.3, 0.0, 0.05, -0.2, 0.2, 0.0};        // rad → rad correction
    PidConfig yaw{0.8, 0.0, 0.0, 0.0, -0.5, 0.5, 0.0};           // rad → rad/s
    PidConfig height{0.10, 0.03, 0.10, 0.08, -0.15, 0.15, 0.0};  // m → throttle (D: m/s)
    double hover_throttle = 0.5;  // nominal hover the height loop works around
};

struct KestrelGains {
    Eigen::Vector3d kp_pos{1.2, 1.2, 1.5};                 // (m/s) per m, x y z
    double max_velocity_correction = 1.0;                  // m/s
    PidConfig vel_xy{3.0, 1.0, 0.0, 1.5, -3.0, 3.0, 1.0};  // (m/s²) per (m/s); out = accel
    PidConfig vel_z{4.0, 1.5, 0.0, 2.0, -3.0, 3.0, 1.0};
    double max_tilt = 0.35;     // rad
    double kp_yaw = 1.5;        // (rad/s) per rad
    double max_yaw_rate = 0.8;  // rad/s
    double min_throttle = 0.08, max_throttle = 0.95;
};

struct ControllerConfig {
    ControllerMode mode = ControllerMode::Kestrel;
    double gravity = 9.81;
    ThesisGains thesis;
    KestrelGains kestrel;
    HoverConfig hover;
};

std::optional<std::string> validate(const ControllerConfig& c);

// What the controller reads each step.
struct ControlInput {
    double t = 0, dt = 0;                   // s
    Eigen::Vector3d position{0, 0, 0};      // m, world (estimator)
    Eigen::Vector3d velocity{0, 0, 0};      // m/s
    Eigen::Vector3d acceleration{0, 0, 0};  // m/s², measured, world
    double specific_force = 9.81;           // m/s², |IMU specific force|
    double roll = 0, pitch = 0;             // rad, orientation sensor
    double yaw = 0;                         // rad, world heading
    double height = 0;                      // m, height estimator (thesis height loop)
    bool airborne = false;                  // off the ground (hover learning)
    Setpoint setpoint;
    // Avoidance (PieEye) tilt override, world frame rad: replaces the positional loop's output.
    std::optional<Eigen::Vector2d> avoidance_tilt;
};

// Terms of the seed's eq. 5.1 loop for one axis.
struct PositionalTerms {
    double vel_error = 0, acc_error = 0, pos_error = 0;
    double p = 0, d = 0, i = 0, ii = 0;  // Kp·Vel, Kd·Acc, Ki·Pos, Kii·∫Pos
    double out = 0;                      // rad, capped
};

// Every loop's terms, both modes (the unused mode's stay zero).
struct ControlTerms {
    ControllerMode mode = ControllerMode::Kestrel;
    // kestrel
    PidTerms pos[3];                     // P only (x, y, z): out = velocity correction, m/s
    PidTerms vel[3];                     // velocity PID (x, y, z): out = acceleration, m/s²
    Eigen::Vector3d accel_cmd{0, 0, 0};  // m/s², feed-forward + PID
    double hover = 0;                    // throttle, current hover estimate
    // thesis
    PositionalTerms positional[2];  // x, y
    PidTerms angle[2];              // roll, pitch
    PidTerms height;
    // both
    PidTerms yaw;
    double target_roll = 0, target_pitch = 0;  // rad, before the angular stage
};

class Controller {
  public:
    explicit Controller(const ControllerConfig& config = {});

    sensors::VehicleCommand update(const ControlInput& in);
    // Clears integrators (take-off, mode switch, after avoidance).
    void reset();
    void setMode(ControllerMode mode);
    void setBatteryVoltage(std::optional<double> volts) { hover_.setVoltage(volts); }
    double hover() const;
    const ControlTerms& terms() const { return terms_; }
    const ControllerConfig& config() const { return config_; }

  private:
    sensors::VehicleCommand updateKestrel(const ControlInput& in);
    sensors::VehicleCommand updateThesis(const ControlInput& in);
    double yawRate(const ControlInput& in);

    ControllerConfig config_;
    HoverEstimator hover_;
    Pid vel_[3];
    Pid angle_[2];
    Pid yaw_;
    Pid height_;
    double ii_integral_[2] = {0, 0};
    ControlTerms terms_;
    double last_throttle_ = 0;
};

}  // namespace kestrel::control
