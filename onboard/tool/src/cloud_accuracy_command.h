// `kestrel-tool cloud-accuracy CLOUD --scenario S [--beyond M] [--distances OUT] [--json]`: how
// far every point of a cloud (PLY, PCD or XYZ, kestrel/cloud/cloud_io.h) lies from the scenario's
// true surfaces (sim::ShapeWorld::distanceToSurface: every shape, meshes included; a solid's
// boundary, so a point inside a wall counts its depth). Prints the point count, mean, median and
// p95 (kestrel/protocol/percentile.h: nearest rank), the largest distance and the share of points
// beyond M (default 0.05 m) — or, with --json, one object on one line. The cloud must be in the
// scenario's world frame. postprocess writes the flight's SLAM map frame, whose origin is the
// take-off pose: the world frame for a scenario whose take-off mark is the origin with yaw 0 (every
// built-in one). Built when `kestrel::cloud` is.
// Exit 0 when measured, 1 when the cloud or the scenario cannot be read (or OUT written), 2 on
// bad usage.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <string>
#include <vector>

#include "kestrel/cloud/cloud_io.h"
#include "kestrel/sim/shape_world.h"

namespace kestrel::tool {

// The figures of one cloud against one world. Distances in m; a figure that could not be
// measured (no points, a world without geometry) is NaN, null in the JSON.
struct CloudAccuracy {
    std::size_t points = 0;
    double mean_m = 0, median_m = 0, p95_m = 0, max_m = 0;
    double beyond_m = 0.05;          // the threshold the share is counted at
    double beyond_share = 0;         // fraction in [0, 1] of the points farther than beyond_m
    std::vector<double> distance_m;  // per point, in the cloud's order
};

// Pure: every point's exact distance to `world`'s surfaces and the figures over them.
CloudAccuracy measureCloudAccuracy(const sim::ShapeWorld& world, const cloud::Points& points,
                                   double beyond_m = 0.05);

int runCloudAccuracy(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
std::string cloudAccuracyUsage();  // generated from its options (command_line.h)

}  // namespace kestrel::tool
