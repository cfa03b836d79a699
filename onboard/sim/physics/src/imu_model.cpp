#include "kestrel/sim/imu_model.h"

#include <cmath>
#include <numbers>

#include "kestrel/sensors/frames.h"

namespace kestrel::sim {

namespace {
constexpr double kDegPerMinToRadPerS = std::numbers::pi / 180.0 / 60.0;
}

std::optional<std::string> validate(const ImuConfig& c) {
    const auto nonneg = [](double v) { return std::isfinite(v) && v >= 0; };
    if (!(c.rate_hz > 0)) return "imu.rate_hz must be > 0";
    if (!(c.attitude_sigma >= 0)) return "imu.attitude_sigma must be >= 0";
    if (!std::isfinite(c.heading_drift_deg_per_min))
        return "imu.heading_drift_deg_per_min must be finite";
    if (!(c.accel_sigma >= 0)) return "imu.accel_sigma must be >= 0";
    if (!(c.gyro_sigma >= 0)) return "imu.gyro_sigma must be >= 0";
    if (!nonneg(c.gyro_bias_sigma)) return "imu.gyro_bias_sigma must be finite and >= 0";
    if (!nonneg(c.heading_bias_sigma)) return "imu.heading_bias_sigma must be finite and >= 0";
    if (!nonneg(c.gyro_bias_walk)) return "imu.gyro_bias_walk must be finite and >= 0";
    if (!nonneg(c.accel_bias_sigma)) return "imu.accel_bias_sigma must be finite and >= 0";
    if (!nonneg(c.accel_bias_walk)) return "imu.accel_bias_walk must be finite and >= 0";
    if (!nonneg(c.vibration_rms_at_hover))
        return "imu.vibration_rms_at_hover must be finite and >= 0";
    if (!(c.vibration_rotor_hz_at_hover > 0 && std::isfinite(c.vibration_rotor_hz_at_hover)))
        return "imu.vibration_rotor_hz_at_hover must be > 0";
    if (!(c.vibration_tone_fraction >= 0 && c.vibration_tone_fraction <= 1))
        return "imu.vibration_tone_fraction must be in [0, 1]";
    return std::nullopt;
}

ImuConfig honest(ImuConfig c) {
    // Values and sources: onboard/sim/physics/README.md, "Honest sensors".
    c.heading_from_gyro_bias = true;
    c.gyro_bias_sigma = 0.25 * std::numbers::pi / 180.0;  // ±0.5 °/s repeatability as 2σ
    c.heading_bias_sigma = 1.0 * kDegPerMinToRadPerS;     // "a degree every minute"
    c.gyro_bias_walk = 2e-5;
    c.accel_bias_sigma = 0.02;
    c.accel_bias_walk = 5e-4;
    c.vibration_rms_at_hover = 0.5;
    c.vibration_rotor_hz_at_hover = 75;
    c.vibration_tone_fraction = 0.5;
    return c;
}

ImuModel::ImuModel(const ImuConfig& config, double gravity, std::mt19937_64 rng,
                   std::mt19937_64 error_rng)
    : config_(config), gravity_(gravity), rng_(rng), error_rng_(error_rng) {
    // Turn-on state, always drawn (its own stream: nothing else moves when the model is off).
    for (int a = 0; a < 3; ++a)
        accel_bias_[a] = config_.accel_bias_sigma * error_normal_(error_rng_);
    gyro_bias_.x() = config_.gyro_bias_sigma * error_normal_(error_rng_);
    gyro_bias_.y() = config_.gyro_bias_sigma * error_normal_(error_rng_);
    gyro_bias_.z() = config_.heading_bias_sigma * error_normal_(error_rng_);
    if (config_.heading_from_gyro_bias)
        gyro_bias_.z() += config_.heading_drift_deg_per_min * kDegPerMinToRadPerS;
    std::uniform_real_distribution<double> phase(0.0, 2.0 * std::numbers::pi);
    for (int a = 0; a < 3; ++a)
        tone_phase_[a] = phase(error_rng_);
}

void ImuModel::advance(double t, double thrust_over_weight) {
    const double dt = t - t_;
    if (!(dt > 0)) return;
    t_ = t;
    const double bz_before = gyro_bias_.z();
    const double walk = std::sqrt(dt);
    for (int a = 0; a < 3; ++a)
        gyro_bias_[a] += config_.gyro_bias_walk * walk * error_normal_(error_rng_);
    for (int a = 0; a < 3; ++a)
        accel_bias_[a] += config_.accel_bias_walk * walk * error_normal_(error_rng_);
    // Trapezoid over the step: exact for a constant bias (then heading error = b t).
    heading_error_ += 0.5 * (bz_before + gyro_bias_.z()) * dt;
    const double rotor_hz =
        config_.vibration_rotor_hz_at_hover * std::sqrt(std::max(0.0, thrust_over_weight));
    rotor_phase_ =
        std::fmod(rotor_phase_ + 2.0 * std::numbers::pi * rotor_hz * dt, 2.0 * std::numbers::pi);
}

sensors::ImuSample ImuModel::sample(double t, const VehicleState& s, double thrust_over_weight) {
    advance(t, thrust_over_weight);
    const auto n = [&](double sigma) { return sigma * normal_(rng_); };
    sensors::ImuSample out;
    out.t = t;
    out.roll = s.roll + n(config_.attitude_sigma);
    out.pitch = s.pitch + n(config_.attitude_sigma);
    if (config_.heading_from_gyro_bias) {
        out.yaw = frames::wrapAngle(s.yaw + heading_error_ + n(config_.attitude_sigma));
    } else {
        // The pre-honest expression, term for term, so simple-model frames stay bit-identical.
        const double drift =
            config_.heading_drift_deg_per_min * std::numbers::pi / 180.0 / 60.0 * t;
        out.yaw = frames::wrapAngle(s.yaw + drift + n(config_.attitude_sigma));
    }
    const Eigen::Matrix3d r = frames::bodyToWorld(s.roll, s.pitch, s.yaw);
    const Eigen::Vector3d f = r.transpose() * (s.acceleration - Eigen::Vector3d(0, 0, -gravity_));
    // Vibration: RMS ∝ thrust, split between the rotor tone (RMS amplitude / sqrt 2) and noise.
    const double rms = config_.vibration_rms_at_hover * std::max(0.0, thrust_over_weight);
    const double tone = std::sqrt(2.0 * config_.vibration_tone_fraction) * rms;
    const double broadband = std::sqrt(1.0 - config_.vibration_tone_fraction) * rms;
    Eigen::Vector3d vibration;
    for (int a = 0; a < 3; ++a)
        vibration[a] =
            tone * std::sin(rotor_phase_ + tone_phase_[a]) + broadband * error_normal_(error_rng_);
    out.ax = f.x() + n(config_.accel_sigma) + accel_bias_.x() + vibration.x();
    out.ay = f.y() + n(config_.accel_sigma) + accel_bias_.y() + vibration.y();
    out.az = f.z() + n(config_.accel_sigma) + accel_bias_.z() + vibration.z();
    const Eigen::Vector3d w =
        frames::bodyRatesFromEulerRates(s.roll, s.pitch, s.roll_rate, s.pitch_rate, s.yaw_rate);
    out.gx = w.x() + n(config_.gyro_sigma) + gyro_bias_.x();
    out.gy = w.y() + n(config_.gyro_sigma) + gyro_bias_.y();
    out.gz = w.z() + n(config_.gyro_sigma) + gyro_bias_.z();
    return out;
}

}  // namespace kestrel::sim
