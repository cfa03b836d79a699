// Mode `thesis`: the seed's rules (Appendix B) — every 5th beam, 14 fixed iterations, the 1 m
// jump and 1.05 error-ratio rejections, insertion only after 0.5 m lateral / 0.2 m height
// movement, heading from the orientation sensor.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "kestrel/slam/thesis_slam.h"
#include "synthetic_clouds.h"

namespace {

using namespace kestrel::slam;
using namespace kestrel::slam::test;

ScanInput input(const PointCloud& body, double height = 0, double heading = 0) {
    ScanInput in;
    in.body_points = body;
    in.height = height;
    in.heading = heading;
    return in;
}

// A level 2D scan of a box room: 1080 beams over 270°, ranges by ray casting in 2D.
kestrel::sensors::LidarScan roomScan(double x, double y, double a = 4, double b = 3) {
    kestrel::sensors::LidarScan s;
    s.first_bearing = -135.0 * std::numbers::pi / 180.0;
    s.bearing_step = 0.25 * std::numbers::pi / 180.0;
    for (int i = 0; i < 1080; ++i) {
        const double t = s.first_bearing + i * s.bearing_step;
        const double c = std::cos(t), d = std::sin(t);
        double r = 1e9;
        if (c > 1e-9) r = std::min(r, (a - x) / c);
        if (c < -1e-9) r = std::min(r, (-a - x) / c);
        if (d > 1e-9) r = std::min(r, (b - y) / d);
        if (d < -1e-9) r = std::min(r, (-b - y) / d);
        s.range.push_back(static_cast<float>(r));
    }
    return s;
}

TEST(ThesisRules, UsesEveryFifthBeamAnd14Iterations) {
    ThesisSlam slam(SlamConfig{});
    ScanInput in;
    in.scan = roomScan(0, 0);
    EXPECT_EQ(slam.process(in).scan_points, 216);
    EXPECT_EQ(slam.mapSize(), 216u);
    in.scan = roomScan(-0.1, 0.05);
    const SlamFix fix = slam.process(in);
    EXPECT_EQ(fix.iterations, 14);
    EXPECT_TRUE(fix.accepted);
    EXPECT_NEAR(fix.x, -0.1, 0.03);  // translation only, toward the truth
    EXPECT_NEAR(fix.y, 0.05, 0.03);
    EXPECT_FALSE(fix.inserted);  // moved < 0.5 m
    EXPECT_TRUE(std::isnan(fix.covariance(0, 0)));
}

TEST(ThesisRules, HeadingComesFromTheOrientationSensor) {
    ThesisSlam slam(SlamConfig{});
    ScanInput in;
    in.scan = roomScan(0, 0);
    slam.process(in);
    in.heading = 0.3;
    EXPECT_DOUBLE_EQ(slam.process(in).yaw, 0.3);
}

TEST(ThesisRules, JumpOverOneMetreIsRolledBackAndSkipped) {
    // Map: a tight cluster. Scan: the same cluster 2 m away — the first ICP step jumps ~2 m.
    PointCloud cluster;
    for (int i = 0; i < 10; ++i)
        for (int j = 0; j < 10; ++j)
            cluster.emplace_back(0.02f * i, 0.02f * j, 0.0f);
    PointCloud shifted;
    for (const auto& p : cluster)
        shifted.push_back(p + Eigen::Vector3f(-2.0f, 0, 0));
    ThesisSlam slam(SlamConfig{});
    slam.process(input(cluster));
    const SlamFix fix = slam.process(input(shifted));
    EXPECT_FALSE(fix.accepted);
    EXPECT_EQ(fix.iterations, 2);  // detected after the step that made the jump
    EXPECT_DOUBLE_EQ(fix.x, 0.0);  // rolled back
    EXPECT_EQ(slam.mapSize(), 100u);
    // With a 3 m limit the same scan is matched.
    SlamConfig loose;
    loose.thesis.max_jump = 3.0;
    ThesisSlam slam2(loose);
    slam2.process(input(cluster));
    const SlamFix ok = slam2.process(input(shifted));
    EXPECT_NEAR(ok.x, 2.0, 0.05);
}

TEST(ThesisRules, ErrorRatioRejectsButKeepsTheTranslation) {
    const PointCloud room = boxRoom(4, 3, 0, 0, 0.05);
    SlamConfig strict;
    strict.thesis.max_error_ratio = 1e-6;  // any remaining error counts as "low correlation"
    ThesisSlam slam(strict);
    slam.process(input(room));
    const SlamFix fix = slam.process(input(seenFrom(room, 0.1, 0.0, 0.0, 0.0)));
    EXPECT_FALSE(fix.accepted);
    EXPECT_FALSE(fix.inserted);
    EXPECT_GT(fix.x, 0.05);  // the seed does not roll back on the ratio rule
    ThesisSlam normal(SlamConfig{});
    normal.process(input(room));
    EXPECT_TRUE(normal.process(input(seenFrom(room, 0.1, 0.0, 0.0, 0.0))).accepted);
}

TEST(ThesisRules, InsertsOnlyAfterHalfAMetreOrTwentyCentimetresOfHeight) {
    ThesisSlam slam(SlamConfig{});
    ScanInput in;
    in.scan = roomScan(0, 0);
    slam.process(in);
    const std::size_t start = slam.mapSize();
    // 0.3 m: not inserted; then 0.3 m more (0.6 m from the last insertion): inserted.
    in.scan = roomScan(0.3, 0);
    EXPECT_FALSE(slam.process(in).inserted);
    EXPECT_EQ(slam.mapSize(), start);
    in.scan = roomScan(0.6, 0);
    const SlamFix moved = slam.process(in);
    EXPECT_TRUE(moved.accepted);
    EXPECT_TRUE(moved.inserted);
    EXPECT_EQ(slam.mapSize(), 2 * start);
    // Height: 0.15 m no, 0.25 m yes (no lateral movement).
    in.height = 0.15;
    EXPECT_FALSE(slam.process(in).inserted);
    in.height = 0.25;
    EXPECT_TRUE(slam.process(in).inserted);
}

}  // namespace
