// Scan projection: hand-worked cases for each angle and the mount offset, and agreement with the
// simulator's LiDAR (noise off): every projected point lies where the simulator's ray hit.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "kestrel/sim/attitude.h"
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
        lidar.scan(*world, pos, kestrel::sim::bodyToWorld(roll, pitch, yaw), 0.0, rng);
    const auto points = projectScan(scan, pc, roll, pitch, yaw, pos);
    ASSERT_GT(points.size(), 500u);
    // Each point is where a ray from the sensor origin toward it first meets a surface.
    const Eigen::Vector3d origin =
        pos + kestrel::sim::bodyToWorld(roll, pitch, yaw) * lc.mount_offset;
    for (const auto& pf : points) {
        const Eigen::Vector3d p = pf.cast<double>();
        const Eigen::Vector3d d = (p - origin).normalized();
        const auto hit = world->cast(origin, d, lc.max_range + 1);
        ASSERT_TRUE(hit);
        EXPECT_NEAR((hit->point - p).norm(), 0.0, 1e-4);
    }
}

}  // namespace
