// The frames of samples.h as arithmetic: the one Z-Y-X attitude rotation, angle wrapping, the
// Euler-rate kinematics and where a LiDAR beam lies. Every library that turns an attitude into a
// rotation (control, the simulator's dynamics and LiDAR, SLAM's projection, the station's scan
// views) uses these, so they cannot drift apart.
//
// Frames: world x forward at take-off, y left, z up; body x forward, y left, z up. Attitude is
// Z-Y-X Euler (yaw about world z, then pitch about the new y, then roll about the new x):
// R = Rz(yaw)·Ry(pitch)·Rx(roll) maps body vectors into the world. Positive roll lowers the right
// (−y) side (thrust tilts to −y), positive pitch lowers the nose (thrust tilts to +x), positive
// yaw turns anticlockwise seen from above. Radians and metres. Pure, header-only, thread-safe.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <numbers>

namespace kestrel::frames {

// R = Rz(yaw)·Ry(pitch)·Rx(roll), written out with sin/cos: the dynamics evaluate it at 400 Hz
// and the explicit form has no rounding beyond the products (Eigen's AngleAxis composes three
// matrices whose diagonals are c + (1 − c), not exactly 1).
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

// Wraps an angle into (−π, π]. NaN stays NaN; ±∞ gives NaN (no angle).
inline double wrapAngle(double a) {
    a = std::remainder(a, 2.0 * std::numbers::pi);
    return a <= -std::numbers::pi ? a + 2.0 * std::numbers::pi : a;
}

// Body angular rates (p, q, r about body x, y, z) from the Euler angles' rates (rad/s).
inline Eigen::Vector3d bodyRatesFromEulerRates(double roll, double pitch, double roll_rate,
                                               double pitch_rate, double yaw_rate) {
    const double cr = std::cos(roll), sr = std::sin(roll);
    const double cp = std::cos(pitch), sp = std::sin(pitch);
    return {roll_rate - yaw_rate * sp, pitch_rate * cr + yaw_rate * cp * sr,
            -pitch_rate * sr + yaw_rate * cp * cr};
}

// Where a 2D LiDAR sits on the body: its origin (m, body frame) and the yaw of its zero bearing
// from body +x (rad). Its scan plane is the body's x-y plane.
struct LidarMount {
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();
    double yaw = 0;
};

// Body point of a return at `range` (m) and `bearing` (rad, the sensor's, anticlockwise from its
// zero): offset + range·(cos b, sin b, 0) with b = bearing + mount yaw.
inline Eigen::Vector3d beamInBody(const LidarMount& mount, double range, double bearing) {
    const double b = bearing + mount.yaw;
    return mount.offset + range * Eigen::Vector3d(std::cos(b), std::sin(b), 0.0);
}

}  // namespace kestrel::frames
