// What the companion computer sends the flight controller: the seed's hexacopter takes the four
// RC-style channels roll, pitch, yaw-rate and throttle (thesis §5.5.5), plus the motors' arm /
// emergency-stop switch. The flight controller (real, or the simulator's dynamics model) closes
// the fast attitude loop; the companion computer only sets targets.
//
// Frames and signs (body = x forward, y left, z up; see samples.h):
//   roll  > 0  rotates about body +x: the left side rises, thrust tilts to -y (vehicle moves right)
//   pitch > 0  rotates about body +y: the nose goes down, thrust tilts to +x (vehicle moves
//   forward) yaw_rate > 0  anticlockwise seen from above
// Units: rad, rad/s; throttle is the fraction 0..1 of the motors' maximum thrust.
#pragma once

namespace kestrel::sensors {

struct VehicleCommand {
    double t = 0;         // s, time the command was issued (injected clock)
    double roll = 0;      // rad, commanded roll angle
    double pitch = 0;     // rad, commanded pitch angle
    double yaw_rate = 0;  // rad/s, commanded yaw rate
    double throttle = 0;  // 0..1 of maximum thrust; values outside are clamped by the receiver
    bool armed = false;   // false = motors off (disarmed or emergency stop)
};

}  // namespace kestrel::sensors
