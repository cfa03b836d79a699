// kestrel-tool postprocess: see postprocess.h.
#include "postprocess.h"

#include <algorithm>
#include <ostream>

#include "command_line.h"
#include "kestrel/protocol/blackbox/log_reader.h"
#include "kestrel/slam/slam.h"
#include "postprocess_pcl.h"
#include "slam_eval_imu.h"

namespace kestrel::tool {

namespace bb = kestrel::protocol::blackbox;

namespace {

struct PostprocessArguments {
    std::string log_path, output;
    DenseFilter filter;
    bool progress = false;
};

std::unique_ptr<CLI::App> postprocessApp(PostprocessArguments& a) {
    auto app = commandApp(
        "postprocess",
        "Dense post-processing of a black-box log (kestrel-onboard --blackbox DIR): re-runs the\n"
        "kestrel SLAM engine over every logged LiDAR sweep with every point and exact nearest\n"
        "neighbours, puts every return at its re-estimated pose, removes outliers (PCL\n"
        "StatisticalOutlierRemoval), thins the cloud (PCL VoxelGrid), moves each point onto the\n"
        "surface fitted to its neighbours (PCL MovingLeastSquares), and writes the inspection\n"
        "cloud as binary PLY or PCD (by the extension).\n");
    app->add_option("LOG", a.log_path, "the black-box log (.kbb)")->type_name("FILE")->required();
    app->add_option("-o", a.output, "output, .ply or .pcd")->type_name("FILE")->required();
    app->add_option("--voxel", a.filter.voxel,
                    "VoxelGrid leaf in m (default 0.02; 0 = keep every inlier)")
        ->type_name("M")
        ->check(number([](double m) { return m >= 0; }, "must be >= 0"));
    app->add_option("--sor-k", a.filter.sor_k,
                    "outlier removal: neighbours per point (default 20; 0 = off)")
        ->type_name("N")
        ->check(wholeNumber());
    app->add_option("--sor-std", a.filter.sor_std,
                    "outlier removal: standard deviations (default 2)")
        ->type_name("S")
        ->check(number([](double s) { return s > 0; }, "must be > 0"));
    app->add_option("--smooth", a.filter.smooth,
                    "moving-least-squares radius in m: each point moved onto the surface\n"
                    "fitted to its neighbours, against the range noise (default 0.1; 0 = off)")
        ->type_name("M")
        ->check(number([](double m) { return m >= 0; }, "must be >= 0"));
    app->add_flag("--progress", a.progress,
                  "print `progress DONE TOTAL` (sweeps done so far) before each sweep and\n"
                  "`stage filter` before the filters, on stdout (for a progress bar)");
    return app;
}

}  // namespace

std::string postprocessUsage() {
    PostprocessArguments unused;
    return postprocessApp(unused)->help();
}

int runPostprocess(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    PostprocessArguments a;
    const auto app = postprocessApp(a);
    if (const auto status = parseCommandLine(*app, args, out, err)) return *status;
    const std::string& log_path = a.log_path;
    const std::string& output = a.output;
    const DenseFilter& filter = a.filter;
    const bool progress = a.progress;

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
        << " after the " << filter.voxel << " m voxel grid"
        << (filter.smooth > 0 ? " and the smoothing" : "") << " → " << output
        << " (the dense engine's own map: " << live_points << " points)\n";
    return 0;
}

}  // namespace kestrel::tool
