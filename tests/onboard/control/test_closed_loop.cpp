// Closed loop with kestrel::sim in the `arena` scenario, gusts on. Position fixes come from a
// SLAM STAND-IN (ground truth + 2 cm noise, 20 Hz, 50 ms delay: closed_loop.h), not from SLAM.
// Mission: take off to 1.5 m, GOTO a point 4 m away, hold 10 s. Prints rmse_target_m and
// max_drift_m for both controllers; the final system's targets (kestrel rmse ≤ 0.10 m, drift ≤
// 0.30 m) are checked with looser bounds here, the figures are reported.
#include <gtest/gtest.h>

#include <cstdio>

#include "closed_loop.h"

namespace kestrel::control {
namespace {

using testing::ClosedLoop;
using testing::FlightScore;

FlightScore flyMission(ControllerMode mode, std::uint64_t seed, bool* reached,
                       const testing::SlamStandIn& slam = {}) {
    FlightStackConfig cfg;
    cfg.controller.mode = mode;
    ClosedLoop loop("arena", seed, cfg);
    loop.slam = slam;
    loop.runFor(1.0);  // sensors settle on the ground
    EXPECT_TRUE(loop.stack().takeoff(1.5)) << loop.stack().takeoff(1.5).error;
    loop.runUntil(20.0, [&] { return loop.stack().state() == FlightState::Hold; });
    EXPECT_EQ(loop.stack().state(), FlightState::Hold) << "take-off did not finish";
    const auto r = loop.stack().goTo({4.0, 0.0, 1.5});
    EXPECT_TRUE(r) << r.error;
    loop.runUntil(loop.sim().time() + 30.0,
                  [&] { return loop.stack().state() == FlightState::Hold; });
    loop.runFor(10.0);
    const FlightScore s = loop.score();
    *reached = (s.final_position - Eigen::Vector3d(4.0, 0.0, 1.5)).norm() < 0.3;
    std::printf(
        "[closed loop] controller=%s seed=%llu fixes=%.0fHz/%.0fmm/%.0fms rmse_target_m=%.3f "
        "max_drift_m=%.3f flight_time_s=%.1f final=(%.2f, %.2f, %.2f)\n",
        controllerModeName(mode), static_cast<unsigned long long>(seed), slam.rate_hz,
        slam.sigma_xy * 1000, slam.delay_s * 1000, s.rmse_target_m, s.max_drift_m, s.flight_time_s,
        s.final_position.x(), s.final_position.y(), s.final_position.z());
    return s;
}

TEST(ClosedLoop, KestrelControllerTakeOffGotoHoldWithGusts) {
    for (std::uint64_t seed : {1, 2, 3}) {
        bool reached = false;
        const FlightScore s = flyMission(ControllerMode::Kestrel, seed, &reached);
        EXPECT_TRUE(reached);
        EXPECT_FALSE(s.collided);
        EXPECT_LT(s.rmse_target_m, 0.15);
        EXPECT_LT(s.max_drift_m, 0.45);
    }
}

TEST(ClosedLoop, ThesisControllerTakeOffGotoHoldWithGusts) {
    for (std::uint64_t seed : {1, 2, 3}) {
        bool reached = false;
        const FlightScore s = flyMission(ControllerMode::Thesis, seed, &reached);
        bool reached_k = false;
        const FlightScore k = flyMission(ControllerMode::Kestrel, seed, &reached_k);
        // The cascade with feed-forward beats the seed's over-damped structure.
        EXPECT_LT(k.rmse_target_m, s.rmse_target_m);
        EXPECT_LT(k.max_drift_m, s.max_drift_m);
        EXPECT_TRUE(reached);
        EXPECT_FALSE(s.collided);
        EXPECT_LT(s.rmse_target_m, 1.2);  // the seed flew 0.72–1.17 m in the real hall
        EXPECT_LT(s.max_drift_m, 4.2);
    }
}

TEST(ClosedLoop, KestrelControllerWithPoorerFixes) {
    // 10 Hz fixes, 5 cm noise, 100 ms delay: closer to a scan matcher in a cluttered hall.
    const testing::SlamStandIn poor{10, 0.10, 0.05, 0.01};
    for (ControllerMode mode : {ControllerMode::Kestrel, ControllerMode::Thesis}) {
        bool reached = false;
        const FlightScore s = flyMission(mode, 4, &reached, poor);
        EXPECT_TRUE(reached);
        EXPECT_FALSE(s.collided);
        if (mode == ControllerMode::Kestrel) {
            EXPECT_LT(s.rmse_target_m, 0.15);
            EXPECT_LT(s.max_drift_m, 0.45);
        }
    }
}

}  // namespace
}  // namespace kestrel::control
