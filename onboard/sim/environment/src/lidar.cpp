#include "kestrel/sim/lidar.h"

#include <cmath>
#include <limits>

namespace kestrel::sim {

std::string validate(const LidarConfig& c) {
    auto num = [](double v) { return std::to_string(v); };
    if (c.beams < 1 || c.beams > 100000)
        return "lidar.beams must be 1 to 100000, got " + std::to_string(c.beams);
    if (!std::isfinite(c.first_bearing) || !std::isfinite(c.bearing_step))
        return "lidar.first_bearing and lidar.bearing_step must be finite";
    if (!(c.rate_hz > 0 && std::isfinite(c.rate_hz)))
        return "lidar.rate_hz must be positive, got " + num(c.rate_hz);
    if (!(c.min_range >= 0) || !(c.max_range > c.min_range) || !std::isfinite(c.max_range))
        return "lidar.min_range (" + num(c.min_range) +
               " m) must be at least 0 and below lidar.max_range (" + num(c.max_range) + " m)";
    if (!(c.sigma_fixed >= 0) || !(c.sigma_proportional >= 0) || !std::isfinite(c.sigma_fixed) ||
        !std::isfinite(c.sigma_proportional))
        return "lidar.sigma_fixed and lidar.sigma_proportional must be finite and at least 0";
    if (!(c.max_incidence > 0 && c.max_incidence <= std::numbers::pi / 2))
        return "lidar.max_incidence must be in (0, pi/2] rad, got " + num(c.max_incidence);
    if (!(c.dropout_probability >= 0 && c.dropout_probability <= 1))
        return "lidar.dropout_probability must be in [0, 1], got " + num(c.dropout_probability);
    if (!c.mount_offset.allFinite()) return "lidar.mount_offset must be finite";
    return {};
}

sensors::LidarScan LidarModel::scan(const World& world, const Eigen::Vector3d& position,
                                    const Eigen::Matrix3d& body_to_world, double t,
                                    std::mt19937_64& rng) const {
    const LidarConfig& c = config_;
    sensors::LidarScan out;
    out.t = t;
    out.first_bearing = c.first_bearing;
    out.bearing_step = c.bearing_step;
    out.range.assign(static_cast<std::size_t>(std::max(c.beams, 0)),
                     std::numeric_limits<float>::quiet_NaN());
    const Eigen::Vector3d origin = position + body_to_world * c.mount_offset;
    const double cos_max_incidence = std::cos(c.max_incidence);
    std::normal_distribution<double> gauss(0.0, 1.0);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    for (int i = 0; i < c.beams; ++i) {
        const double b = c.first_bearing + i * c.bearing_step;
        const Eigen::Vector3d dir = body_to_world * Eigen::Vector3d(std::cos(b), std::sin(b), 0);
        const auto hit = world.cast(origin, dir, c.max_range);
        if (!hit) continue;
        if (-hit->normal.dot(dir) < cos_max_incidence) continue;  // grazing
        if (hit->distance < c.min_range) continue;
        double range = hit->distance;
        if (c.noise) {
            range += gauss(rng) * (c.sigma_fixed + c.sigma_proportional * hit->distance);
            if (uniform(rng) < c.dropout_probability) continue;
        }
        out.range[static_cast<std::size_t>(i)] = static_cast<float>(range);
    }
    return out;
}

}  // namespace kestrel::sim
