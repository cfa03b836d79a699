// Actuator: where the flight loop's VehicleCommands go — the simulator's dynamics, or a flight
// controller link. One command per control iteration; arming, disarming and the emergency stop
// are part of the command (`armed`), so a source of stale commands is never left running: when
// the loop stops sending, a real actuator must time out to its own failsafe.
//
// health() says whether commands reach the vehicle ("ok" false with the reason: link down, flight
// controller refusing). The loop reports it (STATUS actuator, a MSG when it changes) and the
// pre-flight checklist refuses TAKEOFF while it is not ok.
// Threads: send() and pose() on the loop thread; health() from any thread.
#pragma once

#include <limits>
#include <string>

#include "kestrel/sensors/vehicle_command.h"

namespace kestrel::sensors {

// A pose measurement of the vehicle (SLAM's accepted fix) for an actuator whose flight controller
// runs an estimator of its own and can fuse it (MAVLink ODOMETRY). World frame and units as
// samples.h (m, rad; x forward at take-off, y left, z up; yaw anticlockwise). No roll or pitch:
// SLAM does not measure them. A NaN variance: SLAM gave no covariance (mode thesis).
struct PoseReport {
    double t = 0;  // s, the measurement's validity time (the scan's), on the loop's clock
    double x = 0, y = 0, z = 0;
    double yaw = 0;
    double var_x = std::numeric_limits<double>::quiet_NaN();    // m²
    double var_y = std::numeric_limits<double>::quiet_NaN();    // m²
    double var_yaw = std::numeric_limits<double>::quiet_NaN();  // rad²
};

struct ActuatorHealth {
    bool ok = true;
    std::string name;    // e.g. "sim", "mavlink"
    std::string detail;  // why not ok; empty when ok
};

class Actuator {
  public:
    virtual ~Actuator() = default;
    virtual void send(const VehicleCommand& command) = 0;
    virtual ActuatorHealth health() const = 0;
    // SLAM's pose for the flight controller's estimator, each accepted fix (loop thread). The
    // default has no estimator to feed.
    virtual void pose(const PoseReport& report) { (void)report; }
};

}  // namespace kestrel::sensors
