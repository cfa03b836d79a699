#include "kestrel/station/logs/replay_lines.h"

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <map>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <unordered_set>

#include "kestrel/protocol/blackbox/log_reader.h"
#include "kestrel/protocol/message.h"
#include "kestrel/protocol/stream_codec.h"
#include "kestrel/protocol/telemetry.h"
#include "kestrel/sensors/frames.h"
#include "kestrel/station/beam_projection.h"

namespace kestrel::station {
namespace bb = protocol::blackbox;

namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

// The newest record of a t-sorted stream at or before a time; times only grow, so a cursor.
template <class R>
class Newest {
  public:
    explicit Newest(const std::vector<R>& records) : records_(records) {}
    const R* at(double t) {
        while (next_ < records_.size() && records_[next_].t <= t)
            ++next_;
        return next_ == 0 ? nullptr : &records_[next_ - 1];
    }
    std::size_t count() const { return next_; }  // records at or before the last time asked

  private:
    const std::vector<R>& records_;
    std::size_t next_ = 0;
};

// A fixed rate on a record stream's clock: the first record, then the first record at or after
// each multiple of the period from it (within 1 µs: 0.01·140 must meet 0.04·35).
class Ticks {
  public:
    explicit Ticks(double period) : period_(period) {}
    bool due(double t) {
        if (n_ == 0) start_ = t;
        if (t + kTolerance < start_ + static_cast<double>(n_) * period_) return false;
        while (start_ + static_cast<double>(n_) * period_ <= t + kTolerance)
            ++n_;
        return true;
    }

  private:
    static constexpr double kTolerance = 1e-6;  // s
    double period_;
    double start_ = 0;     // s, the first record's time (set while n_ is 0)
    std::uint64_t n_ = 0;  // ticks passed
};

// The events' state at a time: the newest value of each (kind, name). A detail reads
// "<old> -> <new>", or "<new>" for a name's first value (onboard's ChangeTracker).
class EventState {
  public:
    explicit EventState(const std::vector<bb::EventRecord>& events) : events_(events) {}
    void advance(double t) {
        for (; next_ < events_.size() && events_[next_].t <= t; ++next_) {
            const bb::EventRecord& e = events_[next_];
            const auto arrow = e.detail.rfind(" -> ");
            values_[e.kind + "/" + e.name] =
                arrow == std::string::npos ? e.detail : e.detail.substr(arrow + 4);
        }
    }
    std::optional<std::string> value(const std::string& kind, const std::string& name) const {
        const auto it = values_.find(kind + "/" + name);
        if (it == values_.end() || it->second.empty()) return std::nullopt;
        return it->second;
    }

  private:
    const std::vector<bb::EventRecord>& events_;
    std::size_t next_ = 0;
    std::map<std::string, std::string> values_;
};

// An event's value as one RLLC word (values never hold spaces; the log's might).
bool isWord(const std::string& s) {
    return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
        return c > ' ' && c != '=' && static_cast<unsigned char>(c) < 0x7f;
    });
}

std::string formatTel(const bb::EstimatorRecord& e, const bb::SetpointRecord* sp,
                      const EventState& events, const bb::SlamFixRecord* fix,
                      const std::map<std::string, const bb::ControlRecord*>& loops,
                      const bb::DoseRecord* dose, std::size_t dose_seq,
                      const bb::TruthRecord* truth) {
    using rllc::formatNumber;
    rllc::Telemetry tel;
    tel.t = e.t;
    tel.x = e.x, tel.y = e.y, tel.z = e.z;
    tel.roll = e.roll * kRadToDeg, tel.pitch = e.pitch * kRadToDeg, tel.yaw = e.yaw * kRadToDeg;
    // Without a setpoint yet the target is where the vehicle is (what an idle daemon reports).
    tel.tx = sp ? sp->x : e.x, tel.ty = sp ? sp->y : e.y, tel.tz = sp ? sp->z : e.z;
    const auto state = events.value("state", "flight_state");
    tel.mode = state && isWord(*state) ? *state : "unknown";
    if (events.value("sim", "collided") == std::string("on")) tel.mode = "crashed";
    tel.battery = truth ? truth->battery_percent : 0.0;
    if (truth) tel.extra.set("source", "sim");
    if (const auto loc = events.value("state", "localisation"))
        tel.extra.set("est", *loc == "coasting" ? "coasting" : "slam");
    if (sp) {
        tel.extra.set("sx", formatNumber(sp->x, 3));
        tel.extra.set("sy", formatNumber(sp->y, 3));
        tel.extra.set("sz", formatNumber(sp->z, 3));
    }
    tel.extra.set("vx", formatNumber(e.vx, 3));
    tel.extra.set("vy", formatNumber(e.vy, 3));
    tel.extra.set("vz", formatNumber(e.vz, 3));
    if (const auto h = events.value("state", "height_source"); h && isWord(*h))
        tel.extra.set("height_src", *h);
    if (const auto pie = events.value("state", "pie_eye_level"); pie && isWord(*pie))
        tel.extra.set("pie", *pie);
    if (fix) tel.extra.set("degenerate", fix->degenerate ? "yes" : "no");
    for (const auto& [loop, c] : loops) {
        if (!rllc::isValidKey("ctl_" + loop)) continue;
        tel.extra.set("ctl_" + loop, formatNumber(c->p, 4) + "," + formatNumber(c->i, 4) + "," +
                                         formatNumber(c->d, 4) + "," + formatNumber(c->output, 4));
    }
    if (dose) {
        tel.extra.set("dose", formatNumber(dose->rate, 2));
        tel.extra.set("dose_seq", std::to_string(dose_seq));
    }
    if (truth) {
        tel.extra.set("gt_x", formatNumber(truth->x, 3));
        tel.extra.set("gt_y", formatNumber(truth->y, 3));
        tel.extra.set("gt_z", formatNumber(truth->z, 3));
        tel.extra.set("gt_yaw", formatNumber(truth->yaw * kRadToDeg, 2));
        tel.extra.set("gt_battery", formatNumber(truth->battery_percent, 1));
    }
    return rllc::formatLine(rllc::toMessage(tel));  // throws on a non-finite value
}

// The daemon's SCAN of a recorded sweep (onboard/daemon FlightLoop::publishScan).
std::string formatScan(const bb::LidarRecord& scan, const bb::EstimatorRecord& pose,
                       const frames::LidarMount& mount) {
    const Eigen::Vector3d origin =
        Eigen::Vector3d(pose.x, pose.y, pose.z) +
        frames::bodyToWorld(pose.roll, pose.pitch, pose.yaw) * mount.offset;
    rllc::ScanLine line;
    line.t = scan.t;
    line.x = origin.x(), line.y = origin.y(), line.z = origin.z();
    line.roll = pose.roll * kRadToDeg;
    line.pitch = pose.pitch * kRadToDeg;
    line.yaw = pose.yaw * kRadToDeg;
    line.first = (scan.first_bearing + mount.yaw) * kRadToDeg;
    line.step = scan.bearing_step * kRadToDeg;
    line.ranges = scan.ranges;
    rllc::fitScanToLine(line);                       // within RLLC's line limit: every k-th beam
    return rllc::formatLine(rllc::toMessage(line));  // throws on a non-finite pose
}

std::uint64_t cellKey(double x, double y, double z, double cell) {
    // 21 bits per axis: ±104 km at 10 cm, far beyond any indoor flight.
    auto q = [cell](double v) {
        return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(v / cell)) +
                                          (1 << 20)) &
               0x1fffff;
    };
    return q(x) | (q(y) << 21) | (q(z) << 42);
}

// The estimate nearest `t` in a t-sorted stream, or null when none is within `window`.
const bb::EstimatorRecord* nearest(const std::vector<bb::EstimatorRecord>& est, double t,
                                   double window) {
    const auto it = std::lower_bound(
        est.begin(), est.end(), t, [](const bb::EstimatorRecord& e, double v) { return e.t < v; });
    const bb::EstimatorRecord* best = nullptr;
    if (it != est.end()) best = &*it;
    if (it != est.begin() && (!best || t - std::prev(it)->t < best->t - t)) best = &*std::prev(it);
    if (!best || std::abs(best->t - t) > window) return nullptr;
    return best;
}

}  // namespace

ReplayStreams readReplayStreams(bb::LogReader& reader) {
    ReplayStreams s;
    s.header = reader.header();
    s.estimator = reader.read<bb::EstimatorRecord>();
    s.setpoint = reader.read<bb::SetpointRecord>();
    s.control = reader.read<bb::ControlRecord>();
    s.slam_fix = reader.read<bb::SlamFixRecord>();
    s.dose = reader.read<bb::DoseRecord>();
    s.event = reader.read<bb::EventRecord>();
    s.message = reader.read<bb::MessageRecord>();
    s.truth = reader.read<bb::TruthRecord>();
    s.lidar = reader.read<bb::LidarRecord>();
    return s;
}

ReplayLines synthesiseReplayLines(const ReplayStreams& s, const ReplayLinesOptions& o) {
    ReplayLines out;
    auto add = [&](double t, std::string text) { out.lines.push_back({t, std::move(text)}); };

    // TEL at the daemon's rate, on the estimator's clock.
    {
        Newest<bb::SetpointRecord> setpoint(s.setpoint);
        Newest<bb::SlamFixRecord> fix(s.slam_fix);
        Newest<bb::TruthRecord> truth(s.truth);
        Newest<bb::ControlRecord> control(s.control);
        EventState events(s.event);
        std::map<std::string, const bb::ControlRecord*> loops;
        // dose_seq counts the valid samples (the daemon leaves out non-finite and negative ones).
        std::vector<bb::DoseRecord> doses;
        for (const auto& d : s.dose)
            if (std::isfinite(d.rate) && d.rate >= 0) doses.push_back(d);
        Newest<bb::DoseRecord> dose(doses);
        std::size_t control_seen = 0;
        Ticks tick(o.tel_period_s);
        for (const bb::EstimatorRecord& e : s.estimator) {
            if (!tick.due(e.t)) continue;
            events.advance(e.t);
            control.at(e.t);
            for (; control_seen < control.count(); ++control_seen)
                loops[s.control[control_seen].loop] = &s.control[control_seen];
            // Only the loops of the current control cycle (a loop that stopped is not shown).
            std::map<std::string, const bb::ControlRecord*> current;
            for (const auto& [loop, c] : loops)
                if (e.t - c->t <= o.pose_window_s) current.emplace(loop, c);
            const bb::DoseRecord* d = dose.at(e.t);
            try {
                add(e.t, formatTel(e, setpoint.at(e.t), events, fix.at(e.t), current, d,
                                   dose.count(), truth.at(e.t)));
                ++out.tel;
            } catch (const std::invalid_argument&) {
                ++out.skipped;  // a non-finite estimate: RLLC has no number for it
            }
        }
    }

    // SCAN at the daemon's rate; the map from every scan.
    {
        const auto& m = s.header.lidar_mount;
        const frames::LidarMount mount{Eigen::Vector3d(m[0], m[1], m[2]), m[3]};
        std::unordered_set<std::uint64_t> cells;
        std::vector<std::array<float, 3>> fresh;  // new map points not yet sent
        std::uint64_t seq = 0;
        auto flushMap = [&](double t) {
            if (fresh.empty()) return;
            for (const rllc::Message& msg : rllc::toMessages(fresh, seq)) {
                add(t, rllc::formatLine(msg));
                ++seq;
                ++out.map_lines;
            }
            out.map_points += fresh.size();
            fresh.clear();
        };
        Ticks tick(o.scan_period_s);
        double last_t = 0;  // the newest scan that had a pose
        for (const bb::LidarRecord& scan : s.lidar) {
            const bb::EstimatorRecord* pose = nearest(s.estimator, scan.t, o.pose_window_s);
            if (!pose) {
                ++out.skipped;
                continue;
            }
            const BeamProjection project(pose->x, pose->y, pose->z, pose->roll, pose->pitch,
                                         pose->yaw, mount);
            for (std::size_t k = 0; k < scan.ranges.size(); ++k) {
                const double r = scan.ranges[k];
                if (!std::isfinite(r) || r <= 0) continue;
                const auto [x, y, z] =
                    project(r, scan.first_bearing + static_cast<double>(k) * scan.bearing_step);
                if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) continue;
                if (!cells.insert(cellKey(x, y, z, o.map_cell_m)).second) continue;
                fresh.push_back(
                    {static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)});
            }
            last_t = scan.t;
            if (!tick.due(scan.t)) continue;
            try {
                add(scan.t, formatScan(scan, *pose, mount));
                ++out.scans;
            } catch (const std::invalid_argument&) {
                ++out.skipped;
            }
            flushMap(scan.t);
        }
        flushMap(last_t);
    }

    for (const bb::MessageRecord& m : s.message) {
        const std::optional<rllc::Level> level = rllc::levelFromString(m.level);
        if (!level || !isWord(m.source)) {
            ++out.skipped;
            continue;
        }
        try {
            add(m.t, rllc::formatLine(rllc::toMessage(rllc::LogMessage{*level, m.source, m.text})));
            ++out.messages;
        } catch (const std::invalid_argument&) {
            ++out.skipped;  // an empty text or a control character: no MSG line
        }
    }

    std::stable_sort(
        out.lines.begin(), out.lines.end(),
        [](const ReplayTimeline::Line& a, const ReplayTimeline::Line& b) { return a.t < b.t; });
    return out;
}

}  // namespace kestrel::station
