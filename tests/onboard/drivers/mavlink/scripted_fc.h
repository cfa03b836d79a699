// A minimal scripted MAVLink flight controller for the I/O tests (the link's, the daemon's): it
// sends HEARTBEAT (PX4, hexarotor), SYS_STATUS (pre-arm checks passing, a battery) and ATTITUDE
// every `period` of wall time — with HIGHRES_IMU and SCALED_PRESSURE when asked — and answers
// COMMAND_LONGs from system 1 component 191 with `result(command)`, switching mode and arming as
// an accepted command says. Byte transport through the `write` / `read` functions (a pty master,
// a UDP socket). Pumped from the test's thread (pump()); not thread-safe.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "kestrel/drivers/mavlink/offboard_session.h"
#include "kestrel/drivers/mavlink/signing.h"
#include "kestrel/drivers/mavlink/stream_decoder.h"

namespace kestrel::testing {

namespace km = kestrel::drivers::mavlink;

inline double wallSeconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

template <class M>
inline std::vector<std::uint8_t> frameOf(const M& m, std::uint8_t seq) {
    return km::encodeV2({.seq = seq, .sysid = 1, .compid = 1}, M::kId, km::pack(m), M::kCrcExtra);
}

// A flight controller that speaks through `write` and hears through `read`: it sends HEARTBEAT,
// SYS_STATUS and ATTITUDE every `period`, and answers COMMAND_LONGs with `result(command)`.
struct ScriptedPeer {
    std::function<void(const std::vector<std::uint8_t>&)> write;
    std::function<std::vector<std::uint8_t>()> read;
    std::function<std::uint8_t(const km::CommandLong&)> result = [](const km::CommandLong&) {
        return std::uint8_t{0};
    };
    bool armed = false;
    std::uint32_t custom_mode = 3u << 16;  // POSCTL
    double period = 0.05;
    double last_sent = -1;
    bool talking = true;
    // Signing: set, every frame sent is signed with it and every frame received is checked.
    std::optional<km::SigningKey> key;
    std::uint64_t sign_ts = 1000;
    std::optional<km::SignatureVerifier> verifier;
    int signed_ok = 0, signed_bad = 0;

    template <class M>
    std::vector<std::uint8_t> encode(const M& m) {
        if (!key) return frameOf(m, seq++);
        const km::SignParams sign{&*key, 0, ++sign_ts};
        return km::encodeV2({.seq = seq++, .sysid = 1, .compid = 1}, M::kId, km::pack(m),
                            M::kCrcExtra, &sign);
    }
    bool full_telemetry = false;  // HIGHRES_IMU and SCALED_PRESSURE with each burst too
    std::uint8_t seq = 0;
    km::StreamDecoder decoder;
    std::vector<km::CommandLong> commands;
    int heartbeats = 0, targets = 0, odometry = 0;
    km::Odometry last_odometry;

    void sendAll() {
        km::Heartbeat h;
        h.type = 13;
        h.autopilot = 12;
        h.base_mode = static_cast<std::uint8_t>(1 | (armed ? 128 : 0));
        h.custom_mode = custom_mode;
        h.system_status = 3;
        std::vector<std::uint8_t> out = encode(h);
        km::SysStatus s;
        s.onboard_control_sensors_present = km::kSysStatusPrearmCheck;
        s.onboard_control_sensors_health = km::kSysStatusPrearmCheck;
        s.voltage_battery = 16200;
        s.current_battery = 150;
        s.battery_remaining = 90;
        for (auto b : encode(s))
            out.push_back(b);
        km::Attitude a;
        a.yaw = 0.3f;
        for (auto b : encode(a))
            out.push_back(b);
        if (full_telemetry) {
            km::HighresImu imu;
            imu.zacc = -9.81f;
            for (auto b : encode(imu))
                out.push_back(b);
            km::ScaledPressure p;
            p.press_abs = 1013.0f;
            p.temperature = 2000;
            for (auto b : encode(p))
                out.push_back(b);
        }
        write(out);
    }
    void pump() {
        const double now = wallSeconds();
        if (talking && now - last_sent >= period) {
            last_sent = now;
            sendAll();
        }
        const auto bytes = read();
        for (const auto& f : decoder.feed(bytes)) {
            const auto m = km::unpackMessage(f.msgid, f.payload);
            if (!m || f.sysid != 1 || f.compid != 191) continue;
            if (key) {
                if (!verifier) verifier.emplace(*key);
                if (verifier->check(f).ok())
                    ++signed_ok;
                else
                    ++signed_bad;
            }
            if (std::holds_alternative<km::Heartbeat>(*m)) ++heartbeats;
            if (std::holds_alternative<km::SetAttitudeTarget>(*m)) ++targets;
            if (const auto* o = std::get_if<km::Odometry>(&*m)) {
                ++odometry;
                last_odometry = *o;
            }
            const auto* c = std::get_if<km::CommandLong>(&*m);
            if (!c || !talking) continue;
            commands.push_back(*c);
            km::CommandAck ack;
            ack.command = c->command;
            ack.result = result(*c);
            if (ack.result == 0 && c->command == km::kCmdDoSetMode)
                custom_mode = static_cast<std::uint32_t>(c->param2) << 16;
            if (ack.result == 0 && c->command == km::kCmdComponentArmDisarm)
                armed = c->param1 > 0.5f;
            write(encode(ack));
            if (ack.result == 0) sendAll();  // the new state at once, as PX4 does
        }
    }
};

}  // namespace kestrel::testing
