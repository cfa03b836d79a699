#include "flight_reprocess.h"

#include <cmath>
#include <iterator>

#include "kestrel/protocol/blackbox/log_reader.h"
#include "kestrel/sensors/frames.h"
#include "kestrel/slam/slam.h"
#include "slam_eval_imu.h"

namespace kestrel::tool {

namespace bb = kestrel::protocol::blackbox;

std::optional<ReprocessedFlight> reprocessFlight(const std::string& log_path,
                                                 std::vector<std::string>* notes,
                                                 std::string* error,
                                                 const ReprocessProgress& progress) {
    auto fail = [&](const std::string& why) -> std::optional<ReprocessedFlight> {
        if (error) *error = why;
        return std::nullopt;
    };
    // Step 1: the log.
    std::string open_error;
    const auto reader = bb::LogReader::open(log_path, &open_error);
    if (!reader) return fail(open_error);
    const std::vector<bb::LidarRecord> scans = reader->read<bb::LidarRecord>();
    const std::vector<bb::ImuRecord> imu = reader->read<bb::ImuRecord>();
    const std::vector<bb::SlamFixRecord> fixes = reader->read<bb::SlamFixRecord>();
    if (notes)
        for (const auto& p : reader->problems())
            notes->push_back(p);
    if (scans.empty() || imu.empty() || fixes.empty())
        return fail("'" + log_path + "' holds no LiDAR sweeps with attitude and SLAM fixes (" +
                    std::to_string(scans.size()) + " sweeps, " + std::to_string(imu.size()) +
                    " attitude samples, " + std::to_string(fixes.size()) + " fixes)");

    // Step 2: the dense engine, seeing the LiDAR where the flight's own SLAM saw it.
    slam::SlamConfig config;
    config.kestrel.scan_voxel = 0;
    config.kestrel.max_points_per_voxel = 64;
    config.kestrel.min_point_spacing = 0.01;
    const auto& mount = reader->header().lidar_mount;
    config.projection.mount_offset = Eigen::Vector3d(mount[0], mount[1], mount[2]);
    config.projection.mount_yaw = mount[3];
    const auto engine = slam::makeSlam("kestrel", config);

    ReprocessedFlight flight;
    flight.logged = scans.size();
    auto attitude = imu.begin();
    auto fix = fixes.begin();
    LogImuVelocity accelerometer(imu);  // the live run's accelerometer prior
    std::size_t done = 0;
    for (const auto& s : scans) {
        if (progress) progress(done++, scans.size());
        while (std::next(attitude) != imu.end() && std::next(attitude)->t <= s.t)
            ++attitude;
        while (fix != fixes.end() && fix->t < s.t - 1e-9)
            ++fix;
        if (attitude->t > s.t || fix == fixes.end() || std::abs(fix->t - s.t) > 1e-6)
            continue;  // no attitude yet, or the live SLAM did not process this sweep
        const slam::ScanInput in = scanInputOf(s, *attitude, fix->z, accelerometer);
        ++flight.used;
        const slam::SlamFix f = engine->process(in);
        if (!f.accepted) continue;
        ++flight.accepted;
        // Step 3: every return of the sweep at the re-estimated pose, and where the beams left.
        const Eigen::Vector3d position(f.x, f.y, f.z);
        const slam::PointCloud world =
            slam::projectScan(in.scan, config.projection, in.roll, in.pitch, f.yaw, position);
        ReprocessedFlight::Sweep sweep;
        sweep.origin = (position + frames::bodyToWorld(in.roll, in.pitch, f.yaw) *
                                       config.projection.mount_offset)
                           .cast<float>();
        sweep.begin = flight.points.size();
        flight.points.insert(flight.points.end(), world.begin(), world.end());
        sweep.end = flight.points.size();
        flight.sweeps.push_back(sweep);
        flight.live_points = f.map_points;
    }
    if (progress) progress(scans.size(), scans.size());
    if (flight.points.empty()) return fail("no sweep could be localised");
    return flight;
}

}  // namespace kestrel::tool
