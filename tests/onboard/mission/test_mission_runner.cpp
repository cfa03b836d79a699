// MissionRunner: one command at a time, waits, refusals and timeouts, driven by a fake clock.
#include <gtest/gtest.h>

#include "kestrel/mission/mission_runner.h"

namespace kestrel::mission {
namespace {

MissionScript script(const std::string& text) {
    std::string error;
    auto m = parseMission(text, "t.rllc", &error);
    EXPECT_TRUE(m) << error;
    return m ? *m : MissionScript{};
}

MissionProgress progress(bool ready, bool reached) {
    MissionProgress p;
    p.ready = ready;
    p.target_reached = reached;
    return p;
}

rllc::Message ok(const std::string& verb) {
    return rllc::makeOk(verb);
}

TEST(MissionRunner, SendsEachCommandOnceAndWaitsForItsReply) {
    MissionRunner r(script("TAKEOFF 1\nGOTO 1 0 1\nLAND\n"));
    auto m = r.poll(0.0, {});
    ASSERT_TRUE(m);
    EXPECT_EQ(m->verb, "TAKEOFF");
    EXPECT_FALSE(r.poll(0.1, {}));  // no reply yet: nothing more
    r.onReply(0.2, ok("TAKEOFF"));
    m = r.poll(0.3, {});
    ASSERT_TRUE(m);
    EXPECT_EQ(m->verb, "GOTO");
    r.onReply(0.3, ok("GOTO"));
    m = r.poll(0.4, {});
    ASSERT_TRUE(m);
    EXPECT_EQ(m->verb, "LAND");
    EXPECT_FALSE(r.finished());
    r.onReply(0.5, ok("LAND"));
    EXPECT_TRUE(r.completed());
    EXPECT_FALSE(r.poll(0.6, {}));
}

TEST(MissionRunner, WaitSecondsUsesTheCallersClock) {
    MissionRunner r(script("WAIT 2\nLAND\n"));
    EXPECT_FALSE(r.poll(10.0, {}));
    EXPECT_FALSE(r.poll(11.9, {}));
    EXPECT_FALSE(r.poll(12.0, {}));   // the wait ends here...
    const auto m = r.poll(12.0, {});  // ...and the next command goes out
    ASSERT_TRUE(m);
    EXPECT_EQ(m->verb, "LAND");
}

TEST(MissionRunner, WaitReachedWaitsForTheVehicleOrTimesOut) {
    MissionRunner r(script("WAIT reached\nLAND\n"), 30.0);
    EXPECT_FALSE(r.poll(0.0, progress(true, false)));
    EXPECT_FALSE(r.poll(29.0, progress(true, false)));
    EXPECT_FALSE(r.poll(29.5, progress(true, true)));
    EXPECT_EQ(r.poll(29.5, progress(true, false))->verb, "LAND");

    MissionRunner late(script("WAIT reached\nLAND\n"), 30.0);
    late.poll(0.0, progress(true, false));
    late.poll(30.5, progress(true, false));
    EXPECT_TRUE(late.failed());
    EXPECT_EQ(late.failure(), "line 1: WAIT reached timed out after 30 s");
}

TEST(MissionRunner, WaitReachedFailsAtOnceWhenTheGoalWasAbandoned) {
    // Collision avoidance leaves the vehicle holding short of the waypoint: that hold is not
    // arrival, and the mission must not go on to the next waypoint as if it were.
    MissionRunner r(script("WAIT reached\nLAND\n"), 30.0);
    MissionProgress p;
    p.target_reached = true;  // holding, but where the push left it
    p.target_abandoned = "collision avoidance stopped the GOTO at (1, 2, 1.5)";
    EXPECT_FALSE(r.poll(1.0, p));
    EXPECT_TRUE(r.failed());
    EXPECT_EQ(r.failure(),
              "line 1: WAIT reached: collision avoidance stopped the GOTO at (1, 2, 1.5)");
    EXPECT_FALSE(r.poll(2.0, {}));

    // A timed WAIT does not claim arrival: an abandonment does not fail it.
    MissionRunner timed(script("WAIT 2\nLAND\n"));
    EXPECT_FALSE(timed.poll(0.0, p));
    EXPECT_FALSE(timed.poll(2.0, p));
    EXPECT_FALSE(timed.failed());
    EXPECT_EQ(timed.poll(2.0, p)->verb, "LAND");
}

TEST(MissionRunner, ARefusalEndsTheMissionWithTheReason) {
    MissionRunner r(script("TAKEOFF 1\nGOTO 99 0 1\nLAND\n"));
    r.poll(0, {});
    r.onReply(0, ok("TAKEOFF"));
    r.poll(1, {});
    r.onReply(1, rllc::makeErr(rllc::ErrorCode::Range, "outside geofence"));
    EXPECT_TRUE(r.failed());
    EXPECT_FALSE(r.completed());
    EXPECT_EQ(r.failure(), "line 2: GOTO refused: ERR range outside geofence");
    EXPECT_FALSE(r.poll(2, {}));
}

TEST(MissionRunner, WaitsForTheVehicleToBeReadyBeforeTheFirstCommand) {
    MissionRunner r(script("TAKEOFF 1\nLAND\n"), 10.0);
    EXPECT_FALSE(r.poll(0.0, progress(false, false)));
    EXPECT_FALSE(r.poll(5.0, progress(false, false)));
    const auto m = r.poll(6.0, progress(true, false));
    ASSERT_TRUE(m);
    EXPECT_EQ(m->verb, "TAKEOFF");

    MissionRunner never(script("TAKEOFF 1\n"), 10.0);
    never.poll(0.0, progress(false, false));
    never.poll(10.5, progress(false, false));
    EXPECT_TRUE(never.failed());
    EXPECT_EQ(never.failure(), "the vehicle did not become ready within 10 s");
}

}  // namespace
}  // namespace kestrel::mission
