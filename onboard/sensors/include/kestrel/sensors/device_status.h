// DeviceStatus: one sensor device as the operator sees it — what a SensorSource with real (or
// emulated) devices reports for STATUS `devices`, the pre-flight checklist and the station's
// Devices panel. Plain data.
#pragma once

#include <cstdint>
#include <string>

namespace kestrel::sensors {

struct DeviceStatus {
    std::string sensor;    // "lidar" | "imu" | "sonar" (the SensorSource's names)
    std::string driver;    // "scip2" | "xbus" | "srf02"
    std::string endpoint;  // "/dev/ttyACM0", "tcp:192.168.0.10:10940"
    std::string state;     // "connecting" | "ok" | "stalled" | "reconnecting"
    std::string model;     // empty until the device has identified itself (the SRF02 never does)
    std::string firmware;
    std::string serial;
    std::uint64_t samples = 0;
    std::uint64_t errors = 0;   // checksum failures, bad frames, failed opens, misses
    double rate_hz = 0;         // samples per second over the last second
    double last_sample_t = -1;  // s on the clock; < 0 = none yet
    std::string last_sample;    // e.g. "1080 beams, 1052 returns", "roll 1.2 pitch -0.4 yaw 90.1"
    std::string last_error;

    // "UTM-30LX firmware 1.2.0 serial H1234567 on /dev/ttyACM0" (what is known of it).
    std::string describe() const {
        std::string out = model.empty() ? driver : model;
        if (!firmware.empty()) out += " firmware " + firmware;
        if (!serial.empty()) out += " serial " + serial;
        return out + " on " + endpoint;
    }
};

}  // namespace kestrel::sensors
