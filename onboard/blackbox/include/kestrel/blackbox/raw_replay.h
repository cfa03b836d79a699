// Replays the black box's `raw` stream (kestrel-onboard --record-raw, BLACKBOX.md §4.3): each
// device's received bytes as one byte stream, and the LiDAR scans and IMU samples decoded again
// from them through the drivers' own codecs (scip2::ScanReplay with the SCIP clock alignment,
// xbus::ImuReplay), as records of the log's `lidar` and `imu` streams — equal to what the live
// drivers delivered (ranges bit for bit; times from the same arithmetic on the same stamps).
//
// Units: the log's (s since the log's start, m, rad). Threads: none; reads through the caller's
// LogReader.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "kestrel/drivers/scip2/scan_replay.h"
#include "kestrel/drivers/xbus/imu_replay.h"
#include "kestrel/protocol/blackbox/log_reader.h"

namespace kestrel::blackbox {

// FlightHeader::raw_devices read back.
struct RawDevices {
    bool lidar = false, imu = false, sonar = false;
    drivers::scip2::ScanReplayConfig lidar_config;  // mount and extra latency as flown
};

// nullopt + *error when `text` is empty (raw recording was off) or a word is not understood.
std::optional<RawDevices> parseRawDevices(const std::string& text, std::string* error);

// Every chunk `device` ("lidar", "imu", "sonar") received, concatenated in recording order:
// the device's byte stream as the driver read it (what `cat /dev/ttyACM0` would have captured).
std::vector<std::uint8_t> receivedBytes(protocol::blackbox::LogReader& log,
                                        const std::string& device);

struct RawReplay {
    std::vector<protocol::blackbox::LidarRecord> scans;
    std::vector<protocol::blackbox::ImuRecord> imu;
    drivers::scip2::ScanReplayStats lidar_stats;
    drivers::xbus::ImuReplayStats imu_stats;
};

// The log's scans and IMU samples decoded from its raw stream. False + *error when the log was
// not recorded with --record-raw (no raw_devices header) or its header cannot be read.
bool replayRaw(protocol::blackbox::LogReader& log, RawReplay& out, std::string* error);

}  // namespace kestrel::blackbox
