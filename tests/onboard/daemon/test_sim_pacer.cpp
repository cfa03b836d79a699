// SimPacer: simulated time follows wall time × speed, drops lag beyond its limit, and runs in
// fixed batches at max speed. Driven with made-up clocks: no sleeping.
#include "sim_pacer.h"

#include <gtest/gtest.h>

namespace kestrel::daemon {
namespace {

constexpr double kDt = 0.0025;

// Runs the pacer as the daemon's loop does, for `wall_s` seconds of wall time in `tick` steps.
double simulate(SimPacer& pacer, double wall_s, double tick, double sim = 0) {
    for (double wall = 0; wall <= wall_s + 1e-9; wall += tick) {
        sim += static_cast<double>(pacer.stepsDue(wall, sim)) * kDt;
    }
    return sim;
}

TEST(SimPacer, RealTimeKeepsPaceWithTheWallClock) {
    SimPacer pacer(1.0, kDt);
    const double sim = simulate(pacer, 10.0, 0.004);
    EXPECT_NEAR(sim, 10.0, 2 * kDt);
}

TEST(SimPacer, TenTimesRealTime) {
    SimPacer pacer(10.0, kDt);
    const double sim = simulate(pacer, 3.0, 0.01);
    EXPECT_NEAR(sim, 30.0, 2 * kDt);
}

TEST(SimPacer, NothingDueBeforeTheNextStepAndTheWaitSaysWhen) {
    SimPacer pacer(1.0, kDt);
    EXPECT_EQ(pacer.stepsDue(0.001, 0.0), 0u);
    EXPECT_NEAR(pacer.waitHint(0.001, 0.0), kDt - 0.001, 1e-9);
    EXPECT_EQ(pacer.stepsDue(0.0051, 0.0), 2u);
}

TEST(SimPacer, AStallIsNotCaughtUpBeyondTheLagLimit) {
    SimPacer pacer(1.0, kDt, 0.25);
    // The machine stalls for 5 s: at most 0.25 s of simulation is run at once...
    const auto burst = pacer.stepsDue(5.0, 0.0);
    EXPECT_EQ(burst, static_cast<std::uint64_t>(0.25 / kDt));
    double sim = static_cast<double>(burst) * kDt;
    // ...and afterwards the sim is paced from the new anchor, not racing to catch up.
    EXPECT_EQ(pacer.stepsDue(5.0, sim), 0u);
    for (double wall = 5.004; wall <= 6.0 + 1e-9; wall += 0.004) {
        sim += static_cast<double>(pacer.stepsDue(wall, sim)) * kDt;
    }
    EXPECT_NEAR(sim, 1.25, 2 * kDt);
}

TEST(SimPacer, MaxSpeedRunsFixedBatches) {
    SimPacer pacer(std::nullopt, kDt);
    EXPECT_EQ(pacer.stepsDue(0.0, 0.0), SimPacer::kMaxBatch);
    EXPECT_EQ(pacer.stepsDue(0.0, 1e6), SimPacer::kMaxBatch);
    EXPECT_EQ(pacer.waitHint(0.0, 0.0), 0.0);
}

}  // namespace
}  // namespace kestrel::daemon
