// Scip2Device against UrgEmulator, an emulated UTM-30LX on a pseudo-terminal and on a TCP
// listener (127.0.0.1, ephemeral port): the handshake's results (VV, PP), scans with bearings,
// ranges and host-time stamps (the emulator measures step 0 on a whole timer ms and sends after
// the last step, like the sensor), ME with intensities, garbage and bad sums counted while the
// stream goes on, a stall and its resume, a hardware-error status, a stream left running before
// QT, an unplug and replug through a symlink removed first, a missing path, a refused TCP
// connection, steps outside AMIN..AMAX, and QT at stop(). Every wait is bounded (runUntil),
// scaled by KESTREL_TEST_TIME_SCALE for sanitizer builds.
#include "kestrel/drivers/scip2/device.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>
#include <memory>
#include <numbers>
#include <string>
#include <thread>
#include <vector>

#include <boost/asio/io_context.hpp>

#include "asio_run_until.h"
#include "driver_recorder.h"
#include "kestrel/drivers/scip2/encoding.h"
#include "kestrel/drivers/scip2/handshake.h"
#include "temp_dir.h"
#include "urg_emulator.h"

namespace kestrel::drivers::scip2 {
namespace {

using testing::UrgEmulator;
using Clock = std::chrono::steady_clock;
using kestrel::testing::runUntil;

constexpr double kDeg = std::numbers::pi / 180;

using Recorder = kestrel::testing::DriverRecorder<DecodedScan, Scip2Event, Scip2Callbacks>;

class Scip2DeviceTest : public ::testing::Test {
  protected:
    double now() const { return std::chrono::duration<double>(Clock::now() - t0_).count(); }
    double at(Clock::time_point t) const { return std::chrono::duration<double>(t - t0_).count(); }
    std::function<double()> clock() {
        return [this] { return now(); };
    }
    Scip2Config configFor(const std::string& endpoint) {
        Scip2Config c;
        c.endpoint = endpoint;
        c.reply_timeout = 0.5;
        c.stall_timeout = 0.2;
        c.reconnect_period = 0.05;
        return c;
    }
    bool scansAtLeast(std::size_t n, double seconds) {
        return runUntil(
            io_, [&] { return rec_.samples.size() >= n; }, seconds);
    }

    boost::asio::io_context io_;
    Recorder rec_;
    Clock::time_point t0_ = Clock::now();
};

TEST_F(Scip2DeviceTest, ConnectsAndReportsTheSensorFromVvAndPp) {
    UrgEmulator urg;
    Scip2Device dev(io_, configFor(urg.endpoint()), clock(), rec_.callbacks());
    ASSERT_FALSE(dev.start());
    ASSERT_TRUE(runUntil(
        io_, [&] { return dev.connected(); }, 3.0))
        << rec_.all();
    const auto* c = rec_.first(Scip2EventKind::Connected);
    ASSERT_NE(c, nullptr);
    ASSERT_TRUE(c->device);
    EXPECT_EQ(c->text, "UTM-30LX firmware 1.19.3(21/Jun./2011) serial H0906078 on " +
                           urg.slavePath() + ": MD steps 0..1080 cluster 1");
    EXPECT_EQ(c->device->version.product, "SOKUIKI Sensor TOP-URG UTM-30LX");
    EXPECT_EQ(c->device->version.serial, "H0906078");
    EXPECT_EQ(c->device->version.firmware, "1.19.3(21/Jun./2011)");
    EXPECT_EQ(c->device->geometry.ares, 1440);
    EXPECT_EQ(c->device->geometry.amax, 1080);
    EXPECT_EQ(c->device->geometry.afrt, 540);
    EXPECT_EQ(c->device->geometry.scan_rpm, 2400);
    EXPECT_EQ(c->device->endpoint, urg.slavePath());
    EXPECT_EQ(rec_.count(Scip2EventKind::Error), 0) << rec_.all();
    EXPECT_EQ(rec_.count(Scip2EventKind::Warning), 0) << rec_.all();
    EXPECT_EQ(urg.quits, 1);
    EXPECT_EQ(urg.scan_commands, 1);
    EXPECT_EQ(dev.stats().opens, 1u);
}

TEST_F(Scip2DeviceTest, ScansHaveTheRightBearingsRangesAndHostTimes) {
    UrgEmulator urg;
    Scip2Device dev(io_, configFor(urg.endpoint()), clock(), rec_.callbacks());
    ASSERT_FALSE(dev.start());
    ASSERT_TRUE(scansAtLeast(40, 5.0)) << rec_.all();
    const auto& s = rec_.samples.front().scan;
    ASSERT_EQ(s.range.size(), 1081u);
    EXPECT_NEAR(s.first_bearing, -135 * kDeg, 1e-9);
    EXPECT_NEAR(s.bearing_step, 0.25 * kDeg, 1e-12);
    for (std::size_t k = 0; k < s.range.size(); k += 60)
        EXPECT_NEAR(s.range[k], UrgEmulator::rangeOfStep(static_cast<int>(k)) * 1e-3, 1e-6) << k;
    EXPECT_TRUE(rec_.samples.front().intensity.empty());
    // The stamp is the sweep's middle: step 0 + 540 steps of the 25 ms turn. The driver's fixed
    // latency accounts for the 18.75 ms from step 0 to the sending; without it every stamp would
    // be that much late.
    const auto step0 = urg.stepZeroTimes();
    ASSERT_GE(step0.size(), rec_.samples.size());
    const double mid = 540 * 0.025 / 1440;
    double worst = 0;
    for (std::size_t i = 20; i < rec_.samples.size(); ++i) {
        const double error = rec_.samples[i].scan.t - (at(step0[i]) + mid);
        worst = std::max(worst, std::abs(error));
        EXPECT_LE(rec_.samples[i - 1].scan.t, rec_.samples[i].scan.t);
    }
    EXPECT_LT(worst, 0.005);
    // 40 Hz: the median spacing (a loaded machine may make the emulator skip a turn).
    std::vector<double> spacing;
    for (std::size_t i = 21; i < rec_.samples.size(); ++i)
        spacing.push_back(rec_.samples[i].scan.t - rec_.samples[i - 1].scan.t);
    std::nth_element(spacing.begin(), spacing.begin() + spacing.size() / 2, spacing.end());
    EXPECT_NEAR(spacing[spacing.size() / 2], 0.025, 0.001);
    const auto st = dev.stats();
    EXPECT_EQ(st.scans, rec_.samples.size());
    EXPECT_EQ(st.rejected, 0u);
    EXPECT_EQ(st.bad_scans, 0u);
}

TEST_F(Scip2DeviceTest, ClusteredStepsAndAMountAreApplied) {
    UrgEmulator urg;
    auto config = configFor(urg.endpoint());
    config.start_step = 180;
    config.end_step = 900;
    config.cluster = 4;
    config.mount.upside_down = true;
    Scip2Device dev(io_, config, clock(), rec_.callbacks());
    ASSERT_FALSE(dev.start());
    ASSERT_TRUE(scansAtLeast(2, 3.0)) << rec_.all();
    const auto& s = rec_.samples.back().scan;
    ASSERT_EQ(s.range.size(), 181u);  // (900 - 180) / 4 + 1
    // Cluster middle 181.5 → (181.5 - 540) · 0.25° = -89.625°, mirrored.
    EXPECT_NEAR(s.first_bearing, 89.625 * kDeg, 1e-9);
    EXPECT_NEAR(s.bearing_step, -1.0 * kDeg, 1e-12);
    EXPECT_NEAR(s.range[1], UrgEmulator::rangeOfStep(184) * 1e-3, 1e-6);
}

TEST_F(Scip2DeviceTest, MeDeliversIntensities) {
    UrgEmulator urg;
    auto config = configFor(urg.endpoint());
    config.intensities = true;
    Scip2Device dev(io_, config, clock(), rec_.callbacks());
    ASSERT_FALSE(dev.start());
    ASSERT_TRUE(scansAtLeast(3, 3.0)) << rec_.all();
    EXPECT_NE(rec_.first(Scip2EventKind::Connected)->text.find(": ME steps 0..1080"),
              std::string::npos);
    const auto& d = rec_.samples.back();
    ASSERT_EQ(d.intensity.size(), 1081u);
    ASSERT_EQ(d.scan.range.size(), 1081u);
    EXPECT_FLOAT_EQ(d.intensity[0], 100.0f);
    EXPECT_FLOAT_EQ(d.intensity[500], static_cast<float>(UrgEmulator::intensityOfStep(500)));
    EXPECT_NEAR(d.scan.range[500], 1.5, 1e-6);
}

TEST_F(Scip2DeviceTest, AModelWithoutMeFailsTheHandshakeWithItsAnswer) {
    UrgEmulator::Options o;
    o.me_supported = false;
    UrgEmulator urg(UrgEmulator::Link::Pty, o);
    auto config = configFor(urg.endpoint());
    config.intensities = true;
    Scip2Device dev(io_, config, clock(), rec_.callbacks());
    ASSERT_FALSE(dev.start());
    ASSERT_TRUE(runUntil(
        io_, [&] { return rec_.count(Scip2EventKind::Reconnecting) >= 2; }, 3.0))
        << rec_.all();
    EXPECT_EQ(
        rec_.first(Scip2EventKind::Error)->text,
        "ME refused by the UTM-30LX: status 0E (undefined command (2)) on " + urg.slavePath());
    EXPECT_EQ(rec_.count(Scip2EventKind::Error), 1) << rec_.all();  // reported once
    EXPECT_EQ(rec_.count(Scip2EventKind::Connected), 0);
    EXPECT_TRUE(rec_.samples.empty());
}

TEST_F(Scip2DeviceTest, GarbageAndBadSumsAreCountedAndStreamingContinues) {
    UrgEmulator urg;
    Scip2Device dev(io_, configFor(urg.endpoint()), clock(), rec_.callbacks());
    ASSERT_FALSE(dev.start());
    ASSERT_TRUE(scansAtLeast(3, 3.0)) << rec_.all();
    // A reply whose status sum is wrong ("00" sums to 'P'), then line noise and a bad data sum.
    urg.inject("\n\nQT\n00Q\n\n");
    urg.inject("MD0000000101000\n99b\n0000\n");  // "0000" is too short for a sum+data check
    urg.inject("\n\n\x01\x02garbage\n\n");
    const auto before = rec_.samples.size();
    ASSERT_TRUE(runUntil(
        io_,
        [&] { return dev.stats().checksum_failures >= 1 && rec_.samples.size() >= before + 10; },
        3.0))
        << rec_.all();
    const auto st = dev.stats();
    EXPECT_GE(st.rejected, 2u);
    EXPECT_GE(st.checksum_failures, 1u);
    // The first is a Warning, the rest only counted; never an Error or a reconnect.
    EXPECT_EQ(rec_.count(Scip2EventKind::Warning), 1) << rec_.all();
    EXPECT_EQ(rec_.first(Scip2EventKind::Warning)->text.rfind("reply dropped on ", 0), 0u);
    EXPECT_EQ(rec_.count(Scip2EventKind::Error), 0) << rec_.all();
    EXPECT_EQ(st.opens, 1u);
    EXPECT_TRUE(dev.connected());
}

TEST_F(Scip2DeviceTest, AStallIsReportedOnceThenResumed) {
    UrgEmulator urg;
    Scip2Device dev(io_, configFor(urg.endpoint()), clock(), rec_.callbacks());
    ASSERT_FALSE(dev.start());
    ASSERT_TRUE(scansAtLeast(3, 3.0)) << rec_.all();
    urg.paused = true;
    const double paused_at = now();
    ASSERT_TRUE(runUntil(
        io_, [&] { return rec_.count(Scip2EventKind::Stalled) >= 1; }, 2.0))
        << rec_.all();
    const auto* stalled = rec_.first(Scip2EventKind::Stalled);
    EXPECT_GE(stalled->t - paused_at, 0.2 - 0.03);  // the last scan may be up to a turn older
    EXPECT_EQ(stalled->text.rfind("no scan from " + urg.slavePath() + " for 0.2", 0), 0u)
        << stalled->text;
    EXPECT_TRUE(dev.connected());  // the port stays open
    const auto scans = rec_.samples.size();
    urg.paused = false;
    ASSERT_TRUE(runUntil(
        io_,
        [&] { return rec_.count(Scip2EventKind::Resumed) == 1 && rec_.samples.size() > scans; },
        2.0))
        << rec_.all();
    EXPECT_EQ(rec_.count(Scip2EventKind::Stalled), 1);
    EXPECT_EQ(rec_.count(Scip2EventKind::Error), 0) << rec_.all();
    EXPECT_EQ(dev.stats().stalls, 1u);
    EXPECT_EQ(dev.stats().opens, 1u);
}

TEST_F(Scip2DeviceTest, ALongStallRestartsTheHandshake) {
    UrgEmulator urg;
    Scip2Device dev(io_, configFor(urg.endpoint()), clock(), rec_.callbacks());
    ASSERT_FALSE(dev.start());
    ASSERT_TRUE(scansAtLeast(3, 3.0)) << rec_.all();
    urg.paused = true;
    ASSERT_TRUE(runUntil(
        io_, [&] { return rec_.count(Scip2EventKind::Reconnecting) >= 1; }, 3.0))
        << rec_.all();
    const auto* error = rec_.first(Scip2EventKind::Error);
    ASSERT_NE(error, nullptr);
    EXPECT_NE(error->text.find("(4 x stall_timeout): restarting the handshake"), std::string::npos)
        << error->text;
    urg.paused = false;
    ASSERT_TRUE(runUntil(
        io_, [&] { return rec_.count(Scip2EventKind::Connected) == 2; }, 3.0))
        << rec_.all();
    EXPECT_EQ(urg.scan_commands, 2);
}

TEST_F(Scip2DeviceTest, AHardwareErrorStatusIsAnErrorAndTheHandshakeRestarts) {
    UrgEmulator urg;
    Scip2Device dev(io_, configFor(urg.endpoint()), clock(), rec_.callbacks());
    ASSERT_FALSE(dev.start());
    ASSERT_TRUE(scansAtLeast(3, 3.0)) << rec_.all();
    urg.hardware_error = true;
    ASSERT_TRUE(runUntil(
        io_, [&] { return rec_.count(Scip2EventKind::Connected) == 2; }, 3.0))
        << rec_.all();
    const auto* error = rec_.first(Scip2EventKind::Error);
    ASSERT_NE(error, nullptr);
    EXPECT_EQ(error->text, "UTM-30LX on " + urg.slavePath() +
                               " reported MD status 52 (hardware trouble (laser, motor "
                               "malfunction)): restarting the handshake");
    EXPECT_EQ(dev.stats().status_errors, 1u);
    EXPECT_EQ(urg.quits, 2);
    const auto before = rec_.samples.size();
    ASSERT_TRUE(scansAtLeast(before + 3, 3.0)) << rec_.all();
}

TEST_F(Scip2DeviceTest, AStreamLeftRunningIsFlushedBeforeTheHandshake) {
    UrgEmulator::Options o;
    o.stream_before_qt = true;
    UrgEmulator urg(UrgEmulator::Link::Pty, o);
    Scip2Device dev(io_, configFor(urg.endpoint()), clock(), rec_.callbacks());
    ASSERT_FALSE(dev.start());
    ASSERT_TRUE(scansAtLeast(3, 3.0)) << rec_.all();
    EXPECT_GE(urg.old_scans_sent, 1);
    for (const auto& s : rec_.samples)
        EXPECT_EQ(s.scan.range.size(), 1081u);  // never the old 0100..0200 stream's 51 values
    EXPECT_EQ(rec_.count(Scip2EventKind::Error), 0) << rec_.all();
    EXPECT_EQ(rec_.count(Scip2EventKind::Connected), 1);
    // The old stream's scans were decoded (sums fine) and discarded: more replies than the
    // 7 of the handshake plus the scans delivered.
    const auto st = dev.stats();
    EXPECT_GE(st.responses, st.scans + 8) << st.responses << " " << st.scans;
}

TEST_F(Scip2DeviceTest, ReconnectsWhenTheSymlinkPointsToANewDevice) {
    kestrel::testing::TempDir dir("scip2-io");
    const std::string link = dir.file("lidar");
    auto urg = std::make_unique<UrgEmulator>();
    std::filesystem::create_symlink(urg->slavePath(), link);
    Scip2Device dev(io_, configFor(link), clock(), rec_.callbacks());
    ASSERT_FALSE(dev.start());
    ASSERT_TRUE(scansAtLeast(3, 3.0)) << rec_.all();
    // The unplug: the device goes and udev removes its name (so the link never points at a
    // /dev/pts number that another test process running in parallel has been given meanwhile).
    std::filesystem::remove(link);
    urg->unplug();
    ASSERT_TRUE(runUntil(
        io_, [&] { return rec_.count(Scip2EventKind::Reconnecting) >= 2; }, 3.0))
        << rec_.all();
    const auto* error = rec_.first(Scip2EventKind::Error);
    ASSERT_NE(error, nullptr);
    EXPECT_EQ(error->text.rfind("read from " + link + " failed: ", 0), 0u) << error->text;
    EXPECT_FALSE(dev.connected());
    // Re-enumeration: a new device, the same name (atomically re-pointed, as udev does).
    auto replugged = std::make_unique<UrgEmulator>();
    std::filesystem::create_symlink(replugged->slavePath(), link + ".new");
    std::filesystem::rename(link + ".new", link);
    const std::size_t before = rec_.samples.size();
    ASSERT_TRUE(scansAtLeast(before + 3, 3.0)) << rec_.all();
    EXPECT_EQ(rec_.count(Scip2EventKind::Connected), 2);
    EXPECT_EQ(replugged->quits, 1);
    EXPECT_TRUE(dev.connected());
    EXPECT_GT(rec_.samples.back().scan.t, rec_.samples[before - 1].scan.t);
}

TEST_F(Scip2DeviceTest, AMissingPathGivesAPreciseErrorAndIsRetried) {
    kestrel::testing::TempDir dir("scip2-io");
    const std::string path = dir.file("no-such-tty");
    Scip2Device dev(io_, configFor(path), clock(), rec_.callbacks());
    ASSERT_FALSE(dev.start());
    ASSERT_TRUE(runUntil(
        io_, [&] { return rec_.count(Scip2EventKind::Reconnecting) >= 2; }, 2.0));
    EXPECT_EQ(rec_.first(Scip2EventKind::Error)->text,
              "cannot open " + path + ": No such file or directory");
    EXPECT_EQ(rec_.count(Scip2EventKind::Error), 1) << rec_.all();
    EXPECT_EQ(rec_.first(Scip2EventKind::Reconnecting)->text, "reopening " + path + " in 0.05 s");
    EXPECT_GE(dev.stats().failures, 2u);
    EXPECT_FALSE(dev.connected());
}

TEST_F(Scip2DeviceTest, ASilentSensorFailsTheHandshakeAtTheReplyTimeout) {
    UrgEmulator urg;
    urg.silent = true;
    auto config = configFor(urg.endpoint());
    config.reply_timeout = 0.2;
    Scip2Device dev(io_, config, clock(), rec_.callbacks());
    ASSERT_FALSE(dev.start());
    ASSERT_TRUE(runUntil(
        io_, [&] { return rec_.count(Scip2EventKind::Reconnecting) >= 1; }, 2.0));
    EXPECT_EQ(rec_.first(Scip2EventKind::Error)->text,
              "no reply to QT within 0.2 s on " + urg.slavePath());
}

TEST_F(Scip2DeviceTest, StreamsOverTcpAndReconnectsWhenTheConnectionCloses) {
    UrgEmulator urg(UrgEmulator::Link::Tcp);
    Scip2Device dev(io_, configFor(urg.endpoint()), clock(), rec_.callbacks());
    ASSERT_FALSE(dev.start());
    ASSERT_TRUE(scansAtLeast(3, 3.0)) << rec_.all();
    const auto* c = rec_.first(Scip2EventKind::Connected);
    ASSERT_NE(c, nullptr);
    EXPECT_EQ(c->device->endpoint, "tcp:127.0.0.1:" + std::to_string(urg.port()));
    EXPECT_EQ(rec_.samples.back().scan.range.size(), 1081u);
    urg.unplug();
    ASSERT_TRUE(runUntil(
        io_, [&] { return rec_.count(Scip2EventKind::Connected) == 2; }, 3.0))
        << rec_.all();
    EXPECT_EQ(rec_.first(Scip2EventKind::Error)->text,
              "read from " + urg.endpoint() + " failed: End of file");
    EXPECT_EQ(urg.connections, 2);
    const auto before = rec_.samples.size();
    ASSERT_TRUE(scansAtLeast(before + 3, 3.0)) << rec_.all();
}

TEST_F(Scip2DeviceTest, ARefusedTcpConnectionGivesAPreciseError) {
    // A port that was just free: bind, read it, close.
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    ASSERT_GE(fd, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
    socklen_t len = sizeof a;
    ASSERT_EQ(::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len), 0);
    ::close(fd);
    const std::string endpoint = "tcp:127.0.0.1:" + std::to_string(ntohs(a.sin_port));
    Scip2Device dev(io_, configFor(endpoint), clock(), rec_.callbacks());
    ASSERT_FALSE(dev.start());
    ASSERT_TRUE(runUntil(
        io_, [&] { return rec_.count(Scip2EventKind::Reconnecting) >= 2; }, 2.0));
    EXPECT_EQ(rec_.first(Scip2EventKind::Error)->text,
              "cannot connect to " + endpoint + ": Connection refused");
    EXPECT_EQ(rec_.count(Scip2EventKind::Error), 1) << rec_.all();
    EXPECT_FALSE(dev.connected());
}

TEST_F(Scip2DeviceTest, AStartStepOutsideAminAmaxIsAnError) {
    UrgEmulator urg;
    auto config = configFor(urg.endpoint());
    config.start_step = 1200;
    config.end_step = 1300;
    Scip2Device dev(io_, config, clock(), rec_.callbacks());
    ASSERT_FALSE(dev.start());
    ASSERT_TRUE(runUntil(
        io_, [&] { return rec_.count(Scip2EventKind::Reconnecting) >= 1; }, 3.0))
        << rec_.all();
    EXPECT_EQ(rec_.first(Scip2EventKind::Error)->text,
              "start step 1200 outside AMIN..AMAX 0..1080 of the UTM-30LX on " + urg.slavePath());
    EXPECT_EQ(urg.scan_commands, 0);  // never asked for
}

TEST_F(Scip2DeviceTest, StopSendsQtAndEndsAllWork) {
    UrgEmulator urg;
    Scip2Device dev(io_, configFor(urg.endpoint()), clock(), rec_.callbacks());
    ASSERT_FALSE(dev.start());
    ASSERT_TRUE(scansAtLeast(3, 3.0)) << rec_.all();
    EXPECT_EQ(urg.quits, 1);
    const auto t = Clock::now();
    dev.stop();
    EXPECT_LT(Clock::now() - t, std::chrono::milliseconds(100));
    io_.restart();
    const auto t_run = Clock::now();
    io_.run();  // nothing left: returns at once
    EXPECT_LT(Clock::now() - t_run, std::chrono::milliseconds(500));
    EXPECT_FALSE(dev.connected());
    const auto deadline = Clock::now() + std::chrono::seconds(2);
    while (urg.quits < 2 && Clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    EXPECT_EQ(urg.quits, 2);
}

TEST_F(Scip2DeviceTest, StopFromAnotherThreadEndsTheIoContextsWork) {
    UrgEmulator urg;
    Scip2Device dev(io_, configFor(urg.endpoint()), clock(), rec_.callbacks());
    ASSERT_FALSE(dev.start());
    std::thread runner([this] { io_.run(); });
    // connected() and stats() are the thread-safe views; rec_ is read only after the join.
    const auto end =
        Clock::now() + std::chrono::duration_cast<Clock::duration>(
                           std::chrono::duration<double>(3.0 * kestrel::testing::timeScale()));
    while (dev.stats().scans < 5 && Clock::now() < end)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    EXPECT_TRUE(dev.connected());
    dev.stop();
    runner.join();  // returns only once no timer, read or write is left
    EXPECT_FALSE(dev.connected());
    EXPECT_GE(rec_.samples.size(), 5u);
    EXPECT_EQ(rec_.count(Scip2EventKind::Connected), 1);
}

TEST_F(Scip2DeviceTest, RefusesABadConfiguration) {
    auto c = configFor("/dev/ttyACM0");
    EXPECT_FALSE(validate(c));
    c.cluster = 100;
    EXPECT_EQ(validate(c), "cluster count 100 outside 0..99");
    c = configFor("tcp:10.0.0.1:70000");
    EXPECT_EQ(validate(c),
              "bad port '70000' in 'tcp:10.0.0.1:70000': a number in 1..65535 expected");
    c = configFor("/dev/ttyACM0");
    c.start_step = 500;
    c.end_step = 100;
    EXPECT_EQ(validate(c), "end step 100 before start step 500");
    c = configFor("/dev/ttyACM0");
    c.stall_timeout = 0;
    EXPECT_EQ(validate(c), "stall_timeout must be > 0 s");
    Scip2Device bad(io_, configFor(""), clock(), rec_.callbacks());
    EXPECT_EQ(bad.start(), "empty endpoint: give a serial path or tcp:HOST[:PORT]");
    Scip2Device no_clock(io_, configFor("/dev/null"), nullptr, rec_.callbacks());
    EXPECT_EQ(no_clock.start(), "no clock given");
    io_.restart();
    io_.run_for(std::chrono::milliseconds(10));
    EXPECT_TRUE(rec_.events.empty());
}

TEST(Scip2Endpoint, ParsesSerialPathsAndTcpAddresses) {
    auto serial = parseEndpoint("/dev/ttyACM0");
    ASSERT_TRUE(serial);
    EXPECT_EQ(serial->kind, Endpoint::Kind::Serial);
    EXPECT_EQ(describe(*serial), "/dev/ttyACM0");
    auto tcp = parseEndpoint("tcp:192.168.0.10");
    ASSERT_TRUE(tcp);
    EXPECT_EQ(tcp->kind, Endpoint::Kind::Tcp);
    EXPECT_EQ(tcp->host, "192.168.0.10");
    EXPECT_EQ(tcp->port, 10940u);
    EXPECT_EQ(describe(*tcp), "tcp:192.168.0.10:10940");
    auto port = parseEndpoint("tcp:lidar.local:20000");
    ASSERT_TRUE(port);
    EXPECT_EQ(port->host, "lidar.local");
    EXPECT_EQ(port->port, 20000u);
    auto v6 = parseEndpoint("tcp:[::1]:10941");
    ASSERT_TRUE(v6);
    EXPECT_EQ(v6->host, "::1");
    EXPECT_EQ(describe(*v6), "tcp:[::1]:10941");
    EXPECT_EQ(parseEndpoint("").error(), "empty endpoint: give a serial path or tcp:HOST[:PORT]");
    EXPECT_EQ(parseEndpoint("tcp:").error(), "no host in 'tcp:'");
    EXPECT_EQ(parseEndpoint("tcp::10940").error(), "no host in 'tcp::10940'");
    EXPECT_EQ(parseEndpoint("tcp:h:").error(),
              "bad port '' in 'tcp:h:': a number in 1..65535 expected");
    EXPECT_EQ(parseEndpoint("tcp:h:0").error(),
              "bad port '0' in 'tcp:h:0': a number in 1..65535 expected");
    EXPECT_EQ(parseEndpoint("tcp:h:x1").error(),
              "bad port 'x1' in 'tcp:h:x1': a number in 1..65535 expected");
}

}  // namespace
}  // namespace kestrel::drivers::scip2

namespace kestrel::drivers::scip2 {
namespace {

// The raw-bytes tap (on_raw): the received chunks, concatenated, are exactly what the emulated
// UTM-30LX sent (the prefix read before stop()) — handshake replies and scans —, and the sent
// chunks exactly the command lines it read: the handshake's, then the QT of stop().
TEST_F(Scip2DeviceTest, TheRawTapSeesExactlyTheBytesOnTheWireHandshakeAndQtIncluded) {
    UrgEmulator urg;
    std::vector<std::uint8_t> rx, tx;
    double last_t = -1;
    bool ordered = true;
    auto callbacks = rec_.callbacks();
    callbacks.on_raw = [&](sensors::RawDirection dir, std::span<const std::uint8_t> bytes,
                           double t) {
        auto& to = dir == sensors::RawDirection::Rx ? rx : tx;
        to.insert(to.end(), bytes.begin(), bytes.end());
        ordered = ordered && t >= last_t;
        last_t = t;
    };
    Scip2Device dev(io_, configFor(urg.endpoint()), clock(), std::move(callbacks));
    ASSERT_FALSE(dev.start());
    ASSERT_TRUE(scansAtLeast(5, 3.0)) << rec_.all();
    dev.stop();
    io_.restart();
    io_.poll();
    EXPECT_TRUE(ordered);
    const auto end = Clock::now() + std::chrono::seconds(2);
    while (urg.wireRead().size() < tx.size() && Clock::now() < end)
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    // Everything the driver wrote reached the emulator (its QT at stop too).
    EXPECT_EQ(urg.wireRead(), tx);
    // The emulator logs a write after it returns: join its thread before reading the log.
    urg.unplug();
    const auto sent = urg.wireWritten();
    ASSERT_GE(sent.size(), rx.size());
    ASSERT_GT(rx.size(), 5u * 3000);  // five 1081-step MD scans at least
    EXPECT_TRUE(std::equal(rx.begin(), rx.end(), sent.begin()));
    EXPECT_EQ(dev.stats().bytes_read, rx.size());
    const std::string commands(tx.begin(), tx.end());
    EXPECT_TRUE(commands.starts_with("QT\nSCIP2.0\nVV\nPP\nII\nBM\nMD0000108001000\n")) << commands;
    EXPECT_TRUE(commands.ends_with("MD0000108001000\nQT\n")) << commands;
}

}  // namespace
}  // namespace kestrel::drivers::scip2
