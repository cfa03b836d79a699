#include "kestrel/control/hover_estimator.h"

#include <algorithm>
#include <cmath>

namespace kestrel::control {

std::optional<std::string> validate(const HoverConfig& c) {
    if (!(c.min > 0 && c.min <= c.initial && c.initial <= c.max && c.max < 1))
        return "hover needs 0 < min <= initial <= max < 1";
    if (!(c.gravity > 0) || !(c.time_constant > 0) || !(c.motor_time_constant >= 0))
        return "hover gravity, time_constant must be > 0, motor_time_constant >= 0";
    if (!(c.nominal_voltage > 0)) return "hover nominal_voltage must be > 0";
    return std::nullopt;
}

HoverEstimator::HoverEstimator(const HoverConfig& config)
    : config_(config), hover_nominal_(config.initial) {}

void HoverEstimator::reset() {
    hover_nominal_ = config_.initial;
    throttle_eff_ = 0;
}

double HoverEstimator::hover() const {
    double h = hover_nominal_;
    if (voltage_ && *voltage_ > 0.5 * config_.nominal_voltage)
        h *= config_.nominal_voltage / *voltage_;
    return std::clamp(h, config_.min, 1.0);
}

void HoverEstimator::update(double dt, double throttle_commanded, double specific_force,
                            bool airborne) {
    if (!(dt > 0)) return;
    const double k =
        config_.motor_time_constant > 0 ? 1.0 - std::exp(-dt / config_.motor_time_constant) : 1.0;
    throttle_eff_ += k * (throttle_commanded - throttle_eff_);
    if (!airborne || specific_force < 0.5 * config_.gravity || throttle_eff_ < 0.1) return;
    double scale = 1.0;  // throttle_eff expressed at the nominal voltage
    if (voltage_ && *voltage_ > 0.5 * config_.nominal_voltage)
        scale = *voltage_ / config_.nominal_voltage;
    const double measured = throttle_eff_ * scale * config_.gravity / specific_force;
    const double a = 1.0 - std::exp(-dt / config_.time_constant);
    hover_nominal_ =
        std::clamp(hover_nominal_ + a * (measured - hover_nominal_), config_.min, config_.max);
}

}  // namespace kestrel::control
