// Euler-angle helpers of the physics models (same convention as attitude.h's bodyToWorld(),
// written out with sin/cos because the dynamics evaluate it at 400 Hz).
//
// Convention: Z-Y-X Euler angles (yaw about world z, then pitch about the new y, then roll about
// the new x), body = x forward, y left, z up; R = Rz(yaw) Ry(pitch) Rx(roll) maps body vectors
// into the world frame. Positive pitch puts the nose down (thrust tilts to +x), positive roll
// lifts the left side (thrust tilts to -y). Angles in rad.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <numbers>

namespace kestrel::sim {

inline Eigen::Matrix3d rotationFromEuler(double roll, double pitch, double yaw) {
    const double cr = std::cos(roll), sr = std::sin(roll);
    const double cp = std::cos(pitch), sp = std::sin(pitch);
    const double cy = std::cos(yaw), sy = std::sin(yaw);
    Eigen::Matrix3d r;
    r << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,  //
        sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,   //
        -sp, cp * sr, cp * cr;
    return r;
}

// Body angular rates (p, q, r about body x, y, z) from Euler angle rates, for the Z-Y-X sequence.
inline Eigen::Vector3d bodyRatesFromEulerRates(double roll, double pitch, double roll_rate,
                                               double pitch_rate, double yaw_rate) {
    const double cr = std::cos(roll), sr = std::sin(roll);
    const double cp = std::cos(pitch), sp = std::sin(pitch);
    return {roll_rate - yaw_rate * sp, pitch_rate * cr + yaw_rate * cp * sr,
            -pitch_rate * sr + yaw_rate * cp * cr};
}

// Wraps an angle into (-pi, pi].
inline double wrapAngle(double a) {
    a = std::remainder(a, 2.0 * std::numbers::pi);
    return a <= -std::numbers::pi ? a + 2.0 * std::numbers::pi : a;
}

}  // namespace kestrel::sim
