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
        FlightLoopConfig c;
        c.stack = stackConfigFor(o, std::nullopt);
        c.stack.slam.projection.mount_offset = devices.mounts.lidar_offset;
        c.source_name = "devices";
        c.header_config = "controller=" + o.controller + " slam=" + o.slam_mode + " devices";
        c.blackbox = o.blackbox;
        c.blackbox_dir = o.blackbox_dir;
        c.record_raw = o.record_raw;
        c.controller = o.controller;
        c.slam_mode = o.slam_mode;
        c.link_loss_land_s = o.link_loss_land_s;
        c.low_battery_percent = o.low_battery_percent;
        return std::make_unique<FlightLoop>(c, std::make_unique<DeviceSource>(devices.setup, clock),
                                            std::make_unique<NoFlightController>());
    };
}

}  // namespace kestrel::daemon
