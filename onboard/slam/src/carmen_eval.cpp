#include "kestrel/slam/carmen_eval.h"

#include "kestrel/slam/loop_closure.h"
#include "kestrel/slam/projection.h"

namespace kestrel::slam {

CarmenRun runCarmen(const CarmenLog& log, const std::vector<Relation>& relations,
                    std::string_view mode, SlamConfig config, std::size_t max_scans) {
    CarmenRun run;
    if (!log.scans.empty()) {
        const Pose2D& mount = log.scans.front().laser_offset;
        config.projection.mount_offset = Eigen::Vector3d(mount.x, mount.y, 0.0);
        config.projection.mount_yaw = mount.yaw;
    }
    // The seed's system had no back end: its figures stay the seed's.
    if (mode == "thesis") config.loop.enabled = false;
    auto slam = makeSlam(mode, config);
    const std::size_t n = max_scans == 0 ? log.scans.size() : std::min(max_scans, log.scans.size());
    LoopCloser loops(config.loop);
    PoseTimeline frontend;
    std::vector<Eigen::Vector2d> body;
    ScanInput in;
    for (std::size_t i = 0; i < n; ++i) {
        const CarmenScan& s = log.scans[i];
        in.t = s.t;
        in.scan = s.scan;
        in.heading = s.odometry.yaw;
        in.odometry = s.odometry;
        const SlamFix fix = slam->process(in);
        frontend.add(s.t, Pose2D{fix.x, fix.y, fix.yaw});
        if (config.loop.enabled) {
            body.clear();
            for (const auto& p : scanToBody(s.scan, config.projection))
                body.emplace_back(p.x(), p.y());
            loops.addScan(Pose2D{fix.x, fix.y, fix.yaw}, body);
        }
        ++run.scans;
        run.accepted += fix.accepted ? 1 : 0;
        run.degenerate += fix.degenerate ? 1 : 0;
        run.slam_ms += fix.time_ms;
        run.iterations += static_cast<std::size_t>(fix.iterations);
        run.map_points = fix.map_points;
    }
    run.frontend_stats = evaluateRelations(relations, [&](double t) { return frontend.at(t); });
    if (config.loop.enabled) {
        loops.finish();
        for (std::size_t i = 0; i < n; ++i)
            run.poses.add(log.scans[i].t, loops.correctedPose(i));
        run.loops = loops.stats();
        run.stats = evaluateRelations(relations, [&](double t) { return run.poses.at(t); });
    } else {
        run.poses = frontend;
        run.stats = run.frontend_stats;
    }
    return run;
}

}  // namespace kestrel::slam
