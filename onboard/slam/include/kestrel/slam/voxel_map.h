// The kestrel engine's map: a voxel hash map (std::unordered_map from integer voxel keys to small
// point buckets).
//
// Bounds (why per-scan cost and memory do not grow with the map):
//   - a voxel keeps at most max_points points, none closer than min_spacing to another;
//   - removeFarFrom() drops every voxel whose centre is farther than a radius from the vehicle;
//   - a nearest-neighbour query looks at the 3×3×3 voxels around the query only, so it costs at
//     most 27·max_points distance tests, whatever the map's size.
// So the map holds at most max_points × (voxels on surfaces within the radius) points. For the
// 125 m chimney (inner radius 7.5 m, 0.5 m voxels, 40 m radius, 20 points per voxel): the wall
// within ±40 m of the vehicle is 2π·7.5 m × 80 m ≈ 3770 m², ≈ 15 000 voxels of 0.25 m² face
// (a wall cuts up to ~2 voxels deep: ≤ 30 000), so ≤ 600 000 points ≈ 7 MB of floats plus the
// hash table, however long the flight — and the same above 40 m, where old voxels are dropped.
//
// Units: metres, world frame. Not thread-safe.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "kestrel/slam/projection.h"

namespace kestrel::slam {

class VoxelMap {
  public:
    VoxelMap(double voxel_size, int max_points, double min_spacing);

    // Adds points (world frame) subject to the per-voxel bounds.
    void insert(const PointCloud& points);
    // Removes every voxel whose centre is farther than `radius` from `centre`.
    void removeFarFrom(const Eigen::Vector3d& centre, double radius);
    // Up to k nearest stored points within `radius` (≤ voxel_size) of q, nearest first, written
    // to out[0..k); returns how many.
    int nearest(const Eigen::Vector3f& q, double radius, int k, Eigen::Vector3f* out) const;

    std::size_t pointCount() const { return points_; }
    std::size_t voxelCount() const { return voxels_.size(); }
    double voxelSize() const { return size_; }
    PointCloud points() const;
    void clear();

  private:
    struct Key {
        std::int32_t x, y, z;
        bool operator==(const Key&) const = default;
    };
    struct KeyHash {
        std::size_t operator()(const Key& k) const {
            return (static_cast<std::size_t>(k.x) * 73856093u) ^
                   (static_cast<std::size_t>(k.y) * 19349669u) ^
                   (static_cast<std::size_t>(k.z) * 83492791u);
        }
    };
    Key keyOf(const Eigen::Vector3f& p) const;

    double size_;
    double inv_size_;
    int max_points_;
    float min_spacing2_;
    std::size_t points_ = 0;
    std::unordered_map<Key, std::vector<Eigen::Vector3f>, KeyHash> voxels_;
};

}  // namespace kestrel::slam
