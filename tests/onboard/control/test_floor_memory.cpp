// Floor memory (floor_memory.h) and its use by the height estimator: a known level replaces a
// newer measurement of it, closures re-estimate the levels; a real step beyond the tolerance is
// kept.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>

#include "kestrel/control/floor_memory.h"
#include "kestrel/control/height_estimator.h"

namespace kestrel::control {
namespace {

TEST(FloorMemory, ANewLevelIsKeptAndAKnownOneIsFoundByHeight) {
    FloorMemory m;
    EXPECT_EQ(m.current(), 0.0);                   // standing on the take-off floor
    const FloorSettle ledge = m.settle(2.1, 3.0);  // onto a ledge: a level never seen
    EXPECT_FALSE(ledge.known);
    EXPECT_EQ(ledge.level, 2.1);
    EXPECT_EQ(m.levels(), 2u);
    const FloorSettle back = m.settle(0.2, 3.0);  // down again, 0.2 m off: the take-off floor
    EXPECT_TRUE(back.known);
    EXPECT_EQ(back.level, 0.0);  // fixed by definition
    EXPECT_EQ(m.current(), 0.0);
    const FloorSettle step = m.settle(0.4, 0.0);  // 0.4 m: beyond the tolerance, a level of its own
    EXPECT_FALSE(step.known);
    EXPECT_NEAR(step.level, 0.4, 1e-12);
    EXPECT_EQ(m.levels(), 3u);
    EXPECT_FALSE(m.settle(std::nan(""), 1.0).known);
    EXPECT_EQ(m.levels(), 3u);
}

TEST(FloorMemory, AClosureReestimatesTheLevelsFromEveryStep) {
    // Up a 2 m ledge (+2.1 measured over 3 s), down to the take-off floor (−1.9 over 3 s: back
    // on it within the tolerance, 0.2 m off): the two equally certain steps say 2.0.
    FloorMemory m;
    m.settle(2.1, 3.0);
    m.settle(0.2, 3.0);
    EXPECT_EQ(m.current(), 0.0);
    const FloorSettle again = m.settle(2.0, 3.0);  // up once more: the ledge, now 2.0
    EXPECT_TRUE(again.known);
    EXPECT_NEAR(again.level, (2.1 + 1.9 + 2.0) / 3.0, 1e-9);
    // A longer crossing counts less: its step carries more of the reference's drift. Up at once
    // (+2.1, variance 0.03²), down over 30 s (−1.9, variance 0.03² + 0.002 · 30).
    FloorMemory w;
    w.settle(2.1, 0.0);
    w.settle(0.2, 30.0);
    const double w1 = 1 / (0.03 * 0.03), w2 = 1 / (0.03 * 0.03 + 0.06);
    const double ledge = (2.1 * w1 + 1.9 * w2) / (w1 + w2);
    EXPECT_GT(ledge, 2.09);
    // Up again by exactly that estimate: a step that agrees with it changes nothing.
    EXPECT_NEAR(w.settle(ledge, 0.0).level, ledge, 1e-9);
}

TEST(FloorMemory, ALongCrossingsStepIsMatchedWithinAWiderGate) {
    // Back down 0.3 m off the take-off floor: beyond the 0.25 m tolerance after a quick
    // crossing, within 3σ after a 10 s one (σ = √(0.03² + 0.002 · 10) = 0.145 m; capped at 0.4).
    FloorMemory quick, slow;
    quick.settle(2.0, 1.0);
    slow.settle(2.0, 1.0);
    EXPECT_FALSE(quick.settle(2.0 - 1.7, 0.0).known);
    EXPECT_EQ(quick.levels(), 3u);
    const FloorSettle s = slow.settle(2.0 - 1.7, 10.0);
    EXPECT_TRUE(s.known);
    EXPECT_EQ(s.level, 0.0);
    FloorMemory far;
    far.settle(2.0, 1.0);
    EXPECT_FALSE(far.settle(2.0 - 1.55, 100.0).known);  // 0.45 m: beyond max_tolerance
}

TEST(FloorMemory, AFloorSettledWhereALevelWasSeenIsThatLevelWithinTheWiderPlaceGate) {
    // Taken off at (0, 0), up a shaft beyond the sonar's range for 170 s and back: the relock
    // puts the floor 0.72 m off the take-off floor (the baro's drift), beyond any height-only
    // gate (0.40 m).
    const Eigen::Vector2d pad{0, 0};
    FloorMemory here, nowhere, elsewhere;
    for (FloorMemory* m : {&here, &nowhere, &elsewhere})
        m->seen(pad);
    const FloorSettle back = here.settle(-0.72, 170.0, Eigen::Vector2d{0.2, -0.1});
    EXPECT_TRUE(back.known);
    EXPECT_EQ(back.level, 0.0);
    EXPECT_EQ(here.levels(), 1u);
    EXPECT_FALSE(nowhere.settle(-0.72, 170.0).known);                           // place unknown
    EXPECT_FALSE(elsewhere.settle(-0.72, 170.0, Eigen::Vector2d{3, 0}).known);  // not that place
    EXPECT_EQ(elsewhere.levels(), 2u);
    // Beyond place_max_tolerance (1 m) even there: another surface.
    FloorMemory shelf;
    shelf.seen(pad);
    EXPECT_FALSE(shelf.settle(1.2, 170.0, pad).known);
    // A quick crossing's step is certain: the gate stays 3σ (here its 0.25 m floor), place or not.
    FloorMemory quick;
    quick.seen(pad);
    EXPECT_FALSE(quick.settle(0.5, 0.0, pad).known);
}

TEST(FloorMemory, AtAKnownPlaceTheNearestLevelInHeightStillWins) {
    // The take-off floor seen at (0, 0); a level at 0.9 m seen at (5, 0). Settling at 0.8 m
    // after a long crossing at (0, 0): both are within their gates, the nearer (0.9) is taken.
    FloorMemory m;
    m.seen({0, 0});
    m.settle(0.9, 1.0, Eigen::Vector2d{5, 0});
    m.settle(0.0, 1.0, Eigen::Vector2d{1, 0});
    ASSERT_EQ(m.levels(), 2u);
    const FloorSettle s = m.settle(0.8, 100.0, Eigen::Vector2d{0, 0});
    EXPECT_TRUE(s.known);
    EXPECT_NEAR(s.level, 0.9, 0.06);  // re-estimated from both steps
}

TEST(FloorMemory, WithinTheToleranceOfTheLevelLeftIsNoStep) {
    FloorMemory m;
    const FloorSettle s = m.settle(0.15, 2.0);  // a stray edge and back, 0.15 m off
    EXPECT_TRUE(s.known);
    EXPECT_EQ(s.level, 0.0);
    EXPECT_EQ(m.levels(), 1u);
}

TEST(FloorMemory, TheLeastRecentlyVisitedLevelMakesRoom) {
    FloorMemoryConfig c;
    c.max_levels = 3;
    FloorMemory m(c);
    m.settle(1.0, 1.0);  // level 1.0
    m.settle(0.0, 1.0);  // back on the floor
    m.settle(2.0, 1.0);  // level 2.0
    m.settle(0.0, 1.0);
    m.settle(3.0, 1.0);  // a fourth level: 1.0, the least recently visited, makes room
    EXPECT_EQ(m.levels(), 3u);
    m.settle(0.0, 1.0);
    EXPECT_FALSE(m.settle(1.0, 1.0).known);    // forgotten
    EXPECT_EQ(m.settle(0.0, 1.0).level, 0.0);  // the take-off floor is never forgotten
}

TEST(FloorMemory, ConfigIsValidated) {
    EXPECT_FALSE(validate(FloorMemoryConfig{}));
    FloorMemoryConfig c;
    c.step_sigma = 0;
    EXPECT_TRUE(validate(c));
    c = {};
    c.merge = 0.5;  // beyond the tolerance
    EXPECT_TRUE(validate(c));
    c = {};
    c.max_levels = 1;  // the take-off floor alone
    EXPECT_TRUE(validate(c));
    c = {};
    c.max_tolerance = 0.1;  // below the tolerance
    EXPECT_TRUE(validate(c));
    c = {};
    c.place_max_tolerance = 0.3;  // below max_tolerance
    EXPECT_TRUE(validate(c));
    c = {};
    c.max_places = 0;
    EXPECT_TRUE(validate(c));
    HeightConfig h;
    h.floor_memory.drift_rate = -1;
    ASSERT_TRUE(validate(h));
    EXPECT_NE(validate(h)->find("floor memory"), std::string::npos);
}

// Flying along x at 2 m over a 1 m box (x 2..2.4) and back onto the floor, with no accelerometer
// (the plain step filter). Stepping down, the vehicle also rises 0.15 m between two sonar
// samples, so the filter takes a 1.15 m step and the floor offset is left 0.15 m low: the height
// reads 0.15 m low from there on. With the floor memory, once the floor has settled the take-off
// floor replaces the new level, and the height is right again.
struct Flight {
    double height_after = 0, floor_after = 0;
    int matches = 0;
};

Flight fly(bool memory, double box_height) {
    HeightConfig config;
    config.floor_memory.enabled = memory;
    HeightEstimator est(config);
    const auto x = [](double t) { return 0.5 * t; };  // m
    const auto floor = [&](double t) { return x(t) >= 2 && x(t) < 2.4 ? box_height : 0.0; };
    const auto height = [&](double t) { return x(t) < 2.4 ? 2.0 : 2.15; };
    HeightEstimate last;
    for (int k = 0; k < 1400; ++k) {  // 14 s: x from 0 to 7 m
        const double t = k * 0.01;
        if (k % 10 == 0) est.addSonar({t, height(t) - floor(t)}, 0, 0);
        if (k % 4 == 0) est.addBaro({t, height(t) - 0.3});
        last = est.update(t);
    }
    return {last.height, last.floor_offset, last.floor_matches};
}

TEST(HeightFloorMemory, AFloorSeenBeforeCorrectsTheEdgesError) {
    const Flight without = fly(false, 1.0);
    EXPECT_NEAR(without.floor_after, -0.15, 0.02);  // the step filter's error, kept
    EXPECT_NEAR(without.height_after, 2.0, 0.02);   // truth 2.15
    const Flight with = fly(true, 1.0);
    EXPECT_EQ(with.floor_after, 0.0);
    EXPECT_NEAR(with.height_after, 2.15, 0.02);  // blended over within the 8 s left
    EXPECT_EQ(with.matches, 1);
}

TEST(HeightFloorMemory, ARealStepBeyondTheToleranceIsKept) {
    // A platform 0.4 m above the known floor (beyond the 0.25 m tolerance) is a level of its
    // own: kept.
    HeightConfig config;
    HeightEstimator est(config);
    HeightEstimate last;
    for (int k = 0; k < 1000; ++k) {
        const double t = k * 0.01, x = 0.5 * t;
        const double floor = x >= 2 ? 0.4 : 0.0;  // onto a 0.4 m platform at x = 2
        if (k % 10 == 0) est.addSonar({t, 2.0 - floor}, 0, 0);
        if (k % 4 == 0) est.addBaro({t, 2.0 - 0.3});
        last = est.update(t);
    }
    EXPECT_NEAR(last.floor_offset, 0.4, 0.02);
    EXPECT_NEAR(last.height, 2.0, 0.02);
    EXPECT_EQ(last.floor_matches, 0);
}

// Up a shaft beyond the sonar's range and back down over the take-off floor, the barometer
// drifting 0.7 m meanwhile (no accelerometer: the plain step filter). At the relock the height
// is the baro's, 0.7 m high, so the floor below reads 0.7 m off the take-off floor; the floor
// memory, told where the vehicle is, knows the take-off floor there and puts the floor (and the
// height) back. Without the place the drift stays in the height.
HeightEstimate climbAndReturn(bool with_place) {
    HeightEstimator est;
    const auto height = [](double t) {
        if (t < 10) return 3.0;
        if (t < 20) return 3.0 + 0.5 * (t - 10);  // up to 8 m: beyond the sonar's range
        if (t < 190) return 8.0;
        if (t < 200) return 8.0 - 0.5 * (t - 190);
        return 3.0;
    };
    const auto drift = [](double t) { return 0.7 * std::clamp((t - 20) / 170, 0.0, 1.0); };
    const std::optional<Eigen::Vector2d> place =
        with_place ? std::optional<Eigen::Vector2d>(Eigen::Vector2d{0, 0}) : std::nullopt;
    HeightEstimate last;
    for (int k = 0; k < 21500; ++k) {  // 215 s
        const double t = k * 0.01, h = height(t);
        if (k % 10 == 0)
            est.addSonar({t, h < 6.0 ? h : std::nan("")}, 0, 0, 0, std::nan(""), place);
        if (k % 4 == 0) est.addBaro({t, h - 0.3 + drift(t)});
        last = est.update(t);
    }
    return last;
}

TEST(HeightFloorMemory, ARelockAfterALongBaroStretchFindsTheFloorSeenThere) {
    const HeightEstimate without = climbAndReturn(false);
    // The baro's drift (and its low-pass lag in the descent) taken for a floor: truth 3.0 m.
    EXPECT_GT(without.floor_offset, 0.6);
    EXPECT_GT(without.height, 3.6);
    const HeightEstimate with = climbAndReturn(true);
    EXPECT_EQ(with.floor_offset, 0.0);
    EXPECT_NEAR(with.height, 3.0, 0.03);  // blended over in the 15 s since the relock
    EXPECT_EQ(with.floor_matches, 1);
}

}  // namespace
}  // namespace kestrel::control
