#include "kestrel/sim/dosimeter_model.h"

#include <algorithm>
#include <cmath>

namespace kestrel::sim {

std::optional<std::string> validate(const DosimeterConfig& c) {
    if (!(c.rate_hz > 0)) return "dosimeter.rate_hz must be > 0";
    if (!(c.background >= 0)) return "dosimeter.background must be >= 0";
    if (!(c.min_distance > 0)) return "dosimeter.min_distance must be > 0";
    if (!(c.transmission_per_surface > 0 && c.transmission_per_surface <= 1))
        return "dosimeter.transmission_per_surface must be in (0, 1]";
    if (!(c.counts_per_usvh > 0)) return "dosimeter.counts_per_usvh must be > 0";
    if (c.max_surfaces < 0) return "dosimeter.max_surfaces must be >= 0";
    for (std::size_t i = 0; i < c.sources.size(); ++i) {
        if (!c.sources[i].position.allFinite() || !(c.sources[i].rate_at_1m >= 0))
            return "dosimeter.sources[" + std::to_string(i) +
                   "] needs a finite position and rate_at_1m >= 0";
    }
    return std::nullopt;
}

DosimeterModel::DosimeterModel(const DosimeterConfig& config, std::mt19937_64 rng)
    : config_(config), rng_(rng) {}

double DosimeterModel::trueRate(const Eigen::Vector3d& position, const World& world) const {
    double rate = config_.background;
    for (const auto& src : config_.sources) {
        const double d = std::max(config_.min_distance, (position - src.position).norm());
        const int walls =
            std::min(config_.max_surfaces, world.surfaceCrossings(src.position, position));
        rate += src.rate_at_1m / (d * d) * std::pow(config_.transmission_per_surface, walls);
    }
    return rate;
}

sensors::DoseSample DosimeterModel::sample(double t, const Eigen::Vector3d& position,
                                           const World& world) {
    const double window = 1.0 / config_.rate_hz;
    const double scale = config_.counts_per_usvh * window;
    const double mean = trueRate(position, world) * scale;
    sensors::DoseSample out;
    out.t = t;
    if (mean > 0) {
        std::poisson_distribution<long long> counts(mean);
        out.rate = static_cast<double>(counts(rng_)) / scale;
    }
    return out;
}

}  // namespace kestrel::sim
