// Height in closed loop (the FlightStack flies kestrel::sim's vehicle, fixes from the SLAM
// stand-in of closed_loop.h): the sonar lost and regained, and floor steps under the vehicle.
// Scored on the TRUE height against the planner's setpoint.
//
// The bound, 0.15 m: while the sonar is out the height is the barometer's (filtered noise
// σ ≈ 4 cm, the 0.1 m ADC step, the bias learned under the sonar, ≈ 3.5 cm of drift in 3 s),
// so the vehicle may sit up to about a decimetre off during the gap; the sonar's return must
// bring it back, never add to it. Before the re-anchoring against the baro-inertial reference,
// the regained lock absorbed the vehicle's own climb into the floor offset: 1.1–1.8 m above
// the target while the estimate said it was on target.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "closed_loop.h"

namespace kestrel::control {
namespace {

using testing::ClosedLoop;
using testing::takeOff;

constexpr double kBound = 0.15;  // m, see above

// Runs `seconds` and returns the worst |true z − setpoint z| over them.
double worstHeightError(ClosedLoop& loop, double seconds) {
    double worst = 0;
    const double end = loop.sim().time() + seconds;
    while (loop.sim().time() < end - 1e-9) {
        loop.runFor(0.01);
        worst = std::max(worst, std::abs(loop.sim().groundTruth().position.z() -
                                         loop.stack().status().setpoint.position.z()));
    }
    return worst;
}

// Sonar timeout or garbage for 3 s during a climb (1.0 → 2.5 m) or a hover (1.5 m), then back:
// after the return the true height stays within kBound of the setpoint and ends on it.
TEST(HeightClosedLoop, SonarLostAndRegainedDuringAClimbOrHoverKeepsTheTrueHeight) {
    for (const sim::FaultKind kind : {sim::FaultKind::Timeout, sim::FaultKind::Garbage}) {
        for (const bool climb : {true, false}) {
            const std::string what =
                std::string(kind == sim::FaultKind::Timeout ? "timeout" : "garbage") +
                (climb ? " during a climb" : " in a hover");
            SCOPED_TRACE(what);
            ClosedLoop loop("arena", 5, FlightStackConfig{});
            takeOff(loop, climb ? 1.0 : 1.5);
            if (climb) {
                ASSERT_TRUE(loop.stack().goTo(Eigen::Vector3d(0, 0, 2.5)));
                loop.runFor(0.8);
            } else {
                loop.runFor(2.0);
            }
            loop.sim().injectFault(sim::SensorId::Sonar, kind);
            const double during = worstHeightError(loop, 3.0);
            loop.sim().clearFault(sim::SensorId::Sonar);
            const double after = worstHeightError(loop, 12.0);
            const double final_err = std::abs(loop.sim().groundTruth().position.z() -
                                              loop.stack().status().setpoint.position.z());
            std::printf(
                "[height] sonar %s: worst |z - sp| during %.3f m, after %.3f m, final "
                "%.3f m, floor offset %.2f m\n",
                what.c_str(), during, after, final_err, loop.stack().status().height.floor_offset);
            EXPECT_LT(after, kBound);
            EXPECT_LT(final_err, 0.06);
            EXPECT_NEAR(loop.stack().status().height.floor_offset, 0.0, 0.06);
            EXPECT_FALSE(loop.sim().groundTruth().collided);
        }
    }
}

// The pit (the seed's §6.5.2): take off at the bottom of a 1.5 m pit, fly out over the rim at
// 2.5 m and 2.0 m above the pit floor (1.0 / 0.5 m above the room's floor), hold, and back in.
// The sonar's step is the floor's, not the vehicle's: the height above the take-off floor is
// held throughout, and the floor offset ends at the room's floor, then back at the pit's.
TEST(HeightClosedLoop, AFloorStepUnderTheVehicleMovesTheFloorOffsetNotTheHeight) {
    for (const double h : {2.5, 2.0}) {
        SCOPED_TRACE("at " + std::to_string(h) + " m");
        ClosedLoop loop("pit", 2, FlightStackConfig{});
        takeOff(loop, h);
        ASSERT_TRUE(loop.stack().goTo(Eigen::Vector3d(5.5, 0.5, h)));
        const double out = worstHeightError(loop, 20.0);
        const double room_floor = loop.stack().status().height.floor_offset;
        const double above_room = loop.stack().status().height.above_ground;
        const double x_out = loop.sim().groundTruth().position.x();
        ASSERT_TRUE(loop.stack().goTo(Eigen::Vector3d(0.3, 0.2, h)));
        const double back = worstHeightError(loop, 20.0);
        const double x_back = loop.sim().groundTruth().position.x();
        std::printf(
            "[height] pit rim at %.1f m: worst |z - sp| out %.3f m (x %.1f, floor offset "
            "%.2f m, above ground %.2f m), back in %.3f m (x %.1f, floor offset %.2f m)\n",
            h, out, x_out, room_floor, above_room, back, x_back,
            loop.stack().status().height.floor_offset);
        EXPECT_GT(x_out, 5.0);
        EXPECT_LT(x_back, 0.8);
        EXPECT_LT(out, kBound);
        EXPECT_LT(back, kBound);
        EXPECT_NEAR(room_floor, 1.5, 0.1);
        EXPECT_NEAR(loop.stack().status().height.floor_offset, 0.0, 0.1);
        EXPECT_FALSE(loop.sim().groundTruth().collided);
    }
}

// Holding with the sonar's cone on the pit's rim (its nearest echo the rim's corner, which
// moves with every gust): the seed's step filter and the INS-gated edge took the corner's
// slant range changes for height changes (the daemon's pit mission, baseline: 0.72 m low at
// 2.5 m, a collision lower down). Held within kBound now, on both sides of the rim.
TEST(HeightClosedLoop, HoldingOverThePitRimKeepsTheHeight) {
    for (const double h : {2.5, 2.1}) {
        SCOPED_TRACE("at " + std::to_string(h) + " m");
        ClosedLoop loop("pit", 1, FlightStackConfig{});
        takeOff(loop, h);
        double worst = 0;
        for (const double x : {1.7, 2.1, 2.5}) {
            ASSERT_TRUE(loop.stack().goTo(Eigen::Vector3d(x, 0.0, h)));
            worst = std::max(worst, worstHeightError(loop, 14.0));
        }
        std::printf(
            "[height] holding over the pit rim at %.1f m: worst |z - sp| %.3f m, floor "
            "offset %.2f m\n",
            h, worst, loop.stack().status().height.floor_offset);
        EXPECT_LT(worst, kBound);
        EXPECT_NEAR(loop.stack().status().height.floor_offset, 1.5, 0.1);
        EXPECT_FALSE(loop.sim().groundTruth().collided);
    }
}

}  // namespace
}  // namespace kestrel::control
