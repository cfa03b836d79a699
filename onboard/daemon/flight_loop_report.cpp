// FlightLoop's outputs for people: TEL (RLLC.md §5.3), the flight report and the shutdown
// summary.
#include <numbers>

#include "flight_loop.h"
#include "kestrel/control/loop_terms.h"
#include "kestrel/protocol/message.h"
#include "kestrel/protocol/percentile.h"

namespace kestrel::daemon {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

}  // namespace

rllc::Telemetry FlightLoop::telemetry() const {
    Snapshot s;
    {
        std::lock_guard lock(mutex_);
        s = snapshot_;
    }
    const VehicleSnapshot v = stack_.snapshot();
    rllc::Telemetry tel;
    tel.t = s.t;
    tel.mode = control::flightStateName(v.state);
    tel.x = v.position.x();
    tel.y = v.position.y();
    tel.z = v.position.z();
    tel.roll = v.roll * kRadToDeg;
    tel.pitch = v.pitch * kRadToDeg;
    tel.yaw = v.yaw * kRadToDeg;
    tel.tx = v.target.x();
    tel.ty = v.target.y();
    tel.tz = v.target.z();
    // The battery monitor's estimate (RLLC.md §5.3: `battery_state` says whether it is current).
    const std::optional<double> battery = stack_.batteryPercent();
    tel.battery = battery.value_or(0);
    tel.extra.set("battery_state", stack_.batteryState());
    tel.extra.set("source", config_.source_name);
    tel.extra.set("est", v.coasting ? "coasting" : "slam");
    tel.extra.set("sx", rllc::formatNumber(v.setpoint.x(), 3));
    tel.extra.set("sy", rllc::formatNumber(v.setpoint.y(), 3));
    tel.extra.set("sz", rllc::formatNumber(v.setpoint.z(), 3));
    tel.extra.set("vx", rllc::formatNumber(v.velocity.x(), 3));
    tel.extra.set("vy", rllc::formatNumber(v.velocity.y(), 3));
    tel.extra.set("vz", rllc::formatNumber(v.velocity.z(), 3));
    tel.extra.set("height_src", v.height_source);
    tel.extra.set("pie", std::to_string(v.pie_eye_level));
    if (v.pie_eye_level > 0) {
        std::string slices;
        for (const int level : v.pie_severity)
            slices.push_back(static_cast<char>('0' + level));
        if (!slices.empty()) tel.extra.set("pie_slices", slices);
    }
    // What PieEye knows and does, for the operator (RLLC.md §5.3): every slice's source, its
    // answer, and the push's direction.
    if (!v.pie_sources.empty()) tel.extra.set("pie_src", v.pie_sources);
    tel.extra.set("pie_mode", v.pie_mode);
    if (v.pie_push_bearing)
        tel.extra.set("pie_push", rllc::formatNumber(*v.pie_push_bearing * kRadToDeg, 1));
    tel.extra.set("degenerate", v.slam_degenerate ? "yes" : "no");
    // The control loops' terms: ctl_<loop>=p,i,d,out (loop_terms.h; RLLC.md §5.3).
    for (const auto& l : control::activeLoops(stack_.controlTerms())) {
        tel.extra.set(std::string("ctl_") + l.loop,
                      rllc::formatNumber(l.p, 4) + "," + rllc::formatNumber(l.i, 4) + "," +
                          rllc::formatNumber(l.d, 4) + "," + rllc::formatNumber(l.out, 4));
    }
    // Every TEL repeats the newest sample: a client that misses TEL lines still gets each one,
    // once, by its number (RLLC.md §5.3).
    if (s.dose_seq > 0) {
        tel.extra.set("dose", rllc::formatNumber(s.dose, 2));
        tel.extra.set("dose_seq", std::to_string(s.dose_seq));
    }
    if (evaluator_) evaluator_->telemetry(tel);
    return tel;
}

FlightReport FlightLoop::report() const {
    FlightReport r;
    Snapshot s;
    {
        std::lock_guard lock(mutex_);
        s = snapshot_;
        FlightReport calculated;
        calculated_.fill(calculated);
        r.rmse_calculated_m = calculated.rmse_target_m;
        r.max_drift_calculated_m = calculated.max_drift_m;
        if (mission_) {
            r.completed = finished_ && *finished_ == "mission complete";
            if (!r.completed) r.failure = finished_.value_or("not finished");
        }
    }
    if (evaluator_) evaluator_->fill(r);
    r.controller = config_.controller;
    r.slam_mode = config_.slam_mode;
    r.mission = mission_ ? mission_->script().name : "";
    r.sim_time_s = s.t;
    r.wall_time_s = s.wall_s;
    const SlamStats slam = stack_.slamStats();
    r.slam_update_ms_median = protocol::median(slam.update_ms);  // NaN (null) before a scan
    r.slam_update_ms_p99 = protocol::percentile(slam.update_ms, 99);
    r.slam_scans = slam.scans;
    r.slam_degenerate = slam.degenerate;
    r.map_points = slam.map_points;
    return r;
}

std::optional<FlightReport> FlightLoop::flightReport() const {
    // The report's figures are measured against ground truth: only an evaluated flight has them.
    if (!evaluator_) return std::nullopt;
    return report();
}

std::string FlightLoop::summary() const {
    Snapshot s;
    {
        std::lock_guard lock(mutex_);
        s = snapshot_;
    }
    return "flew " + rllc::formatNumber(s.t, 1) + " s of frames in " +
           rllc::formatNumber(s.wall_s, 1) + " s" + blackboxSummary();
}

std::string FlightLoop::blackboxSummary() const {
    if (!blackbox_) return "; black box off";
    const blackbox::RecorderStats s = blackbox_->stats();
    return "; black box " + blackbox_->path() + " (" + std::to_string(s.written) +
           " records written, " + std::to_string(s.dropped_sensor + s.dropped_other) + " dropped)";
}

}  // namespace kestrel::daemon
