// FcModel with the MAVLink codec as the host (the companion computer's side: system 1,
// component 191): identity and rates of the telemetry, the OFFBOARD rules, arming checks, the
// failsafe, every COMMAND_LONG answered, garbage counted. The vehicle is a 1-D plant here (thrust
// against gravity, a floor at 0) so that landings really end on the ground; the closed-loop test
// with the whole simulator is fc_closed_loop_test.cpp. Time is the simulated one (2.5 ms steps),
// so the counts are exact and no wall clock is involved.
#include "kestrel/sim/devices/fc_model.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <functional>
#include <numbers>
#include <random>

#include "kestrel/drivers/mavlink/frame.h"
#include "kestrel/drivers/mavlink/messages.h"
#include "kestrel/drivers/mavlink/signing.h"
#include "kestrel/drivers/mavlink/stream_decoder.h"

namespace kestrel::sim::devices {
namespace {

namespace mavlink = drivers::mavlink;
constexpr double kPi = std::numbers::pi;
constexpr double kDt = 0.0025;
constexpr double kG = 9.81;

// The companion computer: encodes its requests, decodes everything the model sends.
struct Host {
    std::uint8_t seq = 0;
    mavlink::StreamDecoder decoder;
    std::vector<mavlink::Frame> frames;
    std::vector<mavlink::AnyMessage> messages;

    template <class M>
    std::vector<std::uint8_t> encode(const M& m, int version = 2) {
        const auto payload = mavlink::packMessage(mavlink::AnyMessage{m});
        const mavlink::FrameHeader h{seq++, 1, 191, 0};
        if (version == 1) {
            const auto* info = mavlink::messageInfo(M::kId);
            return mavlink::encodeV1(h, static_cast<std::uint8_t>(M::kId),
                                     std::span(payload).first(info->base_length), M::kCrcExtra);
        }
        return mavlink::encodeV2(h, M::kId, payload, M::kCrcExtra);
    }
    void take(const std::vector<std::vector<std::uint8_t>>& out) {
        for (const auto& bytes : out)
            for (auto& f : decoder.feed(bytes)) {
                ASSERT_TRUE(f.checksum_verified);
                EXPECT_EQ(f.version, 2);
                auto m = mavlink::unpackMessage(f.msgid, f.payload);
                ASSERT_TRUE(m);
                messages.push_back(*m);
                frames.push_back(std::move(f));
            }
    }
    template <class M>
    std::vector<M> all() const {
        std::vector<M> v;
        for (const auto& m : messages)
            if (const auto* x = std::get_if<M>(&m)) v.push_back(*x);
        return v;
    }
    std::vector<std::string> texts() const {
        std::vector<std::string> v;
        for (const auto& s : all<mavlink::StatusText>())
            v.push_back(s.textString());
        return v;
    }
    bool said(const std::string& part) const {
        for (const auto& s : texts())
            if (s.find(part) != std::string::npos) return true;
        return false;
    }
    void clear() {
        frames.clear();
        messages.clear();
    }
};

mavlink::CommandLong command(std::uint16_t id, float p1 = 0, float p2 = 0, float p3 = 0) {
    mavlink::CommandLong c;
    c.target_system = 1;
    c.target_component = 1;
    c.command = id;
    c.param1 = p1;
    c.param2 = p2;
    c.param3 = p3;
    return c;
}
mavlink::CommandLong setMode(int main, int sub = 0) {
    return command(mav::kCmdDoSetMode, 1, static_cast<float>(main), static_cast<float>(sub));
}
mavlink::CommandLong arm(bool on, bool force = false) {
    return command(mav::kCmdComponentArmDisarm, on ? 1 : 0, force ? mav::kForceMagic : 0);
}
mavlink::SetAttitudeTarget target(float thrust, double roll = 0, double pitch = 0, double yaw = 0,
                                  float yaw_rate_frd = 0) {
    mavlink::SetAttitudeTarget s;
    s.target_system = 1;
    s.target_component = 1;
    s.type_mask = mav::kIgnoreRollRate | mav::kIgnorePitchRate;
    s.q = nedQuaternionFromKestrel(roll, pitch, yaw);
    s.body_yaw_rate = yaw_rate_frd;
    s.thrust = thrust;
    return s;
}

// A vertical-only vehicle: thrust = throttle / hover · m g along world up, a floor at z = 0.
struct Plant {
    double z = 0, vz = 0;
    bool on_ground = true;
    double roll = 0, pitch = 0;  // what the IMU reports (the plant stays level)
    bool imu = true;
    sensors::SensorFrame step(const sensors::VehicleCommand& c, double t, std::uint64_t k) {
        const double thrust_acc = c.armed ? kG * std::clamp(c.throttle, 0.0, 1.0) / 0.5 : 0;
        double a = thrust_acc - kG;
        if (on_ground && a <= 0) a = 0;
        if (a > 0) on_ground = false;
        vz += a * kDt;
        z += vz * kDt;
        if (z <= 0) {
            z = 0;
            vz = std::max(vz, 0.0);
            on_ground = true;
        }
        sensors::SensorFrame f;
        f.t = t;
        if (imu && k % 4 == 0) {
            sensors::ImuSample s;
            s.t = t;
            s.roll = roll;
            s.pitch = pitch;
            s.az = on_ground ? kG : thrust_acc;  // specific force: the floor or the rotors
            f.imu = s;
        }
        if (k % 16 == 0) f.baro = sensors::BaroSample{t, z};
        if (k % 40 == 0) f.battery = sensors::BatterySample{t, 16.2, 12.5, 80};
        return f;
    }
};

struct Rig {
    FcModel fc;
    Host host;
    Plant plant;
    std::uint64_t k = 0;
    double t = 0;
    bool stream = false;  // SET_ATTITUDE_TARGET at 50 Hz
    float thrust = 0.5f;
    explicit Rig(FcConfig c = {}) : fc(c) {}

    void step(const std::vector<std::uint8_t>& bytes = {}) {
        ++k;
        t = static_cast<double>(k) * kDt;
        fc.sense(plant.step(fc.command(), t, k));
        std::vector<std::uint8_t> in = bytes;
        if (stream && k % 8 == 0) {
            const auto s = host.encode(target(thrust));
            in.insert(in.end(), s.begin(), s.end());
        }
        host.take(fc.receive(in, t));
        host.take(fc.due(t));
    }
    void run(double seconds, const std::function<bool()>& until = nullptr) {
        const auto end = k + static_cast<std::uint64_t>(std::llround(seconds / kDt));
        while (k < end) {
            step();
            if (until && until()) return;
        }
    }
    template <class M>
    void send(const M& m, int version = 2) {
        step(host.encode(m, version));
    }
    // The ACK of the last command sent (the test fails without exactly one new ACK).
    std::uint8_t ackOf(const mavlink::CommandLong& c) {
        const auto before = host.all<mavlink::CommandAck>().size();
        send(c);
        const auto acks = host.all<mavlink::CommandAck>();
        EXPECT_EQ(acks.size(), before + 1);
        if (acks.size() != before + 1) return 255;
        EXPECT_EQ(acks.back().command, c.command);
        EXPECT_EQ(acks.back().target_system, 1);
        EXPECT_EQ(acks.back().target_component, 191);
        return acks.back().result;
    }
    mavlink::Heartbeat lastHeartbeat() const {
        const auto hb = host.all<mavlink::Heartbeat>();
        return hb.empty() ? mavlink::Heartbeat{} : hb.back();
    }
    // Stream, OFFBOARD, arm, climb to `height` on open-loop thrust, then hover thrust.
    void flyTo(double height) {
        stream = true;
        run(1.2);
        ASSERT_EQ(ackOf(setMode(px4::kMainOffboard)), mav::kAccepted);
        ASSERT_EQ(ackOf(arm(true)), mav::kAccepted);
        thrust = 0.6f;
        run(10, [&] { return plant.z >= height; });
        thrust = 0.3f;  // brake
        run(10, [&] { return plant.vz <= 0.05; });
        thrust = 0.5f;
        ASSERT_GE(plant.z, height);
    }
};

TEST(FcModelTest, HeartbeatsAtOneHertzWithThePx4IdentityAndOwnSequence) {
    Rig rig;
    rig.run(10.0);
    const auto hb = rig.host.all<mavlink::Heartbeat>();
    EXPECT_EQ(hb.size(), 11u);  // t = 0.0025 (the first due()), 1, 2, ..., 10
    const auto& h = hb.back();
    EXPECT_EQ(h.type, 13);
    EXPECT_EQ(h.autopilot, 12);
    EXPECT_EQ(h.base_mode, 1);
    EXPECT_EQ(h.custom_mode, 4u << 16 | 3u << 24);  // AUTO.LOITER
    EXPECT_EQ(h.system_status, 3);
    for (std::size_t i = 0; i < rig.host.frames.size(); ++i) {
        EXPECT_EQ(rig.host.frames[i].sysid, 1);
        EXPECT_EQ(rig.host.frames[i].compid, 1);
        EXPECT_EQ(rig.host.frames[i].seq, static_cast<std::uint8_t>(i)) << i;
    }
    EXPECT_EQ(rig.fc.counters().heartbeats_out, 11u);
}

TEST(FcModelTest, TelemetryAtTypicalRatesInMavlinkFramesAndUnits) {
    Rig rig;
    rig.plant.roll = 0.1;
    rig.plant.pitch = 0.2;
    rig.run(0.5);      // sensors present
    rig.plant.z = 10;  // baro height 10 m (the plant sits there, on "ground" at 10 m)
    rig.host.clear();
    rig.run(2.0);
    EXPECT_EQ(rig.host.all<mavlink::Attitude>().size(), 100u);
    EXPECT_EQ(rig.host.all<mavlink::HighresImu>().size(), 100u);
    EXPECT_EQ(rig.host.all<mavlink::ScaledPressure>().size(), 20u);
    EXPECT_EQ(rig.host.all<mavlink::SysStatus>().size(), 4u);
    EXPECT_EQ(rig.host.all<mavlink::BatteryStatus>().size(), 2u);
    EXPECT_EQ(rig.host.all<mavlink::Heartbeat>().size(), 2u);

    const auto a = rig.host.all<mavlink::Attitude>().back();
    EXPECT_FLOAT_EQ(a.roll, 0.1f);
    EXPECT_FLOAT_EQ(a.pitch, -0.2f);    // Kestrel nose-down positive, FRD nose-up positive
    EXPECT_NEAR(a.yaw, kPi / 2, 1e-6);  // Kestrel yaw 0 (world x, "east") = NED yaw 90°
    const auto imu = rig.host.all<mavlink::HighresImu>().back();
    EXPECT_FLOAT_EQ(imu.zacc, static_cast<float>(-kG));  // FRD z down: at rest -g
    EXPECT_EQ(imu.fields_updated & 0x3F, 0x3F);
    const auto p = rig.host.all<mavlink::ScaledPressure>().back();
    EXPECT_NEAR(p.press_abs, 1012.05, 0.01);  // ISA at 10 m
    EXPECT_NEAR(isaHeightFromPressure(p.press_abs), 10.0, 0.05);
    EXPECT_NEAR(p.temperature, 1494, 1);  // 15 °C - 6.5 K/km · 10 m, in cdegC
    const auto s = rig.host.all<mavlink::SysStatus>().back();
    EXPECT_EQ(s.voltage_battery, 16200);
    EXPECT_EQ(s.current_battery, 1250);
    EXPECT_EQ(s.battery_remaining, 80);
    EXPECT_EQ(s.onboard_control_sensors_health & 0xB, 0xBu);  // gyro, accel, baro healthy
    const auto b = rig.host.all<mavlink::BatteryStatus>().back();
    EXPECT_EQ(b.voltages[0], 16200);
    EXPECT_EQ(b.voltages[1], 0xFFFF);
    EXPECT_EQ(b.current_battery, 1250);
    EXPECT_EQ(b.battery_remaining, 80);
    EXPECT_GT(b.current_consumed, 0);  // 12.5 A over 2.5 s ≈ 8.7 mAh
}

TEST(FcModelTest, TheImuGoingSilentStopsAttitudeAndFailsItsHealth) {
    Rig rig;
    rig.run(0.5);
    rig.plant.imu = false;
    rig.run(1.0);  // past imu_timeout
    rig.host.clear();
    rig.run(1.0);
    EXPECT_TRUE(rig.host.all<mavlink::Attitude>().empty());
    EXPECT_TRUE(rig.host.all<mavlink::HighresImu>().empty());
    ASSERT_FALSE(rig.host.all<mavlink::SysStatus>().empty());
    EXPECT_EQ(rig.host.all<mavlink::SysStatus>().back().onboard_control_sensors_health & 3, 0u);
    EXPECT_EQ(rig.ackOf(arm(true)), mav::kDenied);
    EXPECT_TRUE(rig.host.said("Arming denied: no IMU data"));
}

TEST(FcModelTest, OffboardNeedsASetpointStreamForASecondBeforeTheSwitch) {
    Rig rig;
    rig.run(0.5);
    EXPECT_EQ(rig.ackOf(setMode(px4::kMainOffboard)), mav::kTemporarilyRejected);
    EXPECT_TRUE(rig.host.said("Offboard denied: no setpoint stream"));
    EXPECT_EQ(rig.fc.mode(), FcMode::Loiter);
    rig.stream = true;
    rig.run(0.5);  // streaming, but not for offboard_warmup yet
    EXPECT_EQ(rig.ackOf(setMode(px4::kMainOffboard)), mav::kTemporarilyRejected);
    rig.run(0.6);
    EXPECT_EQ(rig.ackOf(setMode(px4::kMainOffboard)), mav::kAccepted);
    EXPECT_EQ(rig.fc.mode(), FcMode::Offboard);
    EXPECT_TRUE(rig.host.said("Mode: OFFBOARD"));
    rig.run(1.1);
    EXPECT_EQ(rig.lastHeartbeat().custom_mode, 6u << 16);
    // A stream slower than 2 Hz never establishes: the gaps exceed COM_OF_LOSS_T.
    Rig slow;
    for (int i = 0; i < 10; ++i) {
        slow.send(target(0.5f));
        slow.run(0.6);
    }
    EXPECT_EQ(slow.ackOf(setMode(px4::kMainOffboard)), mav::kTemporarilyRejected);
}

TEST(FcModelTest, UnusableSetpointsAreCountedAndDoNotFeedTheStream) {
    Rig rig;
    auto bad = target(0.5f);
    bad.q = {0, 0, 0, 0};  // not a rotation
    auto masked = target(0.5f);
    masked.type_mask |= mav::kIgnoreAttitude;
    auto elsewhere = target(0.5f);
    elsewhere.target_system = 2;
    for (int i = 0; i < 100; ++i) {
        rig.send(i % 3 == 0 ? bad : i % 3 == 1 ? masked : elsewhere);
        rig.run(0.0175);
    }
    EXPECT_EQ(rig.fc.counters().setpoints, 0u);
    EXPECT_EQ(rig.fc.counters().rejected_setpoints, 67u);
    EXPECT_EQ(rig.fc.counters().not_for_us, 33u);
    EXPECT_EQ(rig.ackOf(setMode(px4::kMainOffboard)), mav::kTemporarilyRejected);
}

TEST(FcModelTest, OffboardLossLandsLevelAndDisarmsOnTheGround) {
    Rig rig;
    rig.flyTo(3.0);
    rig.run(1.0);
    EXPECT_EQ(rig.fc.mode(), FcMode::Offboard);
    EXPECT_FALSE(rig.fc.landed());
    rig.stream = false;
    const double stop = rig.t;
    rig.run(1.0, [&] { return rig.fc.mode() != FcMode::Offboard; });
    EXPECT_EQ(rig.fc.mode(), FcMode::Land);
    EXPECT_NEAR(rig.t - stop, 0.5, 0.03);  // COM_OF_LOSS_T, within a setpoint period
    EXPECT_TRUE(rig.fc.failsafe());
    EXPECT_TRUE(rig.host.said("Failsafe: offboard setpoints lost, landing"));
    rig.run(1.5);
    EXPECT_EQ(rig.lastHeartbeat().system_status, 5);  // CRITICAL
    EXPECT_EQ(rig.lastHeartbeat().custom_mode, 4u << 16 | 6u << 24);
    EXPECT_EQ(rig.fc.command().roll, 0);
    EXPECT_EQ(rig.fc.command().pitch, 0);
    // Descending at about land_speed.
    EXPECT_NEAR(rig.plant.vz, -0.5, 0.15);
    rig.run(40, [&] { return !rig.fc.armed(); });
    EXPECT_FALSE(rig.fc.armed());
    EXPECT_TRUE(rig.plant.on_ground);
    EXPECT_TRUE(rig.host.said("Disarmed after landing"));
    EXPECT_FALSE(rig.fc.failsafe());
    rig.run(1.1);
    EXPECT_EQ(rig.lastHeartbeat().base_mode & mav::kModeFlagArmed, 0);
    EXPECT_EQ(rig.lastHeartbeat().system_status, 3);
    EXPECT_FALSE(rig.fc.command().armed);
}

TEST(FcModelTest, CompanionHeartbeatLossInOffboardLandsToo) {
    Rig rig;
    mavlink::Heartbeat hb;
    hb.type = 18;
    hb.autopilot = 8;
    rig.send(hb);
    rig.flyTo(1.0);
    // The setpoints keep coming but the companion's heartbeat stopped 3 s ago (flyTo took > 3 s).
    rig.run(3.0, [&] { return rig.fc.mode() != FcMode::Offboard; });
    EXPECT_EQ(rig.fc.mode(), FcMode::Land);
    EXPECT_TRUE(rig.host.said("Failsafe: companion lost, landing"));
}

TEST(FcModelTest, DisarmedOffboardLossFallsBackToHold) {
    Rig rig;
    rig.stream = true;
    rig.run(1.2);
    ASSERT_EQ(rig.ackOf(setMode(px4::kMainOffboard)), mav::kAccepted);
    rig.stream = false;
    rig.run(1.0);
    EXPECT_EQ(rig.fc.mode(), FcMode::Loiter);
    EXPECT_FALSE(rig.fc.failsafe());
    EXPECT_TRUE(rig.host.said("Offboard left: offboard setpoints lost"));
}

TEST(FcModelTest, ArmingChecksRefuseWithTheReason) {
    {
        Rig rig;
        rig.plant.roll = 0.5;
        rig.run(0.5);
        EXPECT_EQ(rig.ackOf(arm(true)), mav::kDenied);
        EXPECT_TRUE(rig.host.said("Arming denied: tilted 29 deg > 20"));
        EXPECT_FALSE(rig.fc.armed());
        // Forced arming skips the checks.
        EXPECT_EQ(rig.ackOf(arm(true, true)), mav::kAccepted);
        EXPECT_TRUE(rig.fc.armed());
    }
    {
        FcConfig c;
        c.refuse_arm = true;
        Rig rig(c);
        rig.run(0.5);
        EXPECT_EQ(rig.ackOf(arm(true)), mav::kDenied);
        EXPECT_TRUE(rig.host.said("Arming denied: preflight check failed (emulated)"));
        rig.fc.setRefuseArm(false);
        EXPECT_EQ(rig.ackOf(arm(true)), mav::kAccepted);
        EXPECT_TRUE(rig.host.said("Armed in AUTO.LOITER"));
        // Armed on the ground in Hold: the motors idle, the vehicle stays down.
        rig.run(2.0);
        EXPECT_TRUE(rig.fc.command().armed);
        EXPECT_EQ(rig.fc.command().throttle, 0);
        EXPECT_TRUE(rig.plant.on_ground);
        EXPECT_EQ(rig.lastHeartbeat().base_mode, 129);
        EXPECT_EQ(rig.lastHeartbeat().system_status, 4);
        // Disarming on the ground needs no force.
        EXPECT_EQ(rig.ackOf(arm(false)), mav::kAccepted);
        EXPECT_FALSE(rig.fc.armed());
    }
    {
        Rig rig;
        rig.stream = true;
        rig.run(1.2);
        ASSERT_EQ(rig.ackOf(setMode(px4::kMainOffboard)), mav::kAccepted);
        // A gap shorter than COM_OF_LOSS_T does not break the stream: arming in OFFBOARD works.
        rig.stream = false;
        rig.run(0.3);
        rig.stream = true;
        rig.run(0.1);
        EXPECT_EQ(rig.fc.mode(), FcMode::Offboard);
        EXPECT_EQ(rig.ackOf(arm(true)), mav::kAccepted);
    }
}

TEST(FcModelTest, DisarmInFlightNeedsForceWhichWorksAtAnyTime) {
    Rig rig;
    rig.flyTo(2.0);
    EXPECT_EQ(rig.ackOf(arm(false)), mav::kDenied);
    EXPECT_TRUE(rig.host.said("Disarming denied: not landed"));
    EXPECT_TRUE(rig.fc.armed());
    EXPECT_EQ(rig.ackOf(arm(false, true)), mav::kAccepted);
    EXPECT_FALSE(rig.fc.armed());
    EXPECT_FALSE(rig.fc.command().armed);
    EXPECT_EQ(rig.fc.command().throttle, 0);
    EXPECT_TRUE(rig.host.said("Disarmed forced"));
}

TEST(FcModelTest, ModeSwitchesTheModelCanHoldAndThoseItRefuses) {
    Rig rig;
    rig.flyTo(2.0);
    EXPECT_EQ(rig.ackOf(setMode(px4::kMainAltctl)), mav::kAccepted);
    EXPECT_EQ(rig.fc.mode(), FcMode::Altctl);
    const double z = rig.plant.z;
    rig.run(5.0);
    EXPECT_NEAR(rig.plant.z, z, 0.5);  // altitude held on the baro
    EXPECT_TRUE(rig.fc.armed());
    EXPECT_EQ(rig.ackOf(setMode(px4::kMainManual)), mav::kDenied);
    EXPECT_TRUE(rig.host.said("needs RC"));
    EXPECT_EQ(rig.ackOf(setMode(px4::kMainAuto, 5)), mav::kDenied);  // RTL: not emulated
    EXPECT_EQ(rig.ackOf(setMode(42)), mav::kDenied);
    EXPECT_EQ(rig.ackOf(command(mav::kCmdDoSetMode, 0, 6)), mav::kDenied);  // no custom flag
    EXPECT_EQ(rig.ackOf(command(mav::kCmdDoSetMode, 1, NAN)), mav::kDenied);
    rig.fc.setRefuseMode(true);
    EXPECT_EQ(rig.ackOf(setMode(px4::kMainAuto, px4::kSubAutoLand)), mav::kDenied);
    EXPECT_TRUE(rig.host.said("Mode switch denied (emulated fault)"));
    rig.fc.setRefuseMode(false);
    EXPECT_EQ(rig.fc.mode(), FcMode::Altctl);
    EXPECT_EQ(rig.ackOf(setMode(px4::kMainAuto, px4::kSubAutoLand)), mav::kAccepted);
    EXPECT_FALSE(rig.fc.failsafe());  // a commanded landing is no failsafe
    rig.run(40, [&] { return !rig.fc.armed(); });
    EXPECT_FALSE(rig.fc.armed());
    EXPECT_TRUE(rig.plant.on_ground);
    EXPECT_EQ(rig.ackOf(arm(true)), mav::kDenied);  // not from AUTO.LAND
    EXPECT_TRUE(rig.host.said("Arming denied: in AUTO.LAND"));
}

TEST(FcModelTest, EveryCommandLongGetsOneAckUnknownOnesUnsupported) {
    Rig rig;
    rig.run(0.5);
    const std::vector<mavlink::CommandLong> cmds = {
        command(520, 1),          // REQUEST_AUTOPILOT_CAPABILITIES
        command(511, 30, 20000),  // SET_MESSAGE_INTERVAL
        setMode(px4::kMainPosctl),
        arm(true),
        arm(true),  // already armed: accepted again
        command(mav::kCmdComponentArmDisarm, NAN),
        command(mav::kCmdComponentArmDisarm, 7),
        arm(false),
        command(0),
        command(65535, 1, 2, 3),
    };
    const std::vector<std::uint8_t> want = {3, 3, 0, 0, 0, 2, 2, 0, 3, 3};
    for (std::size_t i = 0; i < cmds.size(); ++i)
        EXPECT_EQ(rig.ackOf(cmds[i]), want[i]) << "command " << i << " (" << cmds[i].command << ")";
    EXPECT_EQ(rig.fc.counters().commands, cmds.size());
    // Broadcast component 0 is ours too; another system or component gets no answer.
    auto broadcast = command(520);
    broadcast.target_component = 0;
    EXPECT_EQ(rig.ackOf(broadcast), mav::kUnsupported);
    auto other = command(520);
    other.target_system = 3;
    auto other_comp = command(520);
    other_comp.target_component = 100;
    const auto acks = rig.host.all<mavlink::CommandAck>().size();
    rig.send(other);
    rig.send(other_comp);
    EXPECT_EQ(rig.host.all<mavlink::CommandAck>().size(), acks);
    EXPECT_EQ(rig.fc.counters().not_for_us, 2u);
    // MAVLink 1 is read as well.
    const auto before = rig.host.all<mavlink::CommandAck>().size();
    rig.send(command(520), 1);
    ASSERT_EQ(rig.host.all<mavlink::CommandAck>().size(), before + 1);
    EXPECT_EQ(rig.host.all<mavlink::CommandAck>().back().result, mav::kUnsupported);
}

TEST(FcModelTest, GarbageAndCorruptFramesAreCountedNeverAnswered) {
    Rig rig;
    rig.run(0.2);
    std::mt19937_64 rng(7);
    std::vector<std::uint8_t> junk(5000);
    for (auto& b : junk)
        b = static_cast<std::uint8_t>(rng());
    junk.resize(junk.size() + 300, 0);  // completes whatever frame the junk's last magic began
    rig.step(junk);
    auto bad = rig.host.encode(command(520));
    bad[bad.size() - 3] ^= 1;  // payload byte: the checksum fails
    rig.step(bad);
    EXPECT_GT(rig.fc.counters().skipped_bytes, 1000u);
    EXPECT_GE(rig.fc.counters().crc_failures, 1u);
    EXPECT_EQ(rig.fc.counters().commands, 0u);
    EXPECT_TRUE(rig.host.all<mavlink::CommandAck>().empty());
    // The link still works after it, split across reads.
    const auto good = rig.host.encode(command(520));
    rig.step({good.begin(), good.begin() + 5});
    rig.step({good.begin() + 5, good.end()});
    ASSERT_EQ(rig.host.all<mavlink::CommandAck>().size(), 1u);
    EXPECT_FALSE(rig.fc.armed());
}

// Signing is absent: a signed frame is read like an unsigned one (whatever its signature).
TEST(FcModelTest, SignedFramesAreReadWithoutVerification) {
    Rig rig;
    rig.run(0.2);
    mavlink::SigningKey key;
    key.secret.fill(0x42);
    const mavlink::SignParams sign{&key, 3, 123456789};
    const auto payload = mavlink::packMessage(mavlink::AnyMessage{command(520)});
    auto bytes = mavlink::encodeV2({rig.host.seq++, 1, 191, 0}, mavlink::CommandLong::kId, payload,
                                   mavlink::CommandLong::kCrcExtra, &sign);
    bytes.back() ^= 0xFF;  // a wrong signature value: still not checked
    rig.step(bytes);
    ASSERT_EQ(rig.host.all<mavlink::CommandAck>().size(), 1u);
    EXPECT_EQ(rig.host.all<mavlink::CommandAck>()[0].result, mav::kUnsupported);
    for (const auto& f : rig.host.frames)
        EXPECT_FALSE(f.signature);  // the model never signs
}

TEST(FcModelTest, ASonarOnTheFlightControllerIsSentAsDistanceSensor) {
    FcConfig c;
    c.distance_sensor = true;
    FcModel fc(c);
    Host host;
    sensors::SensorFrame f;
    f.t = 0.1;
    f.sonar = sensors::SonarSample{0.1, 1.234};
    fc.sense(f);
    host.take(fc.due(0.1));
    f.t = 0.2;
    f.sonar = sensors::SonarSample{0.2, NAN};  // no lock
    fc.sense(f);
    host.take(fc.due(0.2));
    host.take(fc.due(0.3));  // no new sample: nothing
    const auto d = host.all<mavlink::DistanceSensor>();
    ASSERT_EQ(d.size(), 2u);
    EXPECT_EQ(d[0].current_distance, 123);
    EXPECT_EQ(d[0].min_distance, 16);
    EXPECT_EQ(d[0].max_distance, 600);
    EXPECT_EQ(d[0].orientation, 25);
    EXPECT_EQ(d[0].type, 1);
    EXPECT_EQ(d[0].time_boot_ms, 100u);
    EXPECT_EQ(d[1].current_distance, 601);
    EXPECT_EQ(d[1].signal_quality, 1);
    // Off by default.
    FcModel plain;
    plain.sense(f);
    Host h2;
    h2.take(plain.due(0.2));
    EXPECT_TRUE(h2.all<mavlink::DistanceSensor>().empty());
}

TEST(FcModelTest, HeartbeatStopSilencesOnlyTheHeartbeat) {
    Rig rig;
    rig.run(1.0);
    rig.fc.setHeartbeatStop(true);
    rig.host.clear();
    rig.run(3.0);
    EXPECT_TRUE(rig.host.all<mavlink::Heartbeat>().empty());
    EXPECT_EQ(rig.host.all<mavlink::Attitude>().size(), 150u);
    rig.fc.setHeartbeatStop(false);
    rig.run(1.0);
    EXPECT_EQ(rig.host.all<mavlink::Heartbeat>().size(), 1u);
}

TEST(FcModelTest, OffboardFollowsTheAttitudeTargetInKestrelsFrames) {
    Rig rig;
    rig.stream = true;
    rig.run(1.2);
    ASSERT_EQ(rig.ackOf(setMode(px4::kMainOffboard)), mav::kAccepted);
    ASSERT_EQ(rig.ackOf(arm(true)), mav::kAccepted);
    rig.stream = false;
    // NED roll 0.1, pitch 0.05 (nose up), yaw 30°; FRD yaw rate 0.3 (clockwise from above).
    auto s = target(0.55f);
    s.q = nedQuaternionFromKestrel(0.1, -0.05, kPi / 2 - kPi / 6);
    s.body_yaw_rate = 0.3f;
    rig.send(s);
    const auto& c = rig.fc.command();
    EXPECT_TRUE(c.armed);
    EXPECT_NEAR(c.roll, 0.1, 1e-6);
    EXPECT_NEAR(c.pitch, -0.05, 1e-6);
    EXPECT_NEAR(c.yaw_rate, -0.3, 1e-6);
    EXPECT_NEAR(c.throttle, 0.55, 1e-6);
    // Thrust outside 0..1 is clamped; masked yaw rate: a yaw loop onto the quaternion's yaw.
    s.thrust = 1.7f;
    s.type_mask |= mav::kIgnoreYawRate;
    rig.send(s);
    EXPECT_EQ(rig.fc.command().throttle, 1.0);
    EXPECT_NEAR(rig.fc.command().yaw_rate, 2.0 * (kPi / 2 - kPi / 6), 1e-5);  // IMU yaw 0
}

TEST(FcModelTest, ArduPilotGuidedNoGpsTakesThrustAsClimbRateAndLevelsOnTimeout) {
    FcConfig c;
    c.autopilot = Autopilot::ArduPilot;
    Rig rig(c);
    rig.run(1.1);
    EXPECT_EQ(rig.lastHeartbeat().autopilot, 3);
    EXPECT_EQ(rig.lastHeartbeat().custom_mode, 2u);  // ALT_HOLD
    EXPECT_EQ(rig.ackOf(setMode(ardupilot::kGuided)), mav::kFailed);
    EXPECT_TRUE(rig.host.said("Flight mode change failed: needs position"));
    EXPECT_EQ(rig.ackOf(setMode(ardupilot::kStabilize)), mav::kFailed);
    EXPECT_TRUE(rig.host.said("Flight mode change failed: needs RC"));
    EXPECT_EQ(rig.ackOf(setMode(99)), mav::kFailed);
    // No stream is needed before GUIDED_NOGPS, nor to arm in it.
    EXPECT_EQ(rig.ackOf(setMode(ardupilot::kGuidedNoGps)), mav::kAccepted);
    EXPECT_TRUE(rig.host.said("Mode: GUIDED_NOGPS"));
    EXPECT_EQ(rig.ackOf(arm(true)), mav::kAccepted);
    EXPECT_TRUE(rig.host.said("Armed in GUIDED_NOGPS"));
    // Thrust 0.5 = no climb: it idles on the ground; 0.7 = +0.4 · 2 · 2.5 m/s = 1 m/s up.
    rig.stream = true;
    rig.thrust = 0.5f;
    rig.run(1.0);
    EXPECT_TRUE(rig.plant.on_ground);
    rig.thrust = 0.7f;
    rig.run(3.0);
    EXPECT_NEAR(rig.plant.vz, 1.0, 0.15);
    EXPECT_GT(rig.plant.z, 1.5);
    // The stream stops: after the 1 s attitude timeout level with no climb, still GUIDED_NOGPS.
    rig.stream = false;
    rig.run(3.0);
    EXPECT_LT(std::abs(rig.plant.vz), 0.2);
    const double z = rig.plant.z;
    rig.run(3.0);
    EXPECT_NEAR(rig.plant.z, z, 0.3);
    EXPECT_EQ(rig.fc.mode(), FcMode::GuidedNoGps);
    EXPECT_TRUE(rig.fc.armed());
    EXPECT_FALSE(rig.fc.failsafe());
    EXPECT_EQ(rig.lastHeartbeat().custom_mode, 20u);
    EXPECT_EQ(rig.lastHeartbeat().base_mode, 129);
    EXPECT_EQ(rig.ackOf(arm(false)), mav::kFailed);
    EXPECT_TRUE(rig.host.said("Disarm: not landed"));
    EXPECT_EQ(rig.ackOf(setMode(ardupilot::kLand)), mav::kAccepted);
    rig.run(40, [&] { return !rig.fc.armed(); });
    EXPECT_FALSE(rig.fc.armed());
    EXPECT_TRUE(rig.plant.on_ground);
    EXPECT_EQ(rig.ackOf(arm(true)), mav::kFailed);
    EXPECT_TRUE(rig.host.said("Arm: Mode not armable"));
    rig.fc.setRefuseArm(true);
    EXPECT_EQ(rig.ackOf(setMode(ardupilot::kAltHold)), mav::kAccepted);
    EXPECT_EQ(rig.ackOf(arm(true)), mav::kFailed);
    EXPECT_TRUE(rig.host.said("PreArm: check failed (emulated)"));
}

TEST(FcModelTest, ArduPilotThrustAsThrustWithGuidOptions) {
    FcConfig c;
    c.autopilot = Autopilot::ArduPilot;
    c.ardupilot_thrust_is_thrust = true;
    Rig rig(c);
    rig.run(0.5);
    ASSERT_EQ(rig.ackOf(setMode(ardupilot::kGuidedNoGps)), mav::kAccepted);
    ASSERT_EQ(rig.ackOf(arm(true)), mav::kAccepted);
    rig.stream = true;
    rig.thrust = 0.55f;
    rig.run(0.1);
    EXPECT_NEAR(rig.fc.command().throttle, 0.55, 1e-6);
    EXPECT_EQ(fcModeName(FcMode::Land, Autopilot::ArduPilot), std::string("LAND"));
    EXPECT_EQ(ardupilotCustomMode(FcMode::GuidedNoGps), 20u);
}

// Well-formed frames with arbitrary contents (NaN, infinities, huge numbers, any command, any
// mode, any target): never a crash, one ACK per COMMAND_LONG addressed to the model, and a
// command the vehicle can take (finite, throttle in 0..1).
TEST(FcModelTest, ArbitraryWellFormedFramesGetDefinedAnswers) {
    for (const auto autopilot : {Autopilot::Px4, Autopilot::ArduPilot}) {
        FcConfig c;
        c.autopilot = autopilot;
        Rig rig(c);
        std::mt19937_64 rng(11);
        const float specials[] = {NAN, INFINITY, -INFINITY, 1e30f, -1e30f, 0, 1, 21196, 176, 6};
        auto value = [&]() -> float {
            if (rng() % 3 == 0) return specials[rng() % std::size(specials)];
            return std::uniform_real_distribution<float>(-10, 10)(rng);
        };
        std::uint64_t ours = 0;
        for (int i = 0; i < 3000; ++i) {
            if (rng() % 2) {
                auto m = command(static_cast<std::uint16_t>(rng() % 4 == 0   ? rng()
                                                            : rng() % 3 == 0 ? 176
                                                                             : 400),
                                 value(), value(), value());
                m.target_system = rng() % 8 == 0 ? 7 : 1;
                m.target_component = rng() % 8 == 0 ? 42 : rng() % 2;
                m.param4 = value();
                m.param7 = value();
                ours +=
                    m.target_system == 1 && (m.target_component == 1 || m.target_component == 0);
                rig.send(m);
            } else {
                mavlink::SetAttitudeTarget s;
                s.target_system = 1;
                s.target_component = 1;
                s.type_mask = static_cast<std::uint8_t>(rng() % 4 == 0 ? rng() : 3);
                for (auto& q : s.q)
                    q = value();
                s.body_yaw_rate = value();
                s.thrust = value();
                rig.send(s);
            }
            const auto& cmd = rig.fc.command();
            ASSERT_TRUE(std::isfinite(cmd.roll) && std::isfinite(cmd.pitch) &&
                        std::isfinite(cmd.yaw_rate) && std::isfinite(cmd.throttle))
                << i;
            ASSERT_GE(cmd.throttle, 0.0);
            ASSERT_LE(cmd.throttle, 1.0);
        }
        EXPECT_EQ(rig.host.all<mavlink::CommandAck>().size(), ours);
        EXPECT_EQ(rig.fc.counters().commands, ours);
    }
}

// R_ned = P R_enu D, computed with matrices, against the closed forms.
TEST(FcModelTest, AttitudeConversionBothWaysAgreesWithTheFrameMatrices) {
    Eigen::Matrix3d p, d;
    p << 0, 1, 0, 1, 0, 0, 0, 0, -1;   // ENU-like world → NED
    d << 1, 0, 0, 0, -1, 0, 0, 0, -1;  // FRD body → FLU body
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> tilt(-1.2, 1.2), yaw(-kPi, kPi);
    for (int i = 0; i < 200; ++i) {
        const double r = tilt(rng), pt = tilt(rng), y = yaw(rng);
        const Eigen::Matrix3d r_enu = (Eigen::AngleAxisd(y, Eigen::Vector3d::UnitZ()) *
                                       Eigen::AngleAxisd(pt, Eigen::Vector3d::UnitY()) *
                                       Eigen::AngleAxisd(r, Eigen::Vector3d::UnitX()))
                                          .toRotationMatrix();
        const Eigen::Quaterniond want(p * r_enu * d);
        const auto q = nedQuaternionFromKestrel(r, pt, y);
        const Eigen::Quaterniond got(q[0], q[1], q[2], q[3]);
        EXPECT_NEAR(std::abs(got.dot(want)), 1.0, 1e-6) << i;
        const auto back = kestrelFromNedQuaternion(q);
        EXPECT_NEAR(back.roll, r, 1e-5);
        EXPECT_NEAR(back.pitch, pt, 1e-5);
        EXPECT_NEAR(std::remainder(back.yaw - y, 2 * kPi), 0, 1e-5);
    }
    // Yaw alone: ENU ψ ↔ NED π/2 - ψ (east 0 → 90°, north π/2 → 0, west π → -90°).
    for (const double psi : {0.0, kPi / 2, kPi, -kPi / 2, 0.3}) {
        const auto q = nedQuaternionFromKestrel(0, 0, psi);
        const double ned_yaw = 2 * std::atan2(q[3], q[0]);
        EXPECT_NEAR(std::remainder(ned_yaw - (kPi / 2 - psi), 2 * kPi), 0, 1e-6) << psi;
        EXPECT_NEAR(std::remainder(kestrelFromNedQuaternion(q).yaw - psi, 2 * kPi), 0, 1e-6);
    }
}

TEST(FcModelTest, NonFiniteSensorSamplesAreIgnored) {
    FcModel fc;
    sensors::SensorFrame f;
    f.t = 0.01;
    sensors::ImuSample imu;
    imu.t = 0.01;
    imu.roll = NAN;
    f.imu = imu;
    f.baro = sensors::BaroSample{0.01, INFINITY};
    f.battery = sensors::BatterySample{0.01, NAN, 1, 50};
    fc.sense(f);
    Host host;
    host.take(fc.due(0.01));
    EXPECT_TRUE(host.all<mavlink::Attitude>().empty());
    EXPECT_TRUE(host.all<mavlink::ScaledPressure>().empty());
    EXPECT_TRUE(host.all<mavlink::BatteryStatus>().empty());
    ASSERT_EQ(host.all<mavlink::SysStatus>().size(), 1u);
    EXPECT_EQ(host.all<mavlink::SysStatus>()[0].voltage_battery, 0xFFFF);
    EXPECT_EQ(host.all<mavlink::SysStatus>()[0].battery_remaining, -1);
    EXPECT_TRUE(std::isfinite(fc.estimatedHeight()));
}

}  // namespace
}  // namespace kestrel::sim::devices
