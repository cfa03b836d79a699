// The SLAM map points in the vehicle's column, for the vertical guard (seed's Figure 7.22) and
// PieEye's blind sector: VehicleStack hands them to FlightStack::setObstaclePoints, which stops a
// climb or descent into them and fills the slices the LiDAR cannot see. Pure.
// Frames: `map` in the current SLAM map's frame; `map_to_world` ties that frame to the world
// (identity until SLAM starts a new map, see vehicle_stack.h); `at` and the result in the world
// frame; metres.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "kestrel/slam/pose2d.h"
#include "kestrel/slam/projection.h"

namespace kestrel::daemon {

// The points within `radius` horizontally of `at` (any height), in the world frame.
std::vector<Eigen::Vector3d> columnPoints(const slam::PointCloud& map,
                                          const slam::Pose2D& map_to_world,
                                          const Eigen::Vector3d& at, double radius);

}  // namespace kestrel::daemon
