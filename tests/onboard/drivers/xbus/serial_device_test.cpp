// XbusSerialDevice against MtiEmulator on a pseudo-terminal: configuration and samples, damage
// in the stream, an Error reply, stall, unplug, reconnection through a re-pointed symlink (what a
// udev name does), a missing path, stop() during configuration. Every wait is bounded
// (runUntil), scaled by KESTREL_TEST_TIME_SCALE for sanitizer builds; nothing uses the network.
#include "kestrel/drivers/xbus/serial_device.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <span>
#include <thread>
#include <vector>

#include <boost/asio/io_context.hpp>

#include "asio_run_until.h"
#include "driver_recorder.h"
#include "kestrel/drivers/xbus/encoder.h"
#include "mti_emulator.h"
#include "temp_dir.h"

namespace kestrel::drivers::xbus {
namespace {

using testing::MtiEmulator;
using Clock = std::chrono::steady_clock;
using kestrel::testing::runUntil;
using kestrel::testing::timeScale;

using Recorder = kestrel::testing::DriverRecorder<sensors::ImuSample, XbusEvent, XbusCallbacks>;

class XbusSerialDeviceTest : public ::testing::Test {
  protected:
    double now() const { return std::chrono::duration<double>(Clock::now() - t0_).count(); }
    std::function<double()> clock() {
        return [this] { return now(); };
    }
    XbusSerialConfig configFor(const std::string& path, unsigned baud = 115200) {
        XbusSerialConfig c;
        c.path = path;
        c.baud = baud;
        c.sequencer.step_timeout = 0.1;
        c.sequencer.max_tries = 3;
        c.stall_timeout = 0.2;
        c.reconnect_period = 0.05;
        return c;
    }

    boost::asio::io_context io_;
    Recorder rec_;
    Clock::time_point t0_ = Clock::now();
};

TEST_F(XbusSerialDeviceTest, ConfiguresThenDeliversSamplesWithCorrectValuesAndIncreasingStamps) {
    MtiEmulator mti;
    XbusSerialDevice dev(io_, configFor(mti.slavePath(), 921600), clock(), rec_.callbacks());
    ASSERT_FALSE(dev.start());
    ASSERT_TRUE(runUntil(
        io_, [&] { return rec_.samples.size() >= 20; }, 3.0))
        << rec_.all();
    EXPECT_TRUE(dev.connected());
    const auto* connected = rec_.first(XbusEventKind::Connected);
    ASSERT_NE(connected, nullptr);
    ASSERT_TRUE(connected->device);
    EXPECT_EQ(connected->device->device_id, testing::kDeviceId);
    EXPECT_EQ(connected->device->product_code, "MTi-G-710-2A8G4");
    EXPECT_EQ(connected->text, "MTi-G-710-2A8G4 id 0x037003F2 firmware 1.8.2");
    EXPECT_EQ(rec_.count(XbusEventKind::Error), 0) << rec_.all();
    EXPECT_EQ(mti.measurement_entries, 1);

    constexpr double kDeg = M_PI / 180;
    std::size_t rising = 0;
    for (std::size_t i = 0; i < rec_.samples.size(); ++i) {
        const auto& s = rec_.samples[i];
        EXPECT_NEAR(s.roll, testing::kRollDeg * kDeg, 1e-6);
        EXPECT_NEAR(s.pitch, testing::kPitchDeg * kDeg, 1e-6);
        EXPECT_NEAR(s.yaw, testing::kYawDeg * kDeg, 1e-6);
        EXPECT_DOUBLE_EQ(s.ax, testing::kAcc[0]);
        EXPECT_DOUBLE_EQ(s.ay, testing::kAcc[1]);
        EXPECT_DOUBLE_EQ(s.az, testing::kAcc[2]);
        EXPECT_DOUBLE_EQ(s.gx, testing::kGyro[0]);
        EXPECT_DOUBLE_EQ(s.gy, testing::kGyro[1]);
        EXPECT_DOUBLE_EQ(s.gz, testing::kGyro[2]);
        EXPECT_GE(s.t, connected->t);
        EXPECT_LE(s.t, now());
        // Frames that arrive in one read share its stamp (serial_device.h): never decreasing.
        if (i > 0) {
            EXPECT_GE(s.t, rec_.samples[i - 1].t);
            rising += s.t > rec_.samples[i - 1].t;
        }
    }
    EXPECT_GE(rising, rec_.samples.size() / 2);
    // 100 Hz from the emulator: 20 samples span about 0.19 s of arrival stamps.
    const double span = rec_.samples.back().t - rec_.samples.front().t;
    EXPECT_GT(span, 0.1);
    const auto st = dev.stats();
    EXPECT_EQ(st.opens, 1u);
    EXPECT_GE(st.samples, 20u);
    EXPECT_EQ(st.checksum_failures, 0u);
    EXPECT_EQ(st.skipped_bytes, 0u);
}

TEST_F(XbusSerialDeviceTest, GarbageAndABadChecksumAreSkippedAndCountedWhileSamplesContinue) {
    MtiEmulator mti;
    XbusSerialDevice dev(io_, configFor(mti.slavePath()), clock(), rec_.callbacks());
    ASSERT_FALSE(dev.start());
    ASSERT_TRUE(runUntil(
        io_, [&] { return rec_.samples.size() >= 5; }, 3.0))
        << rec_.all();
    auto corrupt = encode(mid::kMtData2, std::vector<std::uint8_t>{0x10, 0x20, 2, 0, 9});
    corrupt.back() ^= 0x5A;
    std::vector<std::uint8_t> damage = {0x00, 0x13, 0x37, 0x55, 0xAA};
    damage.insert(damage.end(), corrupt.begin(), corrupt.end());
    mti.inject(damage);
    const std::size_t before = rec_.samples.size();
    ASSERT_TRUE(runUntil(
        io_, [&] { return rec_.samples.size() >= before + 10; }, 3.0))
        << rec_.all();
    const auto st = dev.stats();
    EXPECT_EQ(st.checksum_failures, 1u);
    EXPECT_GE(st.skipped_bytes, 5u);
    EXPECT_EQ(st.bad_mtdata2, 0u);
    EXPECT_EQ(rec_.count(XbusEventKind::Error), 0) << rec_.all();
    EXPECT_EQ(rec_.count(XbusEventKind::Stalled), 0);
    // Said once (a damaged line at 100 Hz would flood the log), then only counted.
    ASSERT_EQ(rec_.count(XbusEventKind::Warning), 1) << rec_.all();
    EXPECT_NE(rec_.first(XbusEventKind::Warning)->text.find("frame dropped on " + mti.slavePath()),
              std::string::npos);
    mti.inject(corrupt);
    ASSERT_TRUE(runUntil(
        io_, [&] { return dev.stats().checksum_failures == 2u; }, 3.0));
    EXPECT_EQ(rec_.count(XbusEventKind::Warning), 1) << rec_.all();
}

TEST_F(XbusSerialDeviceTest, AStallWithBytesButNoFramesSaysSo) {
    MtiEmulator mti;
    XbusSerialDevice dev(io_, configFor(mti.slavePath()), clock(), rec_.callbacks());
    ASSERT_FALSE(dev.start());
    ASSERT_TRUE(runUntil(
        io_, [&] { return rec_.samples.size() >= 5; }, 3.0))
        << rec_.all();
    // What a wrong baud rate looks like: bytes, never a frame.
    mti.streaming = false;
    mti.inject(std::vector<std::uint8_t>(40, 0x33));
    ASSERT_TRUE(runUntil(
        io_, [&] { return rec_.count(XbusEventKind::Stalled) == 1; }, 2.0));
    EXPECT_NE(rec_.first(XbusEventKind::Stalled)->text.find("bytes arrived (a wrong baud rate"),
              std::string::npos)
        << rec_.all();
}

TEST_F(XbusSerialDeviceTest, AnErrorReplyToSetOutputConfigurationGivesThePreciseFailure) {
    MtiEmulator mti;
    mti.error_on_set_output = 33;  // InvalidParameter
    XbusSerialDevice dev(io_, configFor(mti.slavePath()), clock(), rec_.callbacks());
    ASSERT_FALSE(dev.start());
    ASSERT_TRUE(runUntil(
        io_, [&] { return rec_.count(XbusEventKind::Reconnecting) >= 1; }, 3.0));
    const auto* error = rec_.first(XbusEventKind::Error);
    ASSERT_NE(error, nullptr);
    EXPECT_EQ(error->text,
              "SetOutputConfiguration refused: InvalidParameter on " + mti.slavePath());
    EXPECT_EQ(rec_.count(XbusEventKind::Connected), 0);
    EXPECT_TRUE(rec_.samples.empty());
    EXPECT_FALSE(dev.connected());
    // The retry runs the configuration again; once the device accepts, it connects.
    mti.error_on_set_output = -1;
    ASSERT_TRUE(runUntil(
        io_, [&] { return !rec_.samples.empty(); }, 3.0))
        << rec_.all();
    EXPECT_GE(dev.stats().opens, 2u);
}

TEST_F(XbusSerialDeviceTest, ASilentDeviceFailsWithTheStepTriesAndBaud) {
    MtiEmulator mti;
    mti.answer = false;
    XbusSerialDevice dev(io_, configFor(mti.slavePath(), 460800), clock(), rec_.callbacks());
    ASSERT_FALSE(dev.start());
    const double t_start = now();
    ASSERT_TRUE(runUntil(
        io_, [&] { return rec_.count(XbusEventKind::Error) >= 1; }, 3.0));
    EXPECT_EQ(rec_.first(XbusEventKind::Error)->text,
              "no answer to GoToConfig after 3 tries at 460800 baud on " + mti.slavePath());
    // 3 tries of 0.1 s each, plus at most a few ticks.
    EXPECT_GE(rec_.first(XbusEventKind::Error)->t - t_start, 0.29);
    EXPECT_LT(rec_.first(XbusEventKind::Error)->t - t_start, 0.3 + 0.5 * timeScale());
}

TEST_F(XbusSerialDeviceTest, AStallIsReportedWithinTheBoundAndTheResumeToo) {
    MtiEmulator mti;
    XbusSerialDevice dev(io_, configFor(mti.slavePath()), clock(), rec_.callbacks());
    ASSERT_FALSE(dev.start());
    ASSERT_TRUE(runUntil(
        io_, [&] { return rec_.samples.size() >= 5; }, 3.0))
        << rec_.all();
    mti.streaming = false;
    ASSERT_TRUE(runUntil(
        io_, [&] { return rec_.count(XbusEventKind::Stalled) == 1; }, 2.0));
    const double last_sample = rec_.samples.back().t;
    const auto* stalled = rec_.first(XbusEventKind::Stalled);
    // Reported after stall_timeout (0.2 s) and before it plus a few ticks of 10 ms.
    EXPECT_GE(stalled->t - last_sample, 0.2);
    EXPECT_LT(stalled->t - last_sample, 0.2 + 0.1 * timeScale());
    EXPECT_NE(stalled->text.find("no MTData2 on " + mti.slavePath()), std::string::npos);
    EXPECT_EQ(stalled->text.find("bytes arrived"), std::string::npos);  // a silent device
    // Reported once, not at every tick.
    runUntil(
        io_, [] { return false; }, 0.1);
    EXPECT_EQ(rec_.count(XbusEventKind::Stalled), 1);
    EXPECT_EQ(dev.stats().stalls, 1u);
    mti.streaming = true;
    ASSERT_TRUE(runUntil(
        io_, [&] { return rec_.count(XbusEventKind::Resumed) == 1; }, 2.0));
    EXPECT_EQ(rec_.count(XbusEventKind::Reconnecting), 0);
}

TEST_F(XbusSerialDeviceTest, AnUnplugIsReportedAndRetriedWithoutHanging) {
    auto mti = std::make_unique<MtiEmulator>();
    // Through a link, as udev names a device: removed at the unplug, so the retries never open
    // the bare /dev/pts number, which a test process running in parallel may be given next.
    kestrel::testing::TempDir dir("xbus-io");
    const std::string path = dir.file("mti");
    std::filesystem::create_symlink(mti->slavePath(), path);
    XbusSerialDevice dev(io_, configFor(path), clock(), rec_.callbacks());
    ASSERT_FALSE(dev.start());
    ASSERT_TRUE(runUntil(
        io_, [&] { return rec_.samples.size() >= 5; }, 3.0))
        << rec_.all();
    std::filesystem::remove(path);
    mti->unplug();
    ASSERT_TRUE(runUntil(
        io_, [&] { return rec_.count(XbusEventKind::Reconnecting) >= 3; }, 3.0))
        << rec_.all();
    const auto* error = rec_.first(XbusEventKind::Error);
    ASSERT_NE(error, nullptr);
    EXPECT_EQ(error->text.rfind("read from " + path + " failed: ", 0), 0u) << error->text;
    EXPECT_FALSE(dev.connected());
    // The later attempts fail to open (the name is gone) and keep being retried.
    EXPECT_GE(dev.stats().failures, 3u) << rec_.all();
    const auto t = Clock::now();
    dev.stop();
    runUntil(
        io_, [] { return false; }, 0.05);
    EXPECT_LT(Clock::now() - t, std::chrono::seconds(1));
}

TEST_F(XbusSerialDeviceTest, ReconnectsWhenTheSymlinkPointsToANewDevice) {
    kestrel::testing::TempDir dir("xbus-io");
    const std::string link = dir.file("mti");
    auto mti = std::make_unique<MtiEmulator>();
    std::filesystem::create_symlink(mti->slavePath(), link);
    XbusSerialDevice dev(io_, configFor(link), clock(), rec_.callbacks());
    ASSERT_FALSE(dev.start());
    ASSERT_TRUE(runUntil(
        io_, [&] { return rec_.samples.size() >= 5; }, 3.0))
        << rec_.all();
    // The unplug: udev removes the device's name (so the link never points at a /dev/pts
    // number that another test process running in parallel has been given meanwhile).
    std::filesystem::remove(link);
    mti->unplug();
    ASSERT_TRUE(runUntil(
        io_, [&] { return rec_.count(XbusEventKind::Reconnecting) >= 2; }, 3.0));
    // Re-enumeration: a new device, the same name (atomically re-pointed, as udev does).
    auto replugged = std::make_unique<MtiEmulator>();
    std::filesystem::create_symlink(replugged->slavePath(), link + ".new");
    std::filesystem::rename(link + ".new", link);
    const std::size_t before = rec_.samples.size();
    ASSERT_TRUE(runUntil(
        io_, [&] { return rec_.samples.size() >= before + 5; }, 3.0))
        << rec_.all();
    EXPECT_EQ(rec_.count(XbusEventKind::Connected), 2);
    EXPECT_EQ(replugged->measurement_entries, 1);
    EXPECT_TRUE(dev.connected());
    EXPECT_GT(rec_.samples.back().t, rec_.samples[before - 1].t);
}

TEST_F(XbusSerialDeviceTest, AMissingPathGivesAPreciseErrorAndIsRetried) {
    kestrel::testing::TempDir dir("xbus-io");
    const std::string path = dir.file("no-such-tty");
    XbusSerialDevice dev(io_, configFor(path), clock(), rec_.callbacks());
    ASSERT_FALSE(dev.start());
    ASSERT_TRUE(runUntil(
        io_, [&] { return rec_.count(XbusEventKind::Reconnecting) >= 2; }, 2.0));
    EXPECT_EQ(rec_.first(XbusEventKind::Error)->text,
              "cannot open " + path + ": No such file or directory");
    // The same failure again is not reported again (it would flood the log at every retry).
    EXPECT_EQ(rec_.count(XbusEventKind::Error), 1) << rec_.all();
    EXPECT_GE(dev.stats().failures, 2u);
    EXPECT_EQ(rec_.first(XbusEventKind::Reconnecting)->text, "reopening " + path + " in 0.05 s");
    EXPECT_FALSE(dev.connected());
}

TEST_F(XbusSerialDeviceTest, StopDuringConfigurationReturnsPromptlyAndEndsAllWork) {
    MtiEmulator mti;
    mti.answer = false;
    auto config = configFor(mti.slavePath());
    config.sequencer.step_timeout = 5.0;  // a step that would wait long
    XbusSerialDevice dev(io_, config, clock(), rec_.callbacks());
    ASSERT_FALSE(dev.start());
    runUntil(
        io_, [] { return false; }, 0.05);
    const auto t = Clock::now();
    dev.stop();
    EXPECT_LT(Clock::now() - t, std::chrono::milliseconds(100));
    // No work is left: run() returns by itself, at once.
    io_.restart();
    const auto t_run = Clock::now();
    io_.run();
    EXPECT_LT(Clock::now() - t_run, std::chrono::milliseconds(500));
    EXPECT_TRUE(rec_.events.empty()) << rec_.all();
}

TEST_F(XbusSerialDeviceTest, StopFromAnotherThreadEndsTheIoContextsWork) {
    MtiEmulator mti;
    XbusSerialDevice dev(io_, configFor(mti.slavePath()), clock(), rec_.callbacks());
    ASSERT_FALSE(dev.start());
    std::thread runner([this] { io_.run(); });
    // connected() and stats() are the thread-safe views; rec_ is read only after the join.
    const auto end = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                        std::chrono::duration<double>(3.0 * timeScale()));
    while (dev.stats().samples < 10 && Clock::now() < end)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    EXPECT_TRUE(dev.connected());
    dev.stop();
    runner.join();  // returns only once no timer, read or write is left
    EXPECT_FALSE(dev.connected());
    EXPECT_GE(rec_.samples.size(), 10u);
    EXPECT_EQ(rec_.count(XbusEventKind::Connected), 1);
}

TEST_F(XbusSerialDeviceTest, RefusesAnUnsupportedBaudRateOrABadConfiguration) {
    XbusSerialDevice slow(io_, configFor("/dev/null", 9600), clock(), rec_.callbacks());
    EXPECT_EQ(slow.start(), "baud rate 9600 not supported: use 115200, 230400, 460800 or 921600");
    auto c = configFor("");
    EXPECT_EQ(validate(c), "no serial port path given");
    c = configFor("/dev/ttyUSB0");
    c.stall_timeout = 0;
    EXPECT_EQ(validate(c), "stall_timeout must be > 0 s");
    EXPECT_TRUE(isSupportedBaud(115200));
    EXPECT_TRUE(isSupportedBaud(921600));
    EXPECT_FALSE(isSupportedBaud(1000000));
    XbusSerialDevice no_clock(io_, configFor("/dev/null"), nullptr, rec_.callbacks());
    EXPECT_EQ(no_clock.start(), "no clock given");
    io_.restart();
    io_.run_for(std::chrono::milliseconds(10));
    EXPECT_TRUE(rec_.events.empty());
}

// The raw-bytes tap (on_raw): the received chunks, concatenated, are exactly what the emulated
// MTi sent (the prefix the driver read before stop()), the sent chunks exactly what it read
// (the configuration commands), and every sample's stamp is the stamp of the chunk it came in.
TEST_F(XbusSerialDeviceTest, TheRawTapSeesExactlyTheBytesOnTheWireWithTheSamplesStamps) {
    MtiEmulator mti;
    std::vector<std::uint8_t> rx, tx;
    std::vector<double> rx_t;
    auto callbacks = rec_.callbacks();
    callbacks.on_raw = [&](sensors::RawDirection dir, std::span<const std::uint8_t> bytes,
                           double t) {
        auto& to = dir == sensors::RawDirection::Rx ? rx : tx;
        to.insert(to.end(), bytes.begin(), bytes.end());
        if (dir == sensors::RawDirection::Rx) rx_t.push_back(t);
    };
    XbusSerialDevice dev(io_, configFor(mti.slavePath(), 921600), clock(), std::move(callbacks));
    ASSERT_FALSE(dev.start());
    ASSERT_TRUE(runUntil(
        io_, [&] { return rec_.samples.size() >= 20; }, 3.0))
        << rec_.all();
    dev.stop();
    io_.restart();
    io_.poll();
    ASSERT_FALSE(rx.empty());
    ASSERT_FALSE(tx.empty());
    const auto end = Clock::now() + std::chrono::seconds(2);
    while (mti.wireRead().size() < tx.size() && Clock::now() < end)
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    // Everything the driver wrote reached the emulator (its QT at stop too).
    EXPECT_EQ(mti.wireRead(), tx);
    // The emulator logs a write after it returns: join its thread before reading the log.
    mti.unplug();
    const auto sent = mti.wireWritten();
    ASSERT_GE(sent.size(), rx.size());
    EXPECT_TRUE(std::equal(rx.begin(), rx.end(), sent.begin()));
    EXPECT_EQ(dev.stats().bytes_read, rx.size());
    for (const auto& s : rec_.samples) {
        EXPECT_NE(std::find(rx_t.begin(), rx_t.end(), s.t), rx_t.end()) << s.t;
    }
}

}  // namespace
}  // namespace kestrel::drivers::xbus
