// Floor memory: the floor levels the height estimator has settled on, as a one-dimensional
// graph of levels joined by the steps measured between them (HeightEstimator, step 5).
//
// Every edge the sonar crosses is absorbed into the floor offset with the error of the
// baro-inertial reference over the crossing (height_estimator.h, step 1): with a vibrating
// accelerometer, a drifting barometer and the SRF02's wide cone (which turns a ledge's side into
// a ramp 1.4 m long at 3 m) that is 0.05–0.3 m per crossing, and the errors add up edge after
// edge. The levels themselves do not move, so the floor memory treats them as a pose graph
// treats places:
//
//   node      a floor level (m, relative to the take-off floor); node 0 IS the take-off floor,
//             fixed at 0 (the world's z = 0 is defined on it)
//   edge      a step measured by a crossing from one settled level to the next: the change of
//             the floor offset, with variance step_sigma² + drift_rate · (crossing's duration)
//             (the reference's error grows like a random walk while the sonar is on an edge)
//   closure   a settled level close to a known level other than the one left is that level
//             (the nearest): the edge joins them, and the levels are re-estimated by weighted
//             least squares over every edge. Close: within gate_sigmas standard deviations of
//             the step, at least `tolerance` and at most `max_tolerance` (a long crossing's
//             step is less certain, so its gate is wider)
//
// So a vehicle that comes back over the take-off floor has its floor at 0 again, whatever the
// edges on the way cost, and a ledge crossed twice is known from both crossings. Indoors a floor
// is one level wherever it is seen (a hall's floor on both sides of a ledge), so levels are
// matched by height alone; the price is that a real step smaller than `tolerance` next to a
// known level is taken for that level (bounded: the height is off by that step while over it),
// where missing a closure leaves the crossing's error on the whole floor for the rest of the
// flight.
//
//   place     where (x-y, the estimator's world frame) a level was seen settled under the
//             vehicle. The world does not move, so a floor settled within place_radius of a
//             level's place is the surface seen there before: its gate is 3σ of the step
//             capped at place_max_tolerance instead of max_tolerance. That matters after a long
//             stretch on the barometer alone (a chimney climbed beyond the sonar's range and
//             back down): the step measured at the relock is the baro's drift over minutes
//             (0.72 m after 170 s on the honest chimney climb, seed 4), beyond any height-only
//             gate, and the floor is the one the vehicle took off from at the same place.
//             Among the levels within their gates the nearest in height still wins.
//
// settle(offset, crossing, place) is called once per settled segment with the floor offset the
// estimator reached and, when the estimator knows it, where the vehicle is; it returns the level
// to use instead (the offset itself for a new level). seen(place) records a place of the level
// under the vehicle while nothing changes (the take-off floor has no settle of its own).
// Units: m, s. Pure, not thread-safe.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace kestrel::control {

struct FloorMemoryConfig {
    bool enabled = true;
    // A settled floor within gate_sigmas σ of its step (σ below), at least `tolerance` and at
    // most `max_tolerance` m, from a known level is that level.
    double tolerance = 0.25;      // m
    double max_tolerance = 0.40;  // m
    double gate_sigmas = 3.0;
    // m: a settled floor this close to the level left is no step at all (the same floor).
    double merge = 0.01;
    // m, 1σ: a step measured by a crossing of no duration (the sonar's 1 cm noise and
    // resolution, and the cone's last mixed returns).
    double step_sigma = 0.03;
    // m²/s: what each second of a crossing adds to a step's variance — the baro-inertial
    // reference's drift over the crossing (measured on the honest arena flights: 0.10 m RMS over
    // 5 s, i.e. 0.002 m²/s).
    double drift_rate = 0.002;
    std::size_t max_levels = 32;
    // m: the same place (the SRF02's 55° cone is 1 m across at 1 m: a place is the patch straight
    // below, well inside it).
    double place_radius = 0.5;
    // m: the widest gate at a known place (a step between two surfaces seen at one place, e.g.
    // a shelf over the floor beside a wall, is more than this; baro drift over minutes is less).
    double place_max_tolerance = 1.0;
    std::size_t max_places = 64;  // per level; the oldest makes room
};

std::optional<std::string> validate(const FloorMemoryConfig& c);

struct FloorSettle {
    double level = 0;    // m, the level to use for the floor offset
    bool known = false;  // a level known before (the one left included): the offset corrected
};

class FloorMemory {
  public:
    explicit FloorMemory(const FloorMemoryConfig& config = {});

    // The floor offset settled at `offset` (m) after a crossing of `crossing` s that began on the
    // level settled before (the take-off floor at first), at `place` (m, world x-y; none: the
    // estimator does not know where it is).
    FloorSettle settle(double offset, double crossing,
                       const std::optional<Eigen::Vector2d>& place = std::nullopt);
    // The level under the vehicle is seen at `place` (m, world x-y).
    void seen(const Eigen::Vector2d& place);
    // The level the vehicle is over now (m).
    double current() const { return levels_[current_].value; }
    std::size_t levels() const { return levels_.size(); }
    // Forget every level but the take-off floor, and stand on it.
    void clear();

  private:
    struct Level {
        double value = 0;            // m
        std::size_t last_visit = 0;  // settle counter
        std::vector<Eigen::Vector2d> places;
        std::size_t next_place = 0;  // the slot the next place takes once `places` is full
    };
    bool seenAt(const Level& level, const Eigen::Vector2d& place) const;
    void addPlace(Level& level, const Eigen::Vector2d& place) const;
    struct Step {
        std::size_t from, to;  // indices into levels_
        double step;           // m, level[to] − level[from] as measured
        double weight;         // 1/m², the inverse variance
    };
    void solve();
    void evict();

    FloorMemoryConfig config_;
    std::vector<Level> levels_;  // [0]: the take-off floor
    std::vector<Step> steps_;
    std::size_t current_ = 0;
    double segment_offset_ = 0;  // m, the floor offset the current segment was given
    std::size_t visits_ = 0;
};

}  // namespace kestrel::control
