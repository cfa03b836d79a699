// The evaluation flight's route (slam_eval_flight.h): legs clipped against the world with the
// planning clearance, so the scripted loop flies collision-free in the 2.4 m corridor of `hall`
// and among the cables and machines of `workshop` (both used to end in a collision after 2.3 s and
// 11.3 s), while the open arena's route stays exactly the published one.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <string>

#include "kestrel/sim/scenario.h"
#include "kestrel/sim/world.h"
#include "slam_eval_flight.h"

namespace {

using kestrel::tool::SimFlight;
using kestrel::tool::SimFlightPlan;

std::unique_ptr<kestrel::sim::World> world(const std::string& name) {
    std::string err;
    const auto scenario = kestrel::sim::loadScenario(name, &err);
    if (!scenario) ADD_FAILURE() << err;
    return scenario ? kestrel::sim::buildWorld(*scenario) : nullptr;
}

SimFlight fly(const std::string& scenario, double seconds) {
    SimFlightPlan plan;
    plan.scenario = scenario;
    plan.seconds = seconds;
    // The route does not depend on the scan rate (PieEye then sees a scan every 0.1 s): 10 Hz
    // instead of 40 keeps the flights short under the sanitizers' Debug build.
    plan.lidar_rate_hz = 10;
    return kestrel::tool::recordSimFlight(plan);
}

TEST(SlamEvalFlightRoute, ClipLegStopsTheClearanceShortOfAWall) {
    const auto hall = world("hall");  // corridor x -2..10, walls' faces at y = ±1.2, ceiling 3 m
    ASSERT_TRUE(hall);
    const Eigen::Vector3d start(0, 0, 1.5);
    const Eigen::Vector3d sideways =
        kestrel::tool::clipLeg(*hall, start, Eigen::Vector3d(0, 3, 1.5), 0.9);
    EXPECT_NEAR(sideways.y(), 1.2 - 0.9, 0.051);  // within one 5 cm sample
    EXPECT_LE(sideways.y(), 1.2 - 0.9 + 1e-9);
    EXPECT_DOUBLE_EQ(sideways.x(), 0);
    // Along the corridor nothing is in the way: the target itself.
    const Eigen::Vector3d along(5, 0, 1.5);
    EXPECT_EQ(kestrel::tool::clipLeg(*hall, start, along, 0.9), along);
    // Up into the ceiling (3 m): stops 0.9 m under it.
    EXPECT_NEAR(kestrel::tool::clipLeg(*hall, start, Eigen::Vector3d(0, 0, 5), 0.9).z(), 2.1,
                0.051);
    // A start that is already too close stays put.
    const Eigen::Vector3d tight(0, 1.0, 1.5);
    EXPECT_EQ(kestrel::tool::clipLeg(*hall, tight, Eigen::Vector3d(0, 0, 1.5), 0.9), tight);
}

TEST(SlamEvalFlightRoute, SlideLegKeepsTheFreeComponentsAlongAWall) {
    const auto hall = world("hall");
    ASSERT_TRUE(hall);
    // Diagonally into the corridor's left wall: the x and z of the leg are flown, y stops 0.9 m
    // from the wall.
    const Eigen::Vector3d start(0, 0, 1.5), target(3, 2, 1.8);
    const Eigen::Vector3d slid = kestrel::tool::slideLeg(*hall, start, target, 0.9);
    EXPECT_NEAR(slid.x(), 3, 1e-9);
    EXPECT_NEAR(slid.z(), 1.8, 1e-9);
    EXPECT_NEAR(slid.y(), 0.3, 0.051);
    EXPECT_FALSE(hall->intersectsSphere(slid, 0.9));
    // In the convex corridor the straight leg to it is free: planLeg flies all of it, where
    // clipLeg alone stops where the diagonal meets the clearance.
    const auto legs = kestrel::tool::planLeg(*hall, start, target, 0.9);
    ASSERT_EQ(legs.size(), 1u);
    EXPECT_TRUE(legs.front().isApprox(slid));
    EXPECT_LT(kestrel::tool::clipLeg(*hall, start, target, 0.9).x(), 0.5);
}

TEST(SlamEvalFlightRoute, PlanLegGoesRoundACableInStraightFreePieces) {
    const auto workshop = world("workshop");  // a cable hangs at x = 3, y = 0 down to z = 2.2
    ASSERT_TRUE(workshop);
    const Eigen::Vector3d start(2.1, 0, 2.0), target(3, 2, 2.5);
    EXPECT_EQ(kestrel::tool::clipLeg(*workshop, start, target, 0.9), start);  // no straight way
    const auto legs = kestrel::tool::planLeg(*workshop, start, target, 0.9);
    ASSERT_GE(legs.size(), 2u);
    EXPECT_LT((legs.back() - target).norm(), 0.2);
    Eigen::Vector3d from = start;
    for (const auto& p : legs) {  // every piece is a free straight line
        EXPECT_EQ(kestrel::tool::clipLeg(*workshop, from, p, 0.9), p);
        from = p;
    }
}

TEST(SlamEvalFlightRoute, HallAndWorkshopFlightsAreCollisionFree) {
    for (const char* scenario : {"hall", "workshop"}) {
        SCOPED_TRACE(scenario);
        const SimFlight f = fly(scenario, 30);
        EXPECT_FALSE(f.collided);
        EXPECT_GE(f.flight_seconds, 30 - 1e-6);
        EXPECT_GT(f.clipped_legs, 0u);  // the geometry shaped the route
        EXPECT_GE(f.route.size(), 3u);
        EXPECT_GT(f.min_clearance_m, 0.5);  // never closer than the vehicle's radius
        // It flew somewhere: the waypoints are not all the take-off hover point.
        double spread = 0;
        for (const auto& p : f.route)
            spread = std::max(spread, (p - f.route.front()).norm());
        EXPECT_GT(spread, 1.0);
    }
}

TEST(SlamEvalFlightRoute, ArenaRouteIsTheUnclippedLoop) {
    const SimFlight f = fly("arena", 15);
    EXPECT_FALSE(f.collided);
    EXPECT_EQ(f.clipped_legs, 0u);
    ASSERT_GE(f.route.size(), 2u);
    EXPECT_TRUE(f.route[0].isApprox(Eigen::Vector3d(3, 0, 2)));  // the loop's first two legs
    EXPECT_TRUE(f.route[1].isApprox(Eigen::Vector3d(3, 2, 2.5)));
}

TEST(SlamEvalFlightRoute, AClearanceBelowTheVehicleRadiusIsRefused) {
    SimFlightPlan plan;
    plan.clearance_m = 0.3;
    plan.seconds = 1;
    EXPECT_THROW(kestrel::tool::recordSimFlight(plan), std::runtime_error);
}

}  // namespace
