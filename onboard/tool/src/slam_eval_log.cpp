// slam-eval --log: see slam_eval_log.h.
#include "slam_eval_log.h"

#include <cmath>
#include <iterator>

#include "kestrel/blackbox/raw_replay.h"
#include "kestrel/protocol/blackbox/log_reader.h"
#include "slam_eval_imu.h"

namespace kestrel::tool {

namespace bb = kestrel::protocol::blackbox;

bool flightFromLog(const std::string& path, bool from_raw, SimFlight& flight, std::string* error) {
    const auto reader = bb::LogReader::open(path, error);
    if (!reader) return false;
    std::vector<bb::LidarRecord> scans;
    std::vector<bb::ImuRecord> imu;
    if (from_raw) {
        blackbox::RawReplay replay;
        if (!blackbox::replayRaw(*reader, replay, error)) {
            *error = "'" + path + "': " + *error;
            return false;
        }
        // Decoded in arrival order: each device's times never decrease (the drivers' rule).
        scans = std::move(replay.scans);
        imu = std::move(replay.imu);
    } else {
        scans = reader->read<bb::LidarRecord>();
        imu = reader->read<bb::ImuRecord>();
    }
    const std::vector<bb::SlamFixRecord> fixes = reader->read<bb::SlamFixRecord>();
    const std::vector<bb::TruthRecord> truth = reader->read<bb::TruthRecord>();
    if (scans.empty() || imu.empty() || fixes.empty() || truth.empty()) {
        *error = "'" + path + "' lacks what a replay needs (" + std::to_string(scans.size()) +
                 " sweeps, " + std::to_string(imu.size()) + " attitude samples, " +
                 std::to_string(fixes.size()) + " SLAM fixes, " + std::to_string(truth.size()) +
                 " ground-truth samples; the truth stream exists in simulated flights only)";
        return false;
    }
    flight = {};
    auto attitude = imu.begin();
    auto fix = fixes.begin();
    auto gt = truth.begin();
    LogImuVelocity accelerometer(imu);
    for (const auto& s : scans) {
        while (std::next(attitude) != imu.end() && std::next(attitude)->t <= s.t)
            ++attitude;
        while (fix != fixes.end() && fix->t < s.t - 1e-9)
            ++fix;
        // The truth sample nearest to the sweep's time.
        while (std::next(gt) != truth.end() &&
               std::abs(std::next(gt)->t - s.t) <= std::abs(gt->t - s.t))
            ++gt;
        if (attitude->t > s.t || fix == fixes.end() || std::abs(fix->t - s.t) > 1e-6)
            continue;  // no attitude yet, or the live SLAM did not process this sweep
        SimFlightScan scan;
        scan.input = scanInputOf(s, *attitude, fix->z, accelerometer);
        scan.truth_position = Eigen::Vector3d(gt->x, gt->y, gt->z);
        scan.truth_velocity = Eigen::Vector3d(gt->vx, gt->vy, gt->vz);
        scan.truth_yaw = gt->yaw;
        flight.collided |= gt->collided;
        flight.scans.push_back(std::move(scan));
    }
    if (flight.scans.empty()) {
        *error = "'" + path + "': no sweep has both an attitude sample and a SLAM fix";
        return false;
    }
    flight.flight_seconds = flight.scans.back().input.t - flight.scans.front().input.t;
    return true;
}

}  // namespace kestrel::tool
