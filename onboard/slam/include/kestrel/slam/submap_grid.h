// A submap's match grid for loop search: a 2D grid over the submap's points (submap frame, the
// pose of its first keyframe) whose cells hold how well a point there matches, 0–255:
// 255·exp(−d²/2σ²), d the distance from the cell's centre to the nearest point's cell,
// σ = `blur` cells, cut off at 3σ. A scan's score at a pose is the mean cell value under its
// points / 255, in [0, 1].
//
// For branch-and-bound (correlative_matcher.h), maxGrids() gives the precomputation stack of
// Olson 2009 / Hess et al. 2016: level h holds, at cell (x, y), the maximum over the 2^h × 2^h
// cells [x, x + 2^h) × [y, y + 2^h) — an upper bound of the score of every finer offset a coarse
// candidate covers. Cells outside the grid are 0. Pure; immutable once built.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace kestrel::slam {

struct GridLevel {
    int width = 0, height = 0;        // cells; level h is the base grid's size + 2^h − 1 each way
    int origin_x = 0, origin_y = 0;   // base cell index of this level's cell (0, 0)
    std::vector<std::uint8_t> cells;  // row-major

    std::uint8_t at(int x, int y) const {  // base cell indices
        const int i = x - origin_x, j = y - origin_y;
        if (i < 0 || j < 0 || i >= width || j >= height) return 0;
        return cells[static_cast<std::size_t>(j) * width + i];
    }
};

class SubmapGrid {
  public:
    // Throws std::invalid_argument for resolution ≤ 0 or blur < 0.
    SubmapGrid(const std::vector<Eigen::Vector2d>& points, double resolution, double blur);
    double resolution() const { return resolution_; }
    // The cell holding point p (submap frame).
    Eigen::Vector2i cellOf(const Eigen::Vector2d& p) const;
    const GridLevel& base() const { return levels_.front(); }
    // Level 0 is the base grid; levels 1..depth as above. Throws for depth < 0.
    std::vector<GridLevel> maxGrids(int depth) const;
    // Mean cell value / 255 of the points (submap frame).
    double score(const std::vector<Eigen::Vector2d>& points) const;

  private:
    double resolution_;
    Eigen::Vector2d min_;  // submap-frame corner of cell (0, 0) before the level's origin
    std::vector<GridLevel> levels_;
};

}  // namespace kestrel::slam
