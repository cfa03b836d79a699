#include "kestrel/sim/baro_model.h"

#include <algorithm>
#include <cmath>

namespace kestrel::sim {

std::optional<std::string> validate(const BaroConfig& c) {
    if (!(c.rate_hz > 0)) return "baro.rate_hz must be > 0";
    if (!(c.noise_sigma >= 0)) return "baro.noise_sigma must be >= 0";
    if (!(c.resolution > 0)) return "baro.resolution must be > 0";
    if (!(c.drift_sigma >= 0)) return "baro.drift_sigma must be >= 0";
    if (!(c.ground_effect_height >= 0)) return "baro.ground_effect_height must be >= 0";
    if (!std::isfinite(c.ground_effect_bias)) return "baro.ground_effect_bias must be finite";
    return std::nullopt;
}

BaroModel::BaroModel(const BaroConfig& config, double reference_z, std::mt19937_64 rng)
    : config_(config), reference_z_(reference_z), rng_(rng) {}

sensors::BaroSample BaroModel::sample(double t, const VehicleState& s,
                                      std::optional<double> clearance, double thrust_ratio) {
    const double elapsed = last_t_ ? std::max(0.0, t - *last_t_) : 0.0;
    last_t_ = t;
    drift_ += config_.drift_sigma * std::sqrt(elapsed) * normal_(rng_);
    double bias = 0;
    if (clearance && config_.ground_effect_height > 0 && *clearance < config_.ground_effect_height)
        bias = config_.ground_effect_bias * (1.0 - *clearance / config_.ground_effect_height) *
               std::clamp(thrust_ratio, 0.0, 1.0);
    const double h =
        s.position.z() - reference_z_ + drift_ + bias + config_.noise_sigma * normal_(rng_);
    sensors::BaroSample out;
    out.t = t;
    out.height = std::round(h / config_.resolution) * config_.resolution;
    return out;
}

}  // namespace kestrel::sim
