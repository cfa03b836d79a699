// The voxel map's bounds: points per voxel, spacing, nearest-neighbour order, and memory that
// stays bounded when the vehicle travels far (voxels beyond the radius are dropped).
#include <gtest/gtest.h>

#include <cmath>

#include "kestrel/slam/kestrel_slam.h"
#include "kestrel/slam/voxel_map.h"
#include "synthetic_clouds.h"

namespace {

using namespace kestrel::slam;

TEST(VoxelMap, BoundsPointsPerVoxelAndSpacing) {
    VoxelMap map(0.5, 5, 0.0355);
    PointCloud pts;
    for (int i = 0; i < 100; ++i)
        pts.emplace_back(0.001f * i, 0.1f, 0.1f);  // 1 mm apart
    map.insert(pts);
    EXPECT_EQ(map.voxelCount(), 1u);
    EXPECT_EQ(map.pointCount(), 3u);  // 0, 0.036, 0.072: spacing limits before the cap
    PointCloud spread;
    for (int i = 0; i < 10; ++i)
        spread.emplace_back(0.05f * i, 0.3f, 0.3f);
    map.insert(spread);
    EXPECT_EQ(map.pointCount(), 5u);  // the cap
}

TEST(VoxelMap, NearestReturnsTheClosestFirstWithinTheRadius) {
    VoxelMap map(0.5, 20, 0.0);
    map.insert({{0, 0, 0}, {0.3f, 0, 0}, {0.1f, 0, 0}, {0.6f, 0, 0}, {2, 0, 0}});
    Eigen::Vector3f out[4];
    const int n = map.nearest({0.12f, 0, 0}, 0.5, 4, out);
    ASSERT_EQ(n, 4);
    EXPECT_FLOAT_EQ(out[0].x(), 0.1f);
    EXPECT_FLOAT_EQ(out[1].x(), 0.0f);
    EXPECT_FLOAT_EQ(out[2].x(), 0.3f);
    EXPECT_FLOAT_EQ(out[3].x(), 0.6f);
    EXPECT_EQ(map.nearest({0.12f, 0, 0}, 0.05, 4, out), 1);
}

TEST(VoxelMap, StaysBoundedWhenDrivingFar) {
    // A 500 m corridor with posts, driven with odometry: the map keeps only what is
    // within map_radius, so its size levels off instead of growing with the distance.
    SlamConfig config;
    config.kestrel.map_radius = 20;
    // Every decimated point registers (not the bounded-cost subsample): this test is about the
    // map's bounds, and in this nearly degenerate corridor only the thin posts fix x — measured,
    // the 0.2 m subsample drifts 0.59 m over the 500 m, the full scans well under 0.5 m.
    config.kestrel.max_register_points = 0;
    KestrelSlam slam(config);
    std::size_t peak = 0, at_100m = 0;
    for (int step = 0; step <= 500; ++step) {
        const double x = step;  // 1 m per scan, 500 m in all
        PointCloud world;
        for (double px = std::floor(x) - 15; px <= x + 15; px += 0.1)
            for (double z = -0.5; z <= 0.5; z += 0.5) {
                world.emplace_back(static_cast<float>(px), 2.0f, static_cast<float>(z));
                world.emplace_back(static_cast<float>(px), -2.0f, static_cast<float>(z));
            }
        // Posts every 1.7 m (not a multiple of the step) give the corridor x structure.
        for (double px = 1.7 * std::ceil((x - 15) / 1.7); px <= x + 15; px += 1.7)
            for (double y = -2.0; y <= -1.8; y += 0.05)
                for (double z = -0.5; z <= 0.5; z += 0.5)
                    world.emplace_back(static_cast<float>(px), static_cast<float>(y),
                                       static_cast<float>(z));
        ScanInput in;
        in.t = step;
        in.body_points = test::seenFrom(world, x, 0, 0, 0);
        in.odometry = Pose2D{x, 0, 0};
        const SlamFix fix = slam.process(in);
        // From 100 m on: before the vehicle is map_radius from the start the map is still
        // filling (its early transient peak, ~2800 points at 25 m, says nothing about bounds).
        if (step >= 100) peak = std::max(peak, fix.map_points);
        if (step == 100) at_100m = fix.map_points;
        if (step == 500) {
            EXPECT_NEAR(fix.x, 500.0, 0.5);
        }
    }
    EXPECT_GT(at_100m, 0u);
    EXPECT_LE(peak, at_100m * 13 / 10);  // the last 400 m added nothing lasting
    EXPECT_LE(
        slam.map().voxelCount() * static_cast<std::size_t>(config.kestrel.max_points_per_voxel),
        200000u);
}

}  // namespace
