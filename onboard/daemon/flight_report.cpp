#include "flight_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "kestrel/protocol/message.h"

namespace kestrel::daemon {
namespace {

std::string jsonString(const std::string& s) {
    std::string out = "\"";
    for (const char c : s) {
        if (c == '"' || c == '\\') {
            out += '\\';
            out += c;
        } else if (static_cast<unsigned char>(c) < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", c);
            out += buf;
        } else {
            out += c;
        }
    }
    return out + "\"";
}

std::string num(double v, int decimals) {
    return rllc::formatNumber(std::isfinite(v) ? v : 0, decimals);
}

std::string minSec(double s) {
    const int total = static_cast<int>(std::lround(s));
    return std::to_string(total / 60) + " min " + std::to_string(total % 60) + " s";
}

}  // namespace

double percentile(std::vector<double> values, double p) {
    if (values.empty()) return 0;
    std::sort(values.begin(), values.end());
    const double rank = std::ceil(p / 100.0 * static_cast<double>(values.size()));
    const std::size_t i =
        static_cast<std::size_t>(std::clamp(rank, 1.0, double(values.size()))) - 1;
    return values[i];
}

void FlightRecorder::sample(double, bool airborne, const Eigen::Vector3d& truth,
                            const Eigen::Vector3d& setpoint, double dt) {
    if (!airborne) return;
    airborne_s_ += dt;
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

void FlightRecorder::failsafe(const std::string& name) {
    if (failsafe_seen_.insert(name).second) failsafes_.push_back(name);
}

void FlightRecorder::clearance(double metres, const Eigen::Vector3d& at) {
    if (metres >= min_clearance_) return;
    min_clearance_ = metres;
    min_clearance_at_ = at;
}

void FlightRecorder::fill(FlightReport& r) const {
    r.flight_time_s = airborne_s_;
    r.rmse_target_m = samples_ ? std::sqrt(sq_sum_ / static_cast<double>(samples_)) : 0;
    r.max_drift_m = max_drift_;
    r.slam_ate_rmse_m = fixes_ ? std::sqrt(fix_sq_sum_ / static_cast<double>(fixes_)) : 0;
    r.slam_heading_error_deg = last_heading_error_;
    r.collisions = collisions_;
    r.min_clearance_m =
        std::isfinite(min_clearance_) ? min_clearance_ : std::numeric_limits<double>::quiet_NaN();
    r.min_clearance_at = min_clearance_at_;
    r.failsafes = failsafes_;
}

std::string FlightReport::toJson() const {
    std::string fs = "[";
    for (std::size_t i = 0; i < failsafes.size(); ++i) {
        fs += (i ? ", " : "") + jsonString(failsafes[i]);
    }
    fs += "]";
    std::string j = "{\n";
    auto add = [&](const std::string& key, const std::string& value, bool last = false) {
        j += "  " + jsonString(key) + ": " + value + (last ? "\n" : ",\n");
    };
    add("scenario", jsonString(scenario));
    add("mission", jsonString(mission));
    add("seed", std::to_string(seed));
    add("controller", jsonString(controller));
    add("slam_mode", jsonString(slam_mode));
    add("completed", completed ? "true" : "false");
    add("failure", jsonString(failure));
    add("flight_time_s", num(flight_time_s, 2));
    add("sim_time_s", num(sim_time_s, 2));
    add("wall_time_s", num(wall_time_s, 2));
    add("realtime_factor", num(wall_time_s > 0 ? sim_time_s / wall_time_s : 0, 1));
    add("rmse_target_m", num(rmse_target_m, 4));
    add("max_drift_m", num(max_drift_m, 4));
    add("rmse_calculated_m", num(rmse_calculated_m, 4));
    add("max_drift_calculated_m", num(max_drift_calculated_m, 4));
    add("slam_ate_rmse_m", num(slam_ate_rmse_m, 4));
    add("slam_heading_error_deg", num(slam_heading_error_deg, 3));
    add("slam_update_ms_median", num(slam_update_ms_median, 3));
    add("slam_update_ms_p99", num(slam_update_ms_p99, 3));
    add("slam_scans", std::to_string(slam_scans));
    add("slam_degenerate", std::to_string(slam_degenerate));
    add("map_points", std::to_string(map_points));
    add("collisions", std::to_string(collisions));
    add("min_clearance_m", std::isnan(min_clearance_m) ? "null" : num(min_clearance_m, 3));
    add("min_clearance_at", std::isnan(min_clearance_m)
                                ? "null"
                                : "[" + num(min_clearance_at.x(), 2) + ", " +
                                      num(min_clearance_at.y(), 2) + ", " +
                                      num(min_clearance_at.z(), 2) + "]");
    add("battery_end_percent", num(battery_end_percent, 1));
    add("failsafes", fs, true);
    return j + "}\n";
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
         num(rmse_calculated_m, 3) + " m, max drift " + num(max_drift_calculated_m, 3) + " m\n";
    t += "completed: " + std::string(completed ? "yes" : "no") +
         (completed ? "" : " (" + failure + ")") + "; collisions: " + std::to_string(collisions) +
         "; min clearance: " +
         (std::isnan(min_clearance_m)
              ? std::string("not measured")
              : num(min_clearance_m, 2) + " m at (" + num(min_clearance_at.x(), 2) + ", " +
                    num(min_clearance_at.y(), 2) + ", " + num(min_clearance_at.z(), 2) + ")") +
         "; failsafes: " + (failsafes.empty() ? std::string("none") : "");
    for (std::size_t i = 0; i < failsafes.size(); ++i)
        t += (i ? ", " : "") + failsafes[i];
    t += "\nSLAM (" + slam_mode + "): ATE RMSE " + num(slam_ate_rmse_m, 3) + " m, heading error " +
         num(slam_heading_error_deg, 2) + " deg, update " + num(slam_update_ms_median, 2) +
         " ms median / " + num(slam_update_ms_p99, 2) + " ms p99 over " +
         std::to_string(slam_scans) + " scans, map " + std::to_string(map_points) + " points\n";
    t += "simulated " + num(sim_time_s, 1) + " s in " + num(wall_time_s, 1) + " s wall (" +
         num(wall_time_s > 0 ? sim_time_s / wall_time_s : 0, 1) + "x real time)\n";
    return t;
}

}  // namespace kestrel::daemon
