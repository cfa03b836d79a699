#include "flight_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "kestrel/onboard/json_figure.h"
#include "kestrel/protocol/message.h"

namespace kestrel::daemon {
namespace {

// A figure in the table text, `unit` appended: "n/a" when not measured (NaN; null in the JSON).
std::string num(double v, int decimals, const char* unit = "") {
    return std::isfinite(v) ? rllc::formatNumber(v, decimals) + unit : "n/a";
}

std::string minSec(double s) {
    const int total = static_cast<int>(std::lround(s));
    return std::to_string(total / 60) + " min " + std::to_string(total % 60) + " s";
}

}  // namespace

void FlightRecorder::sample(double, bool armed, bool imu_frame, const Eigen::Vector3d& truth,
                            const Eigen::Vector3d& setpoint, double dt) {
    if (!armed) return;
    airborne_s_ += dt;
    if (!imu_frame) return;
    const double e = (truth - setpoint).norm();
    sq_sum_ += e * e;
    ++samples_;
    max_drift_ = std::max(max_drift_, e);
}

void FlightRecorder::fix(const Eigen::Vector2d& fix_xy, double fix_yaw,
                         const Eigen::Vector2d& truth_xy, double truth_yaw) {
    fix_sq_sum_ += (fix_xy - truth_xy).squaredNorm();
    ++fixes_;
    last_heading_error_ = std::abs(std::remainder(fix_yaw - truth_yaw, 2 * std::numbers::pi)) *
                          180 / std::numbers::pi;
}

// Times relative to the first sensor frame: the black-box log's clock for a one-flight run.
void FlightRecorder::inFlight(double t, bool in_flight) {
    if (std::isnan(first_t_)) first_t_ = t;
    last_t_ = t - first_t_;
    failsafes_.inFlight(last_t_, in_flight);
}

void FlightRecorder::failsafeFlag(double t, const std::string& name, bool on) {
    if (std::isnan(first_t_)) first_t_ = t;
    failsafes_.flag(t - first_t_, name, on);
}

void FlightRecorder::failsafe(double t, const std::string& name) {
    if (std::isnan(first_t_)) first_t_ = t;
    failsafes_.triggered(t - first_t_, name);
}

void FlightRecorder::clearance(double metres, const Eigen::Vector3d& at) {
    if (metres >= min_clearance_) return;
    min_clearance_ = metres;
    min_clearance_at_ = at;
}

void FlightRecorder::fill(FlightReport& r) const {
    r.flight_time_s = airborne_s_;
    // Without an airborne sample or a SLAM fix the figure was not measured: NaN (null), not 0.
    constexpr double kNaN = FlightReport::kNotMeasured;
    r.rmse_target_m = samples_ ? std::sqrt(sq_sum_ / static_cast<double>(samples_)) : kNaN;
    r.max_drift_m = samples_ ? max_drift_ : kNaN;
    r.slam_ate_rmse_m = fixes_ ? std::sqrt(fix_sq_sum_ / static_cast<double>(fixes_)) : kNaN;
    r.slam_heading_error_deg = fixes_ ? last_heading_error_ : kNaN;
    r.collisions = collisions_;
    r.min_clearance_m = std::isfinite(min_clearance_) ? min_clearance_ : kNaN;
    r.min_clearance_at = min_clearance_at_;
    protocol::blackbox::FailsafeEpisodes episodes = failsafes_;
    episodes.finish(last_t_);
    r.failsafe_episodes = episodes.episodes();
    r.failsafes = episodes.names();
}

std::string FlightReport::toJson() const {
    using onboard::figure;
    onboard::Json j;
    j["scenario"] = scenario;
    j["mission"] = mission;
    j["seed"] = seed;
    j["controller"] = controller;
    j["slam_mode"] = slam_mode;
    j["sensors"] = sensors.empty() ? onboard::Json() : onboard::Json(sensors);
    j["completed"] = completed;
    j["failure"] = failure;
    j["flight_time_s"] = figure(flight_time_s, 2);
    j["sim_time_s"] = figure(sim_time_s, 2);
    j["wall_time_s"] = figure(wall_time_s, 2);
    j["realtime_factor"] = figure(wall_time_s > 0 ? sim_time_s / wall_time_s : kNotMeasured, 1);
    j["rmse_target_m"] = figure(rmse_target_m, 4);
    j["max_drift_m"] = figure(max_drift_m, 4);
    j["rmse_calculated_m"] = figure(rmse_calculated_m, 4);
    j["max_drift_calculated_m"] = figure(max_drift_calculated_m, 4);
    j["slam_ate_rmse_m"] = figure(slam_ate_rmse_m, 4);
    j["slam_heading_error_deg"] = figure(slam_heading_error_deg, 3);
    j["slam_update_ms_median"] = figure(slam_update_ms_median, 3);
    j["slam_update_ms_p99"] = figure(slam_update_ms_p99, 3);
    j["slam_scans"] = slam_scans;
    j["slam_degenerate"] = slam_degenerate;
    j["map_points"] = map_points;
    j["collisions"] = collisions;
    j["min_clearance_m"] = figure(min_clearance_m, 3);
    j["min_clearance_at"] = std::isnan(min_clearance_m)
                                ? onboard::Json(nullptr)
                                : onboard::Json::array({figure(min_clearance_at.x(), 2),
                                                        figure(min_clearance_at.y(), 2),
                                                        figure(min_clearance_at.z(), 2)});
    j["battery_end_percent"] = figure(battery_end_percent, 1);
    j["failsafes"] = failsafes;
    onboard::Json events = onboard::Json::array();
    for (const auto& e : failsafe_episodes)
        events.push_back({{"name", e.name},
                          {"t_s", figure(e.start_s, 2)},
                          {"duration_s", figure(e.duration(), 2)},
                          {"one_shot", e.one_shot},
                          {"open", e.open}});
    j["failsafe_events"] = events;
    return onboard::dump(j, 2) + "\n";
}

std::string FlightReport::tableText() const {
    std::string t;
    t += "Flight-ID                 Flight Time    RMSE from target (m)   Max drift (m)\n";
    char row[256];
    std::snprintf(row, sizeof row, "%-25s %-14s %-22s %s\n",
                  (mission + "/" + controller + "/s" + std::to_string(seed)).c_str(),
                  minSec(flight_time_s).c_str(), num(rmse_target_m, 3).c_str(),
                  num(max_drift_m, 3).c_str());
    t += row;
    t += "calculated (estimate against setpoint, as the seed's Table 7.1): RMSE " +
         num(rmse_calculated_m, 3, " m") + ", max drift " + num(max_drift_calculated_m, 3, " m") +
         "\n";
    t += "completed: " + std::string(completed ? "yes" : "no") +
         (completed ? "" : " (" + failure + ")") + "; collisions: " + std::to_string(collisions) +
         "; min clearance: " +
         (std::isnan(min_clearance_m)
              ? std::string("not measured")
              : num(min_clearance_m, 2) + " m at (" + num(min_clearance_at.x(), 2) + ", " +
                    num(min_clearance_at.y(), 2) + ", " + num(min_clearance_at.z(), 2) + ")") +
         "; failsafes: " + (failsafe_episodes.empty() ? std::string("none") : "");
    for (std::size_t i = 0; i < failsafe_episodes.size(); ++i) {
        const auto& e = failsafe_episodes[i];
        t += (i ? ", " : "") + e.name + " at " + num(e.start_s, 1, " s");
        if (!e.one_shot)
            t += " for " + num(e.duration(), 1, " s") + (e.open ? " (to the end)" : "");
    }
    t += "\nSLAM (" + slam_mode + "): ATE RMSE " + num(slam_ate_rmse_m, 3, " m") +
         ", heading error " + num(slam_heading_error_deg, 2, " deg") + ", update " +
         num(slam_update_ms_median, 2, " ms") + " median / " + num(slam_update_ms_p99, 2, " ms") +
         " p99 over " + std::to_string(slam_scans) + " scans, map " + std::to_string(map_points) +
         " points\n";
    t += "simulated " + num(sim_time_s, 1) + " s in " + num(wall_time_s, 1) + " s wall (" +
         num(wall_time_s > 0 ? sim_time_s / wall_time_s : kNotMeasured, 1, "x") + " real time)\n";
    return t;
}

}  // namespace kestrel::daemon
