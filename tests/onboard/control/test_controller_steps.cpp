// Step responses of each loop of both controllers, on kestrel::sim's vehicle hovering in the
// `arena`. The loops get the TRUE state here (ideal state feedback, no estimator), so these tests
// isolate the control law; the closed-loop tests fly the whole stack.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "kestrel/control/controller.h"
#include "kestrel/control/frames.h"
#include "kestrel/sim/scenario.h"
#include "kestrel/sim/scenario_config.h"
#include "kestrel/sim/simulator.h"

namespace kestrel::control {
namespace {

struct StepResult {
    double final_error = 0;
    double overshoot = 0;    // beyond the target, in the step's direction
    double rise_90 = 1e9;    // s to 90 % of the step
    bool saturated = false;  // a velocity PID saturated on the way
    double learned_hover = 0;
};

// axis 0..2 = x, y, z; 3 = yaw. Hovers 2 s at (0, 0, 1.5), then steps the setpoint by `step`.
StepResult stepResponse(ControllerMode mode, int axis, double step, double seconds,
                        double hover_throttle = 0.5) {
    std::string err;
    const auto sc = sim::loadScenario("arena", &err);
    std::shared_ptr<const sim::World> world = sim::buildWorld(*sc);
    sim::SimulatorConfig sc_cfg = sim::simulatorConfigFor(*sc, 11);
    sc_cfg.lidar_enabled = false;
    sc_cfg.vehicle.initial_height = 1.2;  // centre at 1.5 m, hovering
    sc_cfg.vehicle.hover_throttle = hover_throttle;
    sim::Simulator sim(world, sc_cfg);
    ControllerConfig cfg;
    cfg.mode = mode;
    Controller ctl(cfg);
    sensors::VehicleCommand cmd;
    cmd.armed = true;
    cmd.throttle = hover_throttle;
    Setpoint sp;
    sp.position = {0, 0, 1.5};
    StepResult r;
    double last_t = 0, start = 0, base = 0;
    bool stepped = false;
    while (sim.time() < 2.0 + seconds) {
        const auto f = sim.step(cmd);
        if (!f.imu) continue;
        const sim::Truth t = sim.groundTruth();
        auto value = [&] { return axis < 3 ? t.position(axis) : t.yaw; };
        if (!stepped && sim.time() >= 2.0) {
            base = axis < 3 ? sp.position(axis) : sp.yaw;
            if (axis < 3)
                sp.position(axis) += step;
            else
                sp.yaw += step;
            stepped = true;
            start = sim.time();
        }
        ControlInput in;
        in.t = f.imu->t;
        in.dt = last_t > 0 ? f.imu->t - last_t : 0.0;
        last_t = f.imu->t;
        in.position = t.position;
        in.velocity = t.velocity;
        in.acceleration = bodyToWorld(f.imu->roll, f.imu->pitch, t.yaw) *
                              Eigen::Vector3d(f.imu->ax, f.imu->ay, f.imu->az) -
                          Eigen::Vector3d(0, 0, 9.81);
        in.specific_force =
            std::sqrt(f.imu->ax * f.imu->ax + f.imu->ay * f.imu->ay + f.imu->az * f.imu->az);
        in.roll = t.roll;
        in.pitch = t.pitch;
        in.yaw = t.yaw;
        in.height = t.position.z();
        in.airborne = true;
        in.setpoint = sp;
        cmd = ctl.update(in);
        if (stepped) {
            for (const auto& v : ctl.terms().vel)
                r.saturated = r.saturated || v.saturated;
            const double progress = (value() - base) / step;
            if (progress >= 0.9 && r.rise_90 > 1e8) r.rise_90 = sim.time() - start;
            r.overshoot = std::max(r.overshoot, (progress - 1.0) * std::abs(step));
            r.final_error = std::abs(value() - (base + step));
        }
    }
    r.learned_hover = ctl.hover();
    EXPECT_FALSE(sim.groundTruth().collided);
    return r;
}

void print(const char* what, const StepResult& r) {
    std::printf("[step] %s: rise_90 %.2f s, overshoot %.3f, final error %.4f\n", what, r.rise_90,
                r.overshoot, r.final_error);
}

TEST(ControllerStep, KestrelPositionLoop) {
    const StepResult r = stepResponse(ControllerMode::Kestrel, 0, 1.0, 8.0);
    print("kestrel x 1 m", r);
    EXPECT_LT(r.rise_90, 3.0);
    EXPECT_LT(r.overshoot, 0.15);
    EXPECT_LT(r.final_error, 0.02);
    const StepResult y = stepResponse(ControllerMode::Kestrel, 1, -1.0, 8.0);
    EXPECT_LT(y.final_error, 0.02);
}

TEST(ControllerStep, KestrelHeightLoop) {
    const StepResult r = stepResponse(ControllerMode::Kestrel, 2, 0.5, 6.0);
    print("kestrel z 0.5 m", r);
    EXPECT_LT(r.rise_90, 2.0);
    EXPECT_LT(r.overshoot, 0.08);
    EXPECT_LT(r.final_error, 0.02);
}

TEST(ControllerStep, KestrelYawLoop) {
    const StepResult r = stepResponse(ControllerMode::Kestrel, 3, 0.8, 6.0);
    print("kestrel yaw 0.8 rad", r);
    EXPECT_LT(r.rise_90, 2.5);
    EXPECT_LT(r.overshoot, 0.1);
    EXPECT_LT(r.final_error, 0.02);
}

TEST(ControllerStep, KestrelAntiWindupOnALargeStep) {
    // 8 m at once: the velocity PIDs saturate; without anti-windup the integral would carry the
    // vehicle far past the target.
    const StepResult r = stepResponse(ControllerMode::Kestrel, 0, 8.0, 15.0);
    print("kestrel x 8 m", r);
    EXPECT_TRUE(r.saturated);
    EXPECT_LT(r.overshoot, 0.8);
    EXPECT_LT(r.final_error, 0.05);
}

TEST(ControllerStep, KestrelLearnsTheHoverThrottle) {
    // A heavier vehicle than the controller's nominal 0.5 hover.
    const StepResult r = stepResponse(ControllerMode::Kestrel, 2, 0.3, 12.0, 0.58);
    EXPECT_NEAR(r.learned_hover, 0.58, 0.02);
    EXPECT_LT(r.final_error, 0.03);
}

TEST(ControllerStep, ThesisPositionalLoopIsOverDampedAndSlower) {
    const StepResult t = stepResponse(ControllerMode::Thesis, 0, 1.0, 20.0);
    const StepResult k = stepResponse(ControllerMode::Kestrel, 0, 1.0, 20.0);
    print("thesis x 1 m", t);
    EXPECT_LT(t.overshoot, 0.12);           // "slow and safe": the I² term creeps a little past
    EXPECT_GT(t.rise_90, 1.5 * k.rise_90);  // and slower than the cascade
    EXPECT_LT(t.final_error, 0.12);
}

TEST(ControllerStep, ThesisHeightLoop) {
    const StepResult r = stepResponse(ControllerMode::Thesis, 2, 0.5, 15.0);
    print("thesis z 0.5 m", r);
    EXPECT_LT(r.final_error, 0.05);
    EXPECT_LT(r.overshoot, 0.2);
}

TEST(ControllerStep, ThesisAngularAndYawLoops) {
    const StepResult r = stepResponse(ControllerMode::Thesis, 3, 0.8, 10.0);
    print("thesis yaw 0.8 rad", r);
    EXPECT_LT(r.final_error, 0.03);
    // The angular stage's terms are observable and its output is what goes to the channels.
    ControllerConfig cfg;
    cfg.mode = ControllerMode::Thesis;
    Controller ctl(cfg);
    ControlInput in;
    in.dt = 0.01;
    in.height = 1.5;
    in.setpoint.position = {1.0, 0, 1.5};  // 1 m ahead: lean forward
    in.pitch = 0.0;
    for (int i = 0; i < 50; ++i) {
        in.t = i * 0.01;
        ctl.update(in);
    }
    const ControlTerms& terms = ctl.terms();
    EXPECT_GT(terms.target_pitch, 0);
    EXPECT_GT(terms.positional[0].i, 0);   // Ki·Pos
    EXPECT_GT(terms.positional[0].ii, 0);  // Kii·∫Pos
    EXPECT_GT(terms.angle[1].p, 0);        // pitch error: target above the measured 0
    EXPECT_GT(terms.angle[1].i, 0);
}

}  // namespace
}  // namespace kestrel::control
