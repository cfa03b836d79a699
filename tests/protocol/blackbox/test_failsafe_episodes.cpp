// FailsafeEpisodes: the failsafes that happened in flight, with start and duration.
#include <gtest/gtest.h>

#include "kestrel/protocol/blackbox/failsafe_episodes.h"

namespace bb = kestrel::protocol::blackbox;

TEST(FailsafeEpisodes, FlagsOnTheGroundAreNoEpisode) {
    bb::FailsafeEpisodes f;
    // A log's first records: every flag's initial value, a sonar not reported yet.
    f.flag(0.0, "imu_lost", false);
    f.flag(0.0, "height_lost", true);
    f.flag(0.08, "height_lost", false);
    f.inFlight(2.0, true);
    f.inFlight(60.0, false);
    f.finish(70.0);
    EXPECT_TRUE(f.episodes().empty());
    EXPECT_TRUE(f.names().empty());
}

TEST(FailsafeEpisodes, AFlagInFlightHasItsStartAndDuration) {
    bb::FailsafeEpisodes f;
    f.flag(0.0, "height_lost", false);
    f.inFlight(2.0, true);
    f.flag(10.5, "height_lost", true);
    f.flag(12.0, "height_lost", false);
    f.flag(20.0, "height_lost", true);
    f.inFlight(25.0, false);  // lands with the flag still on: the episode ends with the flight
    f.flag(26.0, "height_lost", false);
    f.finish(30.0);
    ASSERT_EQ(f.episodes().size(), 2u);
    EXPECT_EQ(f.episodes()[0].name, "height_lost");
    EXPECT_DOUBLE_EQ(f.episodes()[0].start_s, 10.5);
    EXPECT_DOUBLE_EQ(f.episodes()[0].duration(), 1.5);
    EXPECT_FALSE(f.episodes()[0].open);
    EXPECT_DOUBLE_EQ(f.episodes()[1].start_s, 20.0);
    EXPECT_DOUBLE_EQ(f.episodes()[1].end_s, 25.0);
    EXPECT_FALSE(f.episodes()[1].open);
    EXPECT_EQ(f.names(), std::vector<std::string>{"height_lost"});
}

TEST(FailsafeEpisodes, AFlagOnAtTakeOffStartsThenAndOneStillOnAtTheEndIsOpen) {
    bb::FailsafeEpisodes f;
    f.flag(0.0, "localisation_lost", true);
    f.inFlight(3.0, true);
    f.flag(4.0, "vertical_guard", true);
    f.finish(9.0);
    f.finish(11.0);  // idempotent
    ASSERT_EQ(f.episodes().size(), 2u);
    EXPECT_EQ(f.episodes()[0].name, "localisation_lost");
    EXPECT_DOUBLE_EQ(f.episodes()[0].start_s, 3.0);
    EXPECT_DOUBLE_EQ(f.episodes()[0].end_s, 9.0);
    EXPECT_TRUE(f.episodes()[0].open);
    EXPECT_EQ(f.episodes()[1].name, "vertical_guard");
    EXPECT_TRUE(f.episodes()[1].open);
}

TEST(FailsafeEpisodes, OneShotsCountWhereverTheyHappenAndNamesAreListedOnce) {
    bb::FailsafeEpisodes f;
    f.triggered(1.0, "link_loss");
    f.inFlight(2.0, true);
    f.triggered(5.0, "sonar_timeout");
    f.triggered(7.0, "link_loss");
    f.finish(8.0);
    ASSERT_EQ(f.episodes().size(), 3u);
    EXPECT_TRUE(f.episodes()[0].one_shot);
    EXPECT_DOUBLE_EQ(f.episodes()[1].duration(), 0.0);
    EXPECT_EQ(f.names(), (std::vector<std::string>{"link_loss", "sonar_timeout"}));
}
