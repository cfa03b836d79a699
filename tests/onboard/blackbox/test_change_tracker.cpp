// ChangeTracker: one event per change of a sampled state, "<old> -> <new>", first value included.
#include <gtest/gtest.h>

#include "kestrel/blackbox/change_tracker.h"

using kestrel::blackbox::ChangeTracker;
namespace bb = kestrel::protocol::blackbox;

TEST(BlackboxChangeTracker, OneEventPerChangeWithOldAndNewValues) {
    ChangeTracker tracker;
    std::vector<bb::EventRecord> events;
    // A C string is a value, not a flag.
    EXPECT_TRUE(tracker.observe(0.0, "state", "flight_state", "landed", events));
    EXPECT_FALSE(tracker.observe(0.01, "state", "flight_state", "landed", events));
    EXPECT_TRUE(tracker.observe(0.5, "state", "flight_state", "takeoff", events));
    EXPECT_TRUE(tracker.observeFlag(0.5, "failsafe", "imu_lost", false, events));
    EXPECT_FALSE(tracker.observeFlag(0.6, "failsafe", "imu_lost", false, events));
    EXPECT_TRUE(tracker.observeFlag(0.7, "failsafe", "imu_lost", true, events));
    // Same name, another kind: its own state.
    EXPECT_TRUE(tracker.observe(0.7, "state", "imu_lost", "x", events));
    ASSERT_EQ(events.size(), 5u);
    EXPECT_EQ(events[0].detail, "landed");
    EXPECT_EQ(events[1].t, 0.5);
    EXPECT_EQ(events[1].kind, "state");
    EXPECT_EQ(events[1].name, "flight_state");
    EXPECT_EQ(events[1].detail, "landed -> takeoff");
    EXPECT_EQ(events[2].detail, "off");
    EXPECT_EQ(events[3].detail, "off -> on");
    EXPECT_EQ(events[3].kind, "failsafe");
    EXPECT_EQ(events[4].detail, "x");
}
