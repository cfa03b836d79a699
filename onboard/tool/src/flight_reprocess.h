// The dense re-run of a logged flight (postprocess.h steps 1–3), shared by `postprocess` (which
// filters and writes the points) and `diff` on two logs (which also casts every sweep's beams from
// its origin: kestrel/cloud/visibility_map.h). Every LiDAR sweep the live SLAM processed is given
// to the kestrel engine with every point; each accepted sweep's returns are put at the re-estimated
// pose, with the LiDAR mount the log's header recorded (BLACKBOX.md, lidar_mount), and kept as one
// sweep: the sensor's origin and its returns.
// Units: m, rad, the flight's world frame (x forward at take-off, y left, z up). One thread:
// runs on the caller's; seconds per minute of flight.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "kestrel/slam/projection.h"

namespace kestrel::tool {

struct ReprocessedFlight {
    struct Sweep {
        Eigen::Vector3f origin = Eigen::Vector3f::Zero();  // the LiDAR's origin, world frame
        std::size_t begin = 0, end = 0;                    // its returns: points[begin, end)
    };
    slam::PointCloud points;  // every return of every accepted sweep, world frame
    std::vector<Sweep> sweeps;
    std::size_t logged = 0;       // sweeps in the log
    std::size_t used = 0;         // with attitude and a live SLAM fix
    std::size_t accepted = 0;     // localised by the dense engine
    std::size_t live_points = 0;  // the dense engine's own map at the end
};

// Called before each logged sweep (done, total) so that a caller can report progress.
using ReprocessProgress = std::function<void(std::size_t done, std::size_t total)>;

// nullopt with *error when the log cannot be read, holds no sweeps with attitude and fixes, or no
// sweep could be localised. The reader's notes (what a cut log lost) go to *notes.
std::optional<ReprocessedFlight> reprocessFlight(const std::string& log_path,
                                                 std::vector<std::string>* notes,
                                                 std::string* error,
                                                 const ReprocessProgress& progress = {});

}  // namespace kestrel::tool
