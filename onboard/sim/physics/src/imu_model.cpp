#include "kestrel/sim/imu_model.h"

#include <cmath>
#include <numbers>

#include "kestrel/sim/euler.h"

namespace kestrel::sim {

std::optional<std::string> validate(const ImuConfig& c) {
    if (!(c.rate_hz > 0)) return "imu.rate_hz must be > 0";
    if (!(c.attitude_sigma >= 0)) return "imu.attitude_sigma must be >= 0";
    if (!std::isfinite(c.heading_drift_deg_per_min))
        return "imu.heading_drift_deg_per_min must be finite";
    if (!(c.accel_sigma >= 0)) return "imu.accel_sigma must be >= 0";
    if (!(c.gyro_sigma >= 0)) return "imu.gyro_sigma must be >= 0";
    return std::nullopt;
}

ImuModel::ImuModel(const ImuConfig& config, double gravity, std::mt19937_64 rng)
    : config_(config), gravity_(gravity), rng_(rng) {}

sensors::ImuSample ImuModel::sample(double t, const VehicleState& s) {
    const auto n = [&](double sigma) { return sigma * normal_(rng_); };
    const double drift = config_.heading_drift_deg_per_min * std::numbers::pi / 180.0 / 60.0 * t;
    sensors::ImuSample out;
    out.t = t;
    out.roll = s.roll + n(config_.attitude_sigma);
    out.pitch = s.pitch + n(config_.attitude_sigma);
    out.yaw = wrapAngle(s.yaw + drift + n(config_.attitude_sigma));
    const Eigen::Matrix3d r = rotationFromEuler(s.roll, s.pitch, s.yaw);
    const Eigen::Vector3d f = r.transpose() * (s.acceleration - Eigen::Vector3d(0, 0, -gravity_));
    out.ax = f.x() + n(config_.accel_sigma);
    out.ay = f.y() + n(config_.accel_sigma);
    out.az = f.z() + n(config_.accel_sigma);
    const Eigen::Vector3d w =
        bodyRatesFromEulerRates(s.roll, s.pitch, s.roll_rate, s.pitch_rate, s.yaw_rate);
    out.gx = w.x() + n(config_.gyro_sigma);
    out.gy = w.y() + n(config_.gyro_sigma);
    out.gz = w.z() + n(config_.gyro_sigma);
    return out;
}

}  // namespace kestrel::sim
