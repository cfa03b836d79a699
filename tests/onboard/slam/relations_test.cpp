// The relation metric on hand-made examples with known answers, the relations-file parser, and
// the timestamp lookup (not file order).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>

#include "kestrel/slam/carmen.h"

namespace {

using namespace kestrel::slam;

TEST(Relations, MetricOnAHandMadeExample) {
    PoseTimeline poses;
    poses.add(2.0, {1, 0, 0});  // added out of time order
    poses.add(1.0, {0, 0, 0});
    poses.add(3.0, {1, 0, 0.1});
    poses.add(4.0, {1, 1, std::numbers::pi / 2});
    const std::vector<Relation> rel = {
        {1.0, 2.0, {1.0, 0.1, 0.0}},  // estimate (1, 0, 0): E = (0, −0.1, 0) → 0.1 m, 0°
        {2.0, 3.0, {0.0, 0.0, 0.0}},  // estimate (0, 0, 0.1): 0 m, 0.1 rad
        {3.0, 4.0, between({1, 0, 0.1}, {1, 1, std::numbers::pi / 2})},  // exact
        {1.0, 9.0, {0, 0, 0}},                                           // 9.0 was never estimated
    };
    const std::vector<Relation>& r = rel;
    const RelationStats s = evaluateRelations(r, [&](double t) { return poses.at(t); });
    EXPECT_EQ(s.relations, 3u);
    EXPECT_EQ(s.missing, 1u);
    EXPECT_NEAR(s.trans_mean, 0.1 / 3, 1e-12);
    EXPECT_NEAR(s.trans_std, std::sqrt(0.01 / 3 - 0.01 / 9), 1e-12);
    const double deg = 0.1 * 180 / std::numbers::pi;
    EXPECT_NEAR(s.rot_mean, deg / 3, 1e-9);
    EXPECT_NEAR(s.rot_std, std::sqrt(deg * deg / 3 - deg * deg / 9), 1e-9);
}

TEST(Relations, RotationErrorUsesTheComposedPose) {
    // Estimated relative pose (1, 0, 0) against truth δ = (1, 0, 90°). By hand: δ⁻¹ = (0, 1, −90°),
    // E = (1, 0, 0)∘(0, 1, −90°) = (1, 1, −90°) → ‖E.t‖ = √2, 90°.
    PoseTimeline poses;
    poses.add(0, {0, 0, 0});
    poses.add(1, {1, 0, 0});
    const RelationStats s = evaluateRelations({{0, 1, {1, 0, std::numbers::pi / 2}}},
                                              [&](double t) { return poses.at(t); });
    EXPECT_NEAR(s.trans_mean, std::sqrt(2.0), 1e-12);
    EXPECT_NEAR(s.rot_mean, 90.0, 1e-9);
    EXPECT_NEAR(s.trans_std, 0.0, 1e-12);
}

TEST(Relations, ParsesTheFileFormatAndRejectsBadLines) {
    std::istringstream good(
        "976052905.167303 976052911.885496 -0.056990 -0.128430 0 0 0 -1.682210\n");
    const auto r = parseRelations(good, "x.relations");
    ASSERT_EQ(r.size(), 1u);
    EXPECT_DOUBLE_EQ(r[0].t1, 976052905.167303);
    EXPECT_DOUBLE_EQ(r[0].delta.yaw, -1.682210);
    std::istringstream bad("1 2 3 4 5 6 7 8\n1 2 3 4 5 6 7\n");
    try {
        parseRelations(bad, "x.relations");
        FAIL() << "no error";
    } catch (const CarmenError& e) {
        EXPECT_STREQ(e.what(), "x.relations:2: relation: line ends early (expected yaw)");
    }
}

TEST(Relations, TimelineLooksUpByTimestampWithinTolerance) {
    PoseTimeline poses;
    poses.add(10.000001, {1, 0, 0});
    poses.add(5.0, {2, 0, 0});
    EXPECT_DOUBLE_EQ(poses.at(10.0)->x, 1.0);
    EXPECT_DOUBLE_EQ(poses.at(5.00002)->x, 2.0);
    EXPECT_FALSE(poses.at(7.0));
}

}  // namespace
