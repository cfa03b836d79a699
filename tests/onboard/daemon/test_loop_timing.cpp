// LoopTiming: iteration time, period jitter and pacing error over a sliding window, from wall and
// simulation times the test passes in (no clock is read).
#include <gtest/gtest.h>

#include <stdexcept>

#include "loop_timing.h"

namespace kestrel::daemon {
namespace {

TEST(LoopTiming, EvenlyPacedIterationsHaveNoJitterAndNoLateness) {
    LoopTiming t(0.0025, 1.0, 100);
    for (int i = 0; i < 50; ++i) {
        const double start = 10.0 + i * 0.0025;
        t.record(start, start + 0.0004, i * 0.0025);
    }
    const LoopTimingStats s = t.stats();
    EXPECT_EQ(s.samples, 50u);
    EXPECT_EQ(s.total, 50u);
    EXPECT_NEAR(s.exec_us_p50, 400, 1e-6);
    EXPECT_NEAR(s.exec_us_max, 400, 1e-6);
    EXPECT_NEAR(s.period_us_p50, 2500, 1e-6);
    ASSERT_TRUE(s.nominal_period_us);
    EXPECT_NEAR(*s.nominal_period_us, 2500, 1e-9);
    EXPECT_NEAR(s.jitter_us_max, 0, 1e-6);
    EXPECT_NEAR(s.late_us_max, 0, 1e-6);
}

TEST(LoopTiming, OneLateIterationShowsAsJitterAndLateness) {
    LoopTiming t(0.0025, 2.0, 1000);  // nominal period 1.25 ms at 2x
    double start = 0;
    for (int i = 0; i < 200; ++i) {
        const double sim_t = i * 0.0025;
        start = sim_t / 2.0 + (i == 100 ? 0.010 : 0.0);  // iteration 100 starts 10 ms late
        t.record(start, start + 0.0001 * (i == 150 ? 50 : 1), sim_t);
    }
    const LoopTimingStats s = t.stats();
    EXPECT_NEAR(s.late_us_max, 10000, 1e-6);
    EXPECT_NEAR(s.jitter_us_max, 10000, 1e-6);  // the late one and the one after it
    EXPECT_NEAR(s.jitter_us_p50, 0, 1e-6);
    EXPECT_NEAR(s.exec_us_max, 5000, 1e-6);
    EXPECT_NEAR(s.exec_us_p50, 100, 1e-6);
}

TEST(LoopTiming, TheWindowForgetsOldIterations) {
    LoopTiming t(0.0025, std::nullopt, 10);
    t.record(0, 1.0, 0);  // a 1 s iteration, then 20 short ones push it out
    for (int i = 1; i <= 20; ++i)
        t.record(i, i + 0.001, i * 0.0025);
    const LoopTimingStats s = t.stats();
    EXPECT_EQ(s.samples, 10u);
    EXPECT_EQ(s.total, 21u);
    EXPECT_NEAR(s.exec_us_max, 1000, 1e-6);
    EXPECT_FALSE(s.nominal_period_us);  // --speed max: no nominal period, no jitter
    EXPECT_EQ(s.jitter_us_p99, 0);
}

TEST(LoopTiming, EmptyAndInvalid) {
    LoopTiming t(0.0025, 1.0);
    EXPECT_EQ(t.stats().samples, 0u);
    EXPECT_THROW(LoopTiming(0, 1.0), std::invalid_argument);
    EXPECT_THROW(LoopTiming(0.0025, 0.0), std::invalid_argument);
    EXPECT_THROW(LoopTiming(0.0025, 1.0, 1), std::invalid_argument);
}

}  // namespace
}  // namespace kestrel::daemon
