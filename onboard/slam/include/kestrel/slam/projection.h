// Scan projection: a 2D LiDAR sweep + the vehicle's attitude and position → 3D points.
//
// Frames (kestrel/sensors/samples.h): world x forward at take-off, y left, z up. Body x forward,
// y left, z up. Attitude is Z-Y-X Euler (kestrel/sensors/frames.h): R = Rz(yaw)·Ry(pitch)·Rx(roll)
// maps body vectors to the world; positive roll lowers the right (−y) side, positive pitch lowers
// the nose, positive yaw turns anticlockwise seen from above.
//
// Beam i leaves the sensor at body position `mount_offset` along body direction
// (cos b, sin b, 0), b = first_bearing + i·bearing_step + mount_yaw. So a return at range r is the
// body point  p_b = mount_offset + r·(cos b, sin b, 0)  and the world point
// p_w = position + R(roll, pitch, yaw)·p_b.
//
// "Levelled" points are p_l = Ry(pitch)·Rx(roll)·p_b: body points with the tilt removed but not
// the heading. The SLAM engines take levelled points so that they can apply their own yaw and
// translation: p_w = Rz(yaw)·p_l + position.
//
// Units: metres and radians. Pure functions, thread-safe.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "kestrel/sensors/frames.h"
#include "kestrel/sensors/samples.h"

namespace kestrel::slam {

struct ProjectionConfig {
    Eigen::Vector3d mount_offset = Eigen::Vector3d::Zero();  // m, sensor origin in the body frame
    double mount_yaw = 0;                                    // rad, added to every bearing
    double min_range = 0.1;  // m; shorter returns are dropped (the vehicle's own frame)
    double max_range = 30;   // m; longer returns are dropped (no return / unreliable)
    // rad; a return whose segments to both neighbouring beams' points lie within this angle of
    // its own line of sight is a veiling point and dropped (0: keep all). See dropVeilingReturns.
    double veil_angle = 0;
};

using PointCloud = std::vector<Eigen::Vector3f>;

// Veiling points (laser_filters' ScanShadowsFilter, with both sides required): where a beam's
// footprint straddles a depth edge the echoes of the near and the far surface merge into a range
// between them, a point floating in free space (a mixed pixel). Seen from the sensor it lies on a
// line nearly along its own beam with its neighbours: the segment from return i to the return of
// beam i±1 makes an angle α with beam i's line of sight, tan α = r_j·sin Δθ / |r_i − r_j·cos Δθ|.
// Return i is unsupported on a side when α < veil_angle there or that beam has no valid return.
// Unsupported on both sides, it is dropped unless it is nearer or farther than both of its two
// valid neighbours (a wire or a pole in front of the background, a gap seen through; a merged
// echo always lies between its neighbours in depth, and so does a surface seen near grazing).
// With a neighbour missing it is dropped (a lone echo with its neighbours lost can be a merged
// echo floating off a surface: one 17 m away, 0.9 m off a tank, stopped the vehicle beside the
// tank). So a surface's
// edge point (its other side lies on the surface) is kept, a surface seen within veil_angle of
// grazing is dropped. Returns the kept flag per beam; an invalid return (non-finite, outside
// [min_range, max_range]) is never kept.
std::vector<bool> dropVeilingReturns(const sensors::LidarScan& scan,
                                     const ProjectionConfig& config);

// Body-frame points of the scan's valid returns (finite, min_range <= r <= max_range) that are
// not veiling points (veil_angle > 0), in beam order. Every `step`-th beam is used (step >= 1;
// 1 = all); veiling is judged against the adjacent beams, whatever the step.
PointCloud scanToBody(const sensors::LidarScan& scan, const ProjectionConfig& config, int step = 1);

using frames::bodyToWorld;

// Body points → levelled points (tilt removed, heading kept; see above).
PointCloud levelPoints(const PointCloud& body, double roll, double pitch);

// Body points → world points for a vehicle at `position` with attitude (roll, pitch, yaw).
PointCloud bodyToWorldPoints(const PointCloud& body, double roll, double pitch, double yaw,
                             const Eigen::Vector3d& position);

// The whole chain: scan + attitude + position → world points.
PointCloud projectScan(const sensors::LidarScan& scan, const ProjectionConfig& config, double roll,
                       double pitch, double yaw, const Eigen::Vector3d& position);

}  // namespace kestrel::slam
