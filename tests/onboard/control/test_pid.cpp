// PID building block: terms add up, step response on a first-order plant, anti-windup.
#include <gtest/gtest.h>

#include "kestrel/control/pid.h"

namespace kestrel::control {
namespace {

// First-order plant y' = (u − y)/tau, PI control to r = 1.
double simulate(Pid& pid, double tau, double seconds, double r = 1.0, double* overshoot = nullptr) {
    double y = 0, peak = 0;
    const double dt = 0.01;
    for (double t = 0; t < seconds; t += dt) {
        const PidTerms terms = pid.update(r - y, dt);
        EXPECT_NEAR(
            terms.out,
            std::clamp(terms.p + terms.i + terms.d, pid.config().out_min, pid.config().out_max),
            1e-12);
        y += (terms.out - y) / tau * dt;
        peak = std::max(peak, y);
    }
    if (overshoot) *overshoot = peak - r;
    return y;
}

TEST(Pid, StepResponseReachesTheSetpointWithoutSteadyStateError) {
    Pid pid(PidConfig{2.0, 2.0, 0.0, 10, -10, 10, 0});
    double overshoot = 0;
    EXPECT_NEAR(simulate(pid, 0.5, 10.0, 1.0, &overshoot), 1.0, 1e-3);
    EXPECT_LT(overshoot, 0.1);
    Pid p_only(PidConfig{2.0, 0.0, 0.0, 10, -10, 10, 0});
    EXPECT_NEAR(simulate(p_only, 0.5, 10.0), 2.0 / 3.0, 1e-3);  // P alone leaves an offset
}

TEST(Pid, DerivativeUsesTheMeasurementRateWhenGiven) {
    Pid pid(PidConfig{0.0, 0.0, 0.5});
    pid.update(0.0, 0.01);
    EXPECT_NEAR(pid.update(1.0, 0.01).d, 50.0, 1e-9);        // error derivative: a kick
    EXPECT_NEAR(pid.update(1.0, 0.01, 2.0).d, -1.0, 1e-12);  // −kd · rate: no kick
}

TEST(Pid, ClampingAntiWindupKeepsTheIntegralFromGrowingInSaturation) {
    PidConfig c{1.0, 1.0, 0.0, 100, -1, 1, 0};
    Pid with(c);
    for (int i = 0; i < 1000; ++i)
        with.update(5.0, 0.01);  // saturated for 10 s
    EXPECT_TRUE(with.last().saturated);
    EXPECT_LT(with.last().i, 0.1);  // integrated only until saturation
    // Recovery: when the error reverses the output leaves saturation at once.
    EXPECT_LT(with.update(-0.5, 0.01).out, 0.0);
}

TEST(Pid, BackCalculationBleedsAnIntegralThatIsAlreadyWound) {
    PidConfig c{1.0, 1.0, 0.0, 100, -1, 1, 2.0};
    Pid pid(c);
    pid.setIntegral(5.0);  // e.g. handed over from another mode
    for (int i = 0; i < 200; ++i)
        pid.update(0.5, 0.01);
    EXPECT_LT(pid.last().i, 1.0);
    Pid clamp_only(PidConfig{1.0, 1.0, 0.0, 100, -1, 1, 0});
    clamp_only.setIntegral(5.0);
    for (int i = 0; i < 200; ++i)
        clamp_only.update(0.5, 0.01);
    EXPECT_GT(clamp_only.last().i, 4.9);
}

TEST(Pid, IntegralLimitAndValidation) {
    Pid pid(PidConfig{0.0, 10.0, 0.0, 0.3, -10, 10, 0});
    for (int i = 0; i < 100; ++i)
        pid.update(1.0, 0.01);
    EXPECT_DOUBLE_EQ(pid.last().i, 0.3);
    EXPECT_TRUE(validate(PidConfig{-1.0}));
    EXPECT_TRUE(validate(PidConfig{1, 0, 0, 1, 1, 1, 0}));
    EXPECT_FALSE(validate(PidConfig{}));
}

}  // namespace
}  // namespace kestrel::control
