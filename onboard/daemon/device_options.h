// The vehicle's devices on kestrel-onboard's command line and in a vehicle file. Pure: text in,
// driver configurations out, with a precise error naming the option or key.
//
//   --lidar scip2:PATH | scip2:tcp:HOST[:PORT]   Hokuyo SCIP 2.0 (USB-ACM path, or Ethernet;
//                                                port 10940 by default)
//   --imu xbus:PATH[:BAUD]                       XSens MTi, 115200 (default) .. 921600 baud
//   --sonar srf02:PATH[:ADDRESS]                 Devantech SRF02 in serial mode, address 0..15
//   --fc mavlink:PATH[:BAUD] | mavlink:udp:ADDR:PORT
//                                                a PX4 / ArduPilot flight controller over MAVLink 2
//                                                (921600 baud by default; UDP: listen on
//                                                ADDR:PORT, reply to the sender)
//   --fc-key FILE                                MAVLink 2 signing on that link: the 32-byte key
//                                                (raw, or 64 hex digits), mode 0600
//   --vehicle FILE                               the same as JSON, with the LiDAR's mount:
//     { "lidar": { "device": "scip2:/dev/ttyACM0",
//                  "mount": { "x": 0.0, "y": 0.0, "z": 0.12,        m, body frame
//                             "yaw_deg": 0.0,                       front from body +x, CCW
//                             "upside_down": false } },
//       "imu":   { "device": "xbus:/dev/ttyUSB0:921600" },
//       "sonar": { "device": "srf02:/dev/ttyUSB1" },
//       "fc":    { "device": "mavlink:/dev/ttyAMA0:921600" } }
//   Unknown keys are refused; a device on the command line replaces the file's.
// A path may contain ':' (udev by-path names do): only a last field of digits is read as the
// baud rate or the address.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "device_sensors.h"
#include "kestrel/slam/projection.h"
#include "options.h"

namespace kestrel::daemon {

std::optional<drivers::scip2::Scip2Config> parseLidarSpec(std::string_view text,
                                                          std::string* error);
std::optional<drivers::xbus::XbusSerialConfig> parseImuSpec(std::string_view text,
                                                            std::string* error);
std::optional<drivers::srf02::Srf02SerialConfig> parseSonarSpec(std::string_view text,
                                                                std::string* error);
std::optional<drivers::mavlink::FcLinkConfig> parseFcSpec(std::string_view text,
                                                          std::string* error);
// The signing key file of --fc-key: refused when group or others may read it.
std::optional<drivers::mavlink::SigningKey> loadFcKey(const std::string& path, std::string* error);

// Where each sensor sits on the body (what the stack needs beyond the drivers).
struct VehicleMounts {
    Eigen::Vector3d lidar_offset = Eigen::Vector3d::Zero();  // m, body frame
};

struct VehicleDevices {
    DeviceSetup setup;
    VehicleMounts mounts;
};

// A vehicle file's text (the JSON above); `name` is used in errors.
std::optional<VehicleDevices> parseVehicleFile(std::string_view text, const std::string& name,
                                               std::string* error);

// The devices chosen by `--vehicle` (read from disk) and `--lidar/--imu/--sonar` (options.h).
std::optional<VehicleDevices> loadVehicleDevices(const DeviceOptions& options, std::string* error);

}  // namespace kestrel::daemon
