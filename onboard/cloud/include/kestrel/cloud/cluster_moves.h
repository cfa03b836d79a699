// Moved objects among the change clusters of a comparison (cloud_diff.h): an object that moved
// between two inspections leaves a disappeared cluster where it was and an appeared cluster where
// it is. Such a pair is recognised by its shape: the two clusters' bounds agree in height, and in
// their two horizontal extents taken in either order (so an object turned by 0°, 90°, 180° or
// 270° matches; one turned by another angle changes its axis-aligned bounds and may not), each
// within max(2·threshold, size_tolerance · extent), and their point counts agree within a factor
// of 2. Among the candidates the most alike pairs are taken first, nearest first on a tie; a
// cluster belongs to one pair at most. A disappeared cluster with no partner was removed, an
// appeared one with no partner is new. This is a reading of the geometry, not object tracking:
// two identical crates swapped pair up either way.
// Units: metres, A's frame. Pure, any thread.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace kestrel::cloud {

struct ChangeCluster;

struct ClusterMove {
    std::size_t from = 0;  // index of the disappeared cluster (where the object was)
    std::size_t to = 0;    // index of the appeared cluster (where it is)
    Eigen::Vector3d shift = Eigen::Vector3d::Zero();  // centroid to centroid, m
};

// Pairs sorted by `from`.
std::vector<ClusterMove> findMoves(const std::vector<ChangeCluster>& clusters, double threshold_m,
                                   double size_tolerance = 0.15);

}  // namespace kestrel::cloud
