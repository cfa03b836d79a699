// FlightRecorder / FlightReport: the figures of one simulated flight, in the form of the seed's
// Table 7.1 (flight time, RMSE from target, maximum drift) plus SLAM accuracy and timing.
// Ground truth is used here — for evaluation only, after the stack has acted.
//
// Definitions (issue 5 §8; "armed" = the vehicle command's armed flag, which the black box
// records, so the station's report of the log gives the same figures):
//   flight_time_s   time armed
//   rmse_target_m   RMSE of the TRUE position against the planner's setpoint while armed
//   max_drift_m     largest distance between the true position and the setpoint while armed
//   slam_ate_rmse_m RMSE of the SLAM fixes' x-y against the true x-y at the scan's time
//   slam_heading_error_deg  |SLAM heading − true heading| at the last fix
//   min_clearance_m the smallest true clearance of the vehicle's outer extent (its collision
//                   spheres, radius 0.5 m) from any geometry, while airborne with the feet at least
//                   kClearanceFeetHeight above the ground below (take-off and landing meet the
//                   floor by design); at most kClearanceCap; NaN (JSON null) when never
//                   measured. min_clearance_at: the true position where it was (JSON [x, y, z];
//                   the floor at that feet height gives 0.67 m, at take-off or landing)
//   rmse_calculated_m, max_drift_calculated_m  the same as rmse_target_m and max_drift_m with the
//                   vehicle's own ESTIMATE in place of the true position, while the stack's state
//                   is airborne: the quantity of the seed's Table 7.1 (it had no ground truth)
//   A figure without its samples (never airborne, no SLAM fix, no SLAM update) is NaN, null in
//   the JSON (never 0: a flight with no accepted SLAM fix has "slam_ate_rmse_m": null).
// Pure; not thread-safe (the owner locks).
#pragma once

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "kestrel/protocol/blackbox/failsafe_episodes.h"

namespace kestrel::daemon {

inline constexpr double kClearanceFeetHeight = 0.5;  // m, feet above the ground below
inline constexpr double kClearanceCap = 3.0;         // m, clearances beyond are reported as this

struct FlightReport {
    std::string scenario, controller, slam_mode, mission;
    // The simulated sensors' error models ("simple", "honest", or per sensor "imu=honest
    // lidar=simple sonar=simple"); "" for a real flight (null in toJson()).
    std::string sensors;
    std::uint64_t seed = 0;
    bool completed = false;
    std::string failure;  // why not, when !completed
    double flight_time_s = 0;
    double sim_time_s = 0;
    double wall_time_s = 0;
    // NaN until measured, and after a flight without the samples (e.g. no SLAM fix): null in
    // toJson(), "n/a" in tableText() — a missing figure never reads as 0.
    static constexpr double kNotMeasured = std::numeric_limits<double>::quiet_NaN();
    double rmse_target_m = kNotMeasured;
    double max_drift_m = kNotMeasured;
    double rmse_calculated_m = kNotMeasured;
    double max_drift_calculated_m = kNotMeasured;
    double slam_ate_rmse_m = kNotMeasured;
    double slam_heading_error_deg = kNotMeasured;
    double slam_update_ms_median = kNotMeasured;
    double slam_update_ms_p99 = kNotMeasured;
    std::size_t slam_scans = 0, slam_degenerate = 0, map_points = 0;
    int collisions = 0;
    double min_clearance_m = kNotMeasured;
    Eigen::Vector3d min_clearance_at{0, 0, 0};  // m, world
    std::vector<std::string> failsafes;         // each kind once, in the order first triggered
    // Each failsafe that happened in flight, with its start (s since the run's first sensor
    // frame, the black-box log's t of a one-flight run) and duration (failsafe_episodes.h).
    std::vector<protocol::blackbox::FailsafeEpisode> failsafe_episodes;
    double battery_end_percent = kNotMeasured;

    std::string toJson() const;
    // The seed's Table 7.1 row, with Kestrel's extra columns, as text lines.
    std::string tableText() const;
};

class FlightRecorder {
  public:
    // Once per simulation step; `armed`: the vehicle command's. The position error is sampled
    // only at `imu_frame`s, the instants the black box records the setpoint and the truth, so
    // the station's figures of the log are the same samples.
    void sample(double t, bool armed, bool imu_frame, const Eigen::Vector3d& truth,
                const Eigen::Vector3d& setpoint, double dt);
    // Once per SLAM fix: its x-y and heading against the truth at the scan's time.
    void fix(const Eigen::Vector2d& fix_xy, double fix_yaw, const Eigen::Vector2d& truth_xy,
             double truth_yaw);
    // Failsafes by failsafe_episodes.h's definitions; t in s of the sensor clock.
    void inFlight(double t, bool in_flight);
    void failsafeFlag(double t, const std::string& name, bool on);
    void failsafe(double t, const std::string& name);  // a one-shot
    void collision() { ++collisions_; }
    // A true clearance of the outer extent (m), measured where min_clearance_m says, with the
    // vehicle's true position.
    void clearance(double metres, const Eigen::Vector3d& at);
    // The smallest so far; +inf before the first.
    double minClearance() const { return min_clearance_; }

    // Fills the flight figures of `report` (times, errors, failsafes, collisions).
    void fill(FlightReport& report) const;

  private:
    double airborne_s_ = 0;
    double sq_sum_ = 0;
    std::size_t samples_ = 0;
    double max_drift_ = 0;
    double fix_sq_sum_ = 0;
    std::size_t fixes_ = 0;
    double last_heading_error_ = 0;
    int collisions_ = 0;
    double min_clearance_ = std::numeric_limits<double>::infinity();
    Eigen::Vector3d min_clearance_at_{0, 0, 0};
    double first_t_ = std::numeric_limits<double>::quiet_NaN();
    double last_t_ = 0;
    protocol::blackbox::FailsafeEpisodes failsafes_;
};

}  // namespace kestrel::daemon
