#include "kestrel/sim/wind.h"

#include <cmath>

namespace kestrel::sim {

std::optional<std::string> validate(const WindConfig& c) {
    if (!c.mean.allFinite()) return "wind.mean must be finite";
    if (!(c.gust_sigma.array() >= 0).all() || !c.gust_sigma.allFinite())
        return "wind.gust_sigma must be finite and >= 0";
    if (!(c.gust_time_constant > 0)) return "wind.gust_time_constant must be > 0";
    return std::nullopt;
}

Wind::Wind(const WindConfig& config, std::mt19937_64 rng) : config_(config), rng_(rng) {}

void Wind::advance(double dt) {
    if ((config_.gust_sigma.array() == 0).all()) return;
    // Exact OU step: x' = a x + sigma sqrt(1 - a^2) n, a = exp(-dt / tau).
    const double a = std::exp(-dt / config_.gust_time_constant);
    const double b = std::sqrt(1.0 - a * a);
    for (int i = 0; i < 3; ++i)
        gust_[i] = a * gust_[i] + config_.gust_sigma[i] * b * normal_(rng_);
}

}  // namespace kestrel::sim
