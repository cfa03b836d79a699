#include "kestrel/sim/sonar_model.h"

#include <cmath>
#include <limits>
#include <numbers>

#include "kestrel/sensors/frames.h"

namespace kestrel::sim {

std::optional<std::string> validate(const SonarConfig& c) {
    if (!(c.rate_hz > 0)) return "sonar.rate_hz must be > 0";
    if (!(c.min_range >= 0)) return "sonar.min_range must be >= 0";
    if (!(c.max_range > c.min_range)) return "sonar.max_range must be > min_range";
    if (!(c.relock_range > c.min_range && c.relock_range <= c.max_range))
        return "sonar.relock_range must be in (min_range, max_range]";
    if (!(c.cone_angle >= 0 && c.cone_angle < std::numbers::pi))
        return "sonar.cone_angle must be in [0, pi)";
    if (c.rings < 1 || c.rings > 16) return "sonar.rings must be 1 to 16";
    if (c.rays_per_ring < 1 || c.rays_per_ring > 360) return "sonar.rays_per_ring must be 1 to 360";
    if (!(c.range_sigma >= 0)) return "sonar.range_sigma must be >= 0";
    if (!(c.resolution > 0)) return "sonar.resolution must be > 0";
    if (!(c.multipath_probability >= 0 && c.multipath_probability <= 1))
        return "sonar.multipath_probability must be in [0, 1]";
    if (!(c.multipath_wall_range > 0 && std::isfinite(c.multipath_wall_range)))
        return "sonar.multipath_wall_range must be > 0";
    return std::nullopt;
}

SonarConfig honest(SonarConfig c) {
    // Values and sources: onboard/sim/physics/README.md, "Honest sensors".
    c.cone_angle = 55.0 * std::numbers::pi / 180.0;
    c.rings = 3;
    c.rays_per_ring = 12;
    c.min_range = 0.16;
    c.multipath_probability = 0.05;
    c.multipath_wall_range = 1.0;
    return c;
}

SonarModel::SonarModel(const SonarConfig& config, std::mt19937_64 rng, std::mt19937_64 artefact_rng)
    : config_(config), rng_(rng), artefact_rng_(artefact_rng) {
    rays_body_.emplace_back(0, 0, -1);
    const double half = config_.cone_angle / 2;
    if (half > 0) {
        for (int k = 1; k <= config_.rings; ++k) {
            // k / rings of the half-angle; for 2 rings exactly half / 2 and half, as before.
            const double off = k == config_.rings ? half : half * k / config_.rings;
            for (int i = 0; i < config_.rays_per_ring; ++i) {
                const double az = 2.0 * std::numbers::pi * i / config_.rays_per_ring;
                rays_body_.emplace_back(std::sin(off) * std::cos(az), std::sin(off) * std::sin(az),
                                        -std::cos(off));
            }
        }
    }
}

std::optional<double> SonarModel::nearestEcho(const VehicleState& s, const World& world) const {
    const Eigen::Matrix3d r = frames::bodyToWorld(s.roll, s.pitch, s.yaw);
    std::optional<double> best;
    for (const auto& ray : rays_body_) {
        const auto hit = world.cast(s.position, r * ray, config_.max_range);
        if (hit && (!best || hit->distance < *best)) best = hit->distance;
    }
    return best;
}

std::optional<double> SonarModel::nearestWall(const VehicleState& s, const World& world) const {
    std::optional<double> best;
    for (int i = 0; i < 8; ++i) {  // horizontal rays every 45°, in the world frame
        const double az = std::numbers::pi / 4 * i;
        const auto hit = world.cast(s.position, Eigen::Vector3d(std::cos(az), std::sin(az), 0),
                                    config_.multipath_wall_range);
        if (hit && std::abs(hit->normal.z()) < 0.5 && (!best || hit->distance < *best))
            best = hit->distance;
    }
    return best;
}

sensors::SonarSample SonarModel::sample(double t, const VehicleState& s, const World& world) {
    sensors::SonarSample out;
    out.t = t;
    auto echo = nearestEcho(s, world);
    if (config_.multipath_probability > 0 && echo) {
        std::uniform_real_distribution<double> uniform(0.0, 1.0);
        const bool multipath = uniform(artefact_rng_) < config_.multipath_probability;
        if (const auto wall = multipath ? nearestWall(s, world) : std::nullopt) {
            const double h = *echo, d = *wall;
            const double via_wall = (d + std::sqrt(d * d + h * h) + h) / 2;
            echo = via_wall <= config_.max_range ? std::optional<double>(via_wall) : std::nullopt;
        }
    }
    if (!echo)
        locked_ = false;
    else if (!locked_ && *echo <= config_.relock_range)
        locked_ = true;
    const double noise = config_.range_sigma * normal_(rng_);  // drawn always: stream stays aligned
    if (!locked_) {
        out.range = std::numeric_limits<double>::quiet_NaN();
        return out;
    }
    const double measured = std::max(config_.min_range, *echo + noise);
    out.range = std::round(measured / config_.resolution) * config_.resolution;
    return out;
}

}  // namespace kestrel::sim
