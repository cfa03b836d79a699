// VehicleStack's failsafes in the closed loop (simulated arena, deterministic SLAM):
// - collision avoidance: a GOTO that PieEye stops short of its goal is reported abandoned, and
//   the hold where the push left the vehicle is not "target reached" (a mission once skipped a
//   waypoint silently this way); a new GOTO clears the abandonment; a LiDAR timeout's hold
//   abandons the GOTO the same way;
// - low battery: a return that avoidance stops short lands there and says so (it once read as
//   "over the take-off point"); a critical battery's landing refuses all but LAND and ESTOP.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "kestrel/sim/scenario.h"
#include "kestrel/sim/scenario_config.h"
#include "kestrel/sim/simulator.h"
#include "options.h"
#include "sim_backend.h"
#include "slam_engine_doubles.h"
#include "vehicle_stack.h"

namespace kestrel::daemon {
namespace {

struct Flight {
    explicit Flight(const sim::Scenario& scenario)
        : sim(sim::buildWorld(scenario), sim::simulatorConfigFor(scenario, 1)),
          stack(deterministic(stackConfigFor(scenario, Options{}))) {}
    Flight(const sim::Scenario& scenario, std::unique_ptr<slam::SlamEngine> engine)
        : sim(sim::buildWorld(scenario), sim::simulatorConfigFor(scenario, 1)),
          stack(deterministic(stackConfigFor(scenario, Options{})), std::move(engine)) {}

    // SLAM on its thread, but its results reach the loop at fixed frames: the same flight on
    // every run and machine.
    static VehicleStackConfig deterministic(VehicleStackConfig c) {
        c.slam_timing = SlamTiming::Deterministic;
        return c;
    }

    // Steps until `done` holds or `seconds` of simulated time pass; true if `done` held.
    template <typename Done>
    bool flyUntil(double seconds, Done done) {
        const auto steps = static_cast<int>(seconds / sim.stepDt());
        for (int i = 0; i < steps; ++i) {
            sensors::SensorFrame frame = sim.step(command);
            // The simulated monitor's reading, or the test's charge in its place.
            if (!battery_percent) frame.battery.reset();
            if (frame.battery) frame.battery->percent = *battery_percent;
            command = stack.process(frame);
            for (auto& e : stack.takeEvents())
                events.push_back(e.event.text);
            if (done()) return true;
        }
        return false;
    }

    bool said(const std::string& text) const {
        return std::any_of(events.begin(), events.end(),
                           [&](const std::string& e) { return e.find(text) != std::string::npos; });
    }

    sim::Simulator sim;
    VehicleStack stack;
    sensors::VehicleCommand command;
    std::optional<double> battery_percent;  // nullopt: no battery monitor
    std::vector<std::string> events;        // every stack event's text, in order
};

// The arena's vehicle, taken off to a 1.5 m hover over the take-off point (0, 0).
class VehicleStackFailsafes : public ::testing::Test {
  protected:
    void SetUp() override {
        std::string error;
        const auto scenario = sim::loadScenario("arena", &error);
        ASSERT_TRUE(scenario) << error;
        flight = std::make_unique<Flight>(*scenario);
        Flight& f = *flight;
        ASSERT_TRUE(f.flyUntil(20, [&] { return f.stack.ready(); })) << "checklist never passed";
        ASSERT_TRUE(f.stack.command([](control::FlightStack& s) { return s.takeoff(1.5); }));
        ASSERT_TRUE(f.flyUntil(30, [&] { return f.stack.targetReached(); })) << "take-off";
    }
    std::unique_ptr<Flight> flight;
};

// Scans that arrive but match nothing (plausible ranges that fit no map: a LiDAR the frame check
// cannot fault): the estimator coasts on the IMU, and when localisation is not restored within
// relocalise_after_s the safety monitor starts a new map (Table 5.2), which localises again.
TEST(VehicleStackLocalisation, UnmatchedScansCoastOnTheImuThenStartANewMap) {
    std::string error;
    const auto scenario = sim::loadScenario("arena", &error);
    ASSERT_TRUE(scenario) << error;
    auto blind = std::make_shared<std::atomic<bool>>(false);
    Flight f(*scenario, std::make_unique<test::BlindableEngine>(
                            slam::makeSlam("kestrel", slam::SlamConfig{}), blind));
    ASSERT_TRUE(f.flyUntil(20, [&] { return f.stack.ready(); })) << "checklist never passed";
    ASSERT_TRUE(f.stack.command([](control::FlightStack& s) { return s.takeoff(1.0); }));
    ASSERT_TRUE(f.flyUntil(30, [&] { return f.stack.targetReached(); })) << "take-off";
    blind->store(true);
    ASSERT_TRUE(f.flyUntil(5, [&] { return f.said("localisation error: INS only"); }));
    ASSERT_TRUE(f.flyUntil(10, [&] { return f.stack.slamResets() > 0; }))
        << "no new map while localisation stayed lost";
    EXPECT_TRUE(f.said("localisation not restored after")) << "the new map is said";
    blind->store(false);
    EXPECT_TRUE(f.flyUntil(15, [&] { return f.said("localisation restored"); }));
    ASSERT_TRUE(f.stack.command([](control::FlightStack& s) { return s.land(); }));
    EXPECT_TRUE(
        f.flyUntil(40, [&] { return f.stack.snapshot().state == control::FlightState::Landed; }));
}

TEST_F(VehicleStackFailsafes, AGotoStoppedShortByAvoidanceIsAbandonedNotReached) {
    Flight& f = *flight;
    EXPECT_FALSE(f.stack.targetAbandoned());

    // The arena's column stands at (2, 5), radius 0.3 m: this goal is 0.7 m from its surface,
    // inside PieEye's first level (1.5 m), so the push stops the vehicle before the goal.
    const Eigen::Vector3d goal(2.0, 4.0, 1.5);
    ASSERT_TRUE(f.stack.command([&](control::FlightStack& s) { return s.goTo(goal); }));
    bool reached = false;
    const bool abandoned = f.flyUntil(30, [&] {
        reached = reached || f.stack.targetReached();
        return f.stack.targetAbandoned().has_value();
    });
    ASSERT_TRUE(abandoned) << "avoidance never stopped the GOTO";
    EXPECT_FALSE(reached) << "the GOTO read as reached before it was abandoned";
    const std::string why = *f.stack.targetAbandoned();
    EXPECT_NE(why.find("collision avoidance stopped the GOTO at ("), std::string::npos) << why;
    EXPECT_NE(why.find("m short of (2.00, 4.00, 1.50)"), std::string::npos) << why;
    EXPECT_TRUE(f.said(why)) << "the operator is not told (MSG) where avoidance stopped the GOTO";
    EXPECT_GT((f.stack.snapshot().position - goal).norm(), 0.15);

    // Holding where the push left it, settled: still not reached, still abandoned.
    f.flyUntil(3, [] { return false; });
    EXPECT_FALSE(f.stack.targetReached());
    EXPECT_TRUE(f.stack.targetAbandoned());

    // A new goal, clear of the column, replaces it and is reached.
    ASSERT_TRUE(f.stack.command([](control::FlightStack& s) { return s.goTo({2.0, 1.5, 1.5}); }));
    EXPECT_FALSE(f.stack.targetAbandoned());
    EXPECT_TRUE(f.flyUntil(30, [&] { return f.stack.targetReached(); }));
}

// Head-on towards the column (centre (2, 5), radius 0.3 m), a goal 1.4 m from its surface, just
// inside PieEye's first level (1.5 m): avoidance stops the approach 0.07 m before it — within the
// 0.15 m in which a hold counts as arrival. That is the goal reached, not abandoned (it failed
// a mission of the seed's system, honest sensors, seed 3).
TEST_F(VehicleStackFailsafes, AGotoStoppedWithinReachOfItsGoalIsReached) {
    Flight& f = *flight;
    ASSERT_TRUE(f.stack.command([&](control::FlightStack& s) { return s.goTo({2.0, 0.0, 1.5}); }));
    ASSERT_TRUE(f.flyUntil(30, [&] { return f.stack.targetReached(); }));
    const Eigen::Vector3d goal(2.0, 3.3, 1.5);
    ASSERT_TRUE(f.stack.command([&](control::FlightStack& s) { return s.goTo(goal); }));
    f.flyUntil(1, [] { return false; });  // under way
    ASSERT_FALSE(f.stack.targetReached());
    f.flyUntil(30, [&] { return f.stack.targetReached() || f.stack.targetAbandoned(); });
    EXPECT_TRUE(f.stack.targetReached())
        << f.stack.targetAbandoned().value_or("never reached, not abandoned");
    EXPECT_FALSE(f.stack.targetAbandoned());
    EXPECT_LT((f.stack.snapshot().position - goal).norm(), 0.15);
    EXPECT_FALSE(f.said("collision avoidance stopped the GOTO"));
}

// A LiDAR outage mid-GOTO: the safety monitor holds, and the hold is the GOTO abandoned, not
// reached — a mission's WAIT reached once passed on it and flew the next legs on the IMU alone,
// down the hall's corridor into a wall.
TEST_F(VehicleStackFailsafes, AGotoHeldByALidarTimeoutIsAbandonedNotReached) {
    Flight& f = *flight;
    const Eigen::Vector3d goal(4.0, 0.0, 1.5);
    ASSERT_TRUE(f.stack.command([&](control::FlightStack& s) { return s.goTo(goal); }));
    f.flyUntil(2, [] { return false; });  // under way
    f.sim.injectFault(sim::SensorId::Lidar, sim::FaultKind::Timeout);
    bool reached = false;
    const bool abandoned = f.flyUntil(3, [&] {
        reached = reached || f.stack.targetReached();
        return f.stack.targetAbandoned().has_value();
    });
    ASSERT_TRUE(abandoned) << "the LiDAR timeout's hold did not abandon the GOTO";
    EXPECT_FALSE(reached);
    EXPECT_TRUE(f.said("LiDAR timeout (no data for"));
    const std::string why = *f.stack.targetAbandoned();
    EXPECT_NE(why.find("LiDAR timeout stopped the GOTO at ("), std::string::npos) << why;
    EXPECT_NE(why.find("m short of (4.00, 0.00, 1.50)"), std::string::npos) << why;
    EXPECT_TRUE(f.said(why)) << "the operator is not told where the GOTO stopped";
    // Holding, settled: still not reached.
    f.flyUntil(3, [] { return false; });
    EXPECT_EQ(f.stack.snapshot().state, control::FlightState::Hold);
    EXPECT_FALSE(f.stack.targetReached());
    EXPECT_TRUE(f.stack.targetAbandoned());
}

TEST_F(VehicleStackFailsafes, ALowBatteryReturnStoppedShortLandsThereAndSaysWhy) {
    Flight& f = *flight;

    // Past the end of the left ledge (x 6..12, y 3..6, 2 m high), clear of everything: the
    // straight way home from there, at 1.5 m, runs into the ledge's end face (x = 12, y ≈ 3.7).
    for (const Eigen::Vector3d& p :
         {Eigen::Vector3d(14.0, 1.3, 1.5), Eigen::Vector3d(14.0, 4.3, 1.5)}) {
        ASSERT_TRUE(f.stack.command([&](control::FlightStack& s) { return s.goTo(p); }));
        ASSERT_TRUE(f.flyUntil(60, [&] { return f.stack.targetReached(); }))
            << "never reached (" << p.transpose() << ")";
    }
    ASSERT_FALSE(f.stack.targetAbandoned());

    f.battery_percent = 19.5;  // below the low-battery level: return to the take-off point
    const bool down = f.flyUntil(120, [&] {
        return f.stack.snapshot().state == control::FlightState::Landed ||
               f.sim.groundTruth().collided;
    });
    ASSERT_TRUE(f.said("returning to the take-off point")) << "no return started";
    ASSERT_TRUE(down) << "never landed";
    EXPECT_FALSE(f.sim.groundTruth().collided);
    EXPECT_TRUE(f.said("battery low: the return failed, collision avoidance stopped the GOTO at"));
    EXPECT_FALSE(f.said("over the take-off point"));
    // Where it stopped, short of the ledge, not home.
    const Eigen::Vector3d at = f.stack.snapshot().position;
    EXPECT_GT(at.head<2>().norm(), 5.0) << at.transpose();
    EXPECT_GT(at.x(), 12.0) << at.transpose();
}

// Critical battery: the landing it commands cannot be stopped by a HOLD or a new goal (nothing
// would command it again: the critical level is latched), only LAND and ESTOP pass.
TEST_F(VehicleStackFailsafes, ACriticalBatteryLandingRefusesEveryCommandButLandAndEstop) {
    Flight& f = *flight;
    ASSERT_TRUE(f.stack.command([](control::FlightStack& s) { return s.goTo({2.0, 1.5, 1.5}); }));
    f.battery_percent = 7.5;
    ASSERT_TRUE(
        f.flyUntil(1, [&] { return f.stack.snapshot().state == control::FlightState::Land; }));
    EXPECT_TRUE(f.said("battery critical (7.5 %): landing now"));
    for (const char* verb : {"HOLD", "GOTO", "MOVE", "VEL", "YAW", "ROTATE", "TAKEOFF"}) {
        const auto why = f.stack.refusal(verb);
        ASSERT_TRUE(why) << verb << " was let through";
        EXPECT_EQ(*why, "state battery critical: landing (only LAND and ESTOP accepted)");
    }
    EXPECT_FALSE(f.stack.refusal("LAND"));
    EXPECT_FALSE(f.stack.refusal("ESTOP"));
    ASSERT_TRUE(
        f.flyUntil(60, [&] { return f.stack.snapshot().state == control::FlightState::Landed; }));
    EXPECT_FALSE(f.sim.groundTruth().collided);
    // Down: the flight stack and the checklist decide again (the battery item refuses TAKEOFF).
    EXPECT_FALSE(f.stack.refusal("HOLD"));
    const auto takeoff = f.stack.refusal("TAKEOFF");
    ASSERT_TRUE(takeoff);
    EXPECT_EQ(takeoff->rfind("state preflight battery", 0), 0u) << *takeoff;
}

}  // namespace
}  // namespace kestrel::daemon
