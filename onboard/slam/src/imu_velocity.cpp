#include "kestrel/slam/imu_velocity.h"

#include <cmath>

#include "kestrel/slam/projection.h"

namespace kestrel::slam {

Eigen::Vector2d horizontalAcceleration(const sensors::ImuSample& s) {
    const Eigen::Vector3d f(s.ax, s.ay, s.az);
    return (bodyToWorld(s.roll, s.pitch, s.yaw) * f).head<2>();
}

double headingRate(const sensors::ImuSample& s) {
    return (s.gy * std::sin(s.roll) + s.gz * std::cos(s.roll)) / std::cos(s.pitch);
}

void ImuVelocityIntegrator::add(const sensors::ImuSample& s) {
    const bool finite = std::isfinite(s.t) && std::isfinite(s.roll) && std::isfinite(s.pitch) &&
                        std::isfinite(s.yaw) && std::isfinite(s.ax) && std::isfinite(s.ay) &&
                        std::isfinite(s.az) && std::isfinite(s.gy) && std::isfinite(s.gz);
    if (!finite) {
        have_sample_ = false;  // the next finite sample starts a new epoch
        return;
    }
    if (have_sample_ && s.t < last_sample_t_) return;  // out of order
    if (!have_sample_ || s.t - last_sample_t_ > max_gap_s_) {
        // The first sample, or one after a gap: nothing is known since the last, so a new epoch.
        ++value_.epoch;
        value_.integral.setZero();
        value_.yaw_integral = 0;
        value_.heading_integral.setZero();
        cursor_ = s.t;
    } else if (s.t > cursor_) {
        value_.integral += last_a_ * (s.t - cursor_);
        value_.yaw_integral += last_yaw_rate_ * (s.t - cursor_);
        value_.heading_integral += last_heading_ * (s.t - cursor_);
        cursor_ = s.t;
    }
    have_sample_ = true;
    last_a_ = horizontalAcceleration(s);
    last_yaw_rate_ = headingRate(s);
    last_heading_ = Eigen::Vector2d(std::cos(s.yaw), std::sin(s.yaw));
    last_sample_t_ = s.t;
}

std::optional<ImuVelocity> ImuVelocityIntegrator::at(double t) {
    if (!have_sample_ || !(t - last_sample_t_ <= max_gap_s_)) return std::nullopt;
    if (t > cursor_) {
        value_.integral += last_a_ * (t - cursor_);
        value_.yaw_integral += last_yaw_rate_ * (t - cursor_);
        value_.heading_integral += last_heading_ * (t - cursor_);
        cursor_ = t;
    }
    return value_;
}

void ImuVelocityIntegrator::reset() {
    const std::uint64_t epoch = value_.epoch;  // epochs stay unique across a reset
    *this = ImuVelocityIntegrator(max_gap_s_);
    value_.epoch = epoch;
}

}  // namespace kestrel::slam
