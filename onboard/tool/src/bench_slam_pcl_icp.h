// The off-the-shelf baseline of bench-slam: PCL's pcl::IterativeClosestPoint used as a user would
// pick it up, behind the SlamEngine interface (kestrel/slam/slam.h) so that it runs over the same
// recorded flight as the other modes. Per scan:
//   1. project the full scan with roll, pitch and heading from the orientation sensor and the
//      height input (like thesis: ICP does not own the heading, but its 6-DoF result may turn it);
//   2. initial guess: last pose + the last motion (constant velocity);
//   3. pcl::IterativeClosestPoint<PointXYZ> (SVD point-to-point, its kd-tree on the target),
//      max correspondence distance 0.5 m, 30 iterations, transformation epsilon 1e-8, against the
//      accumulated map; x, y and yaw are taken from the result (z stays the height input);
//   4. insertion by the thesis's rule (0.5 m lateral or 0.2 m height since the last insertion):
//      append the aligned scan and hand the grown cloud to ICP again (PCL rebuilds the kd-tree).
// Lives in its own library (kestrel_tool_pcl) so that PCL stays out of the rest of kestrel-tool.
#pragma once

#include <memory>

#include "kestrel/slam/slam.h"

namespace kestrel::tool {

std::unique_ptr<slam::SlamEngine> makePclIcpSlam(const slam::SlamConfig& config);

}  // namespace kestrel::tool
