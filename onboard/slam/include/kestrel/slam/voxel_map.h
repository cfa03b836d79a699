// The kestrel engine's map: a voxel hash map — an open-addressing hash table (linear probing,
// power-of-two size) from integer voxel keys to fixed-size point buckets in one flat pool.
//
// Bounds (why per-scan cost and memory do not grow with the map):
//   - a voxel keeps at most max_points points, none closer than min_spacing to another;
//   - removeFarFrom() drops every voxel whose centre is farther than a radius from the vehicle;
//   - a nearest-neighbour query visits only the voxels its search ball touches (at most 2 per
//     axis, since radius ≤ voxel size; 3 × 3 × 3 is the hard limit), so it costs at most
//     8·max_points distance tests plus ≤ 8 hash probes, whatever the map's size.
// So the map holds at most max_points × (voxels on surfaces within the radius) points. For the
// 125 m chimney (inner radius 7.5 m, 0.5 m voxels, 40 m radius, 20 points per voxel): the wall
// within ±40 m of the vehicle is 2π·7.5 m × 80 m ≈ 3770 m², ≈ 15 000 voxels of 0.25 m² face
// (a wall cuts up to ~2 voxels deep: ≤ 30 000), so ≤ 600 000 points ≈ 7 MB of floats plus the
// hash table, however long the flight — and the same above 40 m, where old voxels are dropped.
//
// Why not std::unordered_map: measured on the ACES log, its node-based lookups took 21 % and
// the 27-voxel search 50 % of the kestrel engine's time (perf).
//
// Per-voxel plane cache (optional, PlaneOptions::enabled): each voxel keeps the surface
// (surface_fit.h) fitted to all of its points. insert() refits exactly the voxels that gained a
// point, once per call, so a cached plane always equals a fit of the voxel's current points;
// nearestPlane() then costs ≤ 8 hash probes and dot products per query instead of a k-nearest
// search over ≤ 8 × max_points points and a fit (measured, README: 46 % + 17 % of the engine's
// time went there). Its cost is independent of how densely the voxels are filled.
//
// Units: metres, world frame. Not thread-safe. No allocation once the table and the pool have
// grown to the map's working size (slots of removed voxels are reused).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "kestrel/slam/projection.h"
#include "kestrel/slam/surface_fit.h"

namespace kestrel::slam {

// The per-voxel plane cache (see above). Off: insert() does no fitting.
struct VoxelPlaneOptions {
    bool enabled = false;
    int min_points = 5;     // a voxel with fewer points has no plane
    double max_rms = 0.05;  // m; points farther (RMS) from their plane: no plane (a corner)
};

class VoxelMap {
  public:
    using PlaneOptions = VoxelPlaneOptions;

    VoxelMap(double voxel_size, int max_points, double min_spacing, PlaneOptions planes = {});

    // Adds points (world frame) subject to the per-voxel bounds; with the plane cache on, then
    // refits the plane of every voxel that gained a point.
    void insert(const PointCloud& points);
    // Removes every voxel whose centre is farther than `radius` from `centre`.
    void removeFarFrom(const Eigen::Vector3d& centre, double radius);
    // Up to k (≤ 16) nearest stored points within `radius` (≤ voxel_size) of q, nearest first,
    // written to out[0..k); returns how many.
    int nearest(const Eigen::Vector3f& q, double radius, int k, Eigen::Vector3f* out) const;
    // Plane cache on: among the cached planes of the voxels the ball of `radius` (≤ voxel_size)
    // around q touches whose distance from q along their normal is ≤ radius, the one nearest to
    // q as a patch no larger than its voxel: residual² + (q's distance from the voxel's cube)².
    // Not the smallest residual alone: an infinite plane's extension passes near other surfaces
    // (a corner's other wall, the wall behind a cable), and taking whichever fits best biased
    // registration (onboard/slam/README.md). Not the nearest voxel's mean either: beside a
    // corner that gives a side wall's points to the end wall, and a corridor's x a constraint
    // it does not have. False when there is none (or the cache is off).
    bool nearestPlane(const Eigen::Vector3f& q, double radius, Surface& out) const;
    // Plane cache on: the cached plane of the voxel containing p (false: none).
    bool planeAt(const Eigen::Vector3f& p, Surface& out) const;

    std::size_t pointCount() const { return points_; }
    std::size_t voxelCount() const { return voxels_; }
    double voxelSize() const { return size_; }
    // Heap bytes of the table and the point pool (capacity, not just what is used).
    std::size_t bytes() const;
    PointCloud points() const;
    void clear();

  private:
    struct Key {
        std::int32_t x, y, z;
        bool operator==(const Key&) const = default;
    };
    // A table entry: the key and the voxel's bucket (kEmpty: never used, kGone: removed).
    struct Entry {
        Key key;
        std::int32_t slot;
    };
    static constexpr std::int32_t kEmpty = -1;
    static constexpr std::int32_t kGone = -2;

    // keyOf(), hash() and find() are defined here so that the queries inline them (measured:
    // as calls they were a quarter of the plane-cache path's time).
    Key keyOf(const Eigen::Vector3f& p) const {
        return {static_cast<std::int32_t>(std::floor(p.x() * inv_size_)),
                static_cast<std::int32_t>(std::floor(p.y() * inv_size_)),
                static_cast<std::int32_t>(std::floor(p.z() * inv_size_))};
    }
    // The voxels a ball of radius r around q touches, at most one step from q's voxel per axis
    // (the queries' search box, inclusive bounds).
    std::pair<Key, Key> ballBox(const Eigen::Vector3f& q, float r) const {
        const Key c = keyOf(q);
        const Key lo = keyOf(q - Eigen::Vector3f::Constant(r));
        const Key hi = keyOf(q + Eigen::Vector3f::Constant(r));
        const auto clampAxis = [](std::int32_t a, std::int32_t centre, std::int32_t b) {
            return std::pair{std::max(a, centre - 1), std::min(b, centre + 1)};
        };
        const auto [x0, x1] = clampAxis(lo.x, c.x, hi.x);
        const auto [y0, y1] = clampAxis(lo.y, c.y, hi.y);
        const auto [z0, z1] = clampAxis(lo.z, c.z, hi.z);
        return {Key{x0, y0, z0}, Key{x1, y1, z1}};
    }
    static std::size_t hash(const Key& k) {
        // Large odd multipliers, mixed down: neighbouring keys spread over the table.
        std::uint64_t h =
            static_cast<std::uint64_t>(static_cast<std::uint32_t>(k.x)) * 0x9E3779B185EBCA87ull ^
            static_cast<std::uint64_t>(static_cast<std::uint32_t>(k.y)) * 0xC2B2AE3D27D4EB4Full ^
            static_cast<std::uint64_t>(static_cast<std::uint32_t>(k.z)) * 0x165667B19E3779F9ull;
        return static_cast<std::size_t>(h ^ (h >> 29));
    }
    // The bucket of `k`, or -1.
    std::int32_t find(const Key& k) const {
        const std::size_t mask = table_.size() - 1;
        for (std::size_t i = hash(k) & mask;; i = (i + 1) & mask) {
            const Entry& e = table_[i];
            if (e.slot == kEmpty) return -1;
            if (e.slot >= 0 && e.key == k) return e.slot;
        }
    }
    // The bucket of `k`, created when missing.
    std::int32_t findOrCreate(const Key& k);
    void rehash(std::size_t capacity);
    void refitPlane(std::int32_t slot);

    double size_;
    float inv_size_;
    int max_points_;
    float min_spacing2_;
    std::size_t points_ = 0;
    std::size_t voxels_ = 0;
    std::size_t used_entries_ = 0;       // live + removed entries (probe chains)
    std::vector<Entry> table_;           // size: a power of two
    std::vector<Eigen::Vector3f> pool_;  // slot s holds pool_[s·max_points, +count_[s])
    std::vector<std::uint16_t> count_;   // points per slot
    std::vector<Key> slot_key_;          // the key of each slot (for removal and points())
    std::vector<std::int32_t> free_slots_;
    PlaneOptions plane_options_;
    std::vector<Surface> plane_;             // per slot: the cached plane (plane cache on)
    std::vector<std::uint8_t> plane_state_;  // per slot: 0 none, 1 valid, 2 awaiting a refit
    std::vector<std::int32_t> dirty_;        // slots that gained a point in this insert()
};

}  // namespace kestrel::slam
