// FlightLogAnalysis: what the mission report (issue 8 §3, the seed's Appendix C) shows of one
// black-box log (protocol/BLACKBOX.md), computed once from the log's records: time series of
// target and actual position, the lateral deviation from the target, the SLAM fixes and their
// timing, the velocity estimator against the velocity differentiated from the raw fixes, a
// plan-view cloud re-projected from the recorded scans, the dose rate along the path, and the
// Table 7.1 summary.
//
// Definitions (the same as the daemon's FlightReport, so a report from the log agrees with the
// flight's own --report):
//   airborne           while the recorded vehicle command is armed
//   actual position    the ground truth when the log has it (simulation), else the estimate
//   rmse_target_m      RMSE of the actual position against the planner's setpoint, airborne
//   max_drift_m        largest such distance
//   slam_ate_rmse_m    RMSE of the SLAM fixes' x-y against the truth's x-y at the fix's time
//                      (NaN without truth)
// Units: SI (m, s, m/s), angles in rad, world frame (x forward at take-off, y left, z up); dose
// in µSv/h. t is s since the flight's start.
// Pure logic over a LogReader: no Qt, no I/O besides reading the log. Not thread-safe.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace kestrel::station {

struct Vec3 {
    double x = 0, y = 0, z = 0;
};

struct PoseSample {
    double t = 0;
    Vec3 p;
};

struct FixSample {
    double t = 0;
    Vec3 p;
    double yaw = 0;         // rad
    double interval_s = 0;  // since the previous fix (0 for the first)
    double rms = 0;         // m
    long long inliers = 0;
    bool degenerate = false;
    double update_ms = 0;  // SLAM processing time of the fix's scan; NaN when not recorded
                           // (logs before black-box format 2)
};

struct VelocitySample {
    double t = 0;
    double vx = 0, vy = 0, vz = 0;  // m/s, world
};

struct DeviationSample {
    double t = 0;
    double dx = 0, dy = 0;  // m, actual − target (world)
};

struct DoseSpot {
    double t = 0;
    Vec3 p;           // where the vehicle was (actual position)
    double rate = 0;  // µSv/h
};

struct CloudPoint {
    float x = 0, y = 0, z = 0;
};

struct MessageLine {
    double t = 0;
    std::string level, source, text;
};

// A failsafe that happened in flight (protocol/blackbox/failsafe_episodes.h: the daemon's
// --report uses the same definition).
struct FailsafeSpan {
    std::string name;
    double t = 0;           // s, when it began
    double duration_s = 0;  // 0 for a one-shot (link_loss, <sensor>_timeout, …)
    bool one_shot = false;
    bool open = false;  // still active when the flight (or the log) ended
};

// The Table 7.1 row, with Kestrel's extra figures. NaN where the log cannot say.
struct FlightSummary {
    std::string log_name, start_wall_time, scenario, daemon_version;
    long long seed = 0;
    bool has_truth = false;
    bool ended_cleanly = false;
    std::string damage;        // the reader's damage report (one paragraph)
    double log_span_s = 0;     // first to last record
    double flight_time_s = 0;  // airborne
    double rmse_target_m = 0;
    double max_drift_m = 0;
    double slam_ate_rmse_m = 0;  // NaN without truth
    double slam_fix_interval_median_ms = 0;
    // SLAM update time per fix (slam_fix.update_ms, black-box format 2): over the fixes that
    // recorded it; NaN (and 0 recorded) for older logs. p99 = nearest-rank 99th percentile.
    std::size_t slam_update_recorded = 0;
    double slam_update_median_ms = 0, slam_update_p99_ms = 0;
    std::size_t slam_fixes = 0, slam_degenerate = 0;
    std::size_t scans = 0;
    bool collided = false;
    double battery_end_percent = 0;  // NaN without truth
    // Failsafes in flight (armed or airborne: the log's `flight takeoff`/`landing` events, or
    // the armed command in logs without them): each name once in order, and every episode.
    std::vector<std::string> failsafes;
    std::vector<FailsafeSpan> failsafe_spans;
    // Messages of these levels recorded in flight (the log's messages before take-off and after
    // landing are in FlightAnalysis::messages, not counted here).
    std::size_t warnings = 0, errors = 0, fatals = 0;
    bool has_dose = false;
    double dose_max = 0;  // µSv/h
};

struct AnalysisOptions {
    double cloud_voxel_m = 0.05;  // plan-view cloud: one point per voxel of this size
    std::size_t cloud_max_points = 200000;
    std::size_t beam_stride = 2;  // every n-th beam of each recorded scan
    std::size_t hot_spots = 5;    // hottest dose spots reported (≥ 1 m apart)
    double hot_spot_separation_m = 1.0;
};

struct FlightAnalysis {
    FlightSummary summary;
    std::vector<PoseSample> target;               // setpoint
    std::vector<PoseSample> estimate;             // estimator
    std::vector<PoseSample> truth;                // empty for a real flight
    std::vector<PoseSample> actual;               // truth if present, else estimate
    std::vector<std::array<double, 2>> airborne;  // [t_begin, t_end] intervals
    std::vector<DeviationSample> deviation;       // airborne only, at the setpoint's rate
    std::vector<FixSample> fixes;
    std::vector<VelocitySample> velocity_estimate;  // the estimator's output
    std::vector<VelocitySample> velocity_raw;       // differentiated SLAM fixes
    std::vector<DoseSpot> dose;                     // every dose sample, placed on the path
    std::vector<DoseSpot> hot_spots;                // hottest first
    std::vector<CloudPoint> cloud;                  // plan-view cloud (scans re-projected)
    std::vector<MessageLine> messages;
    std::vector<MessageLine> flight_problems;  // the warnings, errors and fatals in flight
};

// Reads and analyses the log at `path` (PATH.kbb with its -wal beside it). A damaged log is
// analysed up to the damage (summary.damage says what was lost). nullopt + *error when the file
// is not a readable log or holds no flight data at all.
std::optional<FlightAnalysis> analyseFlightLog(const std::string& path,
                                               const AnalysisOptions& options, std::string* error);

// Linear interpolation of a time-sorted series at t (clamped at both ends); nullopt when empty.
std::optional<Vec3> interpolate(const std::vector<PoseSample>& series, double t);

}  // namespace kestrel::station
