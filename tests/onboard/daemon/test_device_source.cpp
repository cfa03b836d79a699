// DeviceSource (device_source.h) over the real Xbus and SRF02 drivers, against the emulated MTi
// and SRF02 of the driver tests on pseudo-terminals: frames in time order carrying each
// device's samples, the devices named with what they said of themselves, an unplug told once
// however many retries follow, and a flight loop over it that refuses TAKEOFF (no flight
// controller). Every wait is bounded.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <span>
#include <thread>

#include "device_backend.h"
#include "device_sensors.h"
#include "device_source.h"
#include "mti_emulator.h"
#include "srf02_emulator.h"
#include "temp_dir.h"

namespace kestrel::daemon {
namespace {

using Clock = std::chrono::steady_clock;

struct Collected {
    std::vector<sensors::SensorFrame> frames;
    std::vector<sensors::SourceEvent> events;
    std::size_t imu = 0, sonar = 0;

    std::size_t count(const std::string& source, sensors::SourceEventLevel level) const {
        std::size_t n = 0;
        for (const auto& e : events)
            n += e.source == source && e.level == level;
        return n;
    }
    std::string all() const {
        std::string out;
        for (const auto& e : events)
            out += e.source + ": " + e.text + "\n";
        return out;
    }
};

// Runs the source until `done` or `limit_s` of wall time.
template <class Done>
bool runUntil(DeviceSource& source, Collected& c, Done done, double limit_s) {
    const auto end = Clock::now() + std::chrono::duration<double>(limit_s);
    while (Clock::now() < end) {
        if (auto f = source.next()) {
            c.imu += f->imu.has_value();
            c.sonar += f->sonar.has_value();
            c.frames.push_back(std::move(*f));
        }
        for (auto& e : source.takeEvents())
            c.events.push_back(std::move(e));
        if (done()) return true;
    }
    return false;
}

class DeviceSourceTest : public ::testing::Test {
  protected:
    DeviceSetup setupFor(const std::string& imu, const std::string& sonar) {
        DeviceSetup s;
        s.imu.emplace();
        s.imu->path = imu;
        s.sonar.emplace();
        s.sonar->path = sonar;
        s.sonar->period = 0.02;  // the emulator ranges in 5 ms
        s.sonar->reply_timeout = 0.05;
        return s;
    }
    onboard::SteadyClock clock_;
    kestrel::testing::TempDir dir_{"device-source"};
};

TEST_F(DeviceSourceTest, FramesCarryEachDevicesSamplesInTimeOrder) {
    drivers::xbus::testing::MtiEmulator mti;
    drivers::srf02::testing::Srf02Emulator sonar({123, 0});
    const std::string imu_link = dir_.file("imu"), sonar_link = dir_.file("sonar");
    std::filesystem::create_symlink(mti.slavePath(), imu_link);
    std::filesystem::create_symlink(sonar.slavePath(), sonar_link);
    DeviceSource source(setupFor(imu_link, sonar_link), clock_);
    Collected c;
    ASSERT_TRUE(runUntil(
        source, c, [&] { return c.imu >= 30 && c.sonar >= 6; }, 5.0))
        << c.all();
    for (std::size_t i = 1; i < c.frames.size(); ++i)
        ASSERT_GT(c.frames[i].t, c.frames[i - 1].t) << i;
    bool lock = false, no_lock = false;
    for (const auto& f : c.frames) {
        if (f.imu) {
            EXPECT_LE(f.imu->t, f.t);
            EXPECT_TRUE(std::isfinite(f.imu->roll) && std::isfinite(f.imu->az));
        }
        if (f.sonar) {
            EXPECT_LE(f.sonar->t, f.t);
            if (std::isnan(f.sonar->range)) {
                no_lock = true;
            } else {
                EXPECT_NEAR(f.sonar->range, 1.23, 1e-9);
                lock = true;
            }
        }
        EXPECT_FALSE(f.lidar);  // none configured
    }
    EXPECT_TRUE(lock && no_lock);  // the script's 123 cm and its 0 (no echo)
    const auto devices = source.devices();
    ASSERT_EQ(devices.size(), 2u);
    EXPECT_EQ(devices[0].sensor, "imu");
    EXPECT_EQ(devices[0].state, "ok");
    EXPECT_FALSE(devices[0].model.empty());
    EXPECT_FALSE(devices[0].firmware.empty());
    EXPECT_EQ(devices[0].serial, "037003F2");
    EXPECT_GE(devices[0].samples, 30u);
    EXPECT_GT(devices[0].rate_hz, 0.0);
    EXPECT_EQ(devices[1].sensor, "sonar");
    EXPECT_EQ(devices[1].endpoint, sonar_link);
    // The connection message names the device as it identified itself.
    bool named = false;
    for (const auto& e : c.events)
        named = named || (e.source == "IMU" && e.level == sensors::SourceEventLevel::Info &&
                          e.text.find("serial 037003F2 on " + imu_link) != std::string::npos);
    EXPECT_TRUE(named) << c.all();
}

// --record-raw's path: the sink gets every chunk of both drivers under its device's name, the
// received bytes exactly what the emulators sent, each IMU sample stamped like a chunk of its own
// device; rawDevices() names the drivers.
TEST_F(DeviceSourceTest, TheRawSinkGetsEveryDevicesBytesUnderItsName) {
    drivers::xbus::testing::MtiEmulator mti;
    drivers::srf02::testing::Srf02Emulator sonar({123, 0});
    DeviceSource source(setupFor(mti.slavePath(), sonar.slavePath()), clock_);
    EXPECT_EQ(source.rawDevices(), "imu=xbus sonar=srf02");
    std::map<std::string, std::vector<std::uint8_t>> rx, tx;
    std::vector<double> imu_t;
    bool other = false;
    source.setRawSink([&](const char* device, sensors::RawDirection dir,
                          std::span<const std::uint8_t> bytes, double t) {
        const std::string name = device;
        other = other || (name != "imu" && name != "sonar");
        auto& to = (dir == sensors::RawDirection::Rx ? rx : tx)[name];
        to.insert(to.end(), bytes.begin(), bytes.end());
        if (name == "imu" && dir == sensors::RawDirection::Rx) imu_t.push_back(t);
    });
    Collected c;
    ASSERT_TRUE(runUntil(
        source, c, [&] { return c.imu >= 20 && c.sonar >= 4; }, 5.0))
        << c.all();
    EXPECT_FALSE(other);
    // The emulators' threads log a write after it returns, so a driver may have read bytes the
    // log does not hold yet: stop them (the threads join) before reading what they sent.
    mti.unplug();
    sonar.unplug();
    const auto imu_sent = mti.wireWritten(), sonar_sent = sonar.wireWritten();
    ASSERT_FALSE(rx["imu"].empty());
    ASSERT_FALSE(rx["sonar"].empty());
    ASSERT_GE(imu_sent.size(), rx["imu"].size());
    ASSERT_GE(sonar_sent.size(), rx["sonar"].size());
    EXPECT_TRUE(std::equal(rx["imu"].begin(), rx["imu"].end(), imu_sent.begin()));
    EXPECT_TRUE(std::equal(rx["sonar"].begin(), rx["sonar"].end(), sonar_sent.begin()));
    EXPECT_FALSE(tx["imu"].empty());    // the configuration
    EXPECT_FALSE(tx["sonar"].empty());  // the ranging commands
    for (const auto& f : c.frames) {
        if (f.imu) {
            EXPECT_NE(std::find(imu_t.begin(), imu_t.end(), f.imu->t), imu_t.end()) << f.imu->t;
        }
    }
}

TEST_F(DeviceSourceTest, AnUnplugIsToldOnceWhileTheRetriesGoOn) {
    auto mti = std::make_unique<drivers::xbus::testing::MtiEmulator>();
    drivers::srf02::testing::Srf02Emulator sonar({100});
    const std::string imu_link = dir_.file("imu"), sonar_link = dir_.file("sonar");
    std::filesystem::create_symlink(mti->slavePath(), imu_link);
    std::filesystem::create_symlink(sonar.slavePath(), sonar_link);
    auto setup = setupFor(imu_link, sonar_link);
    setup.imu->reconnect_period = 0.05;
    DeviceSource source(setup, clock_);
    Collected c;
    ASSERT_TRUE(runUntil(
        source, c, [&] { return c.imu >= 5; }, 5.0))
        << c.all();
    std::filesystem::remove(imu_link);  // udev removes the name first (see the driver tests)
    mti->unplug();
    const std::size_t imu_before = c.imu;
    // Several retries (0.05 s apart) fail while the sonar goes on.
    const std::size_t sonar_before = c.sonar;
    runUntil(
        source, c, [] { return false; }, 0.6);
    EXPECT_EQ(c.imu, imu_before);
    EXPECT_GT(c.sonar, sonar_before + 3);
    EXPECT_EQ(c.count("IMU", sensors::SourceEventLevel::Warning), 1u) << c.all();
    EXPECT_GE(c.count("IMU", sensors::SourceEventLevel::Error), 1u) << c.all();
    EXPECT_EQ(source.devices()[0].state, "reconnecting");
    EXPECT_FALSE(source.devices()[0].last_error.empty());
    // Replugged under the same name: samples again, and one more connection message.
    mti = std::make_unique<drivers::xbus::testing::MtiEmulator>();
    std::filesystem::create_symlink(mti->slavePath(), imu_link);
    ASSERT_TRUE(runUntil(
        source, c, [&] { return c.imu >= imu_before + 5; }, 5.0))
        << c.all();
    EXPECT_EQ(source.devices()[0].state, "ok");
}

TEST_F(DeviceSourceTest, SilentDevicesLetTheLoopRunOnItsClock) {
    // Nothing at the paths: next() returns within its bound every time, with no frame.
    DeviceSource source(setupFor(dir_.file("none-imu"), dir_.file("none-sonar")), clock_);
    Collected c;
    const auto t0 = Clock::now();
    for (int i = 0; i < 40; ++i) {
        const auto t = Clock::now();
        EXPECT_FALSE(source.next());
        EXPECT_LT(Clock::now() - t, std::chrono::milliseconds(100));
    }
    EXPECT_LT(Clock::now() - t0, std::chrono::seconds(2));
    for (auto& e : source.takeEvents())
        c.events.push_back(std::move(e));
    EXPECT_EQ(c.count("IMU", sensors::SourceEventLevel::Error), 1u) << c.all();
    EXPECT_NE(c.all().find("cannot open " + dir_.file("none-imu")), std::string::npos) << c.all();
}

TEST_F(DeviceSourceTest, StatusCountsTheFramesADriverDroppedWhenPolledWithoutWaiting) {
    // poll(0) is every call of the --through-devices source, and DeviceSource's whenever
    // samples are queued: the error count must reach devices() on that path too (it stayed 0).
    drivers::xbus::testing::MtiEmulator mti;
    const std::string imu_link = dir_.file("imu");
    std::filesystem::create_symlink(mti.slavePath(), imu_link);
    DeviceSetup setup;
    setup.imu.emplace();
    setup.imu->path = imu_link;
    DeviceSensors sensors(setup, [this] { return clock_.now(); });
    ASSERT_FALSE(sensors.start());
    const auto end = Clock::now() + std::chrono::seconds(5);
    std::size_t samples = 0;
    bool injected = false;
    while (Clock::now() < end && sensors.devices()[0].errors == 0) {
        sensors.poll(0);
        samples += sensors.imu().size();
        sensors.imu().clear();
        if (samples >= 10 && !injected) {
            // An empty MTData2 whose checksum is off by one: dropped and counted by the decoder.
            std::vector<std::uint8_t> frame{0xFA, 0xFF, 0x36, 0x00, 0xCB};
            frame.back() ^= 0x01;
            mti.inject(frame);
            injected = true;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    EXPECT_TRUE(injected);
    EXPECT_GE(sensors.devices()[0].errors, 1u);
    sensors.stop();
}

TEST(NoFlightController, IsNeverReadyAndSaysWhy) {
    NoFlightController fc;
    const auto h = fc.health();
    EXPECT_FALSE(h.ok);
    EXPECT_NE(h.detail.find("no flight-controller link"), std::string::npos);
}

}  // namespace
}  // namespace kestrel::daemon
