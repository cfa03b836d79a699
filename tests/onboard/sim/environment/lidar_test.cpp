// The LiDAR model: beam layout, tilted scan plane, noise statistics, range limits, grazing
// incidence, dropouts and determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "kestrel/sensors/frames.h"
#include "kestrel/sim/lidar.h"
#include "test_worlds.h"

namespace kestrel::sim {
namespace {

using Eigen::Vector3d;
constexpr double kDeg = std::numbers::pi / 180.0;

LidarConfig noiseless() {
    LidarConfig c;
    c.noise = false;
    return c;
}

// A hollow cylinder around the origin: every horizontal beam from its axis meets the wall at
// `radius`, head on.
ShapeWorld ring(double radius) {
    return test::single(std::make_unique<Cylinder>(Vector3d(0, 0, -50), radius + 1, 100, radius));
}

TEST(Lidar, BeamLayout) {
    const LidarModel lidar;
    EXPECT_EQ(lidar.config().beams, 1080);
    EXPECT_DOUBLE_EQ(lidar.config().rate_hz, 40);
    std::mt19937_64 rng(1);
    const ShapeWorld w = ring(5);
    const auto scan = lidar.scan(w, Vector3d::Zero(), Eigen::Matrix3d::Identity(), 2.5, rng);
    ASSERT_EQ(scan.range.size(), 1080u);
    EXPECT_DOUBLE_EQ(scan.t, 2.5);
    EXPECT_NEAR(scan.first_bearing, -135 * kDeg, 1e-12);
    EXPECT_NEAR(scan.bearing_step, 0.25 * kDeg, 1e-12);
    EXPECT_NEAR(scan.first_bearing + 540 * scan.bearing_step, 0, 1e-12) << "beam 540 ahead";
    EXPECT_NEAR(scan.first_bearing + 1079 * scan.bearing_step, 134.75 * kDeg, 1e-12);
}

TEST(Lidar, ConfigValidation) {
    EXPECT_EQ(validate(LidarConfig{}), "");
    LidarConfig c;
    c.min_range = 0.5;
    c.max_range = 0.2;
    EXPECT_NE(validate(c).find("lidar.min_range"), std::string::npos);
    c = {};
    c.dropout_probability = 1.5;
    EXPECT_NE(validate(c).find("lidar.dropout_probability"), std::string::npos);
    c = {};
    c.beams = 0;
    EXPECT_NE(validate(c).find("lidar.beams"), std::string::npos);
    c = {};
    c.sigma_fixed = -0.01;
    EXPECT_NE(validate(c).find("lidar.sigma_fixed"), std::string::npos);
    c = {};
    c.max_incidence = 2;
    EXPECT_NE(validate(c).find("lidar.max_incidence"), std::string::npos);
}

TEST(Lidar, BearingsFollowTheBodyFrame) {
    // Room interior x ±5, y ±3: ahead 5 m, left (+90°) 3 m, right 3 m; yawed 90° the body's
    // "ahead" is the world's +y.
    const ShapeWorld w = test::roomWorld(5, 3, 4);
    const LidarModel lidar(noiseless());
    std::mt19937_64 rng(1);
    auto scan = lidar.scan(w, Vector3d(0, 0, 1), Eigen::Matrix3d::Identity(), 0, rng);
    EXPECT_NEAR(scan.range[540], 5, 1e-5);
    EXPECT_NEAR(scan.range[900], 3, 1e-5) << "+90° = left";
    EXPECT_NEAR(scan.range[180], 3, 1e-5) << "-90° = right";
    scan = lidar.scan(w, Vector3d(1, 0, 1), frames::bodyToWorld(0, 0, 90 * kDeg), 0, rng);
    EXPECT_NEAR(scan.range[540], 3, 1e-5);
    EXPECT_NEAR(scan.range[900], 6, 1e-5) << "left of a vehicle facing +y is -x";
}

TEST(Lidar, RolledScanHitsTheFloorOnTheRight) {
    // Big room (walls 20 m away), scanner 1 m up, rolled 10° (right side down). A beam at bearing
    // b < 0 descends with slope sin(b)·sin(roll) and meets the floor at 1 / (|sin b| sin 10°).
    const ShapeWorld w = test::roomWorld(20, 20, 4);
    const LidarModel lidar(noiseless());
    std::mt19937_64 rng(1);
    const double roll = 10 * kDeg;
    const auto scan = lidar.scan(w, Vector3d(0, 0, 1), frames::bodyToWorld(roll, 0, 0), 0, rng);
    for (const int i : {180, 240, 300, 360}) {  // bearings -90, -75, -60, -45
        const double b = scan.first_bearing + i * scan.bearing_step;
        const double expected = 1 / (std::abs(std::sin(b)) * std::sin(roll));
        EXPECT_NEAR(scan.range[i], expected, 1e-4) << "bearing " << b / kDeg;
    }
    // At -30° the beam descends at only 5.0°: incidence 85.02° > 85°, so no return.
    EXPECT_TRUE(std::isnan(scan.range[420]));
    // The left side rises and meets the ceiling (3 m above) instead.
    EXPECT_NEAR(scan.range[900], 3 / std::sin(roll), 1e-4);
    EXPECT_NEAR(scan.range[540], 20, 1e-4) << "straight ahead stays level";
}

TEST(Lidar, PitchedScanAndMountOffset) {
    const ShapeWorld w = test::roomWorld(20, 20, 4);
    LidarConfig c = noiseless();
    c.mount_offset = Vector3d(0.2, 0, 0.1);
    const LidarModel lidar(c);
    std::mt19937_64 rng(1);
    // Nose down 15°: the forward beam leaves from 1 m + 0.2 sin15 lower... compute exactly.
    const Eigen::Matrix3d r = frames::bodyToWorld(0, 15 * kDeg, 0);
    const Vector3d origin = Vector3d(0, 0, 1) + r * c.mount_offset;
    const auto scan = lidar.scan(w, Vector3d(0, 0, 1), r, 0, rng);
    EXPECT_NEAR(scan.range[540], origin.z() / std::sin(15 * kDeg), 1e-4);
    const auto level = lidar.scan(w, Vector3d(0, 0, 1), Eigen::Matrix3d::Identity(), 0, rng);
    EXPECT_NEAR(level.range[540], 19.8, 1e-4) << "mounted 0.2 m forward";
}

TEST(Lidar, NoiseStatistics) {
    LidarConfig c;
    c.dropout_probability = 0;
    const LidarModel lidar(c);
    const ShapeWorld w = ring(5);
    std::mt19937_64 rng(42);
    double sum = 0, sum2 = 0;
    int n = 0;
    for (int k = 0; k < 20; ++k) {
        const auto scan = lidar.scan(w, Vector3d::Zero(), Eigen::Matrix3d::Identity(), 0, rng);
        for (const float r : scan.range) {
            ASSERT_FALSE(std::isnan(r));
            const double e = r - 5.0;
            sum += e;
            sum2 += e * e;
            ++n;
        }
    }
    const double mean = sum / n;
    const double sigma = std::sqrt(sum2 / n - mean * mean);
    const double expected = c.sigma_fixed + c.sigma_proportional * 5;  // 1.5 cm
    EXPECT_NEAR(mean, 0, 0.001);
    EXPECT_NEAR(sigma, expected, 0.2 * expected);
    EXPECT_GT(sigma, 0.5 * expected) << "noise is actually applied";
}

TEST(Lidar, DropoutRate) {
    LidarConfig c;
    c.dropout_probability = 0.1;
    const LidarModel lidar(c);
    const ShapeWorld w = ring(5);
    std::mt19937_64 rng(7);
    int lost = 0, n = 0;
    for (int k = 0; k < 10; ++k) {
        for (const float r :
             lidar.scan(w, Vector3d::Zero(), Eigen::Matrix3d::Identity(), 0, rng).range) {
            lost += std::isnan(r);
            ++n;
        }
    }
    EXPECT_NEAR(static_cast<double>(lost) / n, 0.1, 0.015);
    c.noise = false;
    const auto clean = LidarModel(c).scan(w, Vector3d::Zero(), Eigen::Matrix3d::Identity(), 0, rng);
    for (const float r : clean.range)
        EXPECT_FLOAT_EQ(r, 5.0f) << "noise off: no dropouts";
}

TEST(Lidar, NoReturnBeyondRangeOrTooClose) {
    LidarConfig c = noiseless();
    c.max_range = 4.9;
    std::mt19937_64 rng(1);
    const ShapeWorld w = ring(5);
    for (const float r :
         LidarModel(c).scan(w, Vector3d::Zero(), Eigen::Matrix3d::Identity(), 0, rng).range)
        EXPECT_TRUE(std::isnan(r));
    c.max_range = 5.1;
    for (const float r :
         LidarModel(c).scan(w, Vector3d::Zero(), Eigen::Matrix3d::Identity(), 0, rng).range)
        EXPECT_FLOAT_EQ(r, 5.0f);
    const ShapeWorld tiny = ring(0.05);
    for (const float r : LidarModel(noiseless())
                             .scan(tiny, Vector3d::Zero(), Eigen::Matrix3d::Identity(), 0, rng)
                             .range)
        EXPECT_TRUE(std::isnan(r)) << "under the 0.1 m minimum";
}

TEST(Lidar, GrazingIncidenceGivesNoReturn) {
    // Only a floor. Pitched 2° nose down from 1 m, the forward beam meets the floor 28.7 m ahead at
    // 88° incidence: no return. At 10° (80° incidence) it returns; with the limit raised to 89° so
    // does the 2° beam.
    const ShapeWorld floor =
        test::single(std::make_unique<Box>(Vector3d(0, 0, -0.5), Vector3d(200, 200, 1)));
    std::mt19937_64 rng(1);
    const LidarModel lidar(noiseless());
    auto scan = lidar.scan(floor, Vector3d(0, 0, 1), frames::bodyToWorld(0, 2 * kDeg, 0), 0, rng);
    EXPECT_TRUE(std::isnan(scan.range[540]));
    scan = lidar.scan(floor, Vector3d(0, 0, 1), frames::bodyToWorld(0, 10 * kDeg, 0), 0, rng);
    EXPECT_NEAR(scan.range[540], 1 / std::sin(10 * kDeg), 1e-4);
    LidarConfig wide = noiseless();
    wide.max_incidence = 89 * kDeg;
    scan = LidarModel(wide).scan(floor, Vector3d(0, 0, 1), frames::bodyToWorld(0, 2 * kDeg, 0), 0,
                                 rng);
    EXPECT_NEAR(scan.range[540], 1 / std::sin(2 * kDeg), 1e-3);
}

TEST(Lidar, SameSeedSameScan) {
    const ShapeWorld w = test::roomWorld(5, 3, 4);
    const LidarModel lidar;
    const Eigen::Matrix3d r = frames::bodyToWorld(3 * kDeg, -2 * kDeg, 20 * kDeg);
    std::mt19937_64 a(99), b(99), c(100);
    const auto sa = lidar.scan(w, Vector3d(0.5, 0.2, 1.5), r, 0, a);
    const auto sb = lidar.scan(w, Vector3d(0.5, 0.2, 1.5), r, 0, b);
    const auto sc = lidar.scan(w, Vector3d(0.5, 0.2, 1.5), r, 0, c);
    ASSERT_EQ(sa.range.size(), sb.range.size());
    int differ = 0;
    for (std::size_t i = 0; i < sa.range.size(); ++i) {
        EXPECT_TRUE(sa.range[i] == sb.range[i] ||
                    (std::isnan(sa.range[i]) && std::isnan(sb.range[i])));
        differ += sa.range[i] != sc.range[i];
    }
    EXPECT_GT(differ, 1000) << "another seed gives other noise";
}

}  // namespace
}  // namespace kestrel::sim
