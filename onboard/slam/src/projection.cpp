#include "kestrel/slam/projection.h"

#include <Eigen/Geometry>
#include <cmath>

namespace kestrel::slam {

namespace {

bool validReturn(double r, const ProjectionConfig& config) {
    return std::isfinite(r) && r >= config.min_range && r <= config.max_range;
}

}  // namespace

std::vector<bool> dropVeilingReturns(const sensors::LidarScan& scan,
                                     const ProjectionConfig& config) {
    const std::size_t n = scan.range.size();
    std::vector<bool> keep(n, false);
    for (std::size_t i = 0; i < n; ++i)
        keep[i] = validReturn(scan.range[i], config);
    if (!(config.veil_angle > 0)) return keep;
    const double tan_veil = std::tan(config.veil_angle);
    const double s = std::sin(std::abs(scan.bearing_step));
    const double c = std::cos(scan.bearing_step);
    // Whether the segment from return i to return j (an adjacent beam) stands off i's line of
    // sight by at least veil_angle: |r_j sin Δθ| ≥ tan(veil) · |r_i − r_j cos Δθ|.
    const auto supports = [&](std::size_t i, std::size_t j) {
        if (!validReturn(scan.range[j], config)) return false;
        const double ri = scan.range[i], rj = scan.range[j];
        return rj * s >= tan_veil * std::abs(ri - rj * c);
    };
    std::vector<bool> out = keep;
    for (std::size_t i = 0; i < n; ++i) {
        if (!keep[i]) continue;
        if ((i > 0 && supports(i, i - 1)) || (i + 1 < n && supports(i, i + 1))) continue;
        // Unsupported on both sides. A merged echo lies between its neighbours in depth; a
        // return nearer (or farther) than every valid neighbour is a thin object in front of
        // the background (or a gap seen through), kept.
        const bool has_left = i > 0 && keep[i - 1];
        const bool has_right = i + 1 < n && keep[i + 1];
        const double r = scan.range[i];
        // With a neighbour missing there is nothing to stand out against: a merged echo
        // whose neighbours were lost looks exactly like this.
        bool extremum = false;
        if (has_left && has_right) {
            const double a = scan.range[i - 1], b = scan.range[i + 1];
            extremum = r < std::min(a, b) || r > std::max(a, b);
        }
        out[i] = extremum;
    }
    return out;
}

PointCloud scanToBody(const sensors::LidarScan& scan, const ProjectionConfig& config, int step) {
    PointCloud out;
    if (step < 1) step = 1;
    out.reserve(scan.range.size() / static_cast<std::size_t>(step) + 1);
    const frames::LidarMount mount{config.mount_offset, config.mount_yaw};
    const std::vector<bool> keep = dropVeilingReturns(scan, config);
    for (std::size_t i = 0; i < scan.range.size(); i += static_cast<std::size_t>(step)) {
        if (!keep[i]) continue;
        const double r = scan.range[i];
        out.push_back(frames::beamInBody(
                          mount, r, scan.first_bearing + static_cast<double>(i) * scan.bearing_step)
                          .cast<float>());
    }
    return out;
}

PointCloud levelPoints(const PointCloud& body, double roll, double pitch) {
    const Eigen::Matrix3f r = bodyToWorld(roll, pitch, 0.0).cast<float>();
    PointCloud out;
    out.reserve(body.size());
    for (const auto& p : body)
        out.push_back(r * p);
    return out;
}

PointCloud bodyToWorldPoints(const PointCloud& body, double roll, double pitch, double yaw,
                             const Eigen::Vector3d& position) {
    const Eigen::Matrix3d r = bodyToWorld(roll, pitch, yaw);
    PointCloud out;
    out.reserve(body.size());
    for (const auto& p : body)
        out.push_back((r * p.cast<double>() + position).cast<float>());
    return out;
}

PointCloud projectScan(const sensors::LidarScan& scan, const ProjectionConfig& config, double roll,
                       double pitch, double yaw, const Eigen::Vector3d& position) {
    return bodyToWorldPoints(scanToBody(scan, config), roll, pitch, yaw, position);
}

}  // namespace kestrel::slam
