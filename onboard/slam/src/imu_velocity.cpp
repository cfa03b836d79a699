#include "kestrel/slam/imu_velocity.h"

#include <algorithm>
#include <cmath>

#include "kestrel/slam/projection.h"

namespace kestrel::slam {

Eigen::Vector2d horizontalAcceleration(const sensors::ImuSample& s) {
    const Eigen::Vector3d f(s.ax, s.ay, s.az);
    return (bodyToWorld(s.roll, s.pitch, s.yaw) * f).head<2>();
}

void ImuVelocityIntegrator::add(const sensors::ImuSample& s) {
    const bool finite = std::isfinite(s.t) && std::isfinite(s.roll) && std::isfinite(s.pitch) &&
                        std::isfinite(s.yaw) && std::isfinite(s.ax) && std::isfinite(s.ay) &&
                        std::isfinite(s.az);
    if (have_sample_ && finite && s.t < last_sample_t_) return;  // out of order
    if (!finite || !have_sample_ || s.t - last_sample_t_ > max_gap_s_) {
        // A gap (or the first sample): nothing is known between the last sample and this one.
        covered_ = false;
        have_sample_ = finite;
        if (finite) {
            last_a_ = horizontalAcceleration(s);
            last_sample_t_ = s.t;
            cursor_ = std::max(cursor_, s.t);
        }
        return;
    }
    if (s.t > cursor_) {
        sum_ += last_a_ * (s.t - cursor_);
        cursor_ = s.t;
    }
    last_a_ = horizontalAcceleration(s);
    last_sample_t_ = s.t;
}

std::optional<Eigen::Vector2d> ImuVelocityIntegrator::take(double t) {
    std::optional<Eigen::Vector2d> out;
    const bool fresh = have_sample_ && t - last_sample_t_ <= max_gap_s_;
    if (fresh && t > cursor_) {
        sum_ += last_a_ * (t - cursor_);
        cursor_ = t;
    }
    if (have_take_ && covered_ && fresh) out = sum_;
    // The next interval starts here; it is covered if a sample holds at its start.
    have_take_ = true;
    covered_ = fresh;
    sum_.setZero();
    if (t > cursor_) cursor_ = t;
    return out;
}

void ImuVelocityIntegrator::reset() {
    *this = ImuVelocityIntegrator(max_gap_s_);
}

}  // namespace kestrel::slam
