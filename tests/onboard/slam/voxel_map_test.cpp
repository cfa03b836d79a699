// The voxel map's bounds: points per voxel, spacing, nearest-neighbour order, and memory that
// stays bounded when the vehicle travels far (voxels beyond the radius are dropped).
#include <gtest/gtest.h>

#include <cmath>

#include "kestrel/slam/kestrel_slam.h"
#include "kestrel/slam/surface_fit.h"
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

// The per-voxel plane cache: after every insert(), the cached plane of each voxel must be what a
// fresh fit of that voxel's current points gives (the cache is refitted when a voxel gains a
// point, not left stale).
PointCloud voxelPoints(const VoxelMap& map, const Eigen::Vector3f& inside) {
    const float s = static_cast<float>(map.voxelSize());
    PointCloud out;
    for (const auto& p : map.points())
        if (((p / s).array().floor() == (inside / s).array().floor()).all()) out.push_back(p);
    return out;
}

VoxelPlaneOptions planesOn() {
    VoxelPlaneOptions o;
    o.enabled = true;
    return o;
}

TEST(VoxelMapPlanes, CacheEqualsAFreshFitAfterEveryInsertion) {
    VoxelMap map(0.5, 30, 0.0, planesOn());
    const Eigen::Vector3f probe(0.25f, 0.25f, 0.25f);
    Surface cached, fresh;
    EXPECT_FALSE(map.planeAt(probe, cached));  // nothing there yet
    // Batch 1: a wall x = 0.1 (normal ±x) at several heights.
    PointCloud wall;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 3; ++j)
            wall.emplace_back(0.1f, 0.05f + 0.1f * i, 0.1f + 0.1f * j);
    map.insert(wall);
    ASSERT_TRUE(map.planeAt(probe, cached));
    ASSERT_TRUE(fitSurface(voxelPoints(map, probe).data(), 12, fresh, 0.05));
    EXPECT_NEAR(std::abs(cached.n.x()), 1.0, 1e-9);
    EXPECT_EQ(cached.n, fresh.n);
    EXPECT_EQ(cached.mean, fresh.mean);
    // Batch 2: points that tilt the wall (x grows with y): the cached plane must follow.
    PointCloud tilt;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 3; ++j)
            tilt.emplace_back(0.1f + 0.02f * i, 0.05f + 0.1f * i, 0.15f + 0.1f * j);
    map.insert(tilt);
    const PointCloud now = voxelPoints(map, probe);
    ASSERT_EQ(now.size(), 24u);
    ASSERT_TRUE(map.planeAt(probe, cached));
    ASSERT_TRUE(fitSurface(now.data(), static_cast<int>(now.size()), fresh, 0.05));
    EXPECT_EQ(cached.n, fresh.n);
    EXPECT_EQ(cached.mean, fresh.mean);
    EXPECT_GT(std::abs(cached.n.y()), 1e-3);  // it did change
    // A batch whose points are all crowded out (spacing) or go to a full voxel changes nothing.
    VoxelMap full(0.5, 12, 0.0, planesOn());
    full.insert(wall);
    Surface before, after;
    ASSERT_TRUE(full.planeAt(probe, before));
    full.insert(tilt);
    ASSERT_TRUE(full.planeAt(probe, after));
    EXPECT_EQ(before.n, after.n);
}

TEST(VoxelMapPlanes, NearestPlaneGivesTheSameCorrespondenceAsRefittingTheVoxel) {
    // Two parallel walls in neighbouring voxels (x = 0.4 and x = 0.6); a query between them
    // gets the one nearer along the normal, with the plane a fresh fit of that voxel gives.
    VoxelMap map(0.5, 20, 0.0, planesOn());
    PointCloud pts;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 3; ++j) {
            pts.emplace_back(0.4f, 0.05f + 0.1f * i, 0.1f + 0.1f * j);
            pts.emplace_back(0.6f, 0.05f + 0.1f * i, 0.1f + 0.1f * j);
        }
    map.insert(pts);
    Surface got, fresh;
    ASSERT_TRUE(map.nearestPlane({0.47f, 0.2f, 0.2f}, 0.2, got));
    const PointCloud left = voxelPoints(map, {0.4f, 0.2f, 0.2f});
    ASSERT_TRUE(fitSurface(left.data(), static_cast<int>(left.size()), fresh, 0.05));
    EXPECT_EQ(got.mean, fresh.mean);
    EXPECT_NEAR(got.mean.x(), 0.4, 1e-6);
    ASSERT_TRUE(map.nearestPlane({0.56f, 0.2f, 0.2f}, 0.2, got));
    EXPECT_NEAR(got.mean.x(), 0.6, 1e-6);
    // Beyond the radius along the normal: no correspondence.
    EXPECT_FALSE(map.nearestPlane({0.47f, 0.2f, 0.2f}, 0.05, got));
    // Off: never a plane.
    VoxelMap off(0.5, 20, 0.0);
    off.insert(pts);
    EXPECT_FALSE(off.nearestPlane({0.47f, 0.2f, 0.2f}, 0.2, got));
}

TEST(VoxelMapPlanes, NearestPlaneIsTheNearestSurfaceNotTheBestFittingExtension) {
    // A wall x = 0.4 (voxel 0) and, in the next voxel, a wall y = 0.2 across it (x 0.6-0.95).
    // A query 3 cm off the first wall lies exactly on the second wall's plane extended: that
    // plane fits it better (residual 0) but its points are 0.35 m away. The correspondence is
    // the wall the query is on; taking the smallest residual pulls every scan point towards
    // whichever extension passes nearest, which biased the simulated flights' SLAM
    // (onboard/slam/README.md, step 5).
    VoxelMap map(0.5, 20, 0.0, planesOn());
    PointCloud pts;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 3; ++j) {
            pts.emplace_back(0.4f, 0.05f + 0.1f * i, 0.1f + 0.1f * j);
            pts.emplace_back(0.62f + 0.1f * i, 0.2f, 0.1f + 0.1f * j);
        }
    map.insert(pts);
    Surface across;
    ASSERT_TRUE(map.planeAt({0.7f, 0.2f, 0.2f}, across));
    ASSERT_NEAR(std::abs(across.n.y()), 1.0, 1e-6);  // the second wall has its plane
    Surface got;
    ASSERT_TRUE(map.nearestPlane({0.43f, 0.2f, 0.2f}, 0.2, got));
    EXPECT_NEAR(std::abs(got.n.x()), 1.0, 1e-6);
    EXPECT_NEAR(got.mean.x(), 0.4, 1e-6);
    // Beside the second wall (and more than the radius off the first), the second.
    ASSERT_TRUE(map.nearestPlane({0.7f, 0.22f, 0.2f}, 0.2, got));
    EXPECT_NEAR(std::abs(got.n.y()), 1.0, 1e-6);
}

TEST(VoxelMapPlanes, CornersAndSparseVoxelsHaveNoPlaneAndRemovedVoxelsForgetTheirs) {
    VoxelMap map(0.5, 40, 0.0, planesOn());
    // A corner: walls x = 0.1 and y = 0.1 in one voxel — no single plane fits (RMS > 5 cm).
    PointCloud corner;
    for (int i = 0; i < 5; ++i)
        for (int j = 0; j < 3; ++j) {
            corner.emplace_back(0.1f, 0.1f + 0.08f * i, 0.1f + 0.1f * j);
            corner.emplace_back(0.1f + 0.08f * i, 0.1f, 0.1f + 0.1f * j);
        }
    map.insert(corner);
    Surface s;
    EXPECT_FALSE(map.planeAt({0.25f, 0.25f, 0.25f}, s));
    // Four points (< min_points 5) of a clean wall in another voxel: no plane; the fifth: one.
    PointCloud sparse;
    for (int i = 0; i < 4; ++i)
        sparse.emplace_back(2.1f, 0.05f + 0.1f * i, 0.1f + 0.05f * i);
    map.insert(sparse);
    EXPECT_FALSE(map.planeAt({2.25f, 0.25f, 0.25f}, s));
    map.insert({{2.1f, 0.3f, 0.4f}});
    EXPECT_TRUE(map.planeAt({2.25f, 0.25f, 0.25f}, s));
    // Removed, then the slot reused by a new voxel with only two points: no stale plane.
    map.removeFarFrom({0, 0, 0}, 1.0);
    EXPECT_FALSE(map.planeAt({2.25f, 0.25f, 0.25f}, s));
    map.insert({{5.1f, 0.1f, 0.1f}, {5.1f, 0.2f, 0.2f}});
    EXPECT_FALSE(map.planeAt({5.25f, 0.25f, 0.25f}, s));
    EXPECT_FALSE(map.nearestPlane({5.12f, 0.15f, 0.15f}, 0.3, s));
}

}  // namespace
