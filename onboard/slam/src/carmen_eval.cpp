#include "kestrel/slam/carmen_eval.h"

namespace kestrel::slam {

CarmenRun runCarmen(const CarmenLog& log, const std::vector<Relation>& relations,
                    std::string_view mode, SlamConfig config, std::size_t max_scans) {
    CarmenRun run;
    if (!log.scans.empty()) {
        const Pose2D& mount = log.scans.front().laser_offset;
        config.projection.mount_offset = Eigen::Vector3d(mount.x, mount.y, 0.0);
        config.projection.mount_yaw = mount.yaw;
    }
    auto slam = makeSlam(mode, config);
    const std::size_t n = max_scans == 0 ? log.scans.size() : std::min(max_scans, log.scans.size());
    ScanInput in;
    for (std::size_t i = 0; i < n; ++i) {
        const CarmenScan& s = log.scans[i];
        in.t = s.t;
        in.scan = s.scan;
        in.heading = s.odometry.yaw;
        in.odometry = s.odometry;
        const SlamFix fix = slam->process(in);
        run.poses.add(s.t, Pose2D{fix.x, fix.y, fix.yaw});
        ++run.scans;
        run.accepted += fix.accepted ? 1 : 0;
        run.degenerate += fix.degenerate ? 1 : 0;
        run.slam_ms += fix.time_ms;
        run.iterations += static_cast<std::size_t>(fix.iterations);
        run.map_points = fix.map_points;
    }
    run.stats = evaluateRelations(relations, [&](double t) { return run.poses.at(t); });
    return run;
}

}  // namespace kestrel::slam
