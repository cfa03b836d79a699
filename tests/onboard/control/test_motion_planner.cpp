// Motion planner: 3D moves along the seed's profile, mid-move waypoints without jumps, HOLD that
// never snaps back to the take-off point, yaw moves, VEL mode.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "kestrel/control/motion_planner.h"

namespace kestrel::control {
namespace {

TEST(MotionPlanner, ThreeDimensionalMoveFollowsTheSeedProfileAlongTheLine) {
    MotionPlanner p;
    p.holdAt(0, {1, 1, 1.5}, 0);
    p.goTo(0, {1 + 2.4, 1 + 3.2, 1.5});  // 4 m: 13 s
    const Setpoint mid = p.update(6.0);
    EXPECT_NEAR(mid.velocity.norm(), 0.5, 1e-9);
    EXPECT_NEAR((mid.position - Eigen::Vector3d(1, 1, 1.5)).norm(), 1.25 + 0.5, 1e-9);
    EXPECT_NEAR(mid.velocity.normalized().dot(Eigen::Vector3d(0.6, 0.8, 0)), 1.0, 1e-9);
    EXPECT_TRUE(mid.moving);
    const Setpoint end = p.update(13.0 + 1e-6);
    EXPECT_FALSE(end.moving);
    EXPECT_NEAR((end.position - Eigen::Vector3d(3.4, 4.2, 1.5)).norm(), 0.0, 1e-9);
}

TEST(MotionPlanner, MidMoveWaypointStartsFromTheCurrentSetpointAndVelocity) {
    MotionPlanner p;
    p.holdAt(0, {0, 0, 1.5}, 0);
    p.goTo(0, {4, 0, 1.5});
    Setpoint before = p.update(7.0);
    p.goTo(7.0, {4, 3, 2.0});
    Setpoint prev = before;
    double max_dp = 0, max_dv = 0;
    for (double t = 7.001; t < 30; t += 0.001) {
        const Setpoint s = p.update(t);
        max_dp = std::max(max_dp, (s.position - prev.position).norm());
        max_dv = std::max(max_dv, (s.velocity - prev.velocity).norm());
        prev = s;
    }
    EXPECT_LT(max_dp, 0.001);  // ≤ 1 m/s × 1 ms: no jump
    EXPECT_LT(max_dv, 0.001);  // ≤ 0.1 m/s² × 1 ms + margin: no velocity step
    EXPECT_NEAR((prev.position - Eigen::Vector3d(4, 3, 2.0)).norm(), 0.0, 1e-6);
    EXPECT_FALSE(prev.moving);
}

TEST(MotionPlanner, HoldBrakesAheadAndNeverSnapsBackToTakeOff) {
    MotionPlanner p;
    p.holdAt(0, {0, 0, 0.3}, 0);
    p.goTo(0, {0, 0, 1.5});
    p.update(10);
    p.goTo(10, {5, 0, 1.5});
    const Setpoint at_hold = p.update(16);
    p.hold(16);
    const Setpoint end = p.update(40);
    EXPECT_GT(end.position.x(), at_hold.position.x());  // brakes forward, 0.5²/(2·0.1) = 1.25 m
    EXPECT_NEAR(end.position.x(), at_hold.position.x() + 1.25, 1e-6);
    EXPECT_NEAR(end.position.z(), 1.5, 1e-9);
    p.hold(40);  // hold at rest stays put
    EXPECT_NEAR((p.update(50).position - end.position).norm(), 0.0, 1e-12);
}

TEST(MotionPlanner, YawMoveTakesTheShortWayAndRespectsTheRateLimit) {
    MotionPlanner p;
    p.holdAt(0, {0, 0, 1}, 170.0 * std::numbers::pi / 180);
    p.yawTo(0, -170.0 * std::numbers::pi / 180);  // 20° through ±180°
    double max_rate = 0;
    for (double t = 0.01; t < 10; t += 0.01)
        max_rate = std::max(max_rate, p.update(t).yaw_rate);
    EXPECT_GT(max_rate, 0);  // anticlockwise through 180°
    EXPECT_LE(max_rate, 0.35 + 1e-9);
    EXPECT_NEAR(p.current().yaw, -170.0 * std::numbers::pi / 180, 1e-9);
    p.rotateBy(10, 2 * std::numbers::pi);  // ROTATE 360: a full turn, not zero
    double turned = 0, prev = p.current().yaw;
    for (double t = 10.01; t < 40; t += 0.01) {
        const double y = p.update(t).yaw;
        turned += std::remainder(y - prev, 2 * std::numbers::pi);
        prev = y;
    }
    EXPECT_NEAR(turned, 2 * std::numbers::pi, 1e-6);
}

TEST(MotionPlanner, VelocityModeRampsAndAZeroAxisHolds) {
    MotionPlanner p;
    p.holdAt(0, {0, 0, 1.5}, 0);
    p.velocity(0, {0.5, 0, 0}, 0);
    EXPECT_NEAR(p.update(0.5).velocity.x(), 0.25, 1e-9);  // 0.5 m/s² slew
    EXPECT_NEAR(p.update(2.0).velocity.x(), 0.5, 1e-9);
    p.velocity(2.0, {0, 0, 0}, 0);
    const Setpoint stop = p.update(4.0);
    EXPECT_NEAR(stop.velocity.norm(), 0.0, 1e-9);
    EXPECT_NEAR(p.update(10.0).position.x(), stop.position.x(), 1e-12);
    EXPECT_NEAR(stop.position.z(), 1.5, 1e-12);
}

TEST(MotionPlanner, ConfigValidationNamesTheField) {
    MotionPlannerConfig c;
    c.linear.vmax = 0;
    ASSERT_TRUE(validate(c));
    EXPECT_NE(validate(c)->find("linear"), std::string::npos);
    EXPECT_FALSE(validate(MotionPlannerConfig{}));
}

}  // namespace
}  // namespace kestrel::control
