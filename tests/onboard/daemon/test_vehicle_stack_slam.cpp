// VehicleStack with SLAM on its own thread: Deterministic mode flies exactly the Lockstep flight
// (closed loop with the simulator, a real engine made to finish at random moments), and RealTime
// mode's process() never waits for a slow engine (newest scan wins, drops and late fixes counted).
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "kestrel/sim/scenario.h"
#include "kestrel/sim/scenario_config.h"
#include "kestrel/sim/simulator.h"
#include "options.h"
#include "sim_backend.h"
#include "slam_engine_doubles.h"
#include "vehicle_stack.h"

namespace kestrel::daemon {
namespace {

struct Trace {
    std::vector<sensors::VehicleCommand> commands;
    std::vector<Eigen::Vector3d> positions;
    std::vector<slam::SlamFix> fixes;
    SlamStats stats;
    bool took_off = false;
};

// Flies the arena (seed 3) for `seconds`: take-off to 1.5 m once the checklist passes, then a
// GOTO, with the vertical guard's map queries and the SLAM fixes in the loop.
Trace fly(SlamTiming timing, bool jittery, double seconds) {
    std::string error;
    const auto scenario = sim::loadScenario("arena", &error);
    EXPECT_TRUE(scenario) << error;
    if (!scenario) return {};
    sim::Simulator sim(sim::buildWorld(*scenario), sim::simulatorConfigFor(*scenario, 3));
    VehicleStackConfig config = stackConfigFor(*scenario, Options{});
    config.slam_timing = timing;
    auto engine = slam::makeSlam(config.slam_mode, config.slam);
    if (jittery) engine = std::make_unique<test::JitteryEngine>(std::move(engine));
    VehicleStack stack(config, std::move(engine));

    Trace trace;
    sensors::VehicleCommand command;
    bool sent_goto = false;
    const auto steps = static_cast<int>(seconds / sim.stepDt());
    for (int i = 0; i < steps; ++i) {
        const sensors::SensorFrame frame = sim.step(command);
        command = stack.process(frame);
        trace.commands.push_back(command);
        trace.positions.push_back(stack.snapshot().position);
        for (auto& f : stack.takeFixes())
            trace.fixes.push_back(f);
        if (!trace.took_off && stack.ready()) {
            trace.took_off = static_cast<bool>(
                stack.command([](control::FlightStack& f) { return f.takeoff(1.5); }));
        } else if (trace.took_off && !sent_goto && stack.targetReached()) {
            sent_goto = static_cast<bool>(stack.command([](control::FlightStack& f) {
                return f.goTo({1.5, 1.0, 1.5});
            }));
        }
    }
    trace.stats = stack.slamStats();
    return trace;
}

TEST(VehicleStackSlam, DeterministicModeFliesTheLockstepFlightExactly) {
    constexpr double kSeconds = 9;
    const Trace ref = fly(SlamTiming::Lockstep, false, kSeconds);
    const Trace det = fly(SlamTiming::Deterministic, true, kSeconds);
    ASSERT_TRUE(ref.took_off);
    ASSERT_GT(ref.fixes.size(), 200u);
    ASSERT_EQ(det.commands.size(), ref.commands.size());
    for (std::size_t i = 0; i < ref.commands.size(); ++i) {
        // Bit for bit: the same fixes reached the estimator at the same frames.
        ASSERT_EQ(det.commands[i].roll, ref.commands[i].roll) << "frame " << i;
        ASSERT_EQ(det.commands[i].pitch, ref.commands[i].pitch) << "frame " << i;
        ASSERT_EQ(det.commands[i].throttle, ref.commands[i].throttle) << "frame " << i;
        ASSERT_EQ(det.commands[i].yaw_rate, ref.commands[i].yaw_rate) << "frame " << i;
        ASSERT_EQ(det.positions[i], ref.positions[i]) << "frame " << i;
    }
    ASSERT_EQ(det.fixes.size(), ref.fixes.size());
    for (std::size_t i = 0; i < ref.fixes.size(); ++i) {
        EXPECT_EQ(det.fixes[i].t, ref.fixes[i].t);
        EXPECT_EQ(det.fixes[i].x, ref.fixes[i].x);
        EXPECT_EQ(det.fixes[i].y, ref.fixes[i].y);
    }
    EXPECT_EQ(det.stats.dropped, 0u);
    EXPECT_EQ(det.stats.late, 0u);
    EXPECT_EQ(det.stats.wait_timeouts, 0u);
    EXPECT_EQ(det.stats.scans, ref.stats.scans);
}

// A level IMU sample with a slowly turning heading (never bit-identical twice: the frozen-sensor
// check would refuse it) and a LiDAR scan whose ranges differ from scan to scan.
sensors::SensorFrame frameAt(int i) {
    sensors::SensorFrame f;
    f.t = 0.0025 * i;
    sensors::ImuSample imu;
    imu.t = f.t;
    imu.yaw = 1e-4 * i;
    imu.az = 9.81;
    f.imu = imu;
    if (i % 10 == 0) {
        sensors::LidarScan scan;
        scan.t = f.t;
        scan.first_bearing = -2.35;
        scan.bearing_step = 4.7 / 1080;
        scan.range.assign(1080, 4.0f + 0.001f * static_cast<float>(i / 10));
        f.lidar = scan;
    }
    return f;
}

TEST(VehicleStackSlam, RealTimeProcessNeverWaitsForASlowEngine) {
    VehicleStackConfig config;
    config.slam_timing = SlamTiming::RealTime;
    auto engine = std::make_shared<test::Gate>(/*open=*/false, /*limit_s=*/20);
    VehicleStack stack(config, std::make_unique<test::GatedEngine>(engine));

    // 0.5 s of frames (20 scans) while the engine is stuck in its first scan.
    int i = 0;
    for (; i < 10; ++i)
        stack.process(frameAt(i));
    ASSERT_TRUE(engine->waitEntered(1));  // the SLAM thread has taken scan 0
    for (; i < 200; ++i)
        stack.process(frameAt(i));
    // Had process() waited for a fix, the engine's 20 s limit would have finished a scan first.
    EXPECT_EQ(engine->finished(), 0);
    EXPECT_EQ(engine->entered(), 1);
    SlamStats s = stack.slamStats();
    EXPECT_EQ(s.scans, 0u);
    EXPECT_EQ(s.dropped, 18u);  // scans 2-19 superseded; scan 20 waits, scan 1 is matched
    EXPECT_FALSE(stack.lastFix());

    engine->open();
    ASSERT_TRUE(engine->waitEntered(2));  // scan 20 is matched now: no further drop of it
    // The first scan's fix arrives (late) stamped with its scan time; bounded loop.
    for (int tries = 0; tries < 2000 && stack.slamStats().scans < 2; ++tries) {
        stack.process(frameAt(i++));
        std::this_thread::sleep_for(std::chrono::microseconds(500));
    }
    s = stack.slamStats();
    ASSERT_GE(s.scans, 2u);
    const auto fixes = stack.takeFixes();
    ASSERT_GE(fixes.size(), 2u);
    EXPECT_DOUBLE_EQ(fixes[0].t, 0.0);
    EXPECT_DOUBLE_EQ(fixes[1].t, 0.0025 * 190);  // the newest scan at that time won
    EXPECT_GE(s.late, 2u);
    EXPECT_EQ(s.wait_timeouts, 0u);
}

TEST(VehicleStackSlam, DeterministicModeWaitsForTheDueFix) {
    VehicleStackConfig config;  // Deterministic by default
    auto engine = std::make_shared<test::Gate>(/*open=*/false, /*limit_s=*/20);
    VehicleStack stack(config, std::make_unique<test::GatedEngine>(engine));
    // Frames up to just before the first fix is due (scan at 0, latency 20 ms): no wait.
    for (int i = 0; i < 8; ++i)
        stack.process(frameAt(i));
    ASSERT_TRUE(engine->waitEntered(1));
    EXPECT_EQ(engine->finished(), 0);
    std::thread opener([&] {
        std::this_thread::sleep_for(std::chrono::milliseconds(30));
        engine->open();
    });
    stack.process(frameAt(9));  // t = 22.5 ms, past the 20 ms latency: waits for scan 0's fix
    opener.join();
    EXPECT_EQ(stack.slamStats().scans, 1u);
    ASSERT_TRUE(stack.lastFix());
    EXPECT_DOUBLE_EQ(stack.lastFix()->t, 0.0);
    EXPECT_EQ(stack.slamStats().late, 0u);
}

TEST(VehicleStackSlam, SlamTimingOptionPicksTheMode) {
    std::string error;
    const auto scenario = sim::loadScenario("arena", &error);
    ASSERT_TRUE(scenario) << error;
    auto timing = [&](std::vector<std::string> args) {
        const CommandLine cl = parseCommandLine(args, std::string("/home/test"));
        EXPECT_EQ(cl.action, CommandLine::Action::Run) << cl.error;
        return stackConfigFor(*scenario, cl.options).slam_timing;
    };
    EXPECT_EQ(timing({"--sim"}), SlamTiming::RealTime);  // paced at 1x with the server
    EXPECT_EQ(timing({"--sim", "--speed", "max"}), SlamTiming::Deterministic);
    EXPECT_EQ(timing({"--sim", "--speed", "max", "--slam-timing", "lockstep"}),
              SlamTiming::Lockstep);
    EXPECT_EQ(timing({"--sim", "--slam-timing=deterministic"}), SlamTiming::Deterministic);
    EXPECT_EQ(timing({"--sim", "--speed", "max", "--slam-timing", "realtime"}),
              SlamTiming::RealTime);
    const CommandLine bad = parseCommandLine({"--slam-timing", "fast"}, std::string("/h"));
    EXPECT_EQ(bad.action, CommandLine::Action::Error);
    EXPECT_EQ(bad.error, "--slam-timing: fast not in {auto,realtime,deterministic,lockstep}");
}

}  // namespace
}  // namespace kestrel::daemon
