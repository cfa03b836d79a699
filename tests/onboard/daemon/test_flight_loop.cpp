// FlightLoop (flight_loop.h) over scripted sources and a recording actuator: one command per
// frame; frames that go back in time or carry absurd values are dropped with a MSG naming the
// sensor; a real-time source that falls silent still gets fresh commands (empty frames at clock
// time, so the watchdogs act); TAKEOFF is refused while the actuator is not healthy; and the
// stack's commands for a recorded sensor stream are identical with the simulator's evaluator
// attached or not (ground truth observes, never feeds the stack).
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "flight_loop.h"
#include "kestrel/mission/mission_script.h"
#include "kestrel/server/command_dispatcher.h"
#include "kestrel/server/component_registry.h"
#include "kestrel/server/messenger.h"
#include "kestrel/sim/scenario.h"
#include "kestrel/sim/scenario_config.h"
#include "sim_backend.h"

namespace kestrel::daemon {
namespace {

// Hands out a fixed list of frames, then nothing. While `silent_advance` > 0 it answers nullopt
// and moves its clock on by that much per call (a real-time source whose devices are silent).
class ScriptedSource final : public sensors::SensorSource {
  public:
    explicit ScriptedSource(std::vector<sensors::SensorFrame> frames, double period = 0.0025)
        : frames_(std::move(frames)), period_(period) {}
    std::optional<sensors::SensorFrame> next() override {
        if (i_ < frames_.size()) {
            clock_.set(std::max(clock_.now(), frames_[i_].t));
            return frames_[i_++];
        }
        exhausted_ = true;
        if (silent_advance > 0 && clock_.now() < silent_until) clock_.advance(silent_advance);
        return std::nullopt;
    }
    const onboard::Clock& clock() const override { return clock_; }
    double period() const override { return period_; }
    std::optional<double> speed() const override { return std::nullopt; }
    void reinitialise(const std::string& sensor) override { reinitialised.push_back(sensor); }
    bool exhausted() const { return exhausted_; }

    double silent_advance = 0;  // s of clock per silent call
    double silent_until = 0;    // s: the clock stops here
    std::vector<std::string> reinitialised;

  private:
    std::vector<sensors::SensorFrame> frames_;
    std::size_t i_ = 0;
    double period_;
    onboard::SimClock clock_;
    std::atomic<bool> exhausted_{false};
};

class RecordingActuator final : public sensors::Actuator {
  public:
    explicit RecordingActuator(std::vector<sensors::VehicleCommand>& out) : out_(out) {}
    void send(const sensors::VehicleCommand& c) override { out_.push_back(c); }
    sensors::ActuatorHealth health() const override { return health_; }
    sensors::ActuatorHealth health_{true, "test", ""};

  private:
    std::vector<sensors::VehicleCommand>& out_;
};

// Wraps another source and keeps every frame it hands out.
class TappedSource final : public sensors::SensorSource {
  public:
    TappedSource(std::unique_ptr<sensors::SensorSource> inner,
                 std::vector<sensors::SensorFrame>& out)
        : inner_(std::move(inner)), out_(out) {}
    std::optional<sensors::SensorFrame> next() override {
        auto f = inner_->next();
        if (f) out_.push_back(*f);
        return f;
    }
    const onboard::Clock& clock() const override { return inner_->clock(); }
    double period() const override { return inner_->period(); }
    std::optional<double> speed() const override { return inner_->speed(); }
    void reinitialise(const std::string& s) override { inner_->reinitialise(s); }
    std::vector<sensors::SourceEvent> takeEvents() override { return inner_->takeEvents(); }

  private:
    std::unique_ptr<sensors::SensorSource> inner_;
    std::vector<sensors::SensorFrame>& out_;
};

// Forwards to the simulator's actuator and keeps every command.
class TappedActuator final : public sensors::Actuator {
  public:
    TappedActuator(SimActuator& inner, std::vector<sensors::VehicleCommand>& out)
        : inner_(inner), out_(out) {}
    void send(const sensors::VehicleCommand& c) override {
        inner_.send(c);
        out_.push_back(c);
    }
    sensors::ActuatorHealth health() const override { return inner_.health(); }

  private:
    SimActuator& inner_;
    std::vector<sensors::VehicleCommand>& out_;
};

sensors::SensorFrame imuFrame(double t) {
    sensors::SensorFrame f;
    f.t = t;
    sensors::ImuSample imu;
    imu.t = t;
    imu.az = 9.81;
    f.imu = imu;
    return f;
}

FlightLoopConfig quietConfig() {
    FlightLoopConfig c;
    c.blackbox = false;
    c.stack.slam_timing = SlamTiming::Lockstep;
    return c;
}

// The daemon's wiring around a loop, without the network.
struct Wiring {
    server::ComponentRegistry components;
    server::CommandDispatcher dispatcher{components};
    server::Messenger messenger;

    bool said(const std::string& source, const std::string& text) const {
        const auto log = messenger.backlog();
        return std::any_of(log.begin(), log.end(), [&](const server::Messenger::Entry& e) {
            return e.message.source == source && e.message.text.find(text) != std::string::npos;
        });
    }
};

// Runs `loop` on a thread until `done()` or 20 s of wall time; returns whether done() held.
bool runUntil(FlightLoop& loop, const std::function<bool()>& done, bool until_finished = false) {
    std::thread t([&] { loop.run(until_finished); });
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    bool ok = false;
    while (std::chrono::steady_clock::now() < end) {
        if (done() || (until_finished && loop.finished())) {
            ok = true;
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    loop.stop();
    t.join();
    return ok;
}

// Runs the loop over `frames`; returns the commands sent and the wiring (its messages).
std::vector<sensors::VehicleCommand> runFrames(const std::vector<sensors::SensorFrame>& frames,
                                               Wiring& w) {
    auto source = std::make_unique<ScriptedSource>(frames);
    ScriptedSource* s = source.get();
    std::vector<sensors::VehicleCommand> sent;
    FlightLoop loop(quietConfig(), std::move(source), std::make_unique<RecordingActuator>(sent));
    loop.attach(w.dispatcher, w.components, w.messenger);
    EXPECT_TRUE(runUntil(loop, [&] { return s->exhausted(); }));
    return sent;
}

TEST(FlightLoop, SendsOneCommandPerFrameMotorsOffOnTheGround) {
    std::vector<sensors::SensorFrame> frames;
    for (int i = 1; i <= 50; ++i)
        frames.push_back(imuFrame(0.01 * i));
    Wiring w;
    const auto sent = runFrames(frames, w);
    ASSERT_EQ(sent.size(), 50u);
    for (const auto& c : sent)
        EXPECT_FALSE(c.armed);
}

TEST(FlightLoop, AFrameGoingBackInTimeIsDroppedAndSaidSo) {
    Wiring w;
    const auto sent = runFrames(
        {imuFrame(0.01), imuFrame(0.02), imuFrame(0.015), imuFrame(0.03), imuFrame(0.03)}, w);
    EXPECT_EQ(sent.size(), 3u);
    EXPECT_TRUE(w.said(
        "Sensors", "sensor frame dropped: time went back from 0.0200 s to 0.0150 s (1 so far)"));
}

TEST(FlightLoop, AFrameWithoutATimeIsDropped) {
    sensors::SensorFrame nan_time = imuFrame(0.02);
    nan_time.t = std::nan("");
    Wiring w;
    const auto sent = runFrames({imuFrame(0.01), nan_time, imuFrame(0.03)}, w);
    EXPECT_EQ(sent.size(), 2u);
    EXPECT_TRUE(w.said("Sensors", "sensor frame dropped: its time is not a number"));
}

TEST(FlightLoop, AbsurdSamplesAreDroppedNamingTheSensor) {
    sensors::SensorFrame f = imuFrame(0.01);
    f.sonar = sensors::SonarSample{0.01, -3.0};
    f.baro = sensors::BaroSample{0.01, 1e9};
    f.dose = sensors::DoseSample{0.02, 5.0};  // stamped after its frame
    sensors::LidarScan scan;
    scan.t = 0.01;
    scan.bearing_step = 0.01;
    scan.range.assign(100, 2.0f);
    scan.range[3] = -5.0f;  // two absurd beams of 100: read as no return, the scan kept
    scan.range[7] = std::numeric_limits<float>::infinity();
    f.lidar = scan;
    sensors::SensorFrame broken = imuFrame(0.02);
    broken.lidar = scan;
    broken.lidar->t = 0.02;
    for (int i = 0; i < 50; ++i)  // half the beams absurd (52 with the two): a broken device
        broken.lidar->range[static_cast<std::size_t>(2 * i)] = 1e9f;
    Wiring w;
    EXPECT_EQ(runFrames({f, broken, imuFrame(0.03)}, w).size(), 3u);
    EXPECT_TRUE(w.said("Sensors", "sonar dropped: range -3 m (1 so far)"));
    EXPECT_TRUE(w.said("Sensors", "barometer dropped: height 1e+09 m"));
    EXPECT_TRUE(w.said("Sensors", "dosimeter dropped: stamped 0.010 s after its frame"));
    EXPECT_TRUE(w.said("Sensors", "LiDAR: 2 beams out of range"));
    EXPECT_TRUE(w.said("Sensors", "LiDAR dropped: 52 of 100 beams out of range"));
}

TEST(FlightLoop, ASilentRealTimeSourceStillGetsFreshCommandsAndTheWatchdogActs) {
    std::vector<sensors::SensorFrame> frames;
    for (int i = 1; i <= 100; ++i)
        frames.push_back(imuFrame(0.01 * i));
    auto source = std::make_unique<ScriptedSource>(frames);
    ScriptedSource* s = source.get();
    s->silent_advance = 0.005;  // the clock runs on, 5 ms a call, for one more second
    s->silent_until = 2.0;
    std::vector<sensors::VehicleCommand> sent;
    FlightLoop loop(quietConfig(), std::move(source), std::make_unique<RecordingActuator>(sent));
    Wiring w;
    loop.attach(w.dispatcher, w.components, w.messenger);
    ASSERT_TRUE(runUntil(loop, [&] { return s->clock().now() >= 2.0 && !sent.empty(); }));
    // 1 s of silence at one empty frame per kStallFrameS (20 ms): about 50 more commands.
    EXPECT_GE(sent.size(), 140u);
    EXPECT_LE(sent.size(), 160u);
    EXPECT_GT(sent.back().t, 1.9) << "commands keep coming at clock time";
    EXPECT_TRUE(w.said("Sensors", "no sensor frame for"));
    EXPECT_TRUE(w.said("Safety", "orientation sensor timeout"))
        << "the IMU watchdog saw the silence";
    EXPECT_NE(std::find(s->reinitialised.begin(), s->reinitialised.end(), "imu"),
              s->reinitialised.end())
        << "the re-initialisation request reached the source";
}

TEST(FlightLoop, TakeoffIsRefusedWhileTheActuatorIsNotReady) {
    auto source = std::make_unique<ScriptedSource>(std::vector{imuFrame(0.01)});
    std::vector<sensors::VehicleCommand> sent;
    auto actuator = std::make_unique<RecordingActuator>(sent);
    actuator->health_ = {false, "mavlink", "no heartbeat for 3.0 s"};
    FlightLoop loop(quietConfig(), std::move(source), std::move(actuator));
    Wiring w;
    loop.attach(w.dispatcher, w.components, w.messenger);
    const auto reply = w.dispatcher.dispatch(server::SessionInfo{1, rllc::Role::Pilot},
                                             rllc::Message{"TAKEOFF", {"1.0"}});
    ASSERT_EQ(reply.replies.size(), 1u);
    EXPECT_EQ(rllc::formatLine(reply.replies[0]),
              "ERR state actuator mavlink not ready: no heartbeat for 3.0 s");
    EXPECT_FALSE(loop.flightReport()) << "no evaluator, no truth figures";
}

// The stack's output for a recorded sensor stream is identical with the evaluator attached or
// not: a short mission in the arena flown by the simulator (evaluator attached), its frames
// recorded, then replayed into a loop without any evaluator.
TEST(FlightLoop, GroundTruthNeverReachesTheStack) {
    std::string error;
    const auto scenario = sim::loadScenario("arena", &error);
    ASSERT_TRUE(scenario) << error;
    const auto mission = mission::parseMission(
        "TAKEOFF 1.0\nWAIT reached\nGOTO 1.5 0.5 1.0\nWAIT reached\nLAND\n", "short", &error);
    ASSERT_TRUE(mission) << error;
    Options options;
    options.sim_speed = std::nullopt;
    options.headless = true;
    options.blackbox = false;
    FlightLoopConfig config;
    config.stack = stackConfigFor(*scenario, options);
    ASSERT_EQ(config.stack.slam_timing, SlamTiming::Deterministic);
    config.blackbox = false;

    sim::Simulator simulator(sim::buildWorld(*scenario), sim::simulatorConfigFor(*scenario, 1));
    SimActuator sim_actuator;
    SimEvaluator evaluator(simulator);
    std::vector<sensors::SensorFrame> frames;
    std::vector<sensors::VehicleCommand> flown;
    {
        FlightLoop loop(
            config,
            std::make_unique<TappedSource>(
                std::make_unique<SimSource>(simulator, sim_actuator.command(), std::nullopt),
                frames),
            std::make_unique<TappedActuator>(sim_actuator, flown), &evaluator, mission);
        Wiring w;
        loop.attach(w.dispatcher, w.components, w.messenger);
        ASSERT_TRUE(runUntil(
            loop, [] { return false; }, true));
        ASSERT_EQ(loop.finished().value_or(""), "mission complete");
        EXPECT_GT(loop.report().flight_time_s, 3.0);
        // The evaluator measured the true clearance (the arena's floor and walls are far).
        EXPECT_GT(loop.report().min_clearance_m, 0.5);
        EXPECT_LE(loop.report().min_clearance_m, kClearanceCap);
    }
    ASSERT_EQ(frames.size(), flown.size());

    std::vector<sensors::VehicleCommand> replayed;
    auto replay = std::make_unique<ScriptedSource>(frames);
    ScriptedSource* r = replay.get();
    FlightLoop loop(config, std::move(replay), std::make_unique<RecordingActuator>(replayed),
                    nullptr, mission);
    Wiring w;
    loop.attach(w.dispatcher, w.components, w.messenger);
    // The replay ends where the flight ended: at its last frame the mission completes.
    ASSERT_TRUE(runUntil(
        loop, [&] { return r->exhausted(); }, true));
    ASSERT_EQ(replayed.size(), flown.size());
    std::size_t differ = 0;
    for (std::size_t i = 0; i < flown.size(); ++i) {
        const auto& a = flown[i];
        const auto& b = replayed[i];
        if (a.t != b.t || a.roll != b.roll || a.pitch != b.pitch || a.yaw_rate != b.yaw_rate ||
            a.throttle != b.throttle || a.armed != b.armed)
            ++differ;
    }
    EXPECT_EQ(differ, 0u) << "of " << flown.size() << " commands";
    EXPECT_EQ(loop.finished().value_or(""), "mission complete");
}

}  // namespace
}  // namespace kestrel::daemon
