#include "kestrel/control/pie_eye.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "kestrel/control/frames.h"

namespace kestrel::control {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

std::optional<std::string> validate(const PieEyeConfig& c) {
    if (c.slices < 4) return "pie_eye slices must be >= 4";
    if (c.levels.empty()) return "pie_eye levels must not be empty";
    if (c.levels.size() != c.push_tilt.size())
        return "pie_eye levels and push_tilt must have the same length";
    for (std::size_t i = 0; i < c.levels.size(); ++i) {
        if (!(c.levels[i] > 0)) return "pie_eye levels must be > 0";
        if (i > 0 && !(c.levels[i] < c.levels[i - 1]))
            return "pie_eye levels must be strictly descending (first is the outermost)";
        if (!(c.push_tilt[i] >= 0 && c.push_tilt[i] < 0.6)) return "pie_eye push_tilt in [0, 0.6)";
    }
    if (!(c.min_range >= 0) || !(c.clear_time >= 0))
        return "pie_eye min_range and clear_time must be >= 0";
    return std::nullopt;
}

const char* pieEyeEventName(PieEyeEvent e) {
    switch (e) {
        case PieEyeEvent::Breach:
            return "breach";
        case PieEyeEvent::Escalated:
            return "escalated";
        case PieEyeEvent::Eased:
            return "eased";
        case PieEyeEvent::Clear:
            return "clear";
        case PieEyeEvent::None:
            break;
    }
    return "none";
}

PieEye::PieEye(const PieEyeConfig& config) : config_(config) {}

int PieEye::sliceOf(double bearing) const {
    const double w = 2 * std::numbers::pi / config_.slices;
    double b = std::fmod(bearing + 0.5 * w, 2 * std::numbers::pi);
    if (b < 0) b += 2 * std::numbers::pi;
    return std::min(config_.slices - 1, static_cast<int>(b / w));
}

double PieEye::bearingOf(int slice) const {
    return wrapAngle(slice * 2 * std::numbers::pi / config_.slices);
}

PieEyeResult PieEye::update(const sensors::LidarScan& scan) {
    const auto n = static_cast<std::size_t>(config_.slices);
    std::vector<double> sum(n, 0.0), mn(n, kInf);
    std::vector<int> count(n, 0);
    for (std::size_t i = 0; i < scan.range.size(); ++i) {
        const double r = scan.range[i];
        if (!std::isfinite(r) || r < config_.min_range) continue;
        const auto s = static_cast<std::size_t>(
            sliceOf(scan.first_bearing + static_cast<double>(i) * scan.bearing_step));
        sum[s] += r;
        mn[s] = std::min(mn[s], r);
        ++count[s];
    }
    std::vector<double> d(n, kInf);
    for (std::size_t s = 0; s < n; ++s)
        if (count[s] > 0) d[s] = config_.use_minimum ? mn[s] : sum[s] / count[s];
    return updateSlices(scan.t, d);
}

PieEyeResult PieEye::updateSlices(double t, const std::vector<double>& distance) {
    const int n = config_.slices;
    PieEyeResult r;
    r.t = t;
    r.distance = distance;
    r.distance.resize(static_cast<std::size_t>(n), kInf);
    r.severity.assign(static_cast<std::size_t>(n), 0);
    double worst_d = kInf;
    for (int s = 0; s < n; ++s) {
        const double d = r.distance[static_cast<std::size_t>(s)];
        int sev = 0;
        for (double lvl : config_.levels)
            if (d < lvl) ++sev;
        r.severity[static_cast<std::size_t>(s)] = sev;
        if (sev > r.level || (sev == r.level && sev > 0 && d < worst_d)) {
            r.level = sev;
            r.worst_slice = s;
            worst_d = d;
        }
    }
    r.worst_distance = r.worst_slice >= 0 ? worst_d : kInf;
    const int prev = last_.level;
    if (r.level > 0) {
        clear_since_.reset();
        // Largest open area: the widest run of clear slices (circular), ties by mean distance.
        int best_start = -1, best_len = 0;
        double best_mean = -1;
        for (int start = 0; start < n; ++start) {
            const int before = (start + n - 1) % n;
            if (r.severity[static_cast<std::size_t>(start)] != 0) continue;
            if (r.severity[static_cast<std::size_t>(before)] == 0) continue;  // not a run start
            int len = 0;
            double sum = 0;
            while (len < n && r.severity[static_cast<std::size_t>((start + len) % n)] == 0) {
                sum += std::min(r.distance[static_cast<std::size_t>((start + len) % n)], 30.0);
                ++len;
            }
            const double mean = sum / len;
            if (len > best_len || (len == best_len && mean > best_mean)) {
                best_start = start;
                best_len = len;
                best_mean = mean;
            }
        }
        const double away = bearingOf(r.worst_slice) + std::numbers::pi;
        Eigen::Vector2d dir(std::cos(away), std::sin(away));
        if (best_start >= 0) {
            const double centre = (best_start + 0.5 * (best_len - 1)) * 2 * std::numbers::pi / n;
            dir = Eigen::Vector2d(std::cos(centre), std::sin(centre));
            // Never push towards the worst obstacle: drop that component.
            const Eigen::Vector2d threat(std::cos(away + std::numbers::pi),
                                         std::sin(away + std::numbers::pi));
            const double towards = dir.dot(threat);
            if (towards > 0) dir -= towards * threat;
            if (dir.norm() < 1e-6) dir = -threat;
            dir.normalize();
        }
        r.push_bearing = std::atan2(dir.y(), dir.x());
        const double tilt = config_.push_tilt[static_cast<std::size_t>(r.level - 1)];
        r.pitch = tilt * dir.x();  // nose down → forward
        r.roll = -tilt * dir.y();  // roll > 0 → right (−y)
        r.active = true;
        r.event = prev == 0 ? PieEyeEvent::Breach
                            : (r.level > prev
                                   ? PieEyeEvent::Escalated
                                   : (r.level < prev ? PieEyeEvent::Eased : PieEyeEvent::None));
        if (r.event == PieEyeEvent::Breach || r.event == PieEyeEvent::Escalated) {
            char buf[160];
            std::snprintf(buf, sizeof buf,
                          "PieEye level %d: obstacle %.2f m at bearing %.0f deg, pushing towards "
                          "%.0f deg",
                          r.level, r.worst_distance,
                          bearingOf(r.worst_slice) * 180 / std::numbers::pi,
                          r.push_bearing * 180 / std::numbers::pi);
            r.warnings.emplace_back(buf);
        }
    } else if (last_.active) {
        if (!clear_since_) clear_since_ = t;
        if (t - *clear_since_ >= config_.clear_time) {
            r.event = PieEyeEvent::Clear;
            r.warnings.emplace_back("PieEye clear: holding at the current position");
        } else {
            // Still inside the clear time: keep the last push direction at the first level.
            r.active = true;
            r.push_bearing = last_.push_bearing;
            r.pitch = config_.push_tilt[0] * std::cos(r.push_bearing);
            r.roll = -config_.push_tilt[0] * std::sin(r.push_bearing);
        }
    }
    last_ = r;
    last_.warnings.clear();
    return r;
}

VerticalGuardResult verticalGuard(const VerticalGuardConfig& c, const Eigen::Vector3d& position,
                                  const std::vector<Eigen::Vector3d>& points) {
    VerticalGuardResult g;
    for (const auto& p : points) {
        if (std::hypot(p.x() - position.x(), p.y() - position.y()) > c.radius) continue;
        const double dz = p.z() - position.z();
        if (dz > 0)
            g.clearance_above = std::min(g.clearance_above, dz - c.half_height);
        else
            g.clearance_below = std::min(g.clearance_below, -dz - c.half_height);
    }
    g.climb_blocked = g.clearance_above < c.margin;
    g.descent_blocked = g.clearance_below < c.margin;
    return g;
}

}  // namespace kestrel::control
