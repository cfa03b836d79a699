// Frame helpers of the control library (the same Z-Y-X convention as the simulator's euler.h and
// attitude.h, restated here so control does not depend on sim/; a test checks they agree).
// R = Rz(yaw) Ry(pitch) Rx(roll) maps body vectors into the world frame; body = x forward,
// y left, z up; positive pitch = nose down (thrust to +x), positive roll = thrust to −y. Rad.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <numbers>

namespace kestrel::control {

inline Eigen::Matrix3d bodyToWorld(double roll, double pitch, double yaw) {
    const double cr = std::cos(roll), sr = std::sin(roll);
    const double cp = std::cos(pitch), sp = std::sin(pitch);
    const double cy = std::cos(yaw), sy = std::sin(yaw);
    Eigen::Matrix3d r;
    r << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,  //
        sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,   //
        -sp, cp * sr, cp * cr;
    return r;
}

// Wraps an angle into (−π, π].
inline double wrapAngle(double a) {
    a = std::remainder(a, 2.0 * std::numbers::pi);
    return a <= -std::numbers::pi ? a + 2.0 * std::numbers::pi : a;
}

// World-frame horizontal tilt request (tx, ty: the direction and amount the thrust should lean,
// rad, small-angle) → the vehicle's roll and pitch commands at heading `yaw`.
inline void tiltToRollPitch(double tx, double ty, double yaw, double& roll, double& pitch) {
    const double fwd = std::cos(yaw) * tx + std::sin(yaw) * ty;    // along body x
    const double left = -std::sin(yaw) * tx + std::cos(yaw) * ty;  // along body y
    pitch = fwd;                                                   // nose down → +x
    roll = -left;                                                  // roll > 0 → thrust to −y
}

}  // namespace kestrel::control
