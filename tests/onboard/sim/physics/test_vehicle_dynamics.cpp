// Vehicle dynamics: hover, attitude lag, wind drift, ground contact, take-off, collisions.
#include <gtest/gtest.h>

#include <cmath>

#include "kestrel/sim/vehicle_dynamics.h"
#include "test_worlds.h"

namespace kestrel::sim {
namespace {

using sensors::VehicleCommand;
constexpr double kDt = 0.0025;

VehicleCommand hoverCommand(const VehicleConfig& c) {
    VehicleCommand cmd;
    cmd.throttle = c.hover_throttle;
    cmd.armed = true;
    return cmd;
}

struct Flight {
    explicit Flight(const test::BoxesWorld& world, VehicleConfig config = {},
                    Eigen::Vector3d takeoff = {0, 0, 0})
        : dyn(config, BatteryConfig{}, world, takeoff, 0.0) {}
    void run(double seconds, const VehicleCommand& cmd, const Eigen::Vector3d& wind = {0, 0, 0}) {
        const int n = static_cast<int>(std::lround(seconds / kDt));
        for (int i = 0; i < n; ++i) {
            t += kDt;
            dyn.step(kDt, t, cmd, wind, events);
        }
    }
    int count(EventKind kind) const {
        int n = 0;
        for (const auto& e : events)
            n += e.kind == kind;
        return n;
    }
    VehicleDynamics dyn;
    double t = 0;
    std::vector<SimEvent> events;
};

VehicleConfig airborne(double height) {
    VehicleConfig c;
    c.initial_height = height;
    return c;
}

TEST(VehicleDynamics, HoverThrottleHoldsAltitude) {
    test::BoxesWorld world;
    Flight f(world, airborne(2.0));
    const double z0 = f.dyn.state().position.z();
    f.run(10.0, hoverCommand(f.dyn.config()));
    EXPECT_NEAR(f.dyn.state().position.z(), z0, 0.05);
    EXPECT_FALSE(f.dyn.state().landed);
    EXPECT_NEAR(f.dyn.maxThrust() * 0.5, 2.5 * 9.81, 1e-9);
}

TEST(VehicleDynamics, LowThrottleDescends) {
    test::BoxesWorld world;
    Flight f(world, airborne(3.0));
    const double z0 = f.dyn.state().position.z();
    auto cmd = hoverCommand(f.dyn.config());
    cmd.throttle = 0.45;
    f.run(1.0, cmd);
    EXPECT_LT(f.dyn.state().position.z(), z0 - 0.2);
}

TEST(VehicleDynamics, RollStepFollowsFirstOrderLag) {
    test::BoxesWorld world;
    Flight f(world, airborne(5.0));
    auto cmd = hoverCommand(f.dyn.config());
    cmd.roll = 0.1;  // small: the rate limit (3 rad/s) is not reached
    const double tau = f.dyn.config().attitude_time_constant;
    f.run(tau, cmd);
    EXPECT_NEAR(f.dyn.state().roll, 0.1 * (1 - std::exp(-1.0)), 0.002);
    f.run(4 * tau, cmd);
    EXPECT_NEAR(f.dyn.state().roll, 0.1 * (1 - std::exp(-5.0)), 0.002);
}

TEST(VehicleDynamics, LargeTiltStepIsRateAndAngleLimited) {
    test::BoxesWorld world;
    Flight f(world, airborne(5.0));
    auto cmd = hoverCommand(f.dyn.config());
    cmd.pitch = 1.2;  // beyond max_tilt (0.6)
    f.run(0.05, cmd);
    EXPECT_NEAR(f.dyn.state().pitch, 3.0 * 0.05, 0.005);  // rate limit 3 rad/s
    f.run(2.0, cmd);
    EXPECT_NEAR(f.dyn.state().pitch, 0.6, 1e-3);
}

TEST(VehicleDynamics, PositivePitchAcceleratesForward) {
    test::BoxesWorld world;
    Flight f(world, airborne(5.0));
    auto cmd = hoverCommand(f.dyn.config());
    cmd.pitch = 0.1;
    f.run(2.0, cmd);
    EXPECT_GT(f.dyn.state().velocity.x(), 0.5);
    EXPECT_NEAR(f.dyn.state().velocity.y(), 0.0, 1e-9);
}

TEST(VehicleDynamics, YawFollowsYawRate) {
    test::BoxesWorld world;
    Flight f(world, airborne(5.0));
    auto cmd = hoverCommand(f.dyn.config());
    cmd.yaw_rate = 0.5;
    f.run(2.0, cmd);
    EXPECT_NEAR(f.dyn.state().yaw_rate, 0.5, 0.01);
    // ∫ 0.5 (1 - e^{-t/0.2}) dt over 2 s = 0.5 (2 - 0.2 (1 - e^{-10}))
    EXPECT_NEAR(f.dyn.state().yaw, 0.5 * (2 - 0.2), 0.01);
}

TEST(VehicleDynamics, ConstantWindDriftsLevelVehicleToWindSpeed) {
    test::BoxesWorld world;
    Flight f(world, airborne(3.0));
    const double w = 2.0, t = 40.0;
    f.run(t, hoverCommand(f.dyn.config()), {w, 0, 0});
    // Quadratic drag, m dv/dt = k (w - v)²: v = w - 1 / (1/w + k t / m),
    // x = w t - (m / k) ln(1 + k w t / m).
    const double k_m = f.dyn.config().drag_coefficient / f.dyn.config().mass;
    EXPECT_NEAR(f.dyn.state().velocity.x(), w - 1.0 / (1.0 / w + k_m * t), 0.01);
    EXPECT_NEAR(f.dyn.state().position.x(), w * t - std::log(1 + k_m * w * t) / k_m, 0.1);
    EXPECT_NEAR(f.dyn.state().velocity.y(), 0.0, 1e-9);
    EXPECT_NEAR(f.dyn.state().roll, 0.0, 1e-12);
}

TEST(VehicleDynamics, SitsOnTheFloorBelowHoverThrust) {
    test::BoxesWorld world;
    Flight f(world);
    const Eigen::Vector3d p0 = f.dyn.state().position;
    EXPECT_NEAR(p0.z(), f.dyn.config().gear_height, 1e-12);
    auto cmd = hoverCommand(f.dyn.config());
    cmd.throttle = 0.3;
    cmd.pitch = 0.3;
    f.run(5.0, cmd);
    EXPECT_TRUE(f.dyn.state().landed);
    EXPECT_EQ(f.dyn.state().position, p0);
    EXPECT_EQ(f.dyn.state().velocity, Eigen::Vector3d::Zero());
    EXPECT_NEAR(*f.dyn.clearance(), 0.0, 1e-12);
    EXPECT_TRUE(f.events.empty());
}

TEST(VehicleDynamics, StartsAndLandsOnAPlatform) {
    test::BoxesWorld world;
    world.addBox({-2, -2, 0}, {2, 2, 2});
    Flight start(world, {}, {0, 0, 2});
    EXPECT_NEAR(start.dyn.state().position.z(), 2.0 + start.dyn.config().gear_height, 1e-12);

    Flight f(world, airborne(1.0), {0, 0, 2});
    auto cmd = hoverCommand(f.dyn.config());
    cmd.throttle = 0.45;
    f.run(5.0, cmd);
    EXPECT_TRUE(f.dyn.state().landed);
    EXPECT_NEAR(f.dyn.state().position.z(), 2.0 + f.dyn.config().gear_height, 1e-9);
    EXPECT_EQ(f.count(EventKind::Collision), 0);
}

TEST(VehicleDynamics, TakesOffWhenThrustExceedsWeight) {
    test::BoxesWorld world;
    Flight f(world);
    auto cmd = hoverCommand(f.dyn.config());
    cmd.throttle = 0.6;
    f.run(2.0, cmd);
    EXPECT_FALSE(f.dyn.state().landed);
    EXPECT_GT(f.dyn.state().position.z(), f.dyn.config().gear_height + 1.0);
}

TEST(VehicleDynamics, DisarmedVehicleDoesNotTakeOff) {
    test::BoxesWorld world;
    Flight f(world);
    auto cmd = hoverCommand(f.dyn.config());
    cmd.throttle = 1.0;
    cmd.armed = false;
    f.run(2.0, cmd);
    EXPECT_TRUE(f.dyn.state().landed);
    EXPECT_FALSE(f.dyn.state().motors_on);
    EXPECT_EQ(f.dyn.state().thrust, 0.0);
}

TEST(VehicleDynamics, WallCollisionIsReportedOnceAndStopsTheVehicle) {
    test::BoxesWorld world;
    world.addBox({3, -5, 0}, {3.5, 5, 5});
    Flight f(world, airborne(1.5));
    auto cmd = hoverCommand(f.dyn.config());
    cmd.pitch = 0.2;
    cmd.throttle = 0.5 / std::cos(0.2);
    f.run(15.0, cmd);
    EXPECT_EQ(f.count(EventKind::Collision), 1);
    ASSERT_FALSE(f.events.empty());
    EXPECT_EQ(f.events.front().level, EventLevel::Fatal);
    EXPECT_TRUE(f.dyn.state().crashed);
    EXPECT_FALSE(f.dyn.state().motors_on);
    EXPECT_TRUE(f.dyn.state().landed);  // fell and settled
    EXPECT_LT(f.dyn.state().position.x(), 3.0 - f.dyn.config().rotor_radius);
    EXPECT_GT(f.dyn.state().position.x(), 3.0 - f.dyn.config().radius - 0.1);
}

// The outer extent's true clearance: a wall 1 m to the left of a level hexacopter at yaw 0 faces
// the rotor at 90° (arm 0.37 m, sphere 0.13 m), so it is 0.5 m away; the floor 2 m below is
// farther. Capped at `at_most`; on the ground it is the floor's gear_height - rotor_radius.
TEST(VehicleDynamics, ExtentClearanceIsTheMarginOfTheCollisionSpheres) {
    test::BoxesWorld world;
    world.addBox({-5, 1.0, 0}, {5, 1.5, 5});
    Flight f(world, airborne(2.0));
    const double c = f.dyn.extentClearance(3.0, 0.001);
    EXPECT_LE(c, 0.5);
    EXPECT_NEAR(c, 0.5, 0.001);
    EXPECT_FALSE(f.dyn.touchesWithin(0.49));
    EXPECT_TRUE(f.dyn.touchesWithin(0.51));
    EXPECT_DOUBLE_EQ(f.dyn.extentClearance(0.3), 0.3) << "capped";

    test::BoxesWorld open;
    Flight landed(open);
    ASSERT_TRUE(landed.dyn.state().landed);
    EXPECT_NEAR(landed.dyn.extentClearance(3.0, 0.001), 0.30 - 0.13, 0.001);
}

TEST(VehicleDynamics, HardLandingIsACrash) {
    test::BoxesWorld world;
    Flight f(world, airborne(3.0));
    VehicleCommand off;
    f.run(3.0, off);
    EXPECT_EQ(f.count(EventKind::Collision), 1);
    EXPECT_TRUE(f.dyn.state().crashed);
    EXPECT_TRUE(f.dyn.state().landed);
}

TEST(VehicleDynamics, GentleLandingIsNotACrash) {
    test::BoxesWorld world;
    Flight f(world, airborne(0.3));
    VehicleCommand off;  // free fall from 0.3 m: 2.4 m/s
    f.run(2.0, off);
    EXPECT_EQ(f.count(EventKind::Collision), 0);
    EXPECT_TRUE(f.dyn.state().landed);
}

TEST(VehicleDynamics, RejectsInvalidConfigAndMissingGround) {
    test::BoxesWorld world;
    VehicleConfig bad;
    bad.hover_throttle = 1.5;
    EXPECT_THROW(VehicleDynamics(bad, {}, world, {0, 0, 0}, 0), std::invalid_argument);
    test::BoxesWorld no_floor(std::nullopt);
    try {
        VehicleDynamics d({}, {}, no_floor, {1, 2, 3}, 0);
        FAIL() << "expected an exception";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("no ground below the take-off position"),
                  std::string::npos);
    }
}

}  // namespace
}  // namespace kestrel::sim
