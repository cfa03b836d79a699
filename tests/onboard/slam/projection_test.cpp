// Scan projection: hand-worked cases for each angle and the mount offset, and agreement with the
// simulator's LiDAR (noise off): every projected point lies where the simulator's ray hit.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "kestrel/sensors/frames.h"
#include "kestrel/sim/lidar.h"
#include "kestrel/sim/scenario.h"
#include "kestrel/slam/projection.h"

namespace {

using kestrel::slam::ProjectionConfig;
using kestrel::slam::projectScan;
constexpr double kPi = std::numbers::pi;

kestrel::sensors::LidarScan oneBeam(double bearing, float range) {
    kestrel::sensors::LidarScan s;
    s.first_bearing = bearing;
    s.bearing_step = 0.01;
    s.range = {range};
    return s;
}

// The veiling filter at laser_filters' usual 10° (the default is off; a lone return would be
// dropped).
ProjectionConfig veilConfig() {
    ProjectionConfig c;
    c.veil_angle = 10 * kPi / 180;
    return c;
}

void expectNear(const Eigen::Vector3f& p, double x, double y, double z) {
    EXPECT_NEAR(p.x(), x, 1e-5);
    EXPECT_NEAR(p.y(), y, 1e-5);
    EXPECT_NEAR(p.z(), z, 1e-5);
}

TEST(Projection, LevelBeamsPointAlongTheirBearingPlusYaw) {
    const ProjectionConfig c;
    // Straight ahead, 2 m, vehicle at (1, 2, 3): world (3, 2, 3).
    auto p = projectScan(oneBeam(0, 2), c, 0, 0, 0, {1, 2, 3});
    ASSERT_EQ(p.size(), 1u);
    expectNear(p[0], 3, 2, 3);
    // Bearing +90° is body +y (left).
    p = projectScan(oneBeam(kPi / 2, 2), c, 0, 0, 0, {0, 0, 0});
    expectNear(p[0], 0, 2, 0);
    // Yaw +90°: body forward is world +y.
    p = projectScan(oneBeam(0, 2), c, 0, 0, kPi / 2, {0, 0, 0});
    expectNear(p[0], 0, 2, 0);
}

TEST(Projection, RollAndPitchTiltTheScanPlane) {
    const ProjectionConfig c;
    // Pitch +30° lowers the nose: a forward beam of 2 m ends at (2 cos30, 0, −2 sin30).
    auto p = projectScan(oneBeam(0, 2), c, 0, kPi / 6, 0, {0, 0, 1});
    expectNear(p[0], 2 * std::cos(kPi / 6), 0, 1 - 2 * std::sin(kPi / 6));
    // Roll +30° lowers the right side, so the left beam (+y) goes up.
    p = projectScan(oneBeam(kPi / 2, 2), c, kPi / 6, 0, 0, {0, 0, 1});
    expectNear(p[0], 0, 2 * std::cos(kPi / 6), 1 + 2 * std::sin(kPi / 6));
}

TEST(Projection, MountOffsetAndMountYawMoveWithTheBody) {
    ProjectionConfig c;
    c.mount_offset = {0.2, 0.0, -0.1};
    c.mount_yaw = kPi;  // sensor mounted facing backwards
    // Yaw 90°: the offset points to world +y; the beam (bearing 0 + 180°) points to world −y.
    const auto p = projectScan(oneBeam(0, 1), c, 0, 0, kPi / 2, {0, 0, 1});
    expectNear(p[0], 0, 0.2 - 1.0, 0.9);
}

TEST(Projection, DropsNoReturnsAndOutOfRange) {
    ProjectionConfig c;
    c.min_range = 0.5;
    c.max_range = 10;
    kestrel::sensors::LidarScan s;
    s.bearing_step = 0.1;
    s.range = {std::nanf(""), 0.2f, 1.0f, 11.0f, 10.0f};
    const auto p = projectScan(s, c, 0, 0, 0, {0, 0, 0});
    ASSERT_EQ(p.size(), 2u);
    expectNear(p[0], std::cos(0.2), std::sin(0.2), 0);
    // Every n-th beam.
    EXPECT_EQ(kestrel::slam::scanToBody(s, c, 2).size(), 2u);  // beams 0, 2, 4: 2 and 4 valid
}

// A wall 2 m ahead, square to the beams, seen at 0.25° steps: ranges 2 / cos b.
kestrel::sensors::LidarScan wallScan(int beams) {
    kestrel::sensors::LidarScan s;
    s.bearing_step = 0.25 * kPi / 180;
    s.first_bearing = -0.5 * (beams - 1) * s.bearing_step;
    for (int i = 0; i < beams; ++i)
        s.range.push_back(static_cast<float>(2.0 / std::cos(s.first_bearing + i * s.bearing_step)));
    return s;
}

TEST(Projection, VeilingFilterKeepsASurfaceAndItsEdges) {
    const ProjectionConfig c = veilConfig();
    auto s = wallScan(21);
    // The wall ends at beam 14; behind it, another wall 3 m farther.
    for (int i = 15; i < 21; ++i)
        s.range[static_cast<std::size_t>(i)] += 3.0f;
    const auto keep = kestrel::slam::dropVeilingReturns(s, c);
    for (std::size_t i = 0; i < keep.size(); ++i)
        EXPECT_TRUE(keep[i]) << "beam " << i;  // both walls and both edge points
}

TEST(Projection, VeilingFilterDropsMixedPixelsBetweenTwoSurfaces) {
    const ProjectionConfig c = veilConfig();
    auto s = wallScan(21);
    for (int i = 12; i < 21; ++i)
        s.range[static_cast<std::size_t>(i)] += 3.0f;
    // Two merged echoes floating between the near wall's edge (beam 9) and the far wall.
    s.range[10] = s.range[9] + 1.0f;
    s.range[11] = s.range[9] + 2.2f;
    const auto keep = kestrel::slam::dropVeilingReturns(s, c);
    EXPECT_TRUE(keep[9]);
    EXPECT_FALSE(keep[10]);
    EXPECT_FALSE(keep[11]);
    EXPECT_TRUE(keep[12]);
    EXPECT_EQ(kestrel::slam::scanToBody(s, c).size(), 19u);
    // A thin object in front of the background, hit by one beam, stands out: kept. A lone
    // echo (its neighbours lost) has nothing to stand out against: dropped.
    s.range[3] = s.range[3] - 1.0f;
    EXPECT_TRUE(kestrel::slam::dropVeilingReturns(s, c)[3]);
    s.range[5] = std::nanf("");
    s.range[7] = std::nanf("");
    EXPECT_FALSE(kestrel::slam::dropVeilingReturns(s, c)[6]);
    ProjectionConfig off;
    off.veil_angle = 0;
    EXPECT_EQ(kestrel::slam::scanToBody(s, off).size(), 19u);  // 21 beams, 2 without a return
}

TEST(Projection, VeilingFilterDropsAWallSeenNearGrazing) {
    const ProjectionConfig c = veilConfig();
    // A wall along the x axis 0.5 m to the left, seen by beams 5°..15° off it: incidence 75..85°.
    kestrel::sensors::LidarScan s;
    s.bearing_step = 0.25 * kPi / 180;
    s.first_bearing = 5 * kPi / 180;
    for (int i = 0; i <= 40; ++i)
        s.range.push_back(static_cast<float>(0.5 / std::sin(s.first_bearing + i * s.bearing_step)));
    // The line of sight meets the wall at the bearing b: α = b. Below 10° dropped, above kept.
    const auto keep = kestrel::slam::dropVeilingReturns(s, c);
    for (std::size_t i = 0; i < keep.size(); ++i) {
        const double b = (s.first_bearing + static_cast<double>(i) * s.bearing_step) * 180 / kPi;
        if (b < 9.7) {
            EXPECT_FALSE(keep[i]) << b << " deg";
        } else if (b > 10.3) {
            EXPECT_TRUE(keep[i]) << b << " deg";
        }
    }
}

TEST(Projection, AgreesWithTheSimulatorsLidar) {
    std::string error;
    const auto scenario = kestrel::sim::loadScenario("workshop", &error);
    ASSERT_TRUE(scenario) << error;
    const auto world = kestrel::sim::buildWorld(*scenario);
    kestrel::sim::LidarConfig lc;
    lc.noise = false;
    lc.mount_offset = {0.1, -0.05, 0.15};
    const kestrel::sim::LidarModel lidar(lc);
    ProjectionConfig pc;
    pc.mount_offset = lc.mount_offset;
    pc.min_range = lc.min_range;
    pc.max_range = lc.max_range;
    std::mt19937_64 rng(1);
    const Eigen::Vector3d pos(1.0, -0.5, 1.6);
    const double roll = 0.12, pitch = -0.2, yaw = 2.3;
    const auto scan =
        lidar.scan(*world, pos, kestrel::frames::bodyToWorld(roll, pitch, yaw), 0.0, rng);
    const auto points = projectScan(scan, pc, roll, pitch, yaw, pos);
    ASSERT_GT(points.size(), 500u);
    // Each point is where a ray from the sensor origin toward it first meets a surface.
    const Eigen::Vector3d origin =
        pos + kestrel::frames::bodyToWorld(roll, pitch, yaw) * lc.mount_offset;
    for (const auto& pf : points) {
        const Eigen::Vector3d p = pf.cast<double>();
        const Eigen::Vector3d d = (p - origin).normalized();
        const auto hit = world->cast(origin, d, lc.max_range + 1);
        ASSERT_TRUE(hit);
        EXPECT_NEAR((hit->point - p).norm(), 0.0, 1e-4);
    }
}

}  // namespace
