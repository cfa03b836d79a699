// Floor memory: the floor levels the height estimator has seen, and where (HeightEstimator).
//
// Every edge the sonar crosses is absorbed into the floor offset with the error of the
// baro-inertial reference over the crossing (height_estimator.h, step 1): with a vibrating
// accelerometer and the SRF02's wide cone that is 0.1–0.25 m per edge, and the errors add up
// edge after edge, flight after flight over the same boxes. The floor below a place does not
// change between visits, so a level seen before where the vehicle is now is a better answer
// than the one just measured: like a loop closure, but for the floor.
//
//   observe(level, xy)  while the floor offset is settled: the floor below xy is at `level`
//   match(level, xy)    the OLDEST known level within `tolerance` of `level` that was seen
//                       within `radius` of xy, if any (possibly `level` itself). Oldest:
//                       the take-off floor is exact by definition, and every later level was
//                       measured across more edges than the one it was first seen from.
//
// Levels are kept as thinned sets of x-y points (`spacing` apart) so that memory stays bounded
// (max_levels × max_points_per_level); a full level keeps matching on the points it has, and a
// new level beyond max_levels replaces the one least recently observed.
// Units: m, world frame x-y (the estimator's). Pure, not thread-safe.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace kestrel::control {

struct FloorMemoryConfig {
    bool enabled = true;
    // m: one observation point per this spacing.
    double spacing = 0.5;
    // m: a level counts as seen here if one of its points is this close. The SRF02's footprint
    // radius at 3 m with its 55° cone is 1.56 m; the place the floor was measured is anywhere
    // under it.
    double radius = 1.5;
    // m: a measured level this close to a known one is taken for it. Below the step threshold
    // (0.30 m): a real step smaller than this beside a known level is taken for that level.
    double tolerance = 0.25;
    // m: an observed level this close to a stored one adds to it instead of starting another.
    double merge = 0.01;
    std::size_t max_levels = 32;
    std::size_t max_points_per_level = 1024;
};

std::optional<std::string> validate(const FloorMemoryConfig& c);

class FloorMemory {
  public:
    explicit FloorMemory(const FloorMemoryConfig& config = {}) : config_(config) {}

    void observe(double level, const Eigen::Vector2d& xy);
    std::optional<double> match(double level, const Eigen::Vector2d& xy) const;
    void clear() { levels_.clear(); }
    std::size_t levels() const { return levels_.size(); }

  private:
    struct Level {
        double level = 0;
        std::vector<Eigen::Vector2d> points;
        std::size_t last_observed = 0;  // observation counter
        std::size_t created = 0;        // creation order: lower is older
    };
    FloorMemoryConfig config_;
    std::vector<Level> levels_;
    std::size_t observations_ = 0;
    std::size_t created_ = 0;
};

}  // namespace kestrel::control
