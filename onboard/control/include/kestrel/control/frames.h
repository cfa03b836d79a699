// Frame helpers of the control library: the attitude rotation and angle wrapping of
// kestrel/sensors/frames.h (R = Rz(yaw) Ry(pitch) Rx(roll), body → world; positive pitch = nose
// down, thrust to +x; positive roll = thrust to −y), and the controller's tilt mapping. Rad.
#pragma once

#include <cmath>

#include "kestrel/sensors/frames.h"

namespace kestrel::control {

using frames::bodyToWorld;
using frames::wrapAngle;

// World-frame horizontal tilt request (tx, ty: the direction and amount the thrust should lean,
// rad, small-angle) → the vehicle's roll and pitch commands at heading `yaw`.
inline void tiltToRollPitch(double tx, double ty, double yaw, double& roll, double& pitch) {
    const double fwd = std::cos(yaw) * tx + std::sin(yaw) * ty;    // along body x
    const double left = -std::sin(yaw) * tx + std::cos(yaw) * ty;  // along body y
    pitch = fwd;                                                   // nose down → +x
    roll = -left;                                                  // roll > 0 → thrust to −y
}

}  // namespace kestrel::control
