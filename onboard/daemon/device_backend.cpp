#include "device_backend.h"

#include "device_source.h"
#include "flight_loop.h"
#include "kestrel/drivers/mavlink/mavlink_actuator.h"
#include "kestrel/mission/mission_script.h"

namespace kestrel::daemon {

std::optional<BackendFactory> deviceBackendFactory(const Options& options, std::string* error) {
    auto devices = loadVehicleDevices(options.devices, error);
    if (!devices) return std::nullopt;
    if (devices->setup.empty()) {
        *error = "--vehicle " + options.devices.vehicle_file.value_or("") + ": names no device";
        return std::nullopt;
    }
    // A mission is read now, so that a bad one fails before anything opens (options.cpp lets it
    // through only with a flight controller).
    std::optional<mission::MissionScript> mission;
    if (options.mission) {
        std::string why;
        mission = mission::loadMission(*options.mission, &why);
        if (!mission) {
            *error = "--mission: " + why;
            return std::nullopt;
        }
    }
    return [devices = std::move(*devices), mission = std::move(mission)](
               const Options& o, const onboard::Clock& clock) -> std::unique_ptr<VehicleBackend> {
        FlightLoopConfig c = loopConfigFor(o, std::nullopt);
        c.stack.slam.projection.mount_offset = devices.mounts.lidar_offset;
        c.source_name = "devices";
        c.header_config += " devices";
        auto source = std::make_unique<DeviceSource>(devices.setup, clock);
        std::unique_ptr<sensors::Actuator> actuator;
        if (auto fc = source->flightController())
            actuator = std::make_unique<drivers::mavlink::MavlinkActuator>(std::move(fc));
        else
            actuator = std::make_unique<NoFlightController>();
        return std::make_unique<FlightLoop>(c, std::move(source), std::move(actuator), nullptr,
                                            mission);
    };
}

}  // namespace kestrel::daemon
