#include "kestrel/sim/lidar.h"

#include <cmath>
#include <limits>

namespace kestrel::sim {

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
