// Rigid-body model of the seed's hexacopter (MikroKopter HexaKopter, ~2.5 kg with payload) as the
// companion computer sees it: its own flight controller closes the attitude loop, so commanded
// roll/pitch are followed as a rate- and angle-limited first-order lag, the yaw rate as a
// first-order lag, and the motors' thrust as a first-order lag on throttle × maximum thrust along
// body +z. Forces: thrust, gravity, quadratic drag on the air-relative velocity (wind included).
//
// Ground contact: the ground is whatever World::cast finds straight below the vehicle, so
// platforms, pits and ramps work. The vehicle's feet are gear_height below its centre (the
// position reported, where IMU and LiDAR sit). On contact the vehicle is "landed" (zero velocity,
// level) until the vertical thrust exceeds its weight. Touching down faster than
// max_landing_speed is a crash.
//
// Collision: the rotor disc is approximated by one sphere at the centre and one per rotor on a
// ring, all of radius rotor_radius, so the outer extent is `radius`; the spheres stay
// gear_height - rotor_radius above the feet, so sitting on (or just above) the floor is not a
// collision. Checked every step while airborne. A collision is reported once; the vehicle then
// stops (horizontal velocity zeroed, motors off) and falls and settles on the ground.
//
// Integration: semi-implicit Euler at the caller's fixed dt (the simulator uses 400 Hz);
// deterministic. Units: SI, rad; frames as in kestrel/sensors/frames.h. Not thread-safe.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "kestrel/sensors/vehicle_command.h"
#include "kestrel/sim/battery.h"
#include "kestrel/sim/sim_event.h"
#include "kestrel/sim/world.h"

namespace kestrel::sim {

struct VehicleConfig {
    double mass = 2.5;            // kg
    double gravity = 9.81;        // m/s²
    double hover_throttle = 0.5;  // throttle that balances the weight: max thrust = m g / it
    double attitude_time_constant = 0.15;  // s, roll/pitch first-order lag
    double max_tilt = 0.6;                // rad, commanded roll/pitch are clamped to ±this (~34°)
    double max_tilt_rate = 3.0;           // rad/s, roll/pitch rate limit
    double yaw_rate_time_constant = 0.2;  // s, yaw-rate first-order lag
    double max_yaw_rate = 2.0;            // rad/s, commanded yaw rate clamp
    double motor_time_constant = 0.05;    // s, thrust lag
    double drag_coefficient = 0.15;       // kg/m, F = -k |v_air| v_air (½ ρ Cd A)
    double gear_height = 0.30;            // m, centre above the feet
    double radius = 0.50;                 // m, outer extent including rotors
    double rotor_radius = 0.13;           // m, radius of each collision sphere (10" prop)
    int rotors = 6;
    double max_landing_speed = 3.0;   // m/s, touch-down faster than this is a crash
    double ground_probe_range = 500;  // m, how far below the vehicle the ground is searched
    double initial_height = 0;  // m, feet clearance at start: 0 = landed, > 0 = hovering there
};

std::optional<std::string> validate(const VehicleConfig& c);

struct VehicleState {
    Eigen::Vector3d position{0, 0, 0};                   // m, world, vehicle centre
    Eigen::Vector3d velocity{0, 0, 0};                   // m/s, world
    Eigen::Vector3d acceleration{0, 0, 0};               // m/s², world, of the last step
    double roll = 0, pitch = 0, yaw = 0;                 // rad
    double roll_rate = 0, pitch_rate = 0, yaw_rate = 0;  // rad/s, Euler angle rates
    double thrust = 0;                                   // N
    std::optional<double> ground_z;  // m, ground height below the centre (none: no floor)
    bool landed = true;
    bool crashed = false;  // latched after a collision
    bool motors_on = false;
};

class VehicleDynamics {
  public:
    // Starts with its feet on the ground below `feet_position` (searched from gear_height above
    // it), or initial_height above that ground, hovering (thrust = weight, motors spun up). Throws
    // std::invalid_argument if the config is invalid or there is no ground there.
    VehicleDynamics(const VehicleConfig& config, const BatteryConfig& battery, const World& world,
                    const Eigen::Vector3d& feet_position, double yaw);

    // Advances by dt under `command` and the air velocity `wind` (world, m/s). Appends collision
    // and battery events, stamped `t_end`, to `events`.
    void step(double dt, double t_end, const sensors::VehicleCommand& command,
              const Eigen::Vector3d& wind, std::vector<SimEvent>& events);

    const VehicleState& state() const { return state_; }
    const Battery& battery() const { return battery_; }
    const VehicleConfig& config() const { return config_; }
    double maxThrust() const { return max_thrust_; }
    double weight() const { return config_.mass * config_.gravity; }
    // Height of the feet above the ground below (0 when landed; none without a floor).
    std::optional<double> clearance() const;
    // True clearance of the vehicle's outer extent (the collision spheres above, at the current
    // attitude) from the world, for evaluation only: the largest margin in [0, at_most] by which
    // every sphere could grow without touching any geometry, found to within `tolerance` (the
    // answer is never above the true margin). The floor counts like anything else: on the ground
    // the answer is gear_height - rotor_radius (0.17 m by default). Metres.
    double extentClearance(double at_most, double tolerance = 0.005) const;
    // Whether the collision spheres grown by `margin` (m) touch any geometry.
    bool touchesWithin(double margin) const;

  private:
    std::optional<double> groundBelow(const Eigen::Vector3d& centre) const;
    bool touchesEnvironment(const Eigen::Matrix3d& r, double margin = 0) const;

    VehicleConfig config_;
    const World& world_;
    Battery battery_;
    double max_thrust_;
    VehicleState state_;
    bool battery_reported_ = false;
};

}  // namespace kestrel::sim
