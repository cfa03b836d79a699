// The local surface a set of map points describes, as the kestrel engine's point-to-plane ICP
// uses it: a unit normal n and a point on the surface (the points' mean), so that a scan point q
// has the signed residual n·(q − mean).
//
// Two users, one rule (so that both give the same kind of correspondence):
//   - the k-nearest-neighbour path (KestrelSlam::fitSurfaces, kestrel_slam_register.cpp): the few
//     map points nearest to q;
//   - the voxel map's per-voxel plane cache (voxel_map.h): every point of one voxel.
//
// Units: metres, world frame (the map's z-scaled space, see KestrelConfig::vertical_scale).
// Pure functions; thread-safe.
#pragma once

#include <Eigen/Core>
#include <limits>

namespace kestrel::slam {

struct Surface {
    Eigen::Vector3d n = Eigen::Vector3d::Zero();  // unit normal, horizontal part ≥ 0.2
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
};

// The line (points all at one height: 2D scans) or plane through points[0..count); false when
// they do not constrain the horizontal position — fewer than 3, a nearly horizontal surface, a
// near-vertical line — or when their RMS distance from the plane exceeds max_rms (m; a voxel
// that holds a corner or clutter rather than one surface).
//   - one height (z variance < 1e-6 m²): the vertical plane through the x-y line;
//   - a line in 3D (middle eigenvalue < 0.05 × largest; one scan layer with a little tilt): the
//     vertical plane through that line, since the smallest eigenvector may point anywhere around
//     it;
//   - otherwise the plane of the smallest eigenvector.
bool fitSurface(const Eigen::Vector3f* points, int count, Surface& out,
                double max_rms = std::numeric_limits<double>::infinity());

}  // namespace kestrel::slam
