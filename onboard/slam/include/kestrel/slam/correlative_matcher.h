// Branch-and-bound correlative scan matching (Olson 2009; Hess et al., ICRA 2016, §V): the best
// pose of a scan in a submap over a whole search window, found exactly (on the grid's cells and
// the angular step) without trying every pose. Used for loop closure, where the drifted estimate
// is only a centre for the window, not a starting point for a local optimiser.
//
// Window: ±linear_window (m) in x and y around `centre`, ±angular_window (rad); angular step from
// the farthest point so that it moves ≤ one cell: δθ = acos(1 − r²/(2·d_max²)), r the grid's
// resolution. Level `depth` candidates are scored on SubmapGrid::maxGrids (upper bounds),
// best first; a branch below the best score so far (or `min_score`) is cut. Pure.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "kestrel/slam/pose2d.h"
#include "kestrel/slam/submap_grid.h"

namespace kestrel::slam {

struct CorrelativeConfig {
    double linear_window = 20.0;    // m, each way
    double angular_window = 0.524;  // rad, each way (30°)
    int depth = 7;                  // precomputation levels (2^7 cells = 6.4 m at 0.05 m)
    double min_score = 0.55;        // [0, 1]; nothing scoring lower is returned
    // The runner-up: the best pose at least ambiguity_radius (m) from the best that scores above
    // ambiguity_ratio × the best's score (0: not searched). A corridor or a row of equal doors
    // gives one; the caller decides what an ambiguous match is worth.
    double ambiguity_ratio = 0.9;
    double ambiguity_radius = 0.5;  // m
};

struct CorrelativeMatch {
    Pose2D pose;  // the scan's body frame in the submap frame
    double score = 0;
    long candidates = 0;   // scored, all levels (the search's cost), both searches
    double runner_up = 0;  // its score, 0 when none scored above the ratio
    Pose2D runner_up_pose;
};

// Points: the scan in its body frame (m). `levels`: grid.maxGrids(config.depth). Returns nothing
// when no pose in the window scores ≥ min_score.
std::optional<CorrelativeMatch> matchCorrelative(const std::vector<Eigen::Vector2d>& points,
                                                 const SubmapGrid& grid,
                                                 const std::vector<GridLevel>& levels,
                                                 const Pose2D& centre,
                                                 const CorrelativeConfig& config);

}  // namespace kestrel::slam
