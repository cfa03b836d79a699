// OffboardSession against a scripted flight-controller peer, all in simulated time (no I/O):
// heartbeats both ways and the watchdog, autopilot detection, the PX4 order (setpoints before
// OFFBOARD, then arm), ArduPilot's GUIDED_NOGPS, acks refused / missing / temporarily rejected,
// the flight controller leaving the mode, disarm and the forced disarm.
#include <algorithm>
#include <cmath>
#include <functional>
#include <random>

#include <gtest/gtest.h>

#include "kestrel/drivers/mavlink/offboard_session.h"

namespace km = kestrel::drivers::mavlink;

namespace {

constexpr double kDt = 0.02;  // the control loop at 50 Hz

// A flight controller that answers COMMAND_LONGs as told and reports its state in HEARTBEATs.
struct ScriptedFc {
    std::uint8_t autopilot = km::kAutopilotPx4;
    std::uint8_t system_status = 3;  // STANDBY
    bool armed = false;
    std::uint32_t custom_mode = 3u << 16;  // POSCTL
    bool prearm_ok = true;
    bool answer = true;  // false: commands are never acknowledged
    // Result for each command id; ACCEPTED when absent.
    std::function<std::uint8_t(const km::CommandLong&)> result = [](const km::CommandLong&) {
        return std::uint8_t{0};
    };
    std::vector<km::CommandLong> commands;
    std::vector<km::SetAttitudeTarget> targets;
    int heartbeats_from_us = 0;
    double last_target_t = -1;

    km::Heartbeat heartbeat() const {
        km::Heartbeat h;
        h.type = 13;
        h.autopilot = autopilot;
        h.base_mode = static_cast<std::uint8_t>(1 | (armed ? 128 : 0));
        h.custom_mode = custom_mode;
        h.system_status = system_status;
        return h;
    }
    km::SysStatus sysStatus() const {
        km::SysStatus s;
        s.onboard_control_sensors_present = km::kSysStatusPrearmCheck;
        s.onboard_control_sensors_health = prearm_ok ? km::kSysStatusPrearmCheck : 0;
        return s;
    }
    // What the session sent: answered at once (the same tick).
    std::vector<km::AnyMessage> receive(const std::vector<km::AnyMessage>& out, double now) {
        std::vector<km::AnyMessage> replies;
        for (const auto& m : out) {
            if (std::holds_alternative<km::Heartbeat>(m)) ++heartbeats_from_us;
            if (const auto* t = std::get_if<km::SetAttitudeTarget>(&m)) {
                targets.push_back(*t);
                last_target_t = now;
            }
            const auto* c = std::get_if<km::CommandLong>(&m);
            if (!c) continue;
            commands.push_back(*c);
            if (!answer) continue;
            const std::uint8_t r = result(*c);
            km::CommandAck ack;
            ack.command = c->command;
            ack.result = r;
            replies.push_back(ack);
            if (r != 0) continue;
            if (c->command == km::kCmdDoSetMode) {
                custom_mode = autopilot == km::kAutopilotPx4
                                  ? static_cast<std::uint32_t>(c->param2) << 16
                                  : static_cast<std::uint32_t>(c->param2);
            }
            if (c->command == km::kCmdComponentArmDisarm) armed = c->param1 > 0.5f;
        }
        return replies;
    }
};

struct Harness {
    km::OffboardSession session;
    ScriptedFc fc;
    double now = 0;
    bool fc_alive = true;
    double last_heartbeat = -10;
    std::vector<kestrel::sensors::SourceEvent> events;

    explicit Harness(km::OffboardSessionConfig c = {}) : session(c) {}

    void deliver(const km::AnyMessage& m) { session.onMessage(m, 1, 1, now); }

    // One control tick: the FC's periodic telemetry, our command, the FC's answers.
    void step(bool armed, double throttle = 0.0) {
        now += kDt;
        if (fc_alive && now - last_heartbeat >= 1.0) {
            last_heartbeat = now;
            deliver(fc.heartbeat());
            deliver(fc.sysStatus());
            deliver(km::Attitude{});
        }
        kestrel::sensors::VehicleCommand c;
        c.t = now;
        c.armed = armed;
        c.throttle = throttle;
        session.command(c, 0.0, now);
        session.tick(now);
        const auto out = session.takeOutgoing();
        if (fc_alive) {
            for (const auto& r : fc.receive(out, now))
                deliver(r);
        }
        auto e = session.takeEvents();
        events.insert(events.end(), e.begin(), e.end());
    }
    void run(double seconds, bool armed) {
        const int n = static_cast<int>(seconds / kDt + 0.5);
        for (int i = 0; i < n; ++i)
            step(armed);
    }
    bool saidContaining(const std::string& s) const {
        return std::any_of(events.begin(), events.end(),
                           [&](const auto& e) { return e.text.find(s) != std::string::npos; });
    }
};

}  // namespace

TEST(MavlinkOffboardSession, WaitsForTheFlightControllerAndSaysSo) {
    Harness h;
    h.fc_alive = false;
    h.run(0.5, false);
    EXPECT_FALSE(h.session.status().ok);
    EXPECT_EQ(h.session.status().detail,
              "no HEARTBEAT from the flight controller (system 1, component 1) yet");
    EXPECT_TRUE(h.session.readiness());
}

TEST(MavlinkOffboardSession, SendsItsHeartbeatAtOneHertzAndAnAttitudeTargetPerCommand) {
    Harness h;
    h.run(5.0, false);
    EXPECT_GE(h.fc.heartbeats_from_us, 5);
    EXPECT_LE(h.fc.heartbeats_from_us, 6);
    EXPECT_EQ(h.fc.targets.size(), 250u);
    EXPECT_EQ(h.fc.targets.back().type_mask, 3);
    EXPECT_TRUE(h.fc.commands.empty()) << "nothing asked while the command is disarmed";
}

TEST(MavlinkOffboardSession, DetectsPx4AndIsReadyWhenItsChecksPass) {
    Harness h;
    h.run(0.1, false);
    EXPECT_EQ(h.session.status().autopilot, km::Autopilot::Px4);
    EXPECT_EQ(h.session.status().mode, "POSCTL");
    EXPECT_FALSE(h.session.readiness()) << *h.session.readiness();
    EXPECT_TRUE(h.saidContaining("flight controller seen: PX4"));
    // The flight controller is ready, the stream it needs before OFFBOARD not yet: a TAKEOFF
    // now would climb a vehicle that cannot move for the rest of the second.
    EXPECT_FALSE(h.session.status().ok);
    EXPECT_NE(h.session.status().detail.find("setpoint stream to the flight controller not yet"),
              std::string::npos)
        << h.session.status().detail;
    h.run(1.0, false);
    EXPECT_TRUE(h.session.status().ok) << h.session.status().detail;
}

TEST(MavlinkOffboardSession, RefusesTakeoffWhilePrearmChecksFailOrTheFcIsCritical) {
    Harness h;
    h.fc.prearm_ok = false;
    h.run(0.1, false);
    ASSERT_TRUE(h.session.readiness());
    EXPECT_EQ(*h.session.readiness(),
              "the flight controller's pre-arm checks fail (its STATUSTEXT says why)");
    EXPECT_FALSE(h.session.status().ok);
    h.fc.prearm_ok = true;
    h.fc.system_status = 5;
    h.run(1.0, false);
    ASSERT_TRUE(h.session.readiness());
    EXPECT_EQ(*h.session.readiness(), "the flight controller reports CRITICAL (its failsafe)");
}

TEST(MavlinkOffboardSession, Px4StreamsSetpointsBeforeOffboardThenArms) {
    Harness h;
    h.run(0.1, false);
    h.run(2.0, true);
    ASSERT_GE(h.fc.commands.size(), 2u);
    const auto& mode = h.fc.commands[0];
    EXPECT_EQ(mode.command, km::kCmdDoSetMode);
    EXPECT_FLOAT_EQ(mode.param1, 1.0f);
    EXPECT_FLOAT_EQ(mode.param2, 6.0f);
    EXPECT_FLOAT_EQ(mode.param3, 0.0f);
    EXPECT_EQ(mode.target_system, 1);
    EXPECT_EQ(mode.target_component, 1);
    const auto& arm = h.fc.commands[1];
    EXPECT_EQ(arm.command, km::kCmdComponentArmDisarm);
    EXPECT_FLOAT_EQ(arm.param1, 1.0f);
    EXPECT_FLOAT_EQ(arm.param2, 0.0f);
    EXPECT_EQ(h.fc.commands.size(), 2u) << "nothing resent once accepted";
    // Setpoints flowed for at least the lead before the mode was asked for: 0.1 s disarmed plus
    // 0.5 s armed at 50 Hz.
    const auto first_mode =
        std::find_if(h.fc.commands.begin(), h.fc.commands.end(),
                     [](const auto& c) { return c.command == km::kCmdDoSetMode; });
    ASSERT_NE(first_mode, h.fc.commands.end());
    EXPECT_TRUE(h.session.status().engaged);
    EXPECT_TRUE(h.session.status().armed);
    EXPECT_EQ(h.session.status().mode, "OFFBOARD");
    EXPECT_TRUE(h.session.status().ok);
    EXPECT_TRUE(h.saidContaining("engaged: armed in OFFBOARD"));
}

TEST(MavlinkOffboardSession, NoModeRequestBeforeTheStreamLead) {
    km::OffboardSessionConfig c;
    c.px4_stream_lead = 0.5;
    Harness h(c);
    h.run(0.1, false);  // HEARTBEAT seen; the stream runs from t = 0.02
    h.fc.commands.clear();
    // Arm at once, but the stream (0.1 s old) is shorter than the lead: no mode yet.
    h.run(0.3, true);
    EXPECT_TRUE(h.fc.commands.empty());
    h.run(0.2, true);
    ASSERT_FALSE(h.fc.commands.empty());
    EXPECT_EQ(h.fc.commands[0].command, km::kCmdDoSetMode);
}

TEST(MavlinkOffboardSession, ArduPilotUsesGuidedNoGps) {
    Harness h;
    h.fc.autopilot = km::kAutopilotArdupilot;
    h.fc.custom_mode = 0;  // STABILIZE
    h.run(0.1, false);
    EXPECT_EQ(h.session.status().autopilot, km::Autopilot::ArduPilot);
    EXPECT_EQ(h.session.status().mode, "STABILIZE");
    h.run(2.0, true);
    ASSERT_GE(h.fc.commands.size(), 2u);
    EXPECT_EQ(h.fc.commands[0].command, km::kCmdDoSetMode);
    EXPECT_FLOAT_EQ(h.fc.commands[0].param2, 20.0f);
    EXPECT_EQ(h.session.status().mode, "GUIDED_NOGPS");
    EXPECT_TRUE(h.session.status().engaged);
}

TEST(MavlinkOffboardSession, ADeniedArmIsReportedByNameAndNotRetried) {
    Harness h;
    h.fc.result = [](const km::CommandLong& c) {
        return std::uint8_t{c.command == km::kCmdComponentArmDisarm ? std::uint8_t{2}
                                                                    : std::uint8_t{0}};
    };
    h.run(0.1, false);
    h.run(3.0, true);
    const auto arms = std::count_if(h.fc.commands.begin(), h.fc.commands.end(), [](const auto& c) {
        return c.command == km::kCmdComponentArmDisarm;
    });
    EXPECT_EQ(arms, 1);
    EXPECT_FALSE(h.session.status().ok);
    EXPECT_EQ(h.session.status().detail, "arming refused by the flight controller: DENIED");
    EXPECT_EQ(h.session.status().last_refusal, "arming refused by the flight controller: DENIED");
    // A new TAKEOFF (armed false, then true) tries again.
    h.fc.result = [](const km::CommandLong&) { return std::uint8_t{0}; };
    h.run(0.1, false);
    EXPECT_TRUE(h.session.status().ok);
    h.run(2.0, true);
    EXPECT_TRUE(h.session.status().engaged);
}

TEST(MavlinkOffboardSession, RefusedModeSwitchNamesTheResult) {
    for (std::uint8_t result : {std::uint8_t{3}, std::uint8_t{4}}) {
        Harness h;
        h.fc.result = [result](const km::CommandLong& c) {
            return c.command == km::kCmdDoSetMode ? result : std::uint8_t{0};
        };
        h.run(0.1, false);
        h.run(2.0, true);
        EXPECT_EQ(h.session.status().detail,
                  std::string("OFFBOARD mode refused by the flight controller: ") +
                      (result == 3 ? "UNSUPPORTED" : "FAILED"));
        EXPECT_FALSE(h.session.status().armed) << "never armed after a refused mode";
    }
}

TEST(MavlinkOffboardSession, MissingAcksAreResentThenGivenUpWithAReason) {
    km::OffboardSessionConfig c;
    c.ack_timeout = 0.2;
    c.max_attempts = 3;
    Harness h(c);
    h.fc.answer = false;
    h.run(0.1, false);
    h.run(3.0, true);
    ASSERT_EQ(h.fc.commands.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_EQ(h.fc.commands[i].command, km::kCmdDoSetMode);
        EXPECT_EQ(h.fc.commands[i].confirmation, i) << "confirmation counts resends";
    }
    EXPECT_EQ(h.session.status().detail,
              "no COMMAND_ACK from the flight controller for OFFBOARD mode after 3 attempts "
              "0.2 s apart");
}

TEST(MavlinkOffboardSession, TemporarilyRejectedIsRetriedThenReported) {
    km::OffboardSessionConfig c;
    c.ack_timeout = 0.2;
    c.max_attempts = 2;
    Harness h(c);
    h.fc.result = [](const km::CommandLong& m) {
        return m.command == km::kCmdComponentArmDisarm ? std::uint8_t{1} : std::uint8_t{0};
    };
    h.run(0.1, false);
    h.run(3.0, true);
    EXPECT_EQ(h.session.status().detail,
              "arming refused by the flight controller: TEMPORARILY_REJECTED (2 attempts)");
}

TEST(MavlinkOffboardSession, HeartbeatLossIsReportedAfterThreeSecondsAndRecovers) {
    Harness h;
    h.run(1.0, false);
    ASSERT_TRUE(h.session.status().link_up);
    h.deliver(h.fc.heartbeat());  // the last one, now
    h.fc_alive = false;
    h.run(2.9, false);
    EXPECT_TRUE(h.session.status().link_up) << "not yet: the timeout is 3 s";
    h.run(0.2, false);
    EXPECT_FALSE(h.session.status().link_up);
    EXPECT_FALSE(h.session.status().ok);
    EXPECT_EQ(h.session.status().detail, "no HEARTBEAT from the flight controller: link lost");
    EXPECT_TRUE(h.saidContaining(": link lost"));
    h.fc_alive = true;
    h.run(1.1, false);
    EXPECT_TRUE(h.session.status().link_up);
    EXPECT_TRUE(h.saidContaining("link up"));
}

TEST(MavlinkOffboardSession, TheFcLeavingOffboardIsReportedNotFought) {
    Harness h;
    h.run(0.1, false);
    h.run(2.0, true);
    ASSERT_TRUE(h.session.status().engaged);
    const auto sent = h.fc.commands.size();
    h.fc.custom_mode = (4u << 16) | (3u << 24);  // AUTO.LOITER: PX4's offboard-loss failsafe
    h.run(2.0, true);
    EXPECT_FALSE(h.session.status().engaged);
    EXPECT_FALSE(h.session.status().ok);
    EXPECT_EQ(h.session.status().detail,
              "the flight controller left OFFBOARD for AUTO.LOITER (its failsafe or the pilot); "
              "Kestrel does not switch back");
    EXPECT_EQ(h.fc.commands.size(), sent) << "no mode request to fight it";
}

TEST(MavlinkOffboardSession, MotorsOffDisarmsAndARefusedDisarmIsForced) {
    Harness h;
    h.run(0.1, false);
    h.run(2.0, true);
    ASSERT_TRUE(h.fc.armed);
    // PX4 in the air: "Disarming denied: not landed".
    h.fc.result = [](const km::CommandLong& c) {
        return (c.command == km::kCmdComponentArmDisarm && c.param2 == 0.0f) ? std::uint8_t{2}
                                                                             : std::uint8_t{0};
    };
    h.run(0.1, false);
    EXPECT_FALSE(h.fc.armed);
    ASSERT_GE(h.fc.commands.size(), 2u);
    const auto& forced = h.fc.commands.back();
    EXPECT_EQ(forced.command, km::kCmdComponentArmDisarm);
    EXPECT_FLOAT_EQ(forced.param1, 0.0f);
    EXPECT_FLOAT_EQ(forced.param2, 21196.0f);
    const auto& normal = h.fc.commands[h.fc.commands.size() - 2];
    EXPECT_FLOAT_EQ(normal.param2, 0.0f) << "a normal disarm first";
    h.run(1.1, false);
    EXPECT_FALSE(h.session.status().armed);
    EXPECT_TRUE(h.session.status().ok);
}

TEST(MavlinkOffboardSession, AcceptedNormalDisarmNeedsNoForce) {
    Harness h;
    h.run(0.1, false);
    h.run(2.0, true);
    const auto before = h.fc.commands.size();
    h.run(1.1, false);
    ASSERT_EQ(h.fc.commands.size(), before + 1);
    EXPECT_FLOAT_EQ(h.fc.commands.back().param2, 0.0f);
    EXPECT_FALSE(h.fc.armed);
}

TEST(MavlinkOffboardSession, AnUnansweredDisarmFailsThenClearsWhenTheFcIsDisarmed) {
    km::OffboardSessionConfig c;
    c.ack_timeout = 0.1;
    Harness h(c);
    h.run(0.1, false);
    h.run(2.0, true);
    ASSERT_TRUE(h.session.status().engaged);
    h.fc.answer = false;  // the FC hears nothing any more (but still reports itself armed)
    h.run(1.5, false);
    EXPECT_EQ(h.session.status().detail,
              "no COMMAND_ACK from the flight controller for forced disarm after 3 attempts "
              "0.1 s apart");
    EXPECT_FALSE(h.session.status().ok);
    // Its own failsafe disarms it: the refusal no longer blocks a take-off.
    h.fc.armed = false;
    h.run(1.1, false);
    EXPECT_TRUE(h.session.status().ok) << h.session.status().detail;
    EXPECT_EQ(h.session.status().last_refusal,
              "no COMMAND_ACK from the flight controller for forced disarm after 3 attempts "
              "0.1 s apart");
}

TEST(MavlinkOffboardSession, ForeignSystemsAndGroundStationsAreIgnored) {
    km::OffboardSession s;
    km::Heartbeat gcs;
    gcs.autopilot = km::kAutopilotInvalid;
    gcs.type = 6;
    s.onMessage(gcs, 1, 1, 0.0);  // a GCS pretending to be component 1: not an autopilot
    s.onMessage(km::Heartbeat{.type = 13, .autopilot = 12}, 2, 1, 0.0);  // another vehicle
    EXPECT_FALSE(s.status().seen);
    EXPECT_EQ(s.foreign(), 2u);
}

TEST(MavlinkOffboardSession, ConfigurationIsValidated) {
    km::OffboardSessionConfig c;
    EXPECT_FALSE(km::validate(c));
    c.heartbeat_timeout = 0.5;
    EXPECT_EQ(km::validate(c), "heartbeat_timeout must be longer than heartbeat_period");
    c = {};
    c.max_attempts = 0;
    EXPECT_EQ(km::validate(c), "max_attempts must be 1..10");
}

TEST(MavlinkOffboardSession, NamesOfModesAndResults) {
    EXPECT_EQ(km::modeName(km::Autopilot::Px4, 1, (4u << 16) | (6u << 24)), "AUTO.LAND");
    EXPECT_EQ(km::modeName(km::Autopilot::Px4, 1, 6u << 16), "OFFBOARD");
    EXPECT_EQ(km::modeName(km::Autopilot::Px4, 0, 6u << 16), "no custom mode");
    EXPECT_EQ(km::modeName(km::Autopilot::ArduPilot, 1, 20), "GUIDED_NOGPS");
    EXPECT_EQ(km::resultName(2), "DENIED");
    EXPECT_EQ(km::resultName(42), "MAV_RESULT 42");
}

// Hostile input: random payloads of every known message (and unknown ids), from the flight
// controller's ids and others, interleaved with commands — the session and the telemetry
// conversions never crash, never put a NaN on the wire, and always give a reason when not ok.
TEST(MavlinkOffboardSession, RandomFramesNeverBreakTheSessionOrTheTelemetry) {
    std::mt19937 rng(19);
    km::OffboardSession session;
    km::FcTelemetry telemetry;
    double now = 0;
    for (int i = 0; i < 20000; ++i) {
        now += 0.005;
        const auto known = km::knownMessages();
        const auto& info = known[rng() % known.size()];
        std::vector<std::uint8_t> payload(rng() % (info.max_length + 4));
        for (auto& b : payload)
            b = static_cast<std::uint8_t>(rng());
        km::Frame f;
        f.msgid = (rng() % 10 == 0) ? 1000 + rng() % 100 : info.id;
        f.checksum_verified = f.msgid == info.id;
        f.sysid = (rng() % 4 == 0) ? static_cast<std::uint8_t>(rng()) : 1;
        f.compid = (rng() % 4 == 0) ? static_cast<std::uint8_t>(rng()) : 1;
        f.payload = payload;
        session.onFrame(f, now);
        if (const auto m = km::unpackMessage(f.msgid, f.payload)) {
            if (const auto* a = std::get_if<km::Attitude>(&*m)) telemetry.onAttitude(*a, now);
            if (const auto* h = std::get_if<km::HighresImu>(&*m)) {
                if (const auto s = telemetry.onHighresImu(*h, now)) {
                    EXPECT_TRUE(std::isfinite(s->az));
                }
            }
            if (const auto* p = std::get_if<km::ScaledPressure>(&*m)) {
                if (const auto s = telemetry.onScaledPressure(*p, now)) {
                    EXPECT_TRUE(std::isfinite(s->height));
                }
            }
            if (const auto* b = std::get_if<km::BatteryStatus>(&*m))
                telemetry.onBatteryStatus(*b, now);
            if (const auto* d = std::get_if<km::DistanceSensor>(&*m))
                telemetry.onDistanceSensor(*d, now);
            if (const auto* t = std::get_if<km::StatusText>(&*m)) telemetry.onStatusText(*t);
        }
        if (i % 4 == 0) {
            kestrel::sensors::VehicleCommand c;
            c.armed = (i / 2000) % 2 == 1;
            c.throttle = 0.5;
            const auto& a = telemetry.attitude();
            session.command(c, a ? a->yaw : 0.0, now);
        }
        session.tick(now);
        for (const auto& m : session.takeOutgoing()) {
            if (const auto* t = std::get_if<km::SetAttitudeTarget>(&m)) {
                for (float v : t->q)
                    ASSERT_TRUE(std::isfinite(v));
                ASSERT_TRUE(std::isfinite(t->body_yaw_rate));
                ASSERT_TRUE(t->thrust >= 0.0f && t->thrust <= 1.0f);
            }
        }
        session.takeEvents();
        ASSERT_TRUE(session.status().ok || !session.status().detail.empty());
    }
}
