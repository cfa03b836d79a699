// MavlinkActuator: the flight loop's actuator on a vehicle with a MAVLink flight controller. Each
// VehicleCommand goes to FlightControllerLink::command() (one SET_ATTITUDE_TARGET per command,
// arming and disarming from `armed`, offboard_session.h); health() is the session's status:
// ok only while the link is up and the flight controller either flies our targets or could take
// off now — otherwise the reason ("no HEARTBEAT from the flight controller: link lost", "arming
// refused by the flight controller: DENIED", "the flight controller's pre-arm checks fail …").
// The flight loop refuses TAKEOFF while health() is not ok and reports each change.
// Failsafe: when Kestrel stops sending (the loop stopped, the cable cut), the flight controller's
// own offboard-loss failsafe acts (PX4 COM_OF_LOSS_T then COM_OBL_RC_ACT; README).
// Threads: send() from the loop thread (it is dispatched onto the link's io_context, which that
// thread polls); health() from any thread.
#pragma once

#include <memory>

#include "kestrel/drivers/mavlink/fc_link.h"
#include "kestrel/sensors/actuator.h"

namespace kestrel::drivers::mavlink {

class MavlinkActuator final : public sensors::Actuator {
  public:
    // `link` is shared with the sensor source that polls its io_context; never null.
    explicit MavlinkActuator(std::shared_ptr<FlightControllerLink> link) : link_(std::move(link)) {}

    void send(const sensors::VehicleCommand& command) override { link_->command(command); }
    // Each accepted SLAM fix as ODOMETRY, for the flight controller's estimator to fuse.
    void pose(const sensors::PoseReport& report) override { link_->pose(report); }
    sensors::ActuatorHealth health() const override {
        const OffboardStatus s = link_->status();
        return {s.ok, "mavlink", s.ok ? std::string() : s.detail};
    }

  private:
    std::shared_ptr<FlightControllerLink> link_;
};

}  // namespace kestrel::drivers::mavlink
