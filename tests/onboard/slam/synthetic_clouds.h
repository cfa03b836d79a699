// Synthetic 3D point clouds for the SLAM tests: rooms and corridors sampled densely (as a map
// would be), and the same cloud seen from another pose (as the next scan would be).
#pragma once

#include "kestrel/slam/slam.h"

namespace kestrel::slam::test {

// Vertical walls of an axis-aligned box room (x in [-a, a], y in [-b, b]) between z0 and z1,
// sampled every `step` m, plus a few pillars so the room is not symmetric.
PointCloud boxRoom(double a, double b, double z0, double z1, double step);
// Two parallel walls y = ±w, x in [-length/2, length/2].
PointCloud corridor(double length, double w, double z0, double z1, double step);
// The same corridor closed by end walls x = ±length/2 (x observable), walls y from -w to w.
PointCloud closedCorridor(double length, double w, double z0, double z1, double step);
// A round room with conical (tiered) walls: radius r(z) = r0 + slope·z.
PointCloud auditorium(double r0, double slope, double z0, double z1, double step);
// A corridor whose only cross-surface is a shallow ramp (10°) rising along +x.
PointCloud rampCorridor(double length, double w, double step);
// Like rampCorridor (walls from z = -1 to 5), with a ramp `slope_deg` steep rising along +x.
PointCloud steepRampCorridor(double length, double w, double slope_deg, double step);
// World points as seen in the body frame of a vehicle at (x, y, z, yaw), level.
PointCloud seenFrom(const PointCloud& world, double x, double y, double z, double yaw);

}  // namespace kestrel::slam::test
