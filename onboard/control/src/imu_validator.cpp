#include "kestrel/control/imu_validator.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "kestrel/control/frames.h"

namespace kestrel::control {
namespace {

std::string beyond(const char* what, double v, double lim, const char* unit) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%s %.3g %s beyond %.3g %s", what, v, unit, lim, unit);
    return buf;
}

}  // namespace

std::optional<std::string> validate(const ImuValidatorConfig& c) {
    if (!(c.max_tilt > 0 && c.max_tilt < std::numbers::pi / 2))
        return "imu validator max_tilt must be in (0, pi/2) rad";
    if (!(c.min_accel_norm >= 0 && c.min_accel_norm < c.max_accel))
        return "imu validator needs 0 <= min_accel_norm < max_accel";
    if (!(c.max_rate > 0) || !(c.jump_margin >= 0))
        return "imu validator max_rate must be > 0 and jump_margin >= 0";
    if (c.max_identical < 2) return "imu validator max_identical must be >= 2";
    return std::nullopt;
}

ImuValidator::ImuValidator(const ImuValidatorConfig& config) : config_(config) {
    if (auto e = validate(config)) throw std::invalid_argument(*e);
}

std::optional<std::string> ImuValidator::check(const sensors::ImuSample& s) {
    for (double v : {s.roll, s.pitch, s.yaw, s.ax, s.ay, s.az, s.gx, s.gy, s.gz})
        if (!std::isfinite(v)) return std::string("non-finite value");
    const auto same = [](const sensors::ImuSample& a, const sensors::ImuSample& b) {
        return a.roll == b.roll && a.pitch == b.pitch && a.yaw == b.yaw && a.ax == b.ax &&
               a.ay == b.ay && a.az == b.az && a.gx == b.gx && a.gy == b.gy && a.gz == b.gz;
    };
    identical_ = prev_raw_ && same(*prev_raw_, s) ? identical_ + 1 : 0;
    prev_raw_ = s;
    if (identical_ >= config_.max_identical) {
        char buf[96];
        std::snprintf(buf, sizeof buf, "frozen: %d identical samples in a row", identical_ + 1);
        return std::string(buf);
    }
    if (std::abs(s.roll) > config_.max_tilt) return beyond("roll", s.roll, config_.max_tilt, "rad");
    if (std::abs(s.pitch) > config_.max_tilt)
        return beyond("pitch", s.pitch, config_.max_tilt, "rad");
    if (std::abs(s.yaw) > std::numbers::pi + 0.01)
        return beyond("yaw", s.yaw, std::numbers::pi, "rad");
    const double an = std::sqrt(s.ax * s.ax + s.ay * s.ay + s.az * s.az);
    for (double a : {s.ax, s.ay, s.az})
        if (std::abs(a) > config_.max_accel)
            return beyond("acceleration", a, config_.max_accel, "m/s2");
    if (an > config_.max_accel) return beyond("acceleration norm", an, config_.max_accel, "m/s2");
    if (an < config_.min_accel_norm) {
        char buf[96];
        std::snprintf(buf, sizeof buf, "acceleration norm %.3g m/s2 below %.3g m/s2", an,
                      config_.min_accel_norm);
        return std::string(buf);
    }
    for (double g : {s.gx, s.gy, s.gz})
        if (std::abs(g) > config_.max_rate)
            return beyond("body rate", g, config_.max_rate, "rad/s");
    if (last_ && s.t > last_->t) {
        const double allowed = config_.max_rate * (s.t - last_->t) + config_.jump_margin;
        const double d = std::max({std::abs(s.roll - last_->roll), std::abs(s.pitch - last_->pitch),
                                   std::abs(wrapAngle(s.yaw - last_->yaw))});
        if (d > allowed) return beyond("attitude jump", d, allowed, "rad");
    }
    last_ = s;
    return std::nullopt;
}

}  // namespace kestrel::control
