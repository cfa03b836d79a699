// The daemon's vehicle on real devices (`--lidar`, `--imu`, `--sonar`, `--vehicle`, without
// --sim): the generic FlightLoop over DeviceSource (device_source.h). The sensors, SLAM, the map,
// TEL, STATUS per device and the pre-flight checklist all run, so an engineer can see what every
// device says. With `--fc mavlink:…` the actuator is MavlinkActuator (the flight controller in
// OFFBOARD / GUIDED_NOGPS, kestrel/drivers/mavlink/mavlink_actuator.h); without it the actuator
// reports itself not ready and TAKEOFF is refused with that reason — never a vehicle flown blind.
#pragma once

#include <optional>
#include <string>

#include "device_options.h"
#include "kestrel/sensors/actuator.h"
#include "vehicle_backend.h"

namespace kestrel::daemon {

// The actuator of a vehicle without a flight-controller link (no --fc): it takes every command
// and sends none anywhere, and says so.
class NoFlightController final : public sensors::Actuator {
  public:
    void send(const sensors::VehicleCommand&) override {}
    sensors::ActuatorHealth health() const override {
        return {false, "none",
                "no flight-controller link (--fc mavlink:PATH): the sensors run, nothing flies"};
    }
};

// The factory for the devices in `options` (read and checked now: the vehicle file, every
// device's syntax and configuration); nullopt with `error` set when they are refused.
std::optional<BackendFactory> deviceBackendFactory(const Options& options, std::string* error);

}  // namespace kestrel::daemon
