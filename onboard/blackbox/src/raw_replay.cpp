#include "kestrel/blackbox/raw_replay.h"

#include <cstdlib>
#include <span>
#include <sstream>

namespace kestrel::blackbox {

namespace bb = protocol::blackbox;

std::optional<RawDevices> parseRawDevices(const std::string& text, std::string* error) {
    if (text.empty()) {
        *error = "the log has no raw bytes (it was not recorded with kestrel-onboard --record-raw)";
        return std::nullopt;
    }
    RawDevices d;
    std::istringstream words(text);
    std::string word;
    while (words >> word) {
        const auto eq = word.find('=');
        const std::string key = word.substr(0, eq);
        const std::string value = eq == std::string::npos ? "" : word.substr(eq + 1);
        char* end = nullptr;
        const double number = std::strtod(value.c_str(), &end);
        const bool numeric = !value.empty() && end && *end == '\0';
        if (key == "lidar" && value == "scip2") {
            d.lidar = true;
        } else if (key == "imu" && value == "xbus") {
            d.imu = true;
        } else if (key == "sonar" && value == "srf02") {
            d.sonar = true;
        } else if (key == "lidar.upside_down" && numeric) {
            d.lidar_config.mount.upside_down = number != 0;
        } else if (key == "lidar.yaw" && numeric) {
            d.lidar_config.mount.yaw = number;
        } else if (key == "lidar.extra_latency_s" && numeric) {
            d.lidar_config.extra_latency_s = number;
        } else {
            *error = "raw_devices: '" + word + "' is not understood (a newer recorder?)";
            return std::nullopt;
        }
    }
    return d;
}

std::vector<std::uint8_t> receivedBytes(bb::LogReader& log, const std::string& device) {
    std::vector<std::uint8_t> bytes;
    log.forEach<bb::RawRecord>([&](const bb::RawRecord& r) {
        if (r.device == device && r.direction == "rx")
            bytes.insert(bytes.end(), r.bytes.begin(), r.bytes.end());
    });
    return bytes;
}

bool replayRaw(bb::LogReader& log, RawReplay& out, std::string* error) {
    const auto devices = parseRawDevices(log.header().raw_devices, error);
    if (!devices) return false;
    out = {};
    drivers::scip2::ScanReplay lidar(devices->lidar_config);
    drivers::xbus::ImuReplay imu;
    // Recording order (rowid) is each driver's own order of reads and writes.
    log.forEach<bb::RawRecord>([&](const bb::RawRecord& r) {
        const bool rx = r.direction == "rx";
        const std::span<const std::uint8_t> bytes(r.bytes);
        if (r.device == "lidar") {
            if (!rx) {
                lidar.sent(bytes, r.t);
                return;
            }
            for (auto& d : lidar.received(bytes, r.t))
                out.scans.push_back(bb::LidarRecord{d.scan.t, d.scan.first_bearing,
                                                    d.scan.bearing_step, std::move(d.scan.range)});
        } else if (r.device == "imu") {
            if (!rx) {
                imu.sent(bytes, r.t);
                return;
            }
            for (const auto& s : imu.received(bytes, r.t))
                out.imu.push_back(
                    bb::ImuRecord{s.t, s.roll, s.pitch, s.yaw, s.ax, s.ay, s.az, s.gx, s.gy, s.gz});
        }
    });
    out.lidar_stats = lidar.stats();
    out.imu_stats = imu.stats();
    return true;
}

}  // namespace kestrel::blackbox
