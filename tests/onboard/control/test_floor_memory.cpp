// Floor memory (floor_memory.h) and its use by the height estimator: a level seen before at a
// place replaces a newer measurement of it there; a real step beyond the tolerance is kept.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <optional>

#include "kestrel/control/floor_memory.h"
#include "kestrel/control/height_estimator.h"

namespace kestrel::control {
namespace {

TEST(FloorMemory, MatchesAKnownLevelNearWhereItWasSeen) {
    FloorMemory m;
    for (double x = 0; x <= 2.0; x += 0.1)
        m.observe(0.0, {x, 0});
    EXPECT_EQ(m.match(0.15, {3.0, 0}), 0.0);    // 1 m from the nearest point, 0.15 m off
    EXPECT_EQ(m.match(-0.2, {2.0, 1.0}), 0.0);  // within the 0.25 m tolerance
    EXPECT_FALSE(m.match(0.15, {4.0, 0}));      // 2 m away: not seen here
    EXPECT_FALSE(m.match(0.4, {1.0, 0}));       // a real step, not the same floor
    EXPECT_FALSE(m.match(std::nan(""), {1.0, 0}));
    EXPECT_FALSE(m.match(0.0, {std::nan(""), 0}));
}

TEST(FloorMemory, TheOldestLevelWinsAndNewOnesAreThinned) {
    FloorMemory m;
    m.observe(0.0, {0, 0});
    m.observe(0.12, {0.2, 0});  // the same floor measured again, 0.12 m off
    EXPECT_EQ(m.levels(), 2u);
    EXPECT_EQ(m.match(0.12, {0.2, 0}), 0.0);  // the take-off floor, not the newer level
    m.observe(0.005, {0.1, 0});               // within `merge` of 0: the same level
    EXPECT_EQ(m.levels(), 2u);
    FloorMemoryConfig c;
    c.max_levels = 2;
    FloorMemory small(c);
    small.observe(0.0, {0, 0});
    small.observe(1.0, {0, 0});
    small.observe(0.0, {0, 0});  // level 0 observed last: level 1 is the least recent
    small.observe(2.0, {0, 0});  // a third level: level 1 makes room
    EXPECT_FALSE(small.match(1.0, {0, 0}));
    EXPECT_EQ(small.match(2.0, {0, 0}), 2.0);
    EXPECT_EQ(small.match(0.1, {0, 0}), 0.0);
}

TEST(FloorMemory, ConfigIsValidated) {
    EXPECT_FALSE(validate(FloorMemoryConfig{}));
    FloorMemoryConfig c;
    c.radius = 0;
    EXPECT_TRUE(validate(c));
    c = {};
    c.merge = 0.5;  // beyond the tolerance
    EXPECT_TRUE(validate(c));
    HeightConfig h;
    h.floor_memory.spacing = -1;
    ASSERT_TRUE(validate(h));
    EXPECT_NE(validate(h)->find("floor memory"), std::string::npos);
}

// Flying along x at 2 m over a 1 m box (x 2..2.4) and back onto the floor, with no accelerometer
// (the plain step filter). Stepping down, the vehicle also rises 0.15 m between two sonar
// samples, so the filter takes a 1.15 m step and the floor offset is left 0.15 m low: the height
// reads 0.15 m low from there on. With the floor memory, once the floor has settled the take-off
// floor seen 1.4 m back replaces the new level, and the height is right again.
struct Flight {
    double height_after = 0, floor_after = 0;
    int matches = 0;
};

Flight fly(bool memory, bool localised, double box_height) {
    HeightConfig config;
    config.floor_memory.enabled = memory;
    HeightEstimator est(config);
    const auto x = [](double t) { return 0.5 * t; };  // m
    const auto floor = [&](double t) { return x(t) >= 2 && x(t) < 2.4 ? box_height : 0.0; };
    const auto height = [&](double t) { return x(t) < 2.4 ? 2.0 : 2.15; };
    HeightEstimate last;
    for (int k = 0; k < 1400; ++k) {  // 14 s: x from 0 to 7 m
        const double t = k * 0.01;
        est.setPosition(localised ? std::optional<Eigen::Vector2d>({x(t), 0.0}) : std::nullopt);
        if (k % 10 == 0) est.addSonar({t, height(t) - floor(t)}, 0, 0);
        if (k % 4 == 0) est.addBaro({t, height(t) - 0.3});
        last = est.update(t);
    }
    return {last.height, last.floor_offset, last.floor_matches};
}

TEST(HeightFloorMemory, AFloorSeenBeforeCorrectsTheEdgesError) {
    const Flight without = fly(false, true, 1.0);
    EXPECT_NEAR(without.floor_after, -0.15, 0.02);  // the step filter's error, kept
    EXPECT_NEAR(without.height_after, 2.0, 0.02);   // truth 2.15
    const Flight with = fly(true, true, 1.0);
    EXPECT_EQ(with.floor_after, 0.0);
    EXPECT_NEAR(with.height_after, 2.15, 0.02);  // blended over within the 8 s left
    EXPECT_EQ(with.matches, 1);
    // Not localised: the memory has no place to key levels by and stays out of it.
    const Flight lost = fly(true, false, 1.0);
    EXPECT_NEAR(lost.floor_after, -0.15, 0.02);
    EXPECT_EQ(lost.matches, 0);
}

TEST(HeightFloorMemory, ARealStepBeyondTheToleranceIsKept) {
    // A platform 0.4 m above the known floor (beyond the 0.25 m tolerance) is a level of its
    // own, though the floor was seen right beside it: kept.
    HeightConfig config;
    HeightEstimator est(config);
    HeightEstimate last;
    for (int k = 0; k < 1000; ++k) {
        const double t = k * 0.01, x = 0.5 * t;
        est.setPosition(Eigen::Vector2d(x, 0));
        const double floor = x >= 2 ? 0.4 : 0.0;  // onto a 0.4 m platform at x = 2
        if (k % 10 == 0) est.addSonar({t, 2.0 - floor}, 0, 0);
        if (k % 4 == 0) est.addBaro({t, 2.0 - 0.3});
        last = est.update(t);
    }
    EXPECT_NEAR(last.floor_offset, 0.4, 0.02);
    EXPECT_NEAR(last.height, 2.0, 0.02);
    EXPECT_EQ(last.floor_matches, 0);
}

}  // namespace
}  // namespace kestrel::control
