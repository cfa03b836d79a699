// Ground truth of the simulated vehicle, for evaluation, logging and the station's "true pose"
// overlay only. The onboard stack (estimator, SLAM, control, safety) must never read it: it sees
// only SensorFrames. Units: SI and rad; frames as in kestrel/sensors/samples.h (position = the
// vehicle centre, where IMU and LiDAR sit).
#pragma once

#include <Eigen/Core>

namespace kestrel::sim {

struct Truth {
    double t = 0;                         // s
    Eigen::Vector3d position{0, 0, 0};    // m, world
    Eigen::Vector3d velocity{0, 0, 0};    // m/s, world
    double roll = 0, pitch = 0, yaw = 0;  // rad (yaw without the IMU's drift)
    double battery_percent = 0;           // %
    double battery_voltage = 0;           // V
    double height_above_ground = 0;       // m, feet clearance; NaN without ground below
    bool collided = false;                // a collision happened (latched)
    bool landed = true;
    bool motors_on = false;
};

}  // namespace kestrel::sim
