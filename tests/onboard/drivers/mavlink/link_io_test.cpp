// The link's I/O part against a minimal scripted MAVLink flight controller, on a pseudo-terminal
// (the serial path) and on UDP 127.0.0.1: heartbeats both ways, the mode switch and arming with
// their acks, a refused arm, telemetry as samples, corrupted frames, the link cut. The peer is
// pumped from the test's own thread between io_context slices: no threads, bounded waits, no
// timing asserted.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <functional>

#include <gtest/gtest.h>

#include "asio_run_until.h"
#include "kestrel/drivers/mavlink/fc_link.h"
#include "pty_master.h"
#include "scripted_fc.h"

namespace km = kestrel::drivers::mavlink;
using kestrel::testing::frameOf;
using kestrel::testing::runUntil;
using kestrel::testing::ScriptedPeer;
using kestrel::testing::wallSeconds;

namespace {

struct Received {
    std::vector<kestrel::sensors::ImuSample> imu;
    std::vector<kestrel::sensors::BaroSample> baro;
    std::vector<kestrel::sensors::BatterySample> battery;
    std::vector<kestrel::sensors::SonarSample> sonar;
    std::vector<kestrel::sensors::SourceEvent> events;
    bool said(const std::string& s) const {
        for (const auto& e : events)
            if (e.text.find(s) != std::string::npos) return true;
        return false;
    }
};

km::FcLinkCallbacks callbacksInto(Received& r) {
    km::FcLinkCallbacks c;
    c.on_imu = [&r](const auto& s) { r.imu.push_back(s); };
    c.on_baro = [&r](const auto& s) { r.baro.push_back(s); };
    c.on_battery = [&r](const auto& s) { r.battery.push_back(s); };
    c.on_sonar = [&r](const auto& s) { r.sonar.push_back(s); };
    c.on_event = [&r](const auto& e) { r.events.push_back(e); };
    return c;
}

km::FcLinkConfig fastConfig(km::MavlinkEndpoint endpoint) {
    km::FcLinkConfig c;
    c.link.endpoint = std::move(endpoint);
    c.link.reconnect_period = 0.05;
    c.session.heartbeat_period = 0.1;
    c.session.heartbeat_timeout = 0.5;
    c.session.ack_timeout = 0.2;
    c.session.px4_stream_lead = 0.1;
    c.tick = 0.01;
    return c;
}

void attachPty(ScriptedPeer& peer, kestrel::testing::PtyMaster& pty) {
    peer.write = [&pty](const std::vector<std::uint8_t>& b) { pty.writeAll(b); };
    peer.read = [&pty] {
        std::vector<std::uint8_t> out(4096);
        const ssize_t n = pty.open() ? pty.read(out.data(), out.size()) : -1;
        out.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
        return out;
    };
}

// Runs `io` and the peer until `done`, commanding `command` every 20 ms (the control loop).
bool fly(boost::asio::io_context& io, km::FlightControllerLink& link, ScriptedPeer& peer,
         const kestrel::sensors::VehicleCommand& command, const std::function<bool()>& done,
         double seconds = 10) {
    double last = -1;
    return runUntil(
        io,
        [&] {
            peer.pump();
            if (wallSeconds() - last >= 0.02) {
                last = wallSeconds();
                link.command(command);
            }
            return done();
        },
        seconds);
}

}  // namespace

TEST(MavlinkEndpoint, ParsesSerialAndUdpWithPreciseErrors) {
    auto e = km::parseEndpoint("/dev/ttyAMA0:921600");
    ASSERT_TRUE(e) << e.error();
    EXPECT_EQ(e->kind, km::MavlinkEndpoint::Kind::Serial);
    EXPECT_EQ(e->path, "/dev/ttyAMA0");
    EXPECT_EQ(e->baud, 921600u);
    e = km::parseEndpoint("/dev/serial/by-path/platform-fe201000.serial:1.0");
    ASSERT_TRUE(e) << e.error();
    EXPECT_EQ(e->path, "/dev/serial/by-path/platform-fe201000.serial:1.0") << "not a baud";
    EXPECT_EQ(e->baud, 921600u) << "the default";
    e = km::parseEndpoint("udp:0.0.0.0:14540");
    ASSERT_TRUE(e) << e.error();
    EXPECT_EQ(e->kind, km::MavlinkEndpoint::Kind::Udp);
    EXPECT_EQ(e->address, "0.0.0.0");
    EXPECT_EQ(e->port, 14540);
    EXPECT_EQ(km::parseEndpoint("/dev/ttyS0:9600").error(),
              "'/dev/ttyS0:9600': baud rate 9600 not supported: use 57600, 115200, 230400, "
              "460800, 500000, 921600, 1000000, 1500000 or 2000000");
    EXPECT_EQ(km::parseEndpoint("udp:127.0.0.1").error(),
              "'udp:127.0.0.1': no port (udp:ADDR:PORT)");
    EXPECT_EQ(km::parseEndpoint("udp:127.0.0.1:0").error(),
              "'udp:127.0.0.1:0': port '0' is not 1..65535");
    EXPECT_EQ(km::parseEndpoint("udp:localhost:14540").error().substr(0, 40),
              "'udp:localhost:14540': 'localhost' is no");
    EXPECT_EQ(km::parseEndpoint("udp::14540").error(),
              "'udp::14540': no address (0.0.0.0 for any)");
    EXPECT_EQ(km::parseEndpoint("").error(), "no endpoint given (PATH[:BAUD] or udp:ADDR:PORT)");
}

TEST(MavlinkLinkIo, SerialHeartbeatModeSwitchArmAndTelemetry) {
    kestrel::testing::PtyMaster pty;
    ScriptedPeer peer;
    attachPty(peer, pty);
    boost::asio::io_context io;
    Received r;
    km::MavlinkEndpoint ep;
    ep.path = pty.slavePath();
    km::FlightControllerLink link(io, fastConfig(ep), wallSeconds, callbacksInto(r));
    ASSERT_FALSE(link.start());

    kestrel::sensors::VehicleCommand idle;
    ASSERT_TRUE(fly(io, link, peer, idle, [&] { return link.status().ok && peer.heartbeats > 0; }))
        << link.status().detail;
    EXPECT_EQ(link.status().autopilot, km::Autopilot::Px4);
    EXPECT_EQ(link.status().mode, "POSCTL");
    EXPECT_TRUE(r.said("flight controller seen: PX4"));
    EXPECT_TRUE(r.said("opened " + pty.slavePath()));
    ASSERT_FALSE(r.battery.empty());
    EXPECT_DOUBLE_EQ(r.battery.back().voltage, 16.2);

    kestrel::sensors::VehicleCommand takeoff;
    takeoff.armed = true;
    takeoff.throttle = 0.3;
    ASSERT_TRUE(fly(io, link, peer, takeoff, [&] { return link.status().engaged; }))
        << link.status().detail;
    ASSERT_GE(peer.commands.size(), 2u);
    EXPECT_EQ(peer.commands[0].command, km::kCmdDoSetMode);
    EXPECT_EQ(peer.commands[1].command, km::kCmdComponentArmDisarm);
    EXPECT_GT(peer.targets, 0);
    EXPECT_EQ(link.status().mode, "OFFBOARD");

    // Telemetry: the IMU needs ATTITUDE first, then HIGHRES_IMU; the barometer and the sonar.
    km::HighresImu imu;
    imu.zacc = -9.8f;
    km::ScaledPressure p;
    p.press_abs = 1000.0f;
    p.temperature = 2000;
    km::DistanceSensor d;
    d.min_distance = 20;
    d.max_distance = 700;
    d.current_distance = 42;
    d.orientation = 25;
    km::StatusText t;
    t.severity = 4;
    t.setText("Offboard: low battery soon");
    std::vector<std::uint8_t> bytes = frameOf(imu, 200);
    for (const auto& more : {frameOf(p, 201), frameOf(d, 202), frameOf(t, 203)})
        bytes.insert(bytes.end(), more.begin(), more.end());
    pty.writeAll(bytes);
    ASSERT_TRUE(fly(io, link, peer, takeoff, [&] {
        return !r.imu.empty() && !r.baro.empty() && !r.sonar.empty() && r.said("low battery");
    }));
    EXPECT_NEAR(r.imu.back().az, 9.8, 1e-5);
    EXPECT_NEAR(r.imu.back().yaw, M_PI / 2 - 0.3, 1e-6);
    EXPECT_DOUBLE_EQ(r.baro.back().height, 0.0) << "the first pressure is the reference";
    EXPECT_DOUBLE_EQ(r.sonar.back().range, 0.42);

    // SLAM's pose goes out as ODOMETRY.
    kestrel::sensors::PoseReport pose;
    pose.t = 12.5;
    pose.x = 1.0;
    pose.y = 2.0;
    pose.yaw = 0.5;
    link.pose(pose);
    ASSERT_TRUE(fly(io, link, peer, takeoff, [&] { return peer.odometry > 0; }));
    EXPECT_EQ(peer.last_odometry.time_usec, 12500000u);
    EXPECT_FLOAT_EQ(peer.last_odometry.x, 1.0f);
    EXPECT_FLOAT_EQ(peer.last_odometry.y, -2.0f);
    EXPECT_EQ(peer.last_odometry.frame_id, 20);
    link.stop();
}

TEST(MavlinkLinkIo, RefusedArmIsShownWithItsResultName) {
    kestrel::testing::PtyMaster pty;
    ScriptedPeer peer;
    attachPty(peer, pty);
    peer.result = [](const km::CommandLong& c) {
        return c.command == km::kCmdComponentArmDisarm ? std::uint8_t{2} : std::uint8_t{0};
    };
    boost::asio::io_context io;
    Received r;
    km::MavlinkEndpoint ep;
    ep.path = pty.slavePath();
    km::FlightControllerLink link(io, fastConfig(ep), wallSeconds, callbacksInto(r));
    ASSERT_FALSE(link.start());
    kestrel::sensors::VehicleCommand idle;
    ASSERT_TRUE(fly(io, link, peer, idle, [&] { return link.status().ok; }));
    kestrel::sensors::VehicleCommand takeoff;
    takeoff.armed = true;
    ASSERT_TRUE(fly(io, link, peer, takeoff, [&] { return !link.status().last_refusal.empty(); }));
    EXPECT_EQ(link.status().detail, "arming refused by the flight controller: DENIED");
    EXPECT_FALSE(link.status().ok);
    EXPECT_TRUE(r.said("arming refused by the flight controller: DENIED"));
    link.stop();
}

TEST(MavlinkLinkIo, CorruptedFramesAreDroppedAndTheLinkStaysUp) {
    kestrel::testing::PtyMaster pty;
    ScriptedPeer peer;
    attachPty(peer, pty);
    boost::asio::io_context io;
    Received r;
    km::MavlinkEndpoint ep;
    ep.path = pty.slavePath();
    km::FlightControllerLink link(io, fastConfig(ep), wallSeconds, callbacksInto(r));
    ASSERT_FALSE(link.start());
    kestrel::sensors::VehicleCommand idle;
    ASSERT_TRUE(fly(io, link, peer, idle, [&] { return link.status().ok; }));
    // Line noise, then a HEARTBEAT with one payload byte flipped, then an ATTITUDE whose NaN
    // would be absurd — the noise and the damaged frame are dropped and counted.
    km::Heartbeat h;
    h.autopilot = 12;
    h.base_mode = 129;
    h.custom_mode = 6u << 16;
    auto damaged = frameOf(h, 77);
    damaged[12] ^= 0x40;
    std::vector<std::uint8_t> noise = {0x00, 0xFD, 0x03, 0x55, 0xFE, 0x01, 0x02};
    noise.insert(noise.end(), damaged.begin(), damaged.end());
    pty.writeAll(noise);
    ASSERT_TRUE(fly(io, link, peer, idle, [&] { return link.stats().crc_failures > 0; }));
    EXPECT_TRUE(r.said("bad checksum"));
    EXPECT_FALSE(link.status().armed) << "the damaged frame claimed armed; it was dropped";
    const int heartbeats = peer.heartbeats;
    ASSERT_TRUE(fly(io, link, peer, idle, [&] { return peer.heartbeats > heartbeats + 2; }));
    EXPECT_TRUE(link.status().ok) << link.status().detail;
    link.stop();
}

TEST(MavlinkLinkIo, HeartbeatsStoppingAndTheCableCutAreReported) {
    auto pty = std::make_unique<kestrel::testing::PtyMaster>();
    ScriptedPeer peer;
    attachPty(peer, *pty);
    boost::asio::io_context io;
    Received r;
    km::MavlinkEndpoint ep;
    ep.path = pty->slavePath();
    km::FlightControllerLink link(io, fastConfig(ep), wallSeconds, callbacksInto(r));
    ASSERT_FALSE(link.start());
    kestrel::sensors::VehicleCommand idle;
    ASSERT_TRUE(fly(io, link, peer, idle, [&] { return link.status().ok; }));
    // The FC falls silent (the port stays open): the watchdog.
    peer.talking = false;
    ASSERT_TRUE(fly(io, link, peer, idle, [&] { return !link.status().link_up; }));
    EXPECT_EQ(link.status().detail, "no HEARTBEAT from the flight controller: link lost");
    EXPECT_TRUE(r.said(": link lost"));
    peer.talking = true;
    ASSERT_TRUE(fly(io, link, peer, idle, [&] { return link.status().ok; }));
    // The cable cut: the port fails, and the link says so and reopens.
    pty->close();
    ASSERT_TRUE(fly(io, link, peer, idle, [&] { return r.said("reopening"); }));
    EXPECT_FALSE(link.status().ok);
    EXPECT_NE(link.status().detail.find("link to the flight controller: "), std::string::npos)
        << link.status().detail;
    link.stop();
}

namespace {

// A UDP socket on 127.0.0.1 playing the flight controller (as PX4 SITL does towards a companion).
struct UdpPeerSocket {
    int fd = -1;
    sockaddr_in to{};
    explicit UdpPeerSocket(std::uint16_t target_port) {
        fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK, 0);
        sockaddr_in local{};
        local.sin_family = AF_INET;
        local.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        ::bind(fd, reinterpret_cast<sockaddr*>(&local), sizeof local);
        to.sin_family = AF_INET;
        to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        to.sin_port = htons(target_port);
    }
    ~UdpPeerSocket() { ::close(fd); }
};

std::uint16_t freeUdpPort() {
    const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
    socklen_t len = sizeof a;
    ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
    ::close(fd);
    return ntohs(a.sin_port);
}

}  // namespace

TEST(MavlinkLinkIo, UdpRepliesToTheSenderAndEngages) {
    const std::uint16_t port = freeUdpPort();
    UdpPeerSocket sock(port);
    ScriptedPeer peer;
    peer.write = [&sock](const std::vector<std::uint8_t>& b) {
        ::sendto(sock.fd, b.data(), b.size(), 0, reinterpret_cast<const sockaddr*>(&sock.to),
                 sizeof sock.to);
    };
    peer.read = [&sock] {
        std::vector<std::uint8_t> out;
        std::uint8_t buf[2048];
        for (;;) {
            const ssize_t n = ::recv(sock.fd, buf, sizeof buf, 0);
            if (n <= 0) break;
            out.insert(out.end(), buf, buf + n);
        }
        return out;
    };
    boost::asio::io_context io;
    Received r;
    auto ep = km::parseEndpoint("udp:127.0.0.1:" + std::to_string(port));
    ASSERT_TRUE(ep) << ep.error();
    km::FlightControllerLink link(io, fastConfig(*ep), wallSeconds, callbacksInto(r));
    ASSERT_FALSE(link.start());
    kestrel::sensors::VehicleCommand idle;
    ASSERT_TRUE(fly(io, link, peer, idle, [&] { return link.status().ok && peer.heartbeats > 0; }))
        << link.status().detail;
    EXPECT_TRUE(r.said("listening on udp 127.0.0.1:" + std::to_string(port)));
    kestrel::sensors::VehicleCommand takeoff;
    takeoff.armed = true;
    ASSERT_TRUE(fly(io, link, peer, takeoff, [&] { return link.status().engaged; }))
        << link.status().detail;
    EXPECT_GT(peer.targets, 0);
    // Motors off: a normal disarm, accepted.
    ASSERT_TRUE(fly(io, link, peer, idle, [&] { return !peer.armed && !link.status().armed; }));
    EXPECT_FLOAT_EQ(peer.commands.back().param2, 0.0f);
    link.stop();
}

TEST(MavlinkLinkIo, SignedLinkSignsWhatItSendsAndDropsWhatIsNotSignedWithTheKey) {
    kestrel::testing::PtyMaster pty;
    ScriptedPeer peer;
    attachPty(peer, pty);
    km::SigningKey key;
    for (std::size_t i = 0; i < key.secret.size(); ++i)
        key.secret[i] = static_cast<std::uint8_t>(i * 7 + 3);
    peer.key = key;
    boost::asio::io_context io;
    Received r;
    km::MavlinkEndpoint ep;
    ep.path = pty.slavePath();
    auto config = fastConfig(ep);
    config.link.signing_key = key;
    km::FlightControllerLink link(io, config, wallSeconds, callbacksInto(r));
    ASSERT_FALSE(link.start());
    kestrel::sensors::VehicleCommand idle;
    ASSERT_TRUE(fly(io, link, peer, idle, [&] { return link.status().ok && peer.signed_ok > 2; }))
        << link.status().detail;
    EXPECT_EQ(peer.signed_bad, 0) << "every frame we sent verifies with the key";

    // A frame signed with another key, an unsigned one, and a replay of the peer's last: dropped.
    km::SigningKey other = key;
    other.secret[0] ^= 1;
    km::Heartbeat armed;
    armed.autopilot = 12;
    armed.base_mode = 129;
    armed.custom_mode = 6u << 16;
    armed.system_status = 4;
    const km::SignParams wrong{&other, 0, peer.sign_ts + 100};
    auto bytes = km::encodeV2({.seq = 9, .sysid = 1, .compid = 1}, km::Heartbeat::kId,
                              km::pack(armed), km::Heartbeat::kCrcExtra, &wrong);
    const auto plain = frameOf(armed, 10);
    bytes.insert(bytes.end(), plain.begin(), plain.end());
    const km::SignParams old{&key, 0, 5};  // before the peer's first timestamp: a replay
    const auto replay = km::encodeV2({.seq = 11, .sysid = 1, .compid = 1}, km::Heartbeat::kId,
                                     km::pack(armed), km::Heartbeat::kCrcExtra, &old);
    bytes.insert(bytes.end(), replay.begin(), replay.end());
    pty.writeAll(bytes);
    ASSERT_TRUE(fly(io, link, peer, idle, [&] {
        const auto s = link.stats();
        return s.bad_signatures > 0 && s.unsigned_dropped > 0 && s.replayed > 0;
    }));
    EXPECT_FALSE(link.status().armed) << "none of the three reached the session";
    EXPECT_TRUE(r.said("signature does not match the key"));
    EXPECT_TRUE(r.said("unsigned frame"));
    EXPECT_TRUE(r.said("replayed or reordered"));
    EXPECT_TRUE(link.status().ok) << link.status().detail;
    link.stop();
}
