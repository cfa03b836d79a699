// Planar poses (x, y, yaw) and their algebra: a ∘ b, a⁻¹ ∘ b, a⁻¹. Metres and radians; yaw
// anticlockwise seen from above. Pure inline functions.
#pragma once

#include <cmath>

#include "kestrel/sensors/frames.h"

namespace kestrel::slam {

struct Pose2D {
    double x = 0, y = 0, yaw = 0;  // m, m, rad
};

using frames::wrapAngle;  // (−π, π]

// a ∘ b: b expressed in a's frame, composed onto a.
inline Pose2D compose(const Pose2D& a, const Pose2D& b) {
    const double c = std::cos(a.yaw), s = std::sin(a.yaw);
    return {a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y, wrapAngle(a.yaw + b.yaw)};
}

// a⁻¹ ∘ b: b in the frame of a.
inline Pose2D between(const Pose2D& a, const Pose2D& b) {
    const double c = std::cos(a.yaw), s = std::sin(a.yaw);
    const double dx = b.x - a.x, dy = b.y - a.y;
    return {c * dx + s * dy, -s * dx + c * dy, wrapAngle(b.yaw - a.yaw)};
}

inline Pose2D inverse(const Pose2D& a) {
    return between(a, Pose2D{});
}

}  // namespace kestrel::slam
