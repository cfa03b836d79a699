// What one flight saw and where its LiDAR looked through free space (issue 23 §3): a sparse voxel
// grid filled by casting every recorded beam from the LiDAR's origin to its return. Each voxel
// counts the beams that crossed it as free space and the returns that ended in it. A comparison
// of two inspections (cloud_diff.h) asks the other flight's map about each candidate change:
//   - Free:     at least `min_free_passes` beams of that flight crossed the point's voxel and none
//               of its returns ended there: the other flight looked through empty space where this
//               flight has a surface — a real change;
//   - Occupied: the other flight has a return in the point's voxel or a neighbouring one
//               (`surface_margin_voxels`): the same surface, seen a little apart (noise,
//               alignment, an edge of what it saw) — not a change;
//   - Unknown:  neither: the other flight never looked there (occluded, out of its coverage) —
//               "not observed", never a change.
// A beam counts free only the voxels it has wholly left `end_margin_m` before its return (measured
// along the beam), so a return's own surface, its range noise and the voxel quantisation do not
// make the voxels at that surface look free; a surface farther than about end_margin_m + one voxel
// behind a point is what frees it. Beams that graze a surface still cross the voxels of its
// surface layer far from their own return: where the other flight saw that surface nearby, the
// neighbourhood test (Occupied) keeps such a point from being a change. Beams without a return
// (NaN, out of range) are not used: a missing echo says nothing sure about how far the space was
// empty. This is Kestrel's own structure, not OctoMap: counts instead of log-odds, so that "free
// after several passes" is a plain threshold, and no dependency for ~100 lines. Units: metres;
// every sweep is given in the frame the map is built in (a transform places it). Not thread-safe to
// insert; const queries from any thread once built.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

#include "kestrel/cloud/cloud_io.h"

namespace kestrel::cloud {

// One LiDAR sweep: where the sensor was and the returns it measured, in one frame (m).
struct Sweep {
    Eigen::Vector3f origin = Eigen::Vector3f::Zero();
    Points returns;
};
using Sweeps = std::vector<Sweep>;

struct VisibilityConfig {
    double voxel_m = 0.10;       // edge of a voxel, m
    int min_free_passes = 3;     // a voxel is free space once this many beams crossed it
    double end_margin_m = 0.15;  // m before its return along a beam where it stops counting free
    int beam_stride = 1;         // every n-th return of a sweep is cast (1 = all)
    // A return within this many voxels (each axis) of a point: the point is on that surface.
    int surface_margin_voxels = 1;
    double max_range_m = 30;  // longer beams are not cast (as the SLAM projection drops them)
};

enum class Visibility { Free, Occupied, Unknown };
const char* toString(Visibility v);

class VisibilityMap {
  public:
    explicit VisibilityMap(const VisibilityConfig& config = {});

    // Casts every `beam_stride`-th return of the sweep, each point (and the origin) first moved by
    // `to_map` (e.g. the B→A alignment of a comparison).
    void insert(const Sweep& sweep, const Eigen::Matrix4d& to_map = Eigen::Matrix4d::Identity());

    Visibility classify(const Eigen::Vector3f& p) const;
    int freePasses(const Eigen::Vector3f& p) const;
    int returns(const Eigen::Vector3f& p) const;  // in p's voxel
    // Returns in the voxels within surface_margin_voxels of p's (each axis).
    int returnsNear(const Eigen::Vector3f& p) const;

    std::size_t beamsCast() const { return beams_; }
    std::size_t voxelsTouched() const;  // voxels with any count

  private:
    struct Cell {
        std::uint16_t free = 0, hits = 0;  // saturating
    };
    static constexpr int kBlockBits = 3;  // 8³ voxels per block: dense inside, sparse outside
    static constexpr int kBlock = 1 << kBlockBits;
    using Block = std::array<Cell, kBlock * kBlock * kBlock>;

    Cell* cell(const Eigen::Vector3i& v);
    const Cell* cell(const Eigen::Vector3i& v) const;
    Eigen::Vector3i voxelOf(const Eigen::Vector3f& p) const;
    void castBeam(const Eigen::Vector3f& origin, const Eigen::Vector3f& end);

    VisibilityConfig config_;
    std::unordered_map<std::uint64_t, std::unique_ptr<Block>> blocks_;
    std::size_t beams_ = 0;
    // The block of the last lookup: successive voxels of a beam are mostly in one block.
    std::uint64_t last_key_ = ~std::uint64_t{0};
    Block* last_block_ = nullptr;
};

}  // namespace kestrel::cloud
