// Runs a SLAM engine over a parsed CARMEN log and scores it with the relation metric — the core
// of `kestrel-tool slam-eval`, usable by tests. Pure (the caller parses the files).
//
// Each scan becomes a ScanInput: the log's odometry is both the heading input (for `thesis`, in
// place of the orientation sensor) and the odometry prior (for `kestrel`); roll = pitch = 0,
// height 0; the laser mount (carmen.h) sets the projection's offset and yaw. Scans are processed
// in file order; poses are looked up by timestamp. With `config.loop.enabled` (the default) the
// front end's poses and scans feed a LoopCloser (loop_closure.h) and `poses` are its corrected
// poses after finish(); `frontend_stats` scores the front end alone. Mode `thesis` never closes
// loops (the seed's system, as it was).
#pragma once

#include <string_view>

#include "kestrel/slam/carmen.h"
#include "kestrel/slam/slam.h"

namespace kestrel::slam {

struct CarmenRun {
    RelationStats stats;
    std::size_t scans = 0;     // processed
    std::size_t accepted = 0;  // fixes accepted
    std::size_t degenerate = 0;
    std::size_t map_points = 0;    // at the end
    double slam_ms = 0;            // sum of SlamFix::time_ms
    std::size_t iterations = 0;    // sum of SlamFix::iterations
    PoseTimeline poses;            // corrected by loop closure when config.loop.enabled
    RelationStats frontend_stats;  // the front end's own poses, before loop closure
    LoopClosureStats loops;
};

// Processes the first `max_scans` scans (0 = all) and scores the relations whose both timestamps
// were processed (the others count as missing). Throws std::invalid_argument for a bad mode or
// config.
CarmenRun runCarmen(const CarmenLog& log, const std::vector<Relation>& relations,
                    std::string_view mode, SlamConfig config, std::size_t max_scans = 0);

}  // namespace kestrel::slam
