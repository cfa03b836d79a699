#include "kestrel/control/pid.h"

#include <algorithm>
#include <cmath>

namespace kestrel::control {

std::optional<std::string> validate(const PidConfig& c) {
    if (!(c.kp >= 0) || !(c.ki >= 0) || !(c.kd >= 0)) return "pid gains kp, ki, kd must be >= 0";
    if (!(c.i_limit >= 0)) return "pid i_limit must be >= 0";
    if (!(c.out_min < c.out_max)) return "pid out_min must be < out_max";
    if (!(c.back_calculation >= 0)) return "pid back_calculation must be >= 0";
    return std::nullopt;
}

PidTerms Pid::update(double error, double dt, std::optional<double> measurement_rate) {
    PidTerms t;
    t.error = error;
    t.p = config_.kp * error;
    if (dt > 0) {
        if (measurement_rate) {
            t.d = -config_.kd * *measurement_rate;
        } else if (prev_error_) {
            t.d = config_.kd * (error - *prev_error_) / dt;
        }
    }
    // Clamping: integrate unless the output is already saturated in the direction of the error.
    const double unsat_before = t.p + integral_ + t.d;
    const bool high = unsat_before >= config_.out_max && error > 0;
    const bool low = unsat_before <= config_.out_min && error < 0;
    if (dt > 0 && !high && !low) integral_ += config_.ki * error * dt;
    integral_ = std::clamp(integral_, -config_.i_limit, config_.i_limit);
    const double unsat = t.p + integral_ + t.d;
    t.out = std::clamp(unsat, config_.out_min, config_.out_max);
    t.saturated = t.out != unsat;
    if (dt > 0 && config_.back_calculation > 0 && t.saturated && config_.ki > 0) {
        // Back-calculation: bleed the integral by the saturation excess (never past zero).
        const double bleed = config_.back_calculation * (t.out - unsat) * dt;
        const double next = integral_ + bleed;
        integral_ = (next * integral_ < 0) ? 0.0 : next;
    }
    t.i = integral_;
    prev_error_ = error;
    last_ = t;
    return t;
}

void Pid::reset() {
    integral_ = 0;
    prev_error_.reset();
    last_ = PidTerms{};
}

void Pid::setIntegral(double i) {
    integral_ = std::clamp(i, -config_.i_limit, config_.i_limit);
}

}  // namespace kestrel::control
