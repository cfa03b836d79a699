// EmulatedDevices through real pseudo-terminals and a TCP socket, driven with simulated time:
// the test plays the driver (the pure codecs on the host side) and calls service() as the
// simulator's loop does. Reads are bounded polls.
#include "kestrel/sim/devices/emulated_devices.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <thread>

#include "kestrel/drivers/scip2/info.h"
#include "kestrel/drivers/scip2/scan.h"
#include "kestrel/drivers/scip2/stream_decoder.h"
#include "kestrel/drivers/srf02/reply.h"
#include "kestrel/drivers/xbus/config_sequencer.h"
#include "kestrel/drivers/xbus/stream_decoder.h"
#include "temp_dir.h"

namespace kestrel::sim::devices {
namespace {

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
        if (::poll(&p, 1, 2) <= 0 || !(p.revents & POLLIN)) break;
        const ssize_t n = ::read(fd, buf, sizeof buf);
        if (n <= 0) break;
        out.insert(out.end(), buf, buf + n);
    }
    return out;
}

EmulatorConfig configIn(const testing::TempDir& dir) {
    EmulatorConfig c;
    c.dir = dir.path().string();
    return c;
}

TEST(EmulatedDevicesTest, MakesTheLinksAndRemovesThemOnDestruction) {
    testing::TempDir dir("emulated");
    {
        EmulatedDevices devices(configIn(dir));
        const auto p = devices.paths();
        EXPECT_EQ(p.lidar, dir.file("lidar"));
        EXPECT_EQ(p.imu, dir.file("imu"));
        EXPECT_EQ(p.sonar, dir.file("sonar"));
        EXPECT_FALSE(p.tcp_port);
        for (const auto& path : {p.lidar, p.imu, p.sonar})
            EXPECT_TRUE(std::filesystem::is_symlink(path)) << path;
    }
    EXPECT_FALSE(std::filesystem::exists(dir.file("imu")));
}

TEST(EmulatedDevicesTest, SonarAnswersARangingAfterItsRangingTime) {
    testing::TempDir dir("emulated");
    EmulatedDevices devices(configIn(dir));
    const int fd = openSerial(devices.paths().sonar, B9600);
    ASSERT_GE(fd, 0);
    sensors::SensorFrame frame;
    frame.t = 0;
    frame.sonar = sensors::SonarSample{0, 0.87};
    devices.publish(frame);
    const std::uint8_t request[2] = {0x00, 0x54};
    ASSERT_EQ(::write(fd, request, 2), 2);
    std::vector<std::uint8_t> got;
    for (int k = 0; k <= 40 && got.size() < 2; ++k) {  // 2.5 ms steps, 100 ms of sim time
        if (k == 0) std::this_thread::sleep_for(std::chrono::milliseconds(5));
        devices.service(0.0025 * k);
        const auto in = drain(fd);
        got.insert(got.end(), in.begin(), in.end());
        if (!got.empty()) {
            EXPECT_GE(0.0025 * k, 0.065 - 1e-9);
        }
    }
    ASSERT_EQ(got.size(), 2u);
    const auto d = drivers::srf02::decodeRange(got, drivers::srf02::Unit::Centimetres, 0);
    ASSERT_TRUE(d.sample);
    EXPECT_NEAR(d.sample->range, 0.87, 1e-9);
    const auto c = devices.counters(Device::Sonar);
    EXPECT_EQ(c.bytes_in, 2u);
    EXPECT_EQ(c.bytes_out, 2u);
    EXPECT_EQ(c.commands, 1u);
    EXPECT_EQ(c.frames, 1u);
    ::close(fd);
}

TEST(EmulatedDevicesTest, TheXbusSequencerConfiguresTheImuOverThePty) {
    testing::TempDir dir("emulated");
    EmulatedDevices devices(configIn(dir));
    const int fd = openSerial(devices.paths().imu, B115200);
    ASSERT_GE(fd, 0);
    ASSERT_TRUE(devices.baudMatches(Device::Imu));
    drivers::xbus::ConfigSequencer seq;
    drivers::xbus::StreamDecoder decoder;
    auto out = seq.start(0);
    double t = 0;
    for (int k = 0; k < 200 && !seq.measuring(); ++k) {
        if (!out.write.empty()) {
            ASSERT_EQ(::write(fd, out.write.data(), out.write.size()),
                      static_cast<ssize_t>(out.write.size()));
            out.write.clear();
        }
        devices.service(t += 0.0025);
        for (const auto& m : decoder.feed(drain(fd))) {
            auto o = seq.onMessage(m, t);
            out.write.insert(out.write.end(), o.write.begin(), o.write.end());
        }
    }
    ASSERT_TRUE(seq.measuring()) << seq.failure().value_or("not configured");
    sensors::SensorFrame frame;
    frame.t = t;
    frame.imu = sensors::ImuSample{t, 0.1, 0.2, 0.3, 0, 0, 9.81, 0.01, 0.02, 0.03};
    devices.publish(frame);
    const auto msgs = decoder.feed(drain(fd));
    ASSERT_EQ(msgs.size(), 1u);
    const auto o = seq.onMessage(msgs[0], t);
    ASSERT_TRUE(o.sample) << o.sample_error.value_or("");
    EXPECT_NEAR(o.sample->pitch, 0.2, 1e-6);
    EXPECT_EQ(devices.counters(Device::Imu).frames, 1u);
    ::close(fd);
}

TEST(EmulatedDevicesTest, AWrongBaudGarblesTheOutputAndDeafensTheDevice) {
    testing::TempDir dir("emulated");
    EmulatorConfig c = configIn(dir);
    c.mti_baud = 921600;
    EmulatedDevices devices(c);
    const int fd = openSerial(devices.paths().imu, B115200);
    ASSERT_GE(fd, 0);
    EXPECT_FALSE(devices.baudMatches(Device::Imu));
    const auto request = drivers::xbus::ConfigSequencer().start(0).write;
    ASSERT_EQ(::write(fd, request.data(), request.size()), static_cast<ssize_t>(request.size()));
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    devices.service(0.01);
    EXPECT_TRUE(drain(fd).empty());  // the request was noise to the device
    EXPECT_GT(devices.counters(Device::Imu).bytes_in, 0u);
    EXPECT_EQ(devices.counters(Device::Imu).commands, 0u);
    ::close(fd);
}

TEST(EmulatedDevicesTest, UnplugFaultRemovesTheLinkUntilItsEnd) {
    testing::TempDir dir("emulated");
    EmulatedDevices devices(configIn(dir));
    const auto path = devices.paths().sonar;
    devices.fault(Device::Sonar, FaultKind::Unplug, 0.5, 1.0);
    EXPECT_FALSE(std::filesystem::exists(path));
    devices.service(1.4);
    EXPECT_FALSE(std::filesystem::exists(path));
    devices.service(1.5);
    EXPECT_TRUE(std::filesystem::exists(path));
    EXPECT_EQ(devices.counters(Device::Sonar).unplugs, 1u);
}

TEST(EmulatedDevicesTest, TheUsbLidarStreamsTheSimsSweepsOverThePty) {
    testing::TempDir dir("emulated");
    EmulatorConfig c = configIn(dir);
    c.imu = c.sonar = false;
    EmulatedDevices devices(c);
    const int fd = openSerial(devices.paths().lidar, B115200);
    ASSERT_GE(fd, 0);
    const std::string md = "MD0000107900000\n";
    ASSERT_EQ(::write(fd, md.data(), md.size()), static_cast<ssize_t>(md.size()));
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    drivers::scip2::StreamDecoder decoder;
    std::vector<drivers::scip2::Scan> scans;
    const auto geometry = geometryFor(c.lidar_config);
    for (int k = 1; k <= 80; ++k) {  // 0.2 s of 400 Hz steps, a sweep every 10th
        const double t = 0.0025 * k;
        sensors::SensorFrame frame;
        frame.t = t;
        if (k % 10 == 0) {
            sensors::LidarScan s;
            s.t = t;
            s.first_bearing = c.lidar_config.first_bearing;
            s.bearing_step = c.lidar_config.bearing_step;
            s.range.assign(1080, 2.5f + 0.001f * static_cast<float>(k));
            frame.lidar = s;
        }
        devices.publish(frame);
        devices.service(t);
        for (auto& e : decoder.feed(drain(fd))) {
            ASSERT_TRUE(std::holds_alternative<drivers::scip2::Response>(e));
            const auto& r = std::get<drivers::scip2::Response>(e);
            if (!drivers::scip2::carriesScan(r)) continue;
            const auto scan = drivers::scip2::decodeScan(r);
            ASSERT_TRUE(scan.ok()) << scan.error();
            scans.push_back(*scan);
        }
    }
    // Sweeps at 0.025 .. 0.2 s; each leaves ~12.5 ms after its instant, so the last is not due.
    ASSERT_EQ(scans.size(), 7u);
    for (std::size_t i = 0; i < scans.size(); ++i) {
        const double t = 0.025 * static_cast<double>(i + 1);
        const double stamp = t - drivers::scip2::midSweepOffset(scans[i], geometry);
        EXPECT_EQ(scans[i].timestamp_ms, static_cast<std::uint32_t>(std::lround(stamp * 1000)));
        EXPECT_EQ(
            scans[i].range_mm[0],
            static_cast<std::uint32_t>(std::lround(
                static_cast<double>(2.5f + 0.001f * 10.0f * static_cast<float>(i + 1)) * 1000)));
    }
    EXPECT_EQ(devices.counters(Device::Lidar).frames, 7u);
    ::close(fd);
}

TEST(EmulatedDevicesTest, TheEthernetLidarAnswersOverTcp) {
    testing::TempDir dir("emulated");
    EmulatorConfig c = configIn(dir);
    c.tcp_port = 0;
    c.imu = c.sonar = false;
    EmulatedDevices devices(c);
    ASSERT_TRUE(devices.paths().tcp_port);
    const int s = ::socket(AF_INET, SOCK_STREAM, 0);
    ASSERT_GE(s, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(*devices.paths().tcp_port);
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ASSERT_EQ(::connect(s, reinterpret_cast<sockaddr*>(&a), sizeof a), 0) << std::strerror(errno);
    ASSERT_EQ(::send(s, "PP\n", 3, 0), 3);
    drivers::scip2::StreamDecoder decoder;
    std::vector<drivers::scip2::Response> replies;
    for (int k = 0; k < 40 && replies.empty(); ++k) {
        devices.service(0.0025 * k);
        for (auto& e : decoder.feed(drain(s)))
            if (auto* r = std::get_if<drivers::scip2::Response>(&e)) replies.push_back(*r);
        if (replies.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    ASSERT_EQ(replies.size(), 1u);
    const auto pp = drivers::scip2::parseParameters(replies[0]);
    ASSERT_TRUE(pp.ok()) << pp.error();
    EXPECT_EQ(pp->ares, 1440);
    ::close(s);
}

}  // namespace
}  // namespace kestrel::sim::devices
