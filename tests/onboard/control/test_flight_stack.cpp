// FlightStack: command API, refusals, states and the failsafes, flown in kestrel::sim's `arena`.
// Position fixes come from the SLAM STAND-IN of closed_loop.h (truth + noise + 50 ms delay).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "closed_loop.h"
#include "kestrel/control/frames.h"

namespace kestrel::control {
namespace {

using testing::ClosedLoop;
using testing::takeOff;

bool hasEvent(const std::vector<FlightEvent>& ev, const std::string& text) {
    for (const auto& e : ev)
        if (e.text.find(text) != std::string::npos) return true;
    return false;
}

TEST(FlightStack, RefusesCommandsThatNeedTheAirWhileLanded) {
    ClosedLoop loop("arena", 1, FlightStackConfig{});
    loop.runFor(0.5);
    EXPECT_EQ(loop.stack().goTo({1, 0, 1}).error, "state not airborne");
    EXPECT_EQ(loop.stack().vel(0.2, 0, 0, 0).error, "state not airborne");
    EXPECT_EQ(loop.stack().land().error, "state not airborne");
    EXPECT_EQ(loop.stack().takeoff(20).error, "range takeoff height must be 0.6..6.0 m");
    EXPECT_EQ(loop.stack().state(), FlightState::Landed);
    EXPECT_FALSE(loop.stack().status().command.armed);
}

TEST(FlightStack, GeofenceAndGotoDistanceRefusals) {
    FlightStackConfig cfg;
    cfg.geofence = Geofence{{-3.5, -5.5, 0}, {15.5, 5.5, 7.5}};
    ClosedLoop loop("arena", 2, cfg);
    takeOff(loop);
    EXPECT_EQ(loop.stack().goTo({0, 8, 1.5}).error, "range outside geofence");
    EXPECT_EQ(loop.stack().move({0, 0, 7}).error, "range outside geofence");
    FlightStackConfig open;
    ClosedLoop far("arena", 2, open);
    takeOff(far);
    const Eigen::Vector3d here = far.stack().status().estimate.position;
    EXPECT_EQ(far.stack().goTo(here + Eigen::Vector3d(40, 0, 0)).error,
              "range GOTO distance 40.0 m exceeds the 25.0 m limit");
    EXPECT_EQ(far.stack().state(), FlightState::Hold);  // a refusal changes nothing
    EXPECT_EQ(far.stack().takeoff(1.0).error, "state already airborne");
}

TEST(FlightStack, VelMustBeRefreshedOrTheVehicleHolds) {
    ClosedLoop loop("arena", 3, FlightStackConfig{});
    takeOff(loop);
    for (int i = 0; i < 20; ++i) {  // 10 Hz for 2 s
        ASSERT_TRUE(loop.stack().vel(0.4, 0, 0, 0));
        loop.runFor(0.1);
        EXPECT_EQ(loop.stack().state(), FlightState::Vel);
    }
    const double x_moving = loop.sim().groundTruth().position.x();
    EXPECT_GT(x_moving, 0.3);
    loop.runFor(0.25);  // no refresh
    EXPECT_EQ(loop.stack().state(), FlightState::Hold);
    EXPECT_TRUE(hasEvent(loop.stack().takeEvents(), "VEL timeout"));
    loop.runFor(8.0);
    const sim::Truth t = loop.sim().groundTruth();
    EXPECT_LT(t.velocity.norm(), 0.1);
    EXPECT_LT(t.position.x() - x_moving, 1.5);  // braked, not replaying the last VEL
}

TEST(FlightStack, ImuTimeoutGivesLevelTrimAndBelowHoverThrottle) {
    ClosedLoop loop("arena", 4, FlightStackConfig{});
    takeOff(loop, 2.0);
    loop.stack().takeEvents();
    loop.sim().injectFault(sim::SensorId::Imu, sim::FaultKind::Timeout);
    loop.runFor(0.3);
    const sensors::VehicleCommand c = loop.stack().status().command;
    EXPECT_TRUE(c.armed);
    EXPECT_DOUBLE_EQ(c.roll, 0.0);
    EXPECT_DOUBLE_EQ(c.pitch, 0.0);
    EXPECT_DOUBLE_EQ(c.yaw_rate, 0.0);
    EXPECT_LT(c.throttle, loop.stack().status().terms.hover);
    EXPECT_TRUE(loop.stack().status().failsafes.imu_lost);
    EXPECT_TRUE(hasEvent(loop.stack().takeEvents(), "IMU timeout"));
    const double z0 = loop.sim().groundTruth().position.z();
    loop.runFor(1.5);
    EXPECT_LT(loop.sim().groundTruth().position.z(), z0);  // a controlled descent
    loop.sim().clearFault(sim::SensorId::Imu);
    loop.runFor(0.5);
    EXPECT_FALSE(loop.stack().status().failsafes.imu_lost);
}

// The simulator's IMU garbage (NaN, ±1e9 and finite values far out of range): dropped, so the
// controllers never act on it; lasting, it is the IMU timeout's level trim (Table 5.2).
TEST(FlightStack, ImuGarbageIsDroppedAndLevelsTheTrim) {
    ClosedLoop loop("arena", 4, FlightStackConfig{});
    takeOff(loop, 2.0);
    loop.stack().takeEvents();
    loop.sim().injectFault(sim::SensorId::Imu, sim::FaultKind::Garbage);
    double worst_tilt = 0;
    for (int i = 0; i < 30; ++i) {
        loop.runFor(0.01);
        const auto& c = loop.stack().status().command;
        ASSERT_TRUE(std::isfinite(c.roll) && std::isfinite(c.pitch) && std::isfinite(c.throttle));
        worst_tilt = std::max({worst_tilt, std::abs(c.roll), std::abs(c.pitch)});
    }
    EXPECT_LE(worst_tilt, 0.35);  // never beyond the controller's own cap
    EXPECT_TRUE(loop.stack().status().failsafes.imu_implausible);
    EXPECT_TRUE(loop.stack().status().failsafes.imu_lost);
    const sensors::VehicleCommand c = loop.stack().status().command;
    EXPECT_DOUBLE_EQ(c.roll, 0.0);
    EXPECT_DOUBLE_EQ(c.pitch, 0.0);
    EXPECT_LT(c.throttle, loop.stack().status().terms.hover);
    const auto events = loop.stack().takeEvents();
    EXPECT_TRUE(hasEvent(events, "orientation sensor implausible"));
    EXPECT_TRUE(hasEvent(events, "IMU timeout"));
    loop.sim().clearFault(sim::SensorId::Imu);
    loop.runFor(0.5);
    EXPECT_FALSE(loop.stack().status().failsafes.imu_implausible);
    EXPECT_FALSE(loop.stack().status().failsafes.imu_lost);
}

TEST(FlightStack, LandsAndStopsTheMotors) {
    ClosedLoop loop("arena", 5, FlightStackConfig{});
    takeOff(loop);
    ASSERT_TRUE(loop.stack().land());
    loop.runUntil(loop.sim().time() + 30,
                  [&] { return loop.stack().state() == FlightState::Landed; });
    EXPECT_EQ(loop.stack().state(), FlightState::Landed);
    loop.runFor(1.0);
    const sim::Truth t = loop.sim().groundTruth();
    EXPECT_TRUE(t.landed);
    EXPECT_FALSE(t.motors_on);
    EXPECT_FALSE(t.collided);
    EXPECT_LT(t.position.head<2>().norm(), 0.2);
}

TEST(FlightStack, EstopCutsTheMotorsAtOnce) {
    ClosedLoop loop("arena", 6, FlightStackConfig{});
    takeOff(loop);
    ASSERT_TRUE(loop.stack().estop());
    loop.runFor(0.0025);
    EXPECT_FALSE(loop.stack().status().command.armed);
    EXPECT_EQ(loop.stack().goTo({1, 0, 1.5}).error, "state estopped");
    EXPECT_EQ(loop.stack().takeoff(1.5).error, "state estopped");
    loop.runFor(3.0);
    EXPECT_FALSE(loop.stack().status().command.armed);
    ASSERT_TRUE(loop.stack().clearEstop());
    EXPECT_EQ(loop.stack().state(), FlightState::Landed);
}

TEST(FlightStack, LocalisationErrorCoastsOnTheImu) {
    ClosedLoop loop("arena", 7, FlightStackConfig{});
    takeOff(loop);
    loop.stack().takeEvents();
    loop.fixes_degenerate = true;
    loop.runFor(3.0);
    EXPECT_TRUE(loop.stack().status().failsafes.localisation_lost);
    EXPECT_TRUE(loop.stack().status().estimate.coasting);
    EXPECT_TRUE(hasEvent(loop.stack().takeEvents(), "localisation error: INS only"));
    // Three seconds on the IMU alone: the vehicle stays roughly where it was.
    const double drift = loop.sim().groundTruth().position.head<2>().norm();
    std::printf("[coasting] 3 s INS only: horizontal drift %.3f m\n", drift);
    EXPECT_LT(drift, 0.4);
    loop.fixes_degenerate = false;
    loop.runFor(3.0);
    EXPECT_FALSE(loop.stack().status().failsafes.localisation_lost);
    EXPECT_TRUE(hasEvent(loop.stack().takeEvents(), "localisation restored"));
}

TEST(FlightStack, YawAndRotateTurnTheVehicle) {
    ClosedLoop loop("arena", 8, FlightStackConfig{});
    takeOff(loop);
    ASSERT_TRUE(loop.stack().yaw(1.0));
    loop.runFor(8.0);
    EXPECT_NEAR(wrapAngle(loop.sim().groundTruth().yaw - 1.0), 0.0, 0.05);
    ASSERT_TRUE(loop.stack().rotate(-0.5));
    loop.runFor(6.0);
    EXPECT_NEAR(wrapAngle(loop.sim().groundTruth().yaw - 0.5), 0.0, 0.05);
}

TEST(FlightStack, PieEyePushesAwayFromAColumnAndHoldsWhereItCleared) {
    // Column at (2, 5), radius 0.3: a GOTO to (2, 3.6) ends 1.1 m from its surface.
    ClosedLoop loop("arena", 9, FlightStackConfig{}, true, /*lidar=*/true);
    takeOff(loop);
    ASSERT_TRUE(loop.stack().goTo({2.0, 3.6, 1.5}));
    bool breached = false;
    loop.runUntil(loop.sim().time() + 40, [&] {
        breached = breached || loop.stack().status().failsafes.avoidance;
        return breached && loop.stack().state() == FlightState::Hold &&
               !loop.stack().status().failsafes.avoidance;
    });
    EXPECT_TRUE(breached);
    const auto ev = loop.stack().takeEvents();
    EXPECT_TRUE(hasEvent(ev, "PieEye level"));
    EXPECT_TRUE(hasEvent(ev, "PieEye clear"));
    loop.runFor(5.0);
    const sim::Truth t = loop.sim().groundTruth();
    EXPECT_FALSE(t.collided);
    // Held clear of the column: farther than the first level from its centre line.
    EXPECT_GT(std::hypot(t.position.x() - 2.0, t.position.y() - 5.0) - 0.3, 1.2);
    // The setpoint became the position at the clear event, not the GOTO target.
    EXPECT_GT((loop.stack().status().setpoint.position - Eigen::Vector3d(2.0, 3.6, 1.5)).norm(),
              0.1);
}

TEST(FlightStack, MapPointsFillPieEyesBlindSectorTurnedByTheEstimatedYaw) {
    // Facing world +y (yaw 90°), the blind sector behind is world −y. A wall there, known only
    // from the map (world frame), must land in PieEye's rear slices, at its distance; the same
    // points ahead of the vehicle (world +y) are in the scanned part and change nothing there.
    ClosedLoop loop("arena", 11, FlightStackConfig{}, true, /*lidar=*/true);
    takeOff(loop);
    ASSERT_TRUE(loop.stack().yaw(std::numbers::pi / 2));
    loop.runFor(10.0);
    const Eigen::Vector3d p = loop.stack().status().estimate.position;
    ASSERT_NEAR(loop.stack().status().estimate.yaw, std::numbers::pi / 2, 0.05);
    std::vector<Eigen::Vector3d> wall;
    for (double x = -2; x <= 2.001; x += 0.05)
        wall.push_back(p + Eigen::Vector3d(x, -1.2, 0.0));  // 1.2 m behind, world −y
    loop.stack().setObstaclePoints(wall);
    loop.runFor(0.1);
    const PieEyeResult& r = loop.stack().status().pie_eye;
    PieEye pe;
    const auto rear = static_cast<std::size_t>(pe.sliceOf(std::numbers::pi));
    ASSERT_EQ(r.source.size(), 31u);
    EXPECT_EQ(r.source[rear], SliceSource::Map);
    EXPECT_NEAR(r.distance[rear], 1.2, 0.1);
    EXPECT_GT(r.severity[rear], 0);
    // Left (world −x) is scanned: the map does not replace what the scan sees.
    EXPECT_EQ(r.source[static_cast<std::size_t>(pe.sliceOf(std::numbers::pi / 2))],
              SliceSource::Scan);
}

TEST(FlightStack, TowardsTheBlindSectorTheSpeedIsLimited) {
    // No map (no points): the sector behind the vehicle is Unknown. 3 m forwards is flown at
    // the planner's Vmax; the same 3 m backwards, into the blind sector, at PieEye's
    // unknown_speed — and still reaches its target.
    ClosedLoop loop("arena", 12, FlightStackConfig{}, true, /*lidar=*/true);
    takeOff(loop);
    const Eigen::Vector3d p0 = loop.stack().status().estimate.position;
    auto fly = [&](const Eigen::Vector3d& to) {
        EXPECT_TRUE(loop.stack().goTo(to));
        double vmax = 0;
        loop.runUntil(loop.sim().time() + 60, [&] {
            vmax = std::max(vmax, loop.stack().status().setpoint.velocity.head<2>().norm());
            return loop.stack().state() == FlightState::Hold;
        });
        EXPECT_LT((loop.sim().groundTruth().position - to).norm(), 0.2) << "never arrived";
        return vmax;
    };
    const double forwards = fly(p0 + Eigen::Vector3d(3, 0, 0));
    const double backwards = fly(p0);
    const PieEyeConfig pe;
    EXPECT_GT(forwards, 0.45);
    EXPECT_LT(backwards, pe.unknown_speed + 0.02);
    EXPECT_GT(backwards, 0.5 * pe.unknown_speed);  // limited, not stopped
}

// A breach that never clears: a map point 0.4 m behind the vehicle (in the blind sector) that
// follows it — what a phantom in the map does. The push is a held tilt; without a bound on the
// speed it builds, it flew a workshop flight into a wall at 3.6 m/s.
TEST(FlightStack, APushThatNeverClearsIsHeldToItsSpeed) {
    const auto run = [](double push_max_speed) {
        FlightStackConfig config;
        config.pie_eye.push_max_speed = push_max_speed;
        ClosedLoop loop("arena", 13, config, true, /*lidar=*/true);
        takeOff(loop);
        double vmax = 0;
        loop.runUntil(loop.sim().time() + 3.0, [&] {
            const Estimate& e = loop.stack().status().estimate;
            loop.stack().setObstaclePoints(
                {e.position - 0.4 * Eigen::Vector3d(std::cos(e.yaw), std::sin(e.yaw), 0)});
            vmax = std::max(vmax, loop.sim().groundTruth().velocity.head<2>().norm());
            return loop.sim().groundTruth().collided;
        });
        EXPECT_TRUE(loop.stack().status().failsafes.avoidance) << "no push";
        return vmax;
    };
    EXPECT_LT(run(PieEyeConfig{}.push_max_speed), 0.8);
    EXPECT_GT(run(100.0), 1.5);  // unbounded, as before: the test can tell
}

TEST(FlightStack, AGotoCommandedDuringAPushIsFlownNotGivenUpAtItsClear) {
    // A wall 1.2 m behind (world −x, in the blind sector), known from the map: PieEye pushes the
    // holding vehicle forwards. A GOTO along the wall, commanded while the push is on (in its
    // clear time), is the operator's answer to it: it is flown to its target, not dropped when the
    // push clears a moment later.
    ClosedLoop loop("arena", 13, FlightStackConfig{}, true, /*lidar=*/true);
    takeOff(loop);
    const Eigen::Vector3d p = loop.stack().status().estimate.position;
    std::vector<Eigen::Vector3d> wall;
    for (double y = -3; y <= 5.001; y += 0.05)
        wall.push_back(p + Eigen::Vector3d(-1.2, y, 0.0));
    loop.stack().setObstaclePoints(wall);
    // The push's last moments: out of the first level, pushing on for clear_time.
    auto tail = [&] {
        const PieEyeResult& r = loop.stack().status().pie_eye;
        return r.active && r.level == 0;
    };
    loop.runUntil(loop.sim().time() + 5, tail);
    ASSERT_TRUE(tail()) << "no push from the mapped wall";
    const Eigen::Vector3d to = p + Eigen::Vector3d(0, 2.5, 0);
    loop.stack().takeEvents();  // the take-off's "target reached"
    ASSERT_TRUE(loop.stack().goTo(to));
    bool reached = false;
    loop.runUntil(loop.sim().time() + 30, [&] {
        for (const auto& e : loop.stack().takeEvents())
            reached = reached || e.text.find("target reached") != std::string::npos;
        return reached;
    });
    EXPECT_TRUE(reached) << "the GOTO was given up";
    loop.runFor(3.0);  // settled at the target
    EXPECT_LT((loop.sim().groundTruth().position - to).head<2>().norm(), 0.3);
    EXPECT_FALSE(loop.sim().groundTruth().collided);
}

// followRoute (a planned route, RLLC.md §5.2.1): GOTOs one after another, stopping at each
// corner, in Goto the whole way — "target reached" only at the end — with goal() the route's end.
TEST(FlightStack, ARouteIsFlownLegByLegAndReachedOnlyAtItsEnd) {
    ClosedLoop loop("arena", 14, FlightStackConfig{});
    takeOff(loop);
    const Eigen::Vector3d p = loop.stack().status().estimate.position;
    const std::vector<Eigen::Vector3d> route{p + Eigen::Vector3d(1.5, 0, 0),
                                             p + Eigen::Vector3d(1.5, 1.5, 0),
                                             p + Eigen::Vector3d(0, 1.5, 0.3)};
    loop.stack().takeEvents();
    ASSERT_TRUE(loop.stack().followRoute(route));
    EXPECT_EQ(loop.stack().routeLegsLeft(), 2u);
    EXPECT_EQ(loop.stack().goal(), route.back());
    EXPECT_EQ(loop.stack().planner().target(), route.front());
    // Each corner is passed near (the vehicle stops there) in order, never leaving Goto.
    std::size_t next = 0;
    bool left_goto = false;
    loop.runUntil(loop.sim().time() + 40, [&] {
        const Eigen::Vector3d at = loop.sim().groundTruth().position;
        if (next < route.size() && (at - route[next]).norm() < 0.15) ++next;
        if (loop.stack().state() != FlightState::Goto) left_goto = true;
        return left_goto;
    });
    EXPECT_EQ(next, route.size()) << "corner " << next << " was not reached in order";
    EXPECT_EQ(loop.stack().state(), FlightState::Hold);
    EXPECT_EQ(loop.stack().routeLegsLeft(), 0u);
    int reached = 0;
    for (const auto& e : loop.stack().takeEvents())
        reached += e.text == "target reached";
    EXPECT_EQ(reached, 1) << "the corners read as arrivals";
    loop.runFor(2.0);
    EXPECT_LT((loop.sim().groundTruth().position - route.back()).norm(), 0.15);
}

TEST(FlightStack, AnotherCommandEndsARoute) {
    ClosedLoop loop("arena", 15, FlightStackConfig{});
    takeOff(loop);
    const Eigen::Vector3d p = loop.stack().status().estimate.position;
    ASSERT_TRUE(
        loop.stack().followRoute({p + Eigen::Vector3d(2, 0, 0), p + Eigen::Vector3d(2, 2, 0),
                                  p + Eigen::Vector3d(0, 2, 0)}));
    loop.runFor(1.0);
    ASSERT_TRUE(loop.stack().hold());
    EXPECT_EQ(loop.stack().routeLegsLeft(), 0u);
    loop.runFor(6.0);
    EXPECT_EQ(loop.stack().state(), FlightState::Hold);
    EXPECT_LT(loop.sim().groundTruth().position.y() - p.y(), 0.3) << "flew on to the second leg";
    // A GOTO replaces the rest of a route too.
    ASSERT_TRUE(
        loop.stack().followRoute({p + Eigen::Vector3d(1, 0, 0), p + Eigen::Vector3d(1, 2, 0)}));
    ASSERT_TRUE(loop.stack().goTo(p));
    EXPECT_EQ(loop.stack().routeLegsLeft(), 0u);
    EXPECT_EQ(loop.stack().goal(), p);
}

TEST(FlightStack, ARouteIsRefusedAsAGotoWouldBe) {
    FlightStackConfig cfg;
    cfg.geofence = Geofence{{-3.5, -5.5, 0}, {15.5, 5.5, 7.5}};
    ClosedLoop loop("arena", 16, cfg);
    loop.runFor(0.5);
    EXPECT_EQ(loop.stack().followRoute({{1, 0, 1}}).error, "state not airborne");
    takeOff(loop);
    const Eigen::Vector3d p = loop.stack().status().estimate.position;
    EXPECT_EQ(loop.stack().followRoute({}).error, "range the route has no waypoints");
    EXPECT_EQ(loop.stack().followRoute({p + Eigen::Vector3d(1, 0, 0), {1, 8, 1.5}}).error,
              "range outside geofence");
    ClosedLoop open("arena", 16, FlightStackConfig{});
    takeOff(open);
    const Eigen::Vector3d q = open.stack().status().estimate.position;
    EXPECT_EQ(open.stack()
                  .followRoute({q + Eigen::Vector3d(1, 0, 0), q + Eigen::Vector3d(1, 30, 0)})
                  .error,
              "range route leg 2 is 30.0 m, over the 25.0 m limit");
    EXPECT_EQ(open.stack().state(), FlightState::Hold);
    EXPECT_EQ(loop.stack().state(), FlightState::Hold);  // a refusal changes nothing
}

TEST(FlightStack, VerticalGuardRefusesAClimbIntoAnObstacle) {
    ClosedLoop loop("arena", 10, FlightStackConfig{});
    takeOff(loop);
    const Eigen::Vector3d p = loop.stack().status().estimate.position;
    loop.stack().setObstaclePoints({p + Eigen::Vector3d(0.1, 0, 0.7)});  // a beam 0.4 m over
    loop.runFor(0.05);
    EXPECT_TRUE(loop.stack().status().vertical.climb_blocked);
    const auto r = loop.stack().move({0, 0, 1.0});
    EXPECT_FALSE(r);
    EXPECT_NE(r.error.find("blocked climb"), std::string::npos);
    EXPECT_TRUE(loop.stack().move({0, 0, -0.5}));
}

TEST(Frames, ATiltRequestLeansTheThrustThatWay) {
    double roll = 0, pitch = 0;
    tiltToRollPitch(0.1, 0, 0, roll, pitch);  // lean to +x
    EXPECT_GT((bodyToWorld(roll, pitch, 0) * Eigen::Vector3d::UnitZ()).x(), 0);
    tiltToRollPitch(0, 0.1, 0, roll, pitch);  // lean to +y
    EXPECT_GT((bodyToWorld(roll, pitch, 0) * Eigen::Vector3d::UnitZ()).y(), 0);
    tiltToRollPitch(0.1, 0, 1.5707963, roll, pitch);  // facing +y, lean to +x = to the right
    EXPECT_GT((bodyToWorld(roll, pitch, 1.5707963) * Eigen::Vector3d::UnitZ()).x(), 0.09);
}

}  // namespace
}  // namespace kestrel::control

namespace kestrel::control {
namespace {

TEST(FlightStack, SonarLossHandsOverToTheBaroAndLandingStillWorks) {
    testing::ClosedLoop loop("arena", 12, FlightStackConfig{});
    loop.runFor(1.0);
    ASSERT_TRUE(loop.stack().takeoff(1.5));
    loop.runUntil(loop.sim().time() + 20,
                  [&] { return loop.stack().state() == FlightState::Hold; });
    loop.stack().takeEvents();
    loop.sim().injectFault(sim::SensorId::Sonar, sim::FaultKind::Timeout);
    loop.runFor(3.0);
    EXPECT_EQ(loop.stack().status().height.source, HeightSource::Baro);
    EXPECT_TRUE(hasEvent(loop.stack().takeEvents(), "height from barometer"));
    EXPECT_NEAR(loop.sim().groundTruth().position.z(), 1.5, 0.3);
    ASSERT_TRUE(loop.stack().land());
    loop.runUntil(loop.sim().time() + 40,
                  [&] { return loop.stack().state() == FlightState::Landed; });
    EXPECT_EQ(loop.stack().state(), FlightState::Landed);
    EXPECT_TRUE(loop.sim().groundTruth().landed);
    EXPECT_FALSE(loop.sim().groundTruth().collided);
}

// The fault campaign's sonar timeout cleared mid-descent: the landing began blind (its target
// from the floor offset), then the regained lock re-seated the floor offset on a baro height that
// the ground effect had moved by half a metre. The vehicle reached the stale target 0.6 m above
// the real floor and hovered there until the battery ran out. The descent must follow the
// ground the sonar sees again, whatever the moment the sonar comes back. (This harness's
// stand-in fixes do not reproduce the endless hover; the daemon test
// OnboardDaemon.SonarBackDuringABlindLandingTheMissionStillLands does, and fails without the
// change. Here the landing must complete, on the floor, for several outage lengths.)
TEST(FlightStack, SonarBackDuringABlindLandingTheDescentFollowsTheMeasuredGround) {
    for (const double outage : {2.5, 3.5, 4.0}) {
        SCOPED_TRACE("sonar out for " + std::to_string(outage) + " s");
        testing::ClosedLoop loop("arena", 1, FlightStackConfig{});
        takeOff(loop, 1.0);
        ASSERT_TRUE(loop.stack().goTo(Eigen::Vector3d(5, 2, 1)));
        loop.runFor(0.5);
        loop.stack().takeEvents();
        loop.trace = std::getenv("KESTREL_TRACE") != nullptr;
        loop.sim().injectFault(sim::SensorId::Sonar, sim::FaultKind::Timeout);
        loop.runUntil(loop.sim().time() + 5,
                      [&] { return loop.stack().status().height.source == HeightSource::Baro; });
        ASSERT_TRUE(loop.stack().land());
        loop.runFor(outage - 0.5);
        loop.sim().clearFault(sim::SensorId::Sonar);
        // The regained lock must not run away: the floor offset once absorbed the vehicle's
        // own climb (the estimate stayed on the landing target while the vehicle rose from
        // 0.4 m to 1.15 m). The estimate must stay on the true height once the hand-over blend
        // has mostly decayed (1 s on; its time constant is 1.5 s), and the vehicle must not climb
        // back up. Bound 0.35 m: the touch-down stop does not show in the simulator's
        // accelerometer, so after a blind touch-down at ~0.6 m/s the estimator still believes in
        // the descent and the velocity loop lifts the vehicle off by up to ~0.3 m before it settles
        // (a simulator limitation, left alone here).
        const double t_back = loop.sim().time();
        const double z_back = loop.sim().groundTruth().position.z();
        double z_max = z_back, est_err = 0;
        loop.runUntil(loop.sim().time() + 40, [&] {
            z_max = std::max(z_max, loop.sim().groundTruth().position.z());
            if (loop.sim().time() > t_back + 1.0 && !loop.sim().groundTruth().landed)
                est_err = std::max(est_err, std::abs(loop.stack().status().estimate.position.z() -
                                                     loop.sim().groundTruth().position.z()));
            return loop.stack().state() == FlightState::Landed;
        });
        std::printf(
            "[height] sonar back after %.1f s of a blind landing at z %.2f m: highest "
            "%.2f m afterwards, worst |estimate - true z| %.3f m\n",
            outage, z_back, z_max, est_err);
        EXPECT_LT(z_max, z_back + 0.35);
        EXPECT_LT(est_err, 0.3);
        EXPECT_EQ(loop.stack().state(), FlightState::Landed);
        loop.runFor(2.0);  // motors off a few cm up: the airframe settles onto its feet
        EXPECT_TRUE(loop.sim().groundTruth().landed);
        EXPECT_FALSE(loop.sim().groundTruth().collided);
    }
}

}  // namespace
}  // namespace kestrel::control
