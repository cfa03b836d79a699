// The seed's ramped interpolation (thesis eqs 5.2–5.10) against the formulas themselves, with
// the seed's constants: Vmax 0.5 m/s, 5 s ramp-up, 5 s ramp-down (A = 0.1 m/s²).
#include <gtest/gtest.h>

#include <cmath>

#include "kestrel/control/ramp_profile.h"

namespace kestrel::control {
namespace {

const RampLimits kSeed{0.5, 5.0, 5.0};
constexpr double kA = 0.1;  // Vmax / T

// Eq. 5.8 (with the evident Vmax in the ramp-down case) for a long move from speed u.
double seedLong(double t, double d, double u) {
    const double vmax = 0.5;
    const double t_ru = (vmax - u) / kA;                    // 5.2
    const double d_ru = u * t_ru + 0.5 * kA * t_ru * t_ru;  // 5.4
    const double d_rd = vmax * 5.0 - 0.5 * kA * 25.0;       // 5.5
    const double t_cruise = (d - d_ru - d_rd) / vmax;       // 5.7
    const double tc = t_ru + t_cruise, tt = tc + 5.0;
    if (t < t_ru) return u * t + 0.5 * kA * t * t;
    if (t < tc) return d_ru + vmax * (t - t_ru);
    if (t < tt) return d_ru + (d - d_ru - d_rd) + vmax * (t - tc) - 0.5 * kA * (t - tc) * (t - tc);
    return d;
}

TEST(RampProfile, LongMoveFollowsEquations52To58) {
    const RampProfile p(4.0, 0.0, kSeed);
    EXPECT_NEAR(p.duration(), 5.0 + 3.0 + 5.0, 1e-9);  // 1.25 m up, 1.5 m cruise, 1.25 m down
    for (double t = 0; t <= 14; t += 0.25)
        EXPECT_NEAR(p.at(t).s, seedLong(t, 4.0, 0.0), 1e-9) << t;
    EXPECT_NEAR(p.at(6.0).v, 0.5, 1e-12);
    EXPECT_NEAR(p.at(2.0).a, kA, 1e-12);
    EXPECT_NEAR(p.at(10.0).a, -kA, 1e-12);
    EXPECT_DOUBLE_EQ(p.at(20.0).s, 4.0);
    EXPECT_DOUBLE_EQ(p.at(20.0).v, 0.0);
}

TEST(RampProfile, LongMoveWithInitialVelocity) {
    const RampProfile p(4.0, 0.2, kSeed);
    // t_ru = (0.5 − 0.2)/0.1 = 3 s, D_ru = 1.05 m, D_rd = 1.25 m, t_cruise = 1.7/0.5 = 3.4 s.
    EXPECT_NEAR(p.duration(), 3.0 + 3.4 + 5.0, 1e-9);
    for (double t = 0; t <= 12; t += 0.2)
        EXPECT_NEAR(p.at(t).s, seedLong(t, 4.0, 0.2), 1e-9) << t;
    EXPECT_NEAR(p.at(0).v, 0.2, 1e-12);
}

TEST(RampProfile, ShortMoveFollowsEquations59And510) {
    for (double u : {0.0, 0.15}) {
        const double d = 1.0;
        // Eq. 5.9 and 5.10 exactly as printed.
        const double t_ru =
            (std::sqrt(2.0) * std::sqrt(kA * kA * (2 * kA * d + u * u)) - 2 * kA * u) /
            (2 * kA * kA);
        const double t_rd = (u + kA * t_ru) / kA;
        const RampProfile p(d, u, kSeed);
        ASSERT_EQ(p.segments().size(), 2u) << "no cruise stage";
        EXPECT_NEAR(p.segments()[0].duration, t_ru, 1e-9);
        EXPECT_NEAR(p.segments()[1].duration, t_rd, 1e-9);
        EXPECT_LT(p.at(t_ru).v, 0.5);  // Vmax is not reached
        EXPECT_NEAR(p.at(t_ru + t_rd).s, d, 1e-9);
        EXPECT_NEAR(p.at(t_ru + t_rd - 1e-9).v, 0.0, 1e-6);
    }
}

TEST(RampProfile, TooFastToStopBrakesPastTheGoalAndComesBackWithoutJumps) {
    const RampProfile p(0.5, 0.5, kSeed);  // braking needs 1.25 m
    double prev_s = 0, prev_v = 0.5, max_s = 0;
    for (double t = 0.001; t <= p.duration() + 1; t += 0.001) {
        const RampSample s = p.at(t);
        EXPECT_LT(std::abs(s.s - prev_s), 0.001);
        EXPECT_LT(std::abs(s.v - prev_v), 0.001);
        prev_s = s.s;
        prev_v = s.v;
        max_s = std::max(max_s, s.s);
    }
    EXPECT_NEAR(max_s, 1.25, 1e-3);
    EXPECT_DOUBLE_EQ(p.at(p.duration()).s, 0.5);
}

TEST(RampProfile, NegativeDistanceIsMirrored) {
    const RampProfile p(-4.0, 0.0, kSeed);
    for (double t = 0; t <= 14; t += 0.5)
        EXPECT_NEAR(p.at(t).s, -seedLong(t, 4.0, 0.0), 1e-9);
}

TEST(RampProfile, FasterThanVmaxBrakesToVmaxFirst) {
    const RampProfile p(10.0, 0.8, kSeed);
    EXPECT_LT(p.segments().front().accel, 0);
    EXPECT_NEAR(p.at(p.segments().front().duration).v, 0.5, 1e-9);
    EXPECT_NEAR(p.at(p.duration()).s, 10.0, 1e-9);
}

}  // namespace
}  // namespace kestrel::control
