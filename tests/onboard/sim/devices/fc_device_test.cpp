// The flight controller as EmulatedDevices serves it: DIR/fc, a real pseudo-terminal, with the
// test as the companion computer (the MAVLink codec on the host side) and simulated time passed
// to service() as the simulator's loop does. Reads are bounded polls; nothing is timed.
#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>

#include "kestrel/drivers/mavlink/frame.h"
#include "kestrel/drivers/mavlink/messages.h"
#include "kestrel/drivers/mavlink/stream_decoder.h"
#include "kestrel/sim/devices/emulated_devices.h"
#include "temp_dir.h"

namespace kestrel::sim::devices {
namespace {

namespace mavlink = drivers::mavlink;

int openSerial(const std::string& path, speed_t speed) {
    const int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
    if (fd < 0) return fd;
    termios t{};
    ::tcgetattr(fd, &t);
    ::cfmakeraw(&t);
    ::cfsetspeed(&t, speed);
    ::tcsetattr(fd, TCSANOW, &t);
    return fd;
}

std::vector<std::uint8_t> drain(int fd) {
    std::vector<std::uint8_t> out;
    std::uint8_t buf[4096];
    for (;;) {
        pollfd p{fd, POLLIN, 0};
        if (::poll(&p, 1, 1) <= 0 || !(p.revents & POLLIN)) break;
        const ssize_t n = ::read(fd, buf, sizeof buf);
        if (n <= 0) break;
        out.insert(out.end(), buf, buf + n);
    }
    return out;
}

EmulatorConfig fcOnly(const testing::TempDir& dir) {
    EmulatorConfig c;
    c.dir = dir.path().string();
    c.lidar = c.imu = c.sonar = false;
    c.fc = true;
    return c;
}

sensors::SensorFrame level(double t) {
    sensors::SensorFrame f;
    f.t = t;
    sensors::ImuSample s;
    s.t = t;
    s.az = 9.81;
    f.imu = s;
    f.baro = sensors::BaroSample{t, 0};
    return f;
}

struct Companion {
    std::uint8_t seq = 0;
    mavlink::StreamDecoder decoder;
    std::vector<mavlink::Frame> frames;
    template <class M>
    std::vector<std::uint8_t> encode(const M& m) {
        const auto payload = mavlink::packMessage(mavlink::AnyMessage{m});
        return mavlink::encodeV2({seq++, 1, 191, 0}, M::kId, payload, M::kCrcExtra);
    }
    void read(int fd) {
        const auto bytes = drain(fd);
        decoder.feed(bytes, frames);
    }
    std::size_t verified() const {
        std::size_t n = 0;
        for (const auto& f : frames)
            n += f.checksum_verified;
        return n;
    }
    std::size_t count(std::uint32_t msgid) const {
        std::size_t n = 0;
        for (const auto& f : frames)
            n += f.msgid == msgid && f.checksum_verified;
        return n;
    }
};

// `seconds` of simulated 2.5 ms steps: an IMU sample every 4th, service() every step.
void run(EmulatedDevices& emu, double& t, double seconds, int fd, Companion& host) {
    const int steps = static_cast<int>(seconds / 0.0025 + 0.5);
    for (int i = 0; i < steps; ++i) {
        t += 0.0025;
        if (i % 4 == 0) emu.publish(level(t));
        emu.service(t);
        if (fd >= 0 && i % 8 == 0) host.read(fd);
    }
    if (fd >= 0) host.read(fd);
}

TEST(FcDeviceTest, AnswersCommandsAndStreamsTelemetryOverThePty) {
    testing::TempDir dir("fcdev");
    EmulatedDevices emu(fcOnly(dir));
    const auto paths = emu.paths();
    EXPECT_EQ(paths.fc, dir.file("fc"));
    EXPECT_TRUE(paths.imu.empty());
    ASSERT_TRUE(std::filesystem::is_symlink(paths.fc));
    ASSERT_TRUE(emu.fcCommand());
    EXPECT_FALSE(emu.fcCommand()->armed);

    const int fd = openSerial(paths.fc, B921600);
    ASSERT_GE(fd, 0);
    Companion host;
    double t = 0;
    run(emu, t, 0.5, fd, host);
    EXPECT_TRUE(emu.baudMatches(Device::Fc));
    mavlink::CommandLong c;
    c.target_system = 1;
    c.target_component = 1;
    c.command = 520;  // REQUEST_AUTOPILOT_CAPABILITIES: not emulated
    auto bytes = host.encode(c);
    c.command = mav::kCmdComponentArmDisarm;
    c.param1 = 1;
    const auto arm = host.encode(c);
    bytes.insert(bytes.end(), arm.begin(), arm.end());
    ASSERT_EQ(::write(fd, bytes.data(), bytes.size()), static_cast<ssize_t>(bytes.size()));
    run(emu, t, 1.5, fd, host);

    EXPECT_GE(host.count(mavlink::Heartbeat::kId), 2u);
    EXPECT_GE(host.count(mavlink::Attitude::kId), 90u);
    EXPECT_GE(host.count(mavlink::ScaledPressure::kId), 18u);
    std::vector<mavlink::CommandAck> acks;
    for (const auto& f : host.frames)
        if (f.msgid == mavlink::CommandAck::kId)
            acks.push_back(
                std::get<mavlink::CommandAck>(*mavlink::unpackMessage(f.msgid, f.payload)));
    ASSERT_EQ(acks.size(), 2u);
    EXPECT_EQ(acks[0].command, 520);
    EXPECT_EQ(acks[0].result, mav::kUnsupported);
    EXPECT_EQ(acks[1].result, mav::kAccepted);
    EXPECT_TRUE(emu.fc()->armed());
    ASSERT_TRUE(emu.fcCommand());
    EXPECT_TRUE(emu.fcCommand()->armed);  // armed in Hold on the ground: motors idle
    EXPECT_EQ(emu.fcCommand()->throttle, 0);
    const auto counters = emu.counters(Device::Fc);
    EXPECT_EQ(counters.bytes_in, bytes.size());
    EXPECT_EQ(counters.commands, 2u);
    EXPECT_EQ(counters.frames, emu.fc()->counters().frames_out);
    EXPECT_GT(counters.bytes_out, 0u);
    EXPECT_EQ(host.decoder.stats().crc_failures, 0u);
    ::close(fd);
}

TEST(FcDeviceTest, AtTheWrongBaudTheHostReadsNoFrameAndIsNotHeard) {
    testing::TempDir dir("fcdev");
    EmulatedDevices emu(fcOnly(dir));
    const int fd = openSerial(emu.paths().fc, B115200);
    ASSERT_GE(fd, 0);
    Companion host;
    double t = 0;
    run(emu, t, 0.2, fd, host);
    EXPECT_FALSE(emu.baudMatches(Device::Fc));
    mavlink::CommandLong c;
    c.target_system = 1;
    c.target_component = 1;
    c.command = 520;
    const auto bytes = host.encode(c);
    ASSERT_EQ(::write(fd, bytes.data(), bytes.size()), static_cast<ssize_t>(bytes.size()));
    run(emu, t, 1.0, fd, host);
    EXPECT_EQ(host.count(mavlink::Heartbeat::kId), 0u);
    EXPECT_EQ(host.count(mavlink::CommandAck::kId), 0u);
    EXPECT_GT(host.decoder.stats().skipped_bytes, 1000u);  // bytes came, garbled
    EXPECT_EQ(emu.fc()->counters().commands, 0u);
    ::close(fd);
}

TEST(FcDeviceTest, FaultsCorruptStopHeartbeatsAndUnplugWithoutResettingTheFc) {
    testing::TempDir dir("fcdev");
    EmulatedDevices emu(fcOnly(dir));
    int fd = openSerial(emu.paths().fc, B921600);
    ASSERT_GE(fd, 0);
    Companion host;
    double t = 0;
    run(emu, t, 0.5, fd, host);
    // Corrupt: every frame's checksum fails at the host.
    emu.fault(Device::Fc, FaultKind::Corrupt, 0.5, t);
    const auto good_before = host.verified();
    run(emu, t, 0.5, fd, host);
    EXPECT_EQ(host.verified(), good_before);
    EXPECT_GT(host.decoder.stats().crc_failures, 40u);
    // Heartbeats stop, the rest goes on.
    emu.fcFault(FcFault::HeartbeatStop, 2.0, t);
    const auto hb_before = host.count(mavlink::Heartbeat::kId);
    const auto att_before = host.count(mavlink::Attitude::kId);
    run(emu, t, 2.0, fd, host);
    EXPECT_EQ(host.count(mavlink::Heartbeat::kId), hb_before);
    EXPECT_GE(host.count(mavlink::Attitude::kId), att_before + 90);
    run(emu, t, 1.1, fd, host);
    EXPECT_GT(host.count(mavlink::Heartbeat::kId), hb_before);
    // Refused arm, for its window.
    emu.fcFault(FcFault::RefuseArm, 1.0, t);
    mavlink::CommandLong c;
    c.target_system = 1;
    c.target_component = 1;
    c.command = mav::kCmdComponentArmDisarm;
    c.param1 = 1;
    auto bytes = host.encode(c);
    ASSERT_EQ(::write(fd, bytes.data(), bytes.size()), static_cast<ssize_t>(bytes.size()));
    run(emu, t, 0.1, fd, host);
    EXPECT_FALSE(emu.fc()->armed());
    EXPECT_EQ(emu.fc()->statusLog().back(), "Arming denied: preflight check failed (emulated)");
    // Unplug: the link goes, the flight controller does not (same model, still counting).
    const auto* model = emu.fc();
    const auto hb_sent = model->counters().heartbeats_out;
    ::close(fd);
    emu.fault(Device::Fc, FaultKind::Unplug, 2.0, t);
    EXPECT_FALSE(std::filesystem::exists(dir.file("fc")));
    run(emu, t, 2.1, -1, host);
    ASSERT_TRUE(std::filesystem::is_symlink(dir.file("fc")));
    EXPECT_EQ(emu.fc(), model);
    EXPECT_GE(model->counters().heartbeats_out, hb_sent + 2);
    EXPECT_EQ(emu.counters(Device::Fc).unplugs, 1u);
    fd = openSerial(emu.paths().fc, B921600);
    ASSERT_GE(fd, 0);
    bytes = host.encode(c);
    ASSERT_EQ(::write(fd, bytes.data(), bytes.size()), static_cast<ssize_t>(bytes.size()));
    run(emu, t, 0.2, fd, host);
    EXPECT_TRUE(emu.fc()->armed());  // the refuse-arm window is over
    ::close(fd);
}

TEST(FcDeviceTest, NoFlightControllerUnlessAsked) {
    testing::TempDir dir("fcdev");
    EmulatorConfig c;
    c.dir = dir.path().string();
    c.lidar = false;
    EmulatedDevices emu(c);
    EXPECT_FALSE(emu.enabled(Device::Fc));
    EXPECT_FALSE(emu.fcCommand());
    EXPECT_TRUE(emu.paths().fc.empty());
    EXPECT_FALSE(std::filesystem::exists(dir.file("fc")));
    emu.fcFault(FcFault::RefuseArm, 1, 0);  // nothing to refuse: ignored
    std::string error;
    EXPECT_EQ(parseDevice("fc"), Device::Fc);
    EXPECT_EQ(parseFcFault("heartbeat-stop"), FcFault::HeartbeatStop);
    EXPECT_EQ(parseFcFault("refuse-mode"), FcFault::RefuseMode);
    EXPECT_FALSE(parseFcFault("refuse-everything", &error));
    EXPECT_NE(error.find("heartbeat-stop, refuse-arm, refuse-mode"), std::string::npos);
}

}  // namespace
}  // namespace kestrel::sim::devices
