// Srf02SerialDevice against Srf02Emulator on a pseudo-terminal: scripted ranges with arrival
// stamps, a 0 reply (no lock), garbage between requests, a silent sonar's stall and resume, an
// unplug, reconnection through a re-pointed symlink (what a udev name does), a missing path,
// stop() during a pending request and from another thread. Every wait is bounded (runUntil),
// scaled by KESTREL_TEST_TIME_SCALE for sanitizer builds; nothing uses the network.
#include "kestrel/drivers/srf02/serial_device.h"

#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <memory>
#include <span>
#include <thread>
#include <vector>

#include <boost/asio/io_context.hpp>

#include "asio_run_until.h"
#include "driver_recorder.h"
#include "srf02_emulator.h"
#include "temp_dir.h"

namespace kestrel::drivers::srf02 {
namespace {

using testing::Srf02Emulator;
using Clock = std::chrono::steady_clock;
using kestrel::testing::runUntil;
using kestrel::testing::timeScale;

using Recorder = kestrel::testing::DriverRecorder<sensors::SonarSample, Srf02Event, Srf02Callbacks>;

class Srf02SerialDeviceTest : public ::testing::Test {
  protected:
    double now() const { return std::chrono::duration<double>(Clock::now() - t0_).count(); }
    std::function<double()> clock() {
        return [this] { return now(); };
    }
    Srf02SerialConfig configFor(const std::string& path) {
        Srf02SerialConfig c;
        c.path = path;
        c.period = 0.02;        // the emulator answers in 5 ms, not the real ~66 ms
        c.reply_timeout = 0.1;  // ample for a 5 ms answer, even on a loaded machine
        c.stall_after = 3;
        c.reconnect_period = 0.05;
        return c;
    }

    boost::asio::io_context io_;
    Recorder rec_;
    Clock::time_point t0_ = Clock::now();
};

TEST_F(Srf02SerialDeviceTest, ScriptedRangesArriveInOrderWithNonDecreasingStamps) {
    // 150 cm, 2.3 m, 42 cm, 7 m (beyond the 6 m limit: no lock), 17 cm.
    Srf02Emulator sonar({150, 230, 42, 700, 17});
    Srf02SerialDevice dev(io_, configFor(sonar.slavePath()), clock(), rec_.callbacks());
    ASSERT_FALSE(dev.start());
    ASSERT_TRUE(runUntil(
        io_, [&] { return rec_.samples.size() >= 10; }, 3.0))
        << rec_.all();
    EXPECT_TRUE(dev.connected());
    const auto* connected = rec_.first(Srf02EventKind::Connected);
    ASSERT_NE(connected, nullptr);
    EXPECT_EQ(connected->text,
              sonar.slavePath() + " open at 9600 8N2, polling address 0x00 every 0.02 s");
    EXPECT_EQ(rec_.count(Srf02EventKind::Error), 0) << rec_.all();
    const double expected[] = {1.50, 2.30, 0.42, NAN, 0.17};
    for (std::size_t i = 0; i < rec_.samples.size(); ++i) {
        const auto& s = rec_.samples[i];
        const double e = expected[i % 5];
        if (std::isnan(e)) {
            EXPECT_TRUE(std::isnan(s.range)) << i;
        } else {
            EXPECT_NEAR(s.range, e, 1e-9) << i;
        }
        EXPECT_GE(s.t, connected->t);
        EXPECT_LE(s.t, now());
        if (i > 0) {
            EXPECT_GE(s.t, rec_.samples[i - 1].t);
        }
    }
    // One request every 20 ms: 10 samples span 9 periods of requests, give or take the jitter
    // of the emulator's answer (a loaded machine delays one reply more than another).
    EXPECT_GT(rec_.samples.back().t - rec_.samples.front().t, 9 * 0.02 - 0.05);
    const auto st = dev.stats();
    EXPECT_EQ(st.opens, 1u);
    EXPECT_GE(st.samples, 10u);
    EXPECT_EQ(st.samples, st.replies);
    EXPECT_GE(st.no_lock, 1u);
    EXPECT_EQ(st.missed, 0u);
    EXPECT_EQ(st.garbage, 0u);
    EXPECT_EQ(st.bytes_read, 2 * st.replies);
}

TEST_F(Srf02SerialDeviceTest, TheLineIsSetTo9600Baud8DataBitsNoParity2StopBitsNoFlowControl) {
    Srf02Emulator sonar({100});
    Srf02SerialDevice dev(io_, configFor(sonar.slavePath()), clock(), rec_.callbacks());
    ASSERT_FALSE(dev.start());
    ASSERT_TRUE(runUntil(
        io_, [&] { return !rec_.samples.empty(); }, 3.0))
        << rec_.all();
    // The settings belong to the tty, so a second descriptor on the slave reads them.
    const int fd = ::open(sonar.slavePath().c_str(), O_RDONLY | O_NOCTTY | O_NONBLOCK);
    ASSERT_GE(fd, 0);
    termios tio{};
    ASSERT_EQ(::tcgetattr(fd, &tio), 0);
    ::close(fd);
    EXPECT_EQ(::cfgetispeed(&tio), static_cast<speed_t>(B9600));
    EXPECT_EQ(::cfgetospeed(&tio), static_cast<speed_t>(B9600));
    EXPECT_EQ(tio.c_cflag & CSIZE, static_cast<tcflag_t>(CS8));
    EXPECT_EQ(tio.c_cflag & PARENB, 0u);
    EXPECT_NE(tio.c_cflag & CSTOPB, 0u);
    EXPECT_EQ(tio.c_cflag & CRTSCTS, 0u);
    EXPECT_EQ(tio.c_iflag & (IXON | IXOFF), 0u);
}

TEST_F(Srf02SerialDeviceTest, AZeroReplyIsNoLockAndTheAddressIsUsed) {
    Srf02Emulator sonar({0}, 0x07);
    auto config = configFor(sonar.slavePath());
    config.address = 0x07;
    Srf02SerialDevice dev(io_, config, clock(), rec_.callbacks());
    ASSERT_FALSE(dev.start());
    ASSERT_TRUE(runUntil(
        io_, [&] { return rec_.samples.size() >= 3; }, 3.0))
        << rec_.all();
    for (const auto& s : rec_.samples)
        EXPECT_TRUE(std::isnan(s.range));
    EXPECT_EQ(dev.stats().no_lock, dev.stats().samples);
    EXPECT_GE(sonar.commands, 3);
    EXPECT_EQ(rec_.count(Srf02EventKind::Stalled), 0);
}

TEST_F(Srf02SerialDeviceTest, BytesWithoutAPendingRequestAreDiscardedAndCounted) {
    Srf02Emulator sonar({123});
    auto config = configFor(sonar.slavePath());
    config.period = 0.5;  // a long quiet time after each reply
    Srf02SerialDevice dev(io_, config, clock(), rec_.callbacks());
    ASSERT_FALSE(dev.start());
    ASSERT_TRUE(runUntil(
        io_, [&] { return rec_.samples.size() >= 1; }, 3.0))
        << rec_.all();
    sonar.inject({0x01, 0x02, 0x03});
    ASSERT_TRUE(runUntil(
        io_, [&] { return dev.stats().garbage >= 3; }, 0.3))
        << rec_.all();
    EXPECT_EQ(rec_.samples.size(), 1u);
    ASSERT_TRUE(runUntil(
        io_, [&] { return rec_.samples.size() >= 2; }, 2.0))
        << rec_.all();
    EXPECT_NEAR(rec_.samples[1].range, 1.23, 1e-9);
    EXPECT_EQ(dev.stats().garbage, 3u);
}

TEST_F(Srf02SerialDeviceTest, ASilentSonarStallsWithinItsBoundAndResumes) {
    Srf02Emulator sonar({100});
    sonar.answer = false;
    Srf02SerialDevice dev(io_, configFor(sonar.slavePath()), clock(), rec_.callbacks());
    ASSERT_FALSE(dev.start());
    ASSERT_TRUE(runUntil(
        io_, [&] { return rec_.count(Srf02EventKind::Stalled) >= 1; }, 2.0))
        << rec_.all();
    const double connected = rec_.first(Srf02EventKind::Connected)->t;
    const auto* stalled = rec_.first(Srf02EventKind::Stalled);
    // 3 requests of a 0.1 s timeout each, back to back (the timeout exceeds the period).
    EXPECT_GE(stalled->t - connected, 3 * 0.1 - 0.001);
    EXPECT_LT(stalled->t - connected, 3 * 0.1 + 0.1 * timeScale());
    EXPECT_EQ(stalled->text, "no reply from the SRF02 at address 0x00 on " + sonar.slavePath() +
                                 " to 3 requests in a row (timeout 0.1 s each)");
    // Once, not at every further miss; the port stays open.
    runUntil(
        io_, [] { return false; }, 0.25);
    EXPECT_EQ(rec_.count(Srf02EventKind::Stalled), 1);
    EXPECT_GE(dev.stats().missed, 4u);
    EXPECT_TRUE(rec_.samples.empty());
    EXPECT_TRUE(dev.connected());
    sonar.answer = true;
    ASSERT_TRUE(runUntil(
        io_, [&] { return rec_.count(Srf02EventKind::Resumed) == 1 && !rec_.samples.empty(); },
        2.0))
        << rec_.all();
    EXPECT_NEAR(rec_.samples.front().range, 1.0, 1e-9);
    EXPECT_EQ(rec_.count(Srf02EventKind::Reconnecting), 0);
    EXPECT_EQ(dev.stats().stalls, 1u);
}

TEST_F(Srf02SerialDeviceTest, AnUnplugIsReportedAndRetriedWithoutHanging) {
    auto sonar = std::make_unique<Srf02Emulator>(std::vector<std::uint16_t>{80});
    // Through a link, as udev names a device: removed at the unplug, so the retries never open
    // the bare /dev/pts number, which a test process running in parallel may be given next.
    kestrel::testing::TempDir dir("srf02-io");
    const std::string path = dir.file("sonar");
    std::filesystem::create_symlink(sonar->slavePath(), path);
    Srf02SerialDevice dev(io_, configFor(path), clock(), rec_.callbacks());
    ASSERT_FALSE(dev.start());
    ASSERT_TRUE(runUntil(
        io_, [&] { return rec_.samples.size() >= 3; }, 3.0))
        << rec_.all();
    std::filesystem::remove(path);
    sonar->unplug();
    ASSERT_TRUE(runUntil(
        io_, [&] { return rec_.count(Srf02EventKind::Reconnecting) >= 3; }, 3.0))
        << rec_.all();
    const auto* error = rec_.first(Srf02EventKind::Error);
    ASSERT_NE(error, nullptr);
    EXPECT_EQ(error->text.rfind("read from " + path + " failed: ", 0), 0u) << error->text;
    EXPECT_FALSE(dev.connected());
    EXPECT_GE(dev.stats().failures, 3u) << rec_.all();
    const auto t = Clock::now();
    dev.stop();
    runUntil(
        io_, [] { return false; }, 0.05);
    EXPECT_LT(Clock::now() - t, std::chrono::seconds(1));
}

TEST_F(Srf02SerialDeviceTest, ReconnectsWhenTheSymlinkPointsToANewDevice) {
    kestrel::testing::TempDir dir("srf02-io");
    const std::string link = dir.file("sonar");
    auto sonar = std::make_unique<Srf02Emulator>(std::vector<std::uint16_t>{100});
    std::filesystem::create_symlink(sonar->slavePath(), link);
    Srf02SerialDevice dev(io_, configFor(link), clock(), rec_.callbacks());
    ASSERT_FALSE(dev.start());
    ASSERT_TRUE(runUntil(
        io_, [&] { return rec_.samples.size() >= 3; }, 3.0))
        << rec_.all();
    // The unplug: the device goes and udev removes its name (so the link never points at a
    // /dev/pts number that another test process running in parallel has been given meanwhile).
    std::filesystem::remove(link);
    sonar->unplug();
    ASSERT_TRUE(runUntil(
        io_, [&] { return rec_.count(Srf02EventKind::Reconnecting) >= 2; }, 3.0));
    // Re-enumeration: a new device, the same name (atomically re-pointed, as udev does).
    auto replugged = std::make_unique<Srf02Emulator>(std::vector<std::uint16_t>{250});
    std::filesystem::create_symlink(replugged->slavePath(), link + ".new");
    std::filesystem::rename(link + ".new", link);
    const std::size_t before = rec_.samples.size();
    ASSERT_TRUE(runUntil(
        io_, [&] { return rec_.samples.size() >= before + 3; }, 3.0))
        << rec_.all();
    EXPECT_EQ(rec_.count(Srf02EventKind::Connected), 2);
    EXPECT_NEAR(rec_.samples.back().range, 2.5, 1e-9);
    EXPECT_GE(replugged->replies, 3);
    EXPECT_TRUE(dev.connected());
    EXPECT_GT(rec_.samples.back().t, rec_.samples[before - 1].t);
}

TEST_F(Srf02SerialDeviceTest, AMissingPathGivesAPreciseErrorAndIsRetried) {
    kestrel::testing::TempDir dir("srf02-io");
    const std::string path = dir.file("no-such-tty");
    Srf02SerialDevice dev(io_, configFor(path), clock(), rec_.callbacks());
    ASSERT_FALSE(dev.start());
    ASSERT_TRUE(runUntil(
        io_, [&] { return rec_.count(Srf02EventKind::Reconnecting) >= 2; }, 2.0));
    EXPECT_EQ(rec_.first(Srf02EventKind::Error)->text,
              "cannot open " + path + ": No such file or directory");
    EXPECT_EQ(rec_.count(Srf02EventKind::Error), 1) << rec_.all();
    EXPECT_GE(dev.stats().failures, 2u);
    EXPECT_EQ(rec_.first(Srf02EventKind::Reconnecting)->text, "reopening " + path + " in 0.05 s");
    EXPECT_FALSE(dev.connected());
}

TEST_F(Srf02SerialDeviceTest, StopDuringAPendingRequestReturnsPromptlyAndEndsAllWork) {
    Srf02Emulator sonar({100});
    sonar.answer = false;
    auto config = configFor(sonar.slavePath());
    config.reply_timeout = 5.0;  // a request that would wait long
    Srf02SerialDevice dev(io_, config, clock(), rec_.callbacks());
    ASSERT_FALSE(dev.start());
    ASSERT_TRUE(runUntil(
        io_, [&] { return sonar.commands >= 1; }, 1.0));
    EXPECT_EQ(dev.stats().requests, 1u);
    const auto t = Clock::now();
    dev.stop();
    EXPECT_LT(Clock::now() - t, std::chrono::milliseconds(100));
    // No work is left: run() returns by itself, at once.
    io_.restart();
    const auto t_run = Clock::now();
    io_.run();
    EXPECT_LT(Clock::now() - t_run, std::chrono::milliseconds(500));
    EXPECT_EQ(rec_.events.size(), 1u) << rec_.all();  // Connected only
    EXPECT_EQ(dev.stats().missed, 0u);
}

TEST_F(Srf02SerialDeviceTest, StopFromAnotherThreadEndsTheIoContextsWork) {
    Srf02Emulator sonar({90});
    Srf02SerialDevice dev(io_, configFor(sonar.slavePath()), clock(), rec_.callbacks());
    ASSERT_FALSE(dev.start());
    std::thread runner([this] { io_.run(); });
    // connected() and stats() are the thread-safe views; rec_ is read only after the join.
    const auto end = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                        std::chrono::duration<double>(3.0 * timeScale()));
    while (dev.stats().samples < 5 && Clock::now() < end)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    EXPECT_TRUE(dev.connected());
    dev.stop();
    runner.join();  // returns only once no timer, read or write is left
    EXPECT_FALSE(dev.connected());
    EXPECT_GE(rec_.samples.size(), 5u);
    EXPECT_EQ(rec_.count(Srf02EventKind::Connected), 1);
}

TEST_F(Srf02SerialDeviceTest, RefusesABadConfiguration) {
    auto c = configFor("/dev/null");
    c.address = 0x10;
    Srf02SerialDevice bad(io_, c, clock(), rec_.callbacks());
    EXPECT_EQ(bad.start(), "address 0x10 above 0x0F");
    EXPECT_EQ(validate(configFor("")), "no serial port path given");
    c = configFor("/dev/ttyUSB0");
    c.reply_timeout = 0;
    EXPECT_EQ(validate(c), "reply_timeout must be > 0 s");
    c = configFor("/dev/ttyUSB0");
    c.stall_after = 0;
    EXPECT_EQ(validate(c), "stall_after must be >= 1");
    Srf02SerialConfig defaults;
    defaults.path = "/dev/ttyUSB0";
    EXPECT_FALSE(validate(defaults));
    Srf02SerialDevice no_clock(io_, configFor("/dev/null"), nullptr, rec_.callbacks());
    EXPECT_EQ(no_clock.start(), "no clock given");
    io_.restart();
    io_.run_for(std::chrono::milliseconds(10));
    EXPECT_TRUE(rec_.events.empty());
}

// The raw-bytes tap (on_raw): the received chunks, concatenated, are exactly the replies the
// emulated SRF02 sent (the prefix read before stop()), the sent chunks exactly the ranging
// commands it read, and every sample's stamp is the stamp of a received chunk.
TEST_F(Srf02SerialDeviceTest, TheRawTapSeesExactlyTheBytesOnTheWireWithTheSamplesStamps) {
    Srf02Emulator sonar({150, 230, 42});
    std::vector<std::uint8_t> rx, tx;
    std::vector<double> rx_t;
    auto callbacks = rec_.callbacks();
    callbacks.on_raw = [&](sensors::RawDirection dir, std::span<const std::uint8_t> bytes,
                           double t) {
        auto& to = dir == sensors::RawDirection::Rx ? rx : tx;
        to.insert(to.end(), bytes.begin(), bytes.end());
        if (dir == sensors::RawDirection::Rx) rx_t.push_back(t);
    };
    Srf02SerialDevice dev(io_, configFor(sonar.slavePath()), clock(), std::move(callbacks));
    ASSERT_FALSE(dev.start());
    ASSERT_TRUE(runUntil(
        io_, [&] { return rec_.samples.size() >= 6; }, 3.0))
        << rec_.all();
    dev.stop();
    io_.restart();
    io_.poll();
    ASSERT_GE(rx.size(), 12u);
    const auto end = Clock::now() + std::chrono::seconds(2);
    while (sonar.wireRead().size() < tx.size() && Clock::now() < end)
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    // Everything the driver wrote reached the emulator (its QT at stop too).
    EXPECT_EQ(sonar.wireRead(), tx);
    // The emulator logs a write after it returns: join its thread before reading the log.
    sonar.unplug();
    const auto sent = sonar.wireWritten();
    ASSERT_GE(sent.size(), rx.size());
    EXPECT_TRUE(std::equal(rx.begin(), rx.end(), sent.begin()));
    // [address 0x00, 0x54] per request.
    ASSERT_EQ(tx.size() % 2, 0u);
    for (std::size_t i = 0; i < tx.size(); i += 2) {
        EXPECT_EQ(tx[i], 0x00) << i;
        EXPECT_EQ(tx[i + 1], 0x54) << i;
    }
    for (const auto& s : rec_.samples) {
        EXPECT_NE(std::find(rx_t.begin(), rx_t.end(), s.t), rx_t.end()) << s.t;
    }
}

}  // namespace
}  // namespace kestrel::drivers::srf02
