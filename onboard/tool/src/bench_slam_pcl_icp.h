// The off-the-shelf baseline of bench-slam: PCL's pcl::IterativeClosestPoint set up as a PCL user
// would (PCL's registration tutorials: downsample, keep the target's kd-tree, stop on a small
// increment), behind the SlamEngine interface (kestrel/slam/slam.h) so that it runs over the
// same recorded flight as the other modes. Per scan:
//   1. project the full scan with roll, pitch and heading from the orientation sensor and the
//      height input (like thesis: ICP does not own the heading, but its 6-DoF result may turn it),
//      then pcl::VoxelGrid with kestrel's scan_voxel leaf (0.05 m: the same decimation as the
//      kestrel mode);
//   2. initial guess: last pose + the last motion (constant velocity);
//   3. pcl::IterativeClosestPoint<PointXYZ> (SVD point-to-point) against the map: max
//      correspondence distance 0.5 m, at most 30 iterations, converged when an iteration moves
//      less than 1 mm (transformation epsilon 1e-6 m²) or the mean squared error changes by less
//      than 1e-6 m²; x, y and yaw are taken from the result (z stays the height input);
//   4. insertion by the thesis's rule (0.5 m lateral or 0.2 m height since the last insertion):
//      append the aligned scan, VoxelGrid the map with the same leaf, build the target's kd-tree
//      once and keep it until the next insertion (its cost counts as insertion, not per scan).
// Lives in its own library (kestrel_tool_pcl) so that PCL stays out of the rest of kestrel-tool.
#pragma once

#include <memory>

#include "kestrel/slam/slam.h"

namespace kestrel::tool {

std::unique_ptr<slam::SlamEngine> makePclIcpSlam(const slam::SlamConfig& config);

}  // namespace kestrel::tool
