#include "kestrel/station/logs/flight_log_analysis.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <unordered_set>

#include "kestrel/protocol/blackbox/failsafe_episodes.h"
#include "kestrel/protocol/blackbox/log_reader.h"
#include "kestrel/protocol/percentile.h"
#include "kestrel/station/beam_projection.h"

namespace kestrel::station {
namespace bb = protocol::blackbox;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double dist(const Vec3& a, const Vec3& b) {
    return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) +
                     (a.z - b.z) * (a.z - b.z));
}

// Index of the last sample with t ≤ `t` (0 when t precedes all). Series sorted by t.
template <class S>
std::size_t lastAtOrBefore(const std::vector<S>& series, double t) {
    auto it = std::upper_bound(series.begin(), series.end(), t,
                               [](double v, const S& s) { return v < s.t; });
    return it == series.begin() ? 0 : static_cast<std::size_t>(it - series.begin() - 1);
}

// Half-open [begin, end): the record at the disarming instant is no longer armed (the daemon's
// report samples the same way).
bool inIntervals(const std::vector<std::array<double, 2>>& intervals, double t) {
    for (const auto& iv : intervals)
        if (t >= iv[0] && t < iv[1]) return true;
    return false;
}

// Voxel key for the plan-view cloud; 21 bits per axis (±10⁵ voxels) is ample for a building.
std::uint64_t voxelKey(double x, double y, double z, double voxel) {
    auto q = [voxel](double v) {
        return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(v / voxel)) +
                                          (1 << 20)) &
               0x1FFFFF;
    };
    return (q(x) << 42) | (q(y) << 21) | q(z);
}

}  // namespace

std::optional<Vec3> interpolate(const std::vector<PoseSample>& series, double t) {
    if (series.empty()) return std::nullopt;
    if (t <= series.front().t) return series.front().p;
    if (t >= series.back().t) return series.back().p;
    const std::size_t i = lastAtOrBefore(series, t);
    const PoseSample& a = series[i];
    const PoseSample& b = series[std::min(i + 1, series.size() - 1)];
    const double span = b.t - a.t;
    const double u = span > 0 ? (t - a.t) / span : 0.0;
    return Vec3{a.p.x + u * (b.p.x - a.p.x), a.p.y + u * (b.p.y - a.p.y),
                a.p.z + u * (b.p.z - a.p.z)};
}

std::optional<FlightAnalysis> analyseFlightLog(const std::string& path,
                                               const AnalysisOptions& options, std::string* error) {
    std::string open_error;
    std::unique_ptr<bb::LogReader> reader = bb::LogReader::open(path, &open_error);
    if (!reader) {
        if (error) *error = open_error;
        return std::nullopt;
    }
    FlightAnalysis a;
    FlightSummary& s = a.summary;
    s.log_name = std::filesystem::path(path).filename().string();
    s.start_wall_time = reader->header().start_wall_time;
    s.scenario = reader->header().scenario;
    s.daemon_version = reader->header().daemon_version;
    s.seed = reader->header().seed;
    s.ended_cleanly = reader->endedCleanly();
    s.damage = reader->damageReport();
    s.log_span_s = reader->lastTime();

    const auto setpoints = reader->read<bb::SetpointRecord>();
    const auto estimates = reader->read<bb::EstimatorRecord>();
    const auto truths = reader->read<bb::TruthRecord>();
    const auto commands = reader->read<bb::CommandRecord>();
    const auto fixes = reader->read<bb::SlamFixRecord>();
    const auto doses = reader->read<bb::DoseRecord>();
    const auto events = reader->read<bb::EventRecord>();
    const auto messages = reader->read<bb::MessageRecord>();
    if (setpoints.empty() && estimates.empty() && truths.empty() && fixes.empty()) {
        if (error)
            *error = path +
                     ": the log holds no flight data (no setpoint, estimate, truth "
                     "or SLAM record)";
        return std::nullopt;
    }

    for (const auto& r : setpoints)
        a.target.push_back({r.t, {r.x, r.y, r.z}});
    for (const auto& r : estimates) {
        a.estimate.push_back({r.t, {r.x, r.y, r.z}});
        a.velocity_estimate.push_back({r.t, r.vx, r.vy, r.vz});
    }
    for (const auto& r : truths)
        a.truth.push_back({r.t, {r.x, r.y, r.z}});
    s.has_truth = !a.truth.empty();
    a.actual = s.has_truth ? a.truth : a.estimate;

    // Airborne intervals: while the command is armed.
    bool armed = false;
    double since = 0;
    for (const auto& c : commands) {
        if (c.armed && !armed) since = c.t;
        if (!c.armed && armed) a.airborne.push_back({since, c.t});
        armed = c.armed;
    }
    if (armed) a.airborne.push_back({since, commands.back().t});
    for (const auto& iv : a.airborne)
        s.flight_time_s += iv[1] - iv[0];

    // Target against actual, at the setpoint's rate, airborne only.
    double sq = 0;
    std::size_t n = 0;
    for (const PoseSample& sp : a.target) {
        if (!inIntervals(a.airborne, sp.t)) continue;
        const std::optional<Vec3> act = interpolate(a.actual, sp.t);
        if (!act) break;
        const double d = dist(*act, sp.p);
        sq += d * d;
        ++n;
        s.max_drift_m = std::max(s.max_drift_m, d);
        a.deviation.push_back({sp.t, act->x - sp.p.x, act->y - sp.p.y});
    }
    s.rmse_target_m = n ? std::sqrt(sq / static_cast<double>(n)) : kNaN;
    if (!n) s.max_drift_m = kNaN;

    // SLAM fixes, their spacing, their accuracy against the truth, raw velocity.
    std::vector<double> intervals, updates;
    double fix_sq = 0;
    for (std::size_t i = 0; i < fixes.size(); ++i) {
        const auto& f = fixes[i];
        FixSample fs{f.t, {f.x, f.y, f.z}, f.yaw, 0, f.rms, f.inliers, f.degenerate, f.update_ms};
        if (std::isfinite(f.update_ms)) updates.push_back(f.update_ms);
        if (i > 0) {
            fs.interval_s = f.t - fixes[i - 1].t;
            intervals.push_back(fs.interval_s * 1e3);
        }
        if (f.degenerate) ++s.slam_degenerate;
        if (s.has_truth) {
            const std::optional<Vec3> tr = interpolate(a.truth, f.t);
            const double dx = f.x - tr->x, dy = f.y - tr->y;
            fix_sq += dx * dx + dy * dy;
        }
        a.fixes.push_back(fs);
    }
    s.slam_fixes = fixes.size();
    s.slam_fix_interval_median_ms = protocol::median(intervals);
    s.slam_update_recorded = updates.size();
    s.slam_update_median_ms = protocol::median(updates);
    s.slam_update_p99_ms = protocol::percentile(updates, 99);
    s.slam_ate_rmse_m = s.has_truth && !fixes.empty()
                            ? std::sqrt(fix_sq / static_cast<double>(fixes.size()))
                            : kNaN;
    // Central difference over ±2 fixes: one fix apart is dominated by the fixes' noise.
    for (std::size_t i = 2; i + 2 < a.fixes.size(); ++i) {
        const FixSample& p = a.fixes[i - 2];
        const FixSample& q = a.fixes[i + 2];
        const double dt = q.t - p.t;
        if (dt <= 0) continue;
        a.velocity_raw.push_back(
            {a.fixes[i].t, (q.p.x - p.p.x) / dt, (q.p.y - p.p.y) / dt, (q.p.z - p.p.z) / dt});
    }

    // Truth-only figures.
    s.battery_end_percent = truths.empty() ? kNaN : truths.back().battery_percent;
    for (const auto& r : truths)
        s.collided = s.collided || r.collided;

    // In flight: the recorder's own take-off/landing events (armed or airborne), or the armed
    // intervals in logs without them.
    std::vector<std::array<double, 2>> in_flight;
    {
        bool any = false, on = false;
        double since = 0;
        for (const auto& e : events) {
            if (e.kind != "flight") continue;
            any = true;
            if (e.name == "takeoff" && !on) on = true, since = e.t;
            if (e.name == "landing" && on) on = false, in_flight.push_back({since, e.t});
        }
        if (on) in_flight.push_back({since, s.log_span_s});
        if (!any) in_flight = a.airborne;
    }
    // Failsafes by failsafe_episodes.h, the daemon's definition: flags from their "on"/"off"
    // change events, one-shots from "triggered" (any other detail: a one-shot too).
    bb::FailsafeEpisodes episodes;
    std::size_t next_edge = 0;  // edges of in_flight, in time order: 2k begin, 2k+1 end
    auto advanceTo = [&](double t) {
        while (next_edge < 2 * in_flight.size()) {
            const double edge = in_flight[next_edge / 2][next_edge % 2];
            if (edge > t) break;
            episodes.inFlight(edge, next_edge % 2 == 0);
            ++next_edge;
        }
    };
    for (const auto& e : events) {
        if (e.kind != "failsafe") continue;
        advanceTo(e.t);
        const std::string& d = e.detail;
        const bool on = d == "on" || (d.size() > 4 && d.compare(d.size() - 4, 4, "> on") == 0);
        const bool off = d == "off" || (d.size() > 5 && d.compare(d.size() - 5, 5, "> off") == 0);
        if (on || off)
            episodes.flag(e.t, e.name, on);
        else
            episodes.triggered(e.t, e.name);
    }
    advanceTo(s.log_span_s);
    episodes.finish(s.log_span_s);
    s.failsafes = episodes.names();
    for (const auto& e : episodes.episodes())
        s.failsafe_spans.push_back({e.name, e.start_s, e.duration(), e.one_shot, e.open});
    for (const auto& m : messages) {
        a.messages.push_back({m.t, m.level, m.source, m.text});
        const bool problem = m.level == "warning" || m.level == "error" || m.level == "fatal";
        if (!problem || !inIntervals(in_flight, m.t)) continue;
        if (m.level == "warning") ++s.warnings;
        if (m.level == "error") ++s.errors;
        if (m.level == "fatal") ++s.fatals;
        a.flight_problems.push_back(a.messages.back());
    }

    // Dose along the path and the hottest spots, at least hot_spot_separation_m apart.
    for (const auto& d : doses) {
        const std::optional<Vec3> p = interpolate(a.actual, d.t);
        if (!p || !std::isfinite(d.rate)) continue;
        a.dose.push_back({d.t, *p, d.rate});
        s.dose_max = std::max(s.dose_max, d.rate);
    }
    s.has_dose = !a.dose.empty();
    std::vector<DoseSpot> by_rate = a.dose;
    std::sort(by_rate.begin(), by_rate.end(),
              [](const DoseSpot& x, const DoseSpot& y) { return x.rate > y.rate; });
    for (const DoseSpot& d : by_rate) {
        if (a.hot_spots.size() >= options.hot_spots) break;
        const bool near = std::any_of(a.hot_spots.begin(), a.hot_spots.end(), [&](const auto& h) {
            return dist(h.p, d.p) < options.hot_spot_separation_m;
        });
        if (!near) a.hot_spots.push_back(d);
    }

    // Plan-view cloud: each recorded scan projected with the estimator's pose at the scan's time
    // and the LiDAR mount the header recorded (BeamProjection; BLACKBOX.md frames).
    // The estimate, not the truth: the cloud is what the vehicle believed, like the seed's
    // Figure 7.6. Deduplicated per voxel so a long flight stays bounded.
    std::unordered_set<std::uint64_t> voxels;
    const std::size_t stride = std::max<std::size_t>(1, options.beam_stride);
    const double voxel = options.cloud_voxel_m > 0 ? options.cloud_voxel_m : 0.05;
    const auto& m = reader->header().lidar_mount;
    const frames::LidarMount mount{Eigen::Vector3d(m[0], m[1], m[2]), m[3]};
    reader->forEach<bb::LidarRecord>([&](const bb::LidarRecord& scan) {
        ++s.scans;
        if (estimates.empty() || a.cloud.size() >= options.cloud_max_points) return;
        std::size_t i = lastAtOrBefore(estimates, scan.t);
        if (i + 1 < estimates.size() &&
            std::abs(estimates[i + 1].t - scan.t) < std::abs(estimates[i].t - scan.t))
            ++i;
        const auto& e = estimates[i];
        if (std::abs(e.t - scan.t) > 0.1) return;  // no pose near this scan
        const BeamProjection project(e.x, e.y, e.z, e.roll, e.pitch, e.yaw, mount);
        for (std::size_t k = 0; k < scan.ranges.size(); k += stride) {
            const double r = scan.ranges[k];
            if (!std::isfinite(r) || r <= 0) continue;
            const auto [wx, wy, wz] =
                project(r, scan.first_bearing + static_cast<double>(k) * scan.bearing_step);
            if (!voxels.insert(voxelKey(wx, wy, wz, voxel)).second) continue;
            a.cloud.push_back(
                {static_cast<float>(wx), static_cast<float>(wy), static_cast<float>(wz)});
            if (a.cloud.size() >= options.cloud_max_points) return;
        }
    });
    return a;
}

}  // namespace kestrel::station
