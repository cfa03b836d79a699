#include "kestrel/slam/obstacle_memory.h"

#include <cmath>
#include <numbers>
#include <sstream>

namespace kestrel::slam {

namespace {

// The beam whose bearing is nearest `bearing` (rad, sensor frame), or −1 outside the sweep.
long beamAt(const sensors::LidarScan& scan, double bearing) {
    const double turn = 2 * std::numbers::pi;
    double rel = std::fmod(bearing - scan.first_bearing, turn);
    if (scan.bearing_step > 0 && rel < 0) rel += turn;
    if (scan.bearing_step < 0 && rel > 0) rel -= turn;
    const long i = std::lround(rel / scan.bearing_step);
    return i >= 0 && i < static_cast<long>(scan.range.size()) ? i : -1;
}

}  // namespace

std::string validate(const ObstacleMemoryConfig& c) {
    std::ostringstream e;
    if (!(c.voxel > 0))
        e << "obstacle memory voxel (" << c.voxel << " m) must be > 0";
    else if (!(c.radius > c.voxel))
        e << "obstacle memory radius (" << c.radius << " m) must exceed its voxel";
    else if (!(c.veil_angle >= 0 && c.veil_angle < 1.5707963267948966))
        e << "obstacle memory veil_angle (" << c.veil_angle << " rad) must be in [0, pi/2)";
    else if (!(c.see_through_margin >= 0))
        e << "obstacle memory see_through_margin must be >= 0";
    else if (!(c.plane_tolerance > 0))
        e << "obstacle memory plane_tolerance must be > 0";
    else if (c.hit_score < 1 || c.max_score < c.hit_score)
        e << "obstacle memory hit_score must be >= 1 and max_score >= hit_score";
    return e.str();
}

ObstacleMemory::ObstacleMemory(const ObstacleMemoryConfig& config) : config_(config) {}

std::uint64_t ObstacleMemory::key(const Eigen::Vector3f& p) const {
    // 21 bits per axis (±105 km at 0.1 m), offset to be non-negative.
    const auto axis = [&](float v) {
        const auto i = static_cast<std::int64_t>(std::floor(v / config_.voxel)) + (1 << 20);
        return static_cast<std::uint64_t>(i) & 0x1FFFFF;
    };
    return axis(p.x()) | (axis(p.y()) << 21) | (axis(p.z()) << 42);
}

void ObstacleMemory::update(const sensors::LidarScan& scan, const ProjectionConfig& projection,
                            double roll, double pitch, double yaw,
                            const Eigen::Vector3d& position) {
    ++scans_;
    const Eigen::Matrix3d r = bodyToWorld(roll, pitch, yaw);
    const Eigen::Vector3d origin = position + r * projection.mount_offset;
    const double r2 = config_.radius * config_.radius;
    const auto n = static_cast<long>(scan.range.size());
    const auto valid = [&](double range) {
        return std::isfinite(range) && range >= projection.min_range &&
               range <= projection.max_range;
    };
    // Steps 1 and 3: see through, forget the far.
    for (auto it = cells_.begin(); it != cells_.end();) {
        Cell& cell = it->second;
        const Eigen::Vector3d p = cell.point.cast<double>();
        if ((p - position).head<2>().squaredNorm() > r2) {
            it = cells_.erase(it);
            continue;
        }
        const Eigen::Vector3d q = r.transpose() * (p - origin);  // sensor frame
        if (std::abs(q.z()) <= config_.plane_tolerance && n > 0 && scan.bearing_step != 0) {
            const double d = std::hypot(q.x(), q.y());
            const long i = beamAt(scan, std::atan2(q.y(), q.x()) - projection.mount_yaw);
            if (i >= 0) {
                const double range = scan.range[static_cast<std::size_t>(i)];
                if (valid(range) && range > d + config_.see_through_margin && --cell.score <= 0) {
                    it = cells_.erase(it);
                    continue;
                }
            }
        }
        ++it;
    }
    // Step 2: mark.
    ProjectionConfig veiled = projection;
    veiled.veil_angle = std::max(projection.veil_angle, config_.veil_angle);
    const std::vector<bool> keep = dropVeilingReturns(scan, veiled);
    const frames::LidarMount mount{projection.mount_offset, projection.mount_yaw};
    for (long i = 0; i < n; ++i) {
        if (!keep[static_cast<std::size_t>(i)]) continue;
        const double range = scan.range[static_cast<std::size_t>(i)];
        const Eigen::Vector3d body = frames::beamInBody(
            mount, range, scan.first_bearing + static_cast<double>(i) * scan.bearing_step);
        const Eigen::Vector3d w = position + r * body;
        if ((w - position).head<2>().squaredNorm() > r2) continue;
        const Eigen::Vector3f wf = w.cast<float>();
        Cell& cell = cells_[key(wf)];
        cell.point = wf;
        if (cell.hit_scan == scans_) continue;
        cell.hit_scan = scans_;
        cell.score = std::min(config_.max_score, cell.score + config_.hit_score);
    }
}

std::vector<Eigen::Vector3d> ObstacleMemory::pointsNear(const Eigen::Vector3d& at,
                                                        double radius) const {
    std::vector<Eigen::Vector3d> out;
    const double r2 = radius * radius;
    for (const auto& [k, cell] : cells_) {
        const Eigen::Vector3d p = cell.point.cast<double>();
        if ((p - at).head<2>().squaredNorm() <= r2) out.push_back(p);
    }
    return out;
}

void ObstacleMemory::clear() {
    cells_.clear();
}

}  // namespace kestrel::slam
