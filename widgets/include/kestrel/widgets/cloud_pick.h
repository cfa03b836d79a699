// Picking and measuring in a point cloud: which stored point a click means (the point nearest the
// click's ray, front-most among those close enough), and the distance between two picks.
// Pure (no GL), any thread; O(n) over the points per pick, which is ~10 ms for 5·10⁶ points — a
// click, not a per-frame cost.
//
// Units: metres, world frame. Points are packed x, y, z floats (the layout CloudView stores).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <optional>

#include "kestrel/widgets/cloud_camera.h"

namespace kestrel::widgets {

// How far from the ray a point may lie and still be picked: absolute_m + per_depth · depth
// (a cylinder for parallel views, a cone for perspective ones).
struct PickTolerance {
    double absolute_m = 0;
    double per_depth = 0;
};

// The tolerance that corresponds to `radius_px` pixels around the cursor.
PickTolerance pixelTolerance(const CameraPose& pose, int viewport_height, double radius_px);

struct PickResult {
    std::size_t index = 0;  // into the points given
    Eigen::Vector3d point;  // the stored point itself (not the ray's closest approach)
    double depth = 0;       // m along the ray from its origin
    double off_ray_m = 0;   // perpendicular distance from the ray
};

// Among `count` points (xyz packed, 3·count floats) lying in front of the ray's origin and
// within `tol` of the ray, the one with the smallest depth; ties within one tolerance band are
// resolved by the smaller off-ray distance, so a click on a dense surface gets the point under the
// cursor rather than one at the rim of the cone. nullopt when none qualifies.
std::optional<PickResult> pickAlongRay(const Ray& ray, const float* xyz, std::size_t count,
                                       const PickTolerance& tol);

// Distance between two picked points and its components (for the measure readout).
struct Measurement {
    Eigen::Vector3d a, b;
    double distance_m = 0;    // |b - a|
    double horizontal_m = 0;  // in the x-y plane
    double vertical_m = 0;    // b.z - a.z
};
Measurement measure(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

}  // namespace kestrel::widgets
