// kestrel-tool postprocess: see postprocess.h.
#include "postprocess.h"

#include <algorithm>
#include <ostream>

#include "arguments.h"
#include "kestrel/protocol/blackbox/log_reader.h"
#include "kestrel/slam/slam.h"
#include "postprocess_pcl.h"
#include "slam_eval_imu.h"

namespace kestrel::tool {

namespace bb = kestrel::protocol::blackbox;

const char* const kPostprocessUsage =
    "usage: kestrel-tool postprocess LOG -o FILE.ply|FILE.pcd [--voxel M] [--sor-k N]\n"
    "                                [--sor-std S] [--progress]\n"
    "\n"
    "Dense post-processing of a black-box log (kestrel-onboard --blackbox DIR): re-runs the\n"
    "kestrel SLAM engine over every logged LiDAR sweep with every point and exact nearest\n"
    "neighbours, puts every return at its re-estimated pose, removes outliers (PCL\n"
    "StatisticalOutlierRemoval) and thins the cloud (PCL VoxelGrid), and writes the inspection\n"
    "cloud as binary PLY or PCD (by the extension).\n"
    "  -o FILE      output, .ply or .pcd\n"
    "  --voxel M    VoxelGrid leaf in m (default 0.02; 0 = keep every inlier)\n"
    "  --sor-k N    outlier removal: neighbours per point (default 20; 0 = off)\n"
    "  --sor-std S  outlier removal: standard deviations (default 2)\n"
    "  --progress   print `progress DONE TOTAL` (sweeps done so far) before each sweep and\n"
    "               `stage filter` before the filters, on stdout (for a progress bar)\n";

int runPostprocess(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    std::string log_path, output;
    DenseFilter filter;
    bool progress = false;
    try {
        for (std::size_t i = 0; i < args.size(); ++i) {
            const auto value = [&]() -> const std::string& {
                if (i + 1 >= args.size()) throw UsageError(args[i] + " needs a value");
                return args[++i];
            };
            if (args[i] == "-o")
                output = value();
            else if (args[i] == "--voxel")
                filter.voxel = parseDouble(value(), "--voxel");
            else if (args[i] == "--sor-k")
                filter.sor_k = static_cast<int>(parseUnsigned(value(), "--sor-k"));
            else if (args[i] == "--sor-std")
                filter.sor_std = parseDouble(value(), "--sor-std");
            else if (args[i] == "--progress")
                progress = true;
            else if (!args[i].empty() && args[i][0] == '-')
                throw UsageError("unexpected option '" + args[i] + "'");
            else if (log_path.empty())
                log_path = args[i];
            else
                throw UsageError("unexpected argument '" + args[i] + "'");
        }
        if (log_path.empty() || output.empty()) throw UsageError("LOG and -o FILE are required");
        if (filter.voxel < 0) throw UsageError("--voxel must be >= 0");
        if (!(filter.sor_std > 0)) throw UsageError("--sor-std must be > 0");
    } catch (const UsageError& e) {
        err << "kestrel-tool postprocess: " << e.what() << "\n" << kPostprocessUsage;
        return 2;
    }

    std::string error;
    const auto reader = bb::LogReader::open(log_path, &error);
    if (!reader) {
        err << "kestrel-tool postprocess: " << error << "\n";
        return 1;
    }
    const std::vector<bb::LidarRecord> scans = reader->read<bb::LidarRecord>();
    const std::vector<bb::ImuRecord> imu = reader->read<bb::ImuRecord>();
    const std::vector<bb::SlamFixRecord> fixes = reader->read<bb::SlamFixRecord>();
    for (const auto& p : reader->problems())
        err << "kestrel-tool postprocess: note: " << p << "\n";
    if (scans.empty() || imu.empty() || fixes.empty()) {
        err << "kestrel-tool postprocess: '" << log_path << "' holds no LiDAR sweeps with "
            << "attitude and SLAM fixes (" << scans.size() << " sweeps, " << imu.size()
            << " attitude samples, " << fixes.size() << " fixes)\n";
        return 1;
    }

    // Step 2: the dense engine.
    slam::SlamConfig config;
    config.kestrel.scan_voxel = 0;
    config.kestrel.max_points_per_voxel = 64;
    config.kestrel.min_point_spacing = 0.01;
    const auto engine = slam::makeSlam("kestrel", config);

    slam::PointCloud dense;
    std::size_t used = 0, accepted = 0, live_points = 0;
    auto attitude = imu.begin();
    auto fix = fixes.begin();
    LogImuVelocity accelerometer(imu);  // the live run's accelerometer prior
    std::size_t done = 0;
    for (const auto& s : scans) {
        // Flushed, so that a caller reading the pipe sees each step as it happens.
        if (progress) out << "progress " << done++ << " " << scans.size() << std::endl;
        while (std::next(attitude) != imu.end() && std::next(attitude)->t <= s.t)
            ++attitude;
        while (fix != fixes.end() && fix->t < s.t - 1e-9)
            ++fix;
        if (attitude->t > s.t || fix == fixes.end() || std::abs(fix->t - s.t) > 1e-6)
            continue;  // no attitude yet, or the live SLAM did not process this sweep
        slam::ScanInput in;
        in.t = s.t;
        in.scan.t = s.t;
        in.scan.first_bearing = s.first_bearing;
        in.scan.bearing_step = s.bearing_step;
        in.scan.range = s.ranges;
        in.roll = attitude->roll;
        in.pitch = attitude->pitch;
        in.heading = attitude->yaw;
        in.height = fix->z;
        in.imu_velocity = accelerometer.at(s.t);
        ++used;
        const slam::SlamFix f = engine->process(in);
        if (!f.accepted) continue;
        ++accepted;
        // Step 3: every return at the re-estimated pose.
        const slam::PointCloud world = slam::projectScan(in.scan, config.projection, in.roll,
                                                         in.pitch, f.yaw, {f.x, f.y, f.z});
        dense.insert(dense.end(), world.begin(), world.end());
        live_points = f.map_points;
    }
    if (dense.empty()) {
        err << "kestrel-tool postprocess: no sweep could be localised\n";
        return 1;
    }

    // Steps 4-5.
    if (progress)
        out << "progress " << scans.size() << " " << scans.size() << "\nstage filter" << std::endl;
    DenseResult result;
    if (!filterAndWrite(dense, filter, output, result, &error)) {
        err << "kestrel-tool postprocess: " << error << "\n";
        return 1;
    }
    out << "postprocess: " << used << " sweeps (" << accepted << " localised), " << dense.size()
        << " points, " << result.after_outliers << " after outlier removal, " << result.after_voxel
        << " after the " << filter.voxel << " m voxel grid → " << output
        << " (the dense engine's own map: " << live_points << " points)\n";
    return 0;
}

}  // namespace kestrel::tool
