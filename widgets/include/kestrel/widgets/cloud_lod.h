// Level of detail for the cloud view (issue 8 §1: interactive with 5·10⁶ points).
//
// Drawing order. Each chunk of the cloud (CloudView stores its points in chunks of at most
// kLodChunkPoints, uploaded once each) draws its points in *class order*: point i of the chunk
// belongs to class c(i) = i mod kLodClasses, and the classes follow each other in bit-reversed
// order (0, 128, 64, 192, 32, …). The first m classes of that order hold the points whose
// residue is one of m residues spread evenly over 0…255, so *every prefix ending on a class
// boundary is a uniform subsample of the chunk* — drawing fewer points is drawing a shorter prefix
// of the same, already uploaded index buffer: no re-upload, no second copy, any of 256 levels.
//
// Budget. FrameBudget picks how many points the moving camera may draw so that a frame takes
// about target_frame_ms: after each frame it scales the budget by (target / measured)^gain,
// limited per frame to ÷max_step_down and ×max_step_up (down fast: a slow frame is what the user
// feels; up gently: a lucky fast frame must not buy a slow one) and to [min_points, max_points].
// When even a nearly empty frame is slower than the target (the fixed cost of the frame — clearing,
// eye-dome lighting, the blit, the window system — exceeds it), the budget falls to min_points: as
// responsive as the machine allows; nothing can reach the target then.
//
// Pure (no Qt, no GL, no clock: the caller measures frame times), any thread.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace kestrel::widgets {

inline constexpr std::size_t kLodClasses = 256;                       // levels of detail per chunk
inline constexpr std::size_t kLodChunkPoints = std::size_t{1} << 18;  // 262 144 points

// Bit reversal of the 8-bit class position: the residue drawn at position `pos` (0…255).
std::uint32_t lodClassResidue(std::uint32_t pos);

// The drawing order of a chunk of `count` points (indices 0…count-1, a permutation) and where
// each class ends in it: ends[m] = number of indices in the first m classes (ends[0] = 0,
// ends[kLodClasses] = count).
struct LodOrder {
    std::vector<std::uint32_t> order;
    std::array<std::uint32_t, kLodClasses + 1> ends{};
};
LodOrder lodOrder(std::uint32_t count);

// Indices drawn of a chunk of `count` points when its first `classes` classes are drawn
// (classes clamped to [0, kLodClasses]); equals lodOrder(count).ends[classes], in O(classes).
std::size_t lodPrefixLength(std::size_t count, std::size_t classes);

// The most classes (1…kLodClasses) whose prefixes, summed over chunks of the given sizes, stay
// within `budget` points; 1 when even one class exceeds it (the coarsest level is always drawn),
// kLodClasses when everything fits.
std::size_t lodClassesWithin(const std::vector<std::size_t>& chunk_sizes, std::size_t budget);

struct FrameBudgetConfig {
    double target_frame_ms = 1000.0 / 30;  // the interactive frame rate asked for: 30 frames/s
    std::size_t initial_points = 250'000;
    std::size_t min_points = 20'000;  // never fewer while moving: the scene stays recognisable
    std::size_t max_points = std::size_t{1} << 31;
    double gain = 0.5;  // 0…1: fraction of the measured error corrected per frame (damps noise)
    double max_step_down = 8.0;  // at most ÷8 per frame
    double max_step_up = 1.5;    // at most ×1.5 per frame
};

class FrameBudget {
  public:
    explicit FrameBudget(const FrameBudgetConfig& config = {});
    const FrameBudgetConfig& config() const { return config_; }
    std::size_t budget() const { return budget_; }
    // One interactive frame took frame_ms (ignored unless finite and > 0). drawn_points: what it
    // drew; when fewer than the budget (the cloud is smaller), the budget is not raised further.
    void frameDrawn(std::size_t drawn_points, double frame_ms);
    void reset();  // back to initial_points

  private:
    FrameBudgetConfig config_;
    std::size_t budget_;
};

}  // namespace kestrel::widgets
