// SafetyMonitor: the vehicle-level failsafes that need more than the flight stack sees (issue 5
// §7): the per-sensor watchdog with the seed's Table 5.2 responses, link loss, low battery. Pure
// logic: the caller (VehicleStack) feeds it every sensor frame and the stack's state, and applies
// the actions it returns to the flight stack, the SLAM engine and the sensor drivers.
//
// Responses (the seed's Table 5.2, then Kestrel's additions):
//   sonar timeout (no samples — not "no echo", which the height estimator already hands over to
//     the barometer)  → LAND: a controlled descent on the barometer's height, the last metre at
//     just below hover throttle (FlightStack's blind landing); re-initialise the sonar; notify.
//     Without a barometer as well the flight stack already holds the throttle just below hover.
//   orientation-sensor timeout → the flight stack levels the trim (its own failsafe); here:
//     re-initialise the sensor, notify. Implausible samples (control/imu_validator.h: finite
//     but beyond the airframe's range, or jumps) count as missing ones, with their own notice
//     and the failsafe kind "imu_garbage".
//   LiDAR timeout → re-initialise, notify; and HOLD (Kestrel: without scans there is no
//     localisation and PieEye is blind, so a move in progress is not continued).
//   localisation error (fixes degenerate or rejected) → the estimator coasts on the IMU (flight
//     stack); if not restored within `relocalise_after_s`, RESET SLAM: the old map is discarded
//     and a new one started at the INS estimate.
//   link loss (the pilot seat empty while airborne, link monitored) → HOLD at once; LAND after
//     `link_loss_land_s` unless a pilot command (onPilotCommand) cancels the countdown. A pilot
//     reconnecting alone does not cancel it; a stale command is never replayed.
//   low battery (≤ low_battery_percent) → RETURN to the take-off point at the current height, then
//     LAND; ≤ critical_battery_percent → LAND where it is.
// Re-initialisation is requested every `reinit_interval_s` while a sensor stays silent.
// Time: the frames' t (s, injected). Not thread-safe (the control thread).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "kestrel/control/flight_stack.h"
#include "kestrel/control/imu_validator.h"
#include "kestrel/sensors/samples.h"

namespace kestrel::safety {

struct SafetyConfig {
    double imu_timeout_s = 0.1;           // s without an orientation sample → IMU timeout
    double lidar_timeout_s = 0.3;         // s without a scan (40 Hz LiDAR: 12 sweeps)
    double sonar_timeout_s = 0.5;         // s without a sonar sample (10 Hz sonar: 5 samples)
    double baro_timeout_s = 0.5;          // s without a barometer sample
    double reinit_interval_s = 1.0;       // s between re-initialisation attempts
    double relocalise_after_s = 3.0;      // s of localisation error before a new map
    double restored_after_s = 0.5;        // s of good fixes that end a localisation error
    double link_loss_land_s = 30.0;       // s of link loss (hold) before landing
    double low_battery_percent = 20;      // % → return to the take-off point and land
    double critical_battery_percent = 8;  // % → land where it is
};

// Empty if usable, else what is wrong (names the field).
std::optional<std::string> validate(const SafetyConfig& c);

enum class Sensor { Imu, Lidar, Sonar, Baro };
const char* sensorLabel(Sensor s);  // "orientation sensor", "LiDAR", "sonar", "barometer"
const char* sensorKey(Sensor s);    // "imu", "lidar", "sonar", "baro"

// What the stack looks like to the monitor this frame.
struct SafetyInput {
    control::FlightState state = control::FlightState::Landed;
    Eigen::Vector3d position{0, 0, 0};  // m, estimate (world)
    bool target_reached = false;        // holding at the target
    // Collision avoidance or a failsafe hold stopped the current goal short: why, where and how far
    // short (VehicleStack::targetAbandoned); the vehicle then holds where it stopped, not at the
    // goal.
    std::optional<std::string> target_abandoned;
    // Localisation this frame: a fix arrived, and it was usable (accepted, not degenerate).
    bool fix_arrived = false;
    bool fix_good = false;
    std::optional<bool> pilot_present;  // nullopt: the link is not monitored (mission, headless)
    std::optional<double> battery_percent;  // nullopt: no battery monitor
};

enum class SafetyAction { Hold, Land, ReturnHome, ResetSlam, ReinitSensor };
struct SafetyCommand {
    SafetyAction action = SafetyAction::Hold;
    Sensor sensor = Sensor::Imu;      // ReinitSensor only
    Eigen::Vector3d target{0, 0, 0};  // ReturnHome only: world, take-off x y at the current z
    // Hold only: what stops the motion ("LiDAR timeout"); a GOTO, TAKEOFF or VEL it interrupts is
    // then abandoned (VehicleStack::targetAbandoned), not reached. Empty: a plain hold.
    std::string cause{};
};

struct SafetyOutput {
    std::vector<SafetyCommand> commands;
    std::vector<control::FlightEvent> events;
    std::vector<std::string> failsafes;  // kinds that triggered this frame (report names)
};

class SafetyMonitor {
  public:
    // Throws std::invalid_argument for an invalid config.
    explicit SafetyMonitor(const SafetyConfig& config = {});

    SafetyOutput update(const sensors::SensorFrame& frame, const SafetyInput& in);
    // An accepted command from the pilot (network or mission): cancels the link-loss countdown.
    // (A low-battery return is not cancelled by commands: the caller refuses every command but
    // LAND and ESTOP while returningHome(), and while batteryCritical() in the air.)
    std::vector<control::FlightEvent> onPilotCommand(double t);

    // s since the sensor's last sample at t; nullopt = never seen.
    std::optional<double> age(Sensor s, double t) const;
    bool timedOut(Sensor s, double t) const;
    bool linkLost() const { return link_lost_since_.has_value(); }
    bool landingCountdown() const { return countdown_; }
    bool returningHome() const { return returning_; }
    // The charge fell to critical_battery_percent in flight and the landing was commanded: latched
    // (a HOLD or GOTO must not stop that landing, which nothing would command again).
    bool batteryCritical() const { return critical_battery_; }
    std::optional<Eigen::Vector3d> home() const { return home_; }
    const SafetyConfig& config() const { return config_; }

  private:
    struct Watch {
        std::optional<double> last_t;
        bool timed_out = false;
        double last_reinit_t = -1e9;
        double silent_for = 0;  // s, how long it had been silent (for the "again" notice)
        int attempts = 0;
    };
    void watchSensors(double t, const SafetyInput& in, SafetyOutput& out);
    void watchLocalisation(double t, const SafetyInput& in, SafetyOutput& out);
    void watchLink(double t, const SafetyInput& in, SafetyOutput& out);
    void watchBattery(double t, const SafetyInput& in, SafetyOutput& out);
    double timeoutOf(Sensor s) const;

    SafetyConfig config_;
    Watch watch_[4];
    control::ImuValidator imu_check_;
    bool imu_garbage_ = false;
    std::optional<double> start_t_;
    bool was_airborne_ = false;
    std::optional<Eigen::Vector3d> home_;
    std::optional<double> loc_bad_since_;
    std::optional<double> good_since_;
    bool loc_reset_done_ = false;
    std::optional<double> link_lost_since_;
    bool countdown_ = false;
    bool pilot_seen_back_ = false;
    bool reminded_ = false;
    bool low_battery_ = false, critical_battery_ = false;
    bool returning_ = false;
};

}  // namespace kestrel::safety
