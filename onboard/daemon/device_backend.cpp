#include "device_backend.h"

#include "device_source.h"
#include "flight_loop.h"

namespace kestrel::daemon {

std::optional<BackendFactory> deviceBackendFactory(const Options& options, std::string* error) {
    auto devices = loadVehicleDevices(options.devices, error);
    if (!devices) return std::nullopt;
    if (devices->setup.empty()) {
        *error = "--vehicle " + options.devices.vehicle_file.value_or("") + ": names no device";
        return std::nullopt;
    }
    return [devices = std::move(*devices)](
               const Options& o, const onboard::Clock& clock) -> std::unique_ptr<VehicleBackend> {
        FlightLoopConfig c = loopConfigFor(o, std::nullopt);
        c.stack.slam.projection.mount_offset = devices.mounts.lidar_offset;
        c.source_name = "devices";
        c.header_config += " devices";
        return std::make_unique<FlightLoop>(c, std::make_unique<DeviceSource>(devices.setup, clock),
                                            std::make_unique<NoFlightController>());
    };
}

}  // namespace kestrel::daemon
