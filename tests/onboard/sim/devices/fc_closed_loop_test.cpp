// The flight controller flying the simulator: a scripted companion computer (the MAVLink codec)
// streams attitude targets, switches to OFFBOARD and arms; the simulated vehicle leaves the
// ground (ground truth), then the companion falls silent and the model's failsafe lands it on its
// own baro + IMU estimate and disarms. FcModel is wired as EmulatedDevices wires it (sense(frame),
// receive(), due(), command() into the next step), without the pty, so the run is deterministic.
// Bounded: at most 60 s of simulated time.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "kestrel/drivers/mavlink/frame.h"
#include "kestrel/drivers/mavlink/messages.h"
#include "kestrel/drivers/mavlink/stream_decoder.h"
#include "kestrel/sim/devices/fc_model.h"
#include "kestrel/sim/scenario.h"
#include "kestrel/sim/scenario_config.h"
#include "kestrel/sim/simulator.h"

namespace kestrel::sim::devices {
namespace {

namespace mavlink = drivers::mavlink;

struct Companion {
    std::uint8_t seq = 0;
    mavlink::StreamDecoder decoder;
    std::vector<mavlink::CommandAck> acks;
    std::vector<std::string> texts;
    std::optional<mavlink::Heartbeat> heartbeat;

    template <class M>
    std::vector<std::uint8_t> encode(const M& m) {
        const auto payload = mavlink::packMessage(mavlink::AnyMessage{m});
        return mavlink::encodeV2({seq++, 1, 191, 0}, M::kId, payload, M::kCrcExtra);
    }
    void take(const std::vector<std::vector<std::uint8_t>>& out) {
        for (const auto& bytes : out)
            for (const auto& f : decoder.feed(bytes)) {
                const auto m = mavlink::unpackMessage(f.msgid, f.payload);
                if (!m) continue;
                if (const auto* a = std::get_if<mavlink::CommandAck>(&*m)) acks.push_back(*a);
                if (const auto* s = std::get_if<mavlink::StatusText>(&*m))
                    texts.push_back(s->textString());
                if (const auto* h = std::get_if<mavlink::Heartbeat>(&*m)) heartbeat = *h;
            }
    }
};

TEST(FcClosedLoopTest, OffboardTakeOffThenTheStreamStopsAndTheFailsafeLandsAndDisarms) {
    std::string error;
    const auto scenario = loadScenario("arena", &error);  // 8 m ceiling
    ASSERT_TRUE(scenario) << error;
    SimulatorConfig config = simulatorConfigFor(*scenario, 1);
    config.lidar_enabled = false;
    Simulator sim(buildWorld(*scenario), config);
    FcConfig fc_config;
    fc_config.hover_throttle = config.vehicle.hover_throttle;
    FcModel fc(fc_config);
    Companion host;

    const double z0 = sim.groundTruth().position.z();
    double z_max = z0;
    double disarmed_at = -1, failsafe_at = -1, vz_min = 0;
    bool mode_sent = false, arm_sent = false;
    std::uint64_t k = 0;
    while (sim.time() < 60.0) {
        ++k;
        const auto frame = sim.step(fc.command());
        const double t = sim.time();
        fc.sense(frame);
        // The companion's script: 50 Hz level targets (thrust 0 until armed, then open loop:
        // 0.57 to 2.5 s, 0.43 to 3.5 s — up about a metre and stopped —, then 0.5, the hover
        // trim), OFFBOARD at 1.5 s, arm once that is accepted, and silence from 5 s on.
        std::vector<std::uint8_t> in;
        auto put = [&](const std::vector<std::uint8_t>& b) {
            in.insert(in.end(), b.begin(), b.end());
        };
        if (k % 160 == 0) {
            mavlink::Heartbeat hb;
            hb.type = 18;
            hb.autopilot = 8;
            if (t < 5.0) put(host.encode(hb));
        }
        if (k % 8 == 0 && t < 5.0) {
            mavlink::SetAttitudeTarget s;
            s.target_system = 1;
            s.target_component = 1;
            s.type_mask = 3;
            s.q = nedQuaternionFromKestrel(0, 0, 0);
            s.thrust = !fc.armed() ? 0.0f : t < 2.5 ? 0.57f : t < 3.5 ? 0.43f : 0.5f;
            put(host.encode(s));
        }
        if (t >= 1.5 && !mode_sent) {
            mavlink::CommandLong c;
            c.target_system = 1;
            c.target_component = 1;
            c.command = mav::kCmdDoSetMode;
            c.param1 = 1;
            c.param2 = px4::kMainOffboard;
            put(host.encode(c));
            mode_sent = true;
        } else if (mode_sent && !arm_sent && !host.acks.empty() && host.acks.back().result == 0) {
            mavlink::CommandLong c;
            c.target_system = 1;
            c.target_component = 1;
            c.command = mav::kCmdComponentArmDisarm;
            c.param1 = 1;
            put(host.encode(c));
            arm_sent = true;
        }
        host.take(fc.receive(in, t));
        host.take(fc.due(t));
        z_max = std::max(z_max, sim.groundTruth().position.z());
        if (fc.failsafe() && failsafe_at < 0) failsafe_at = t;
        if (failsafe_at > 0) vz_min = std::min(vz_min, sim.groundTruth().velocity.z());
        if (arm_sent && !fc.armed() && disarmed_at < 0) {
            disarmed_at = t;
            break;
        }
    }
    ASSERT_EQ(host.acks.size(), 2u);
    EXPECT_EQ(host.acks[0].command, mav::kCmdDoSetMode);
    EXPECT_EQ(host.acks[0].result, mav::kAccepted);
    EXPECT_EQ(host.acks[1].command, mav::kCmdComponentArmDisarm);
    EXPECT_EQ(host.acks[1].result, mav::kAccepted);
    // It flew: the vehicle's centre rose well above its standing height.
    EXPECT_GT(z_max - z0, 0.5) << "z0 " << z0 << " z_max " << z_max;
    // The stream's end (5 s) became the failsafe after COM_OF_LOSS_T.
    EXPECT_NEAR(failsafe_at, 5.5, 0.05);
    // Landed and disarmed by the model itself, gently (land_speed 0.5 m/s) and without hitting
    // anything.
    EXPECT_GT(vz_min, -0.8);
    ASSERT_GT(disarmed_at, 0) << "still armed at " << sim.time() << " s, z "
                              << sim.groundTruth().position.z();
    const auto truth = sim.groundTruth();
    EXPECT_TRUE(truth.landed);
    EXPECT_FALSE(truth.collided);
    EXPECT_NEAR(truth.position.z(), z0, 0.05);
    EXPECT_FALSE(fc.command().armed);
    EXPECT_NE(std::find(host.texts.begin(), host.texts.end(),
                        "Failsafe: offboard setpoints lost, landing"),
              host.texts.end());
    EXPECT_NE(std::find(host.texts.begin(), host.texts.end(), "Disarmed after landing"),
              host.texts.end());
    std::printf(
        "[          ] climbed %.2f m, failsafe at %.2f s, fastest descent %.2f m/s, "
        "disarmed at %.2f s\n",
        z_max - z0, failsafe_at, vz_min, disarmed_at);
}

}  // namespace
}  // namespace kestrel::sim::devices
