// The real drivers' I/O parts (XbusSerialDevice, Srf02SerialDevice, on their own io_context
// thread) against EmulatedDevices serviced from the test thread in real time, as kestrel-tool
// emulate runs it: configuration, samples with the published values, and a reconnection after
// an Unplug fault. Bounded: each wait ends after at most 3 s (× KESTREL_TEST_TIME_SCALE).
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <limits>
#include <mutex>
#include <thread>

#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/io_context.hpp>

#include "kestrel/drivers/scip2/device.h"
#include "kestrel/drivers/srf02/serial_device.h"
#include "kestrel/drivers/xbus/serial_device.h"
#include "kestrel/sim/devices/emulated_devices.h"
#include "temp_dir.h"

namespace kestrel::sim::devices {
namespace {

using Clock = std::chrono::steady_clock;

double timeScale() {
    const char* s = std::getenv("KESTREL_TEST_TIME_SCALE");
    return s ? std::max(1.0, std::atof(s)) : 1.0;
}

class RealDriversTest : public ::testing::Test {
  protected:
    RealDriversTest() {
        EmulatorConfig c;
        c.dir = dir_.path().string();
        c.tcp_port = 0;
        devices_.emplace(c);
    }
    ~RealDriversTest() override {
        work_.reset();
        io_.stop();
        if (runner_.joinable()) runner_.join();
    }

    double now() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
    std::function<double()> clock() {
        return [this] { return now(); };
    }

    // Steps the emulation (400 Hz, IMU samples at 100 Hz, the sonar's range at 10 Hz) until
    // `done` or `limit` s of real time.
    template <typename Done>
    bool runUntil(Done done, double limit) {
        const double end = now() + limit * timeScale();
        while (now() < end) {
            const double t = now();
            sensors::SensorFrame frame;
            frame.t = t;
            if (t >= next_imu_) {
                next_imu_ = t + 0.01;
                frame.imu = sensors::ImuSample{t, 0.1, -0.05, 1.0, 0.2, 0.1, 9.81, 0, 0, 0.3};
            }
            frame.sonar = sensors::SonarSample{t, 1.42};
            if (t >= next_lidar_) {
                // A sweep every 25 ms whose ranges say when it was taken (1 m + t · 1 m/s: the
                // millimetres on the wire carry it to the millisecond).
                next_lidar_ = t + 0.025;
                sensors::LidarScan scan;
                scan.t = t;
                scan.first_bearing = lidar_.first_bearing;
                scan.bearing_step = lidar_.bearing_step;
                scan.range.assign(static_cast<std::size_t>(lidar_.beams),
                                  static_cast<float>(1.0 + t));
                scan.range[100] = std::numeric_limits<float>::quiet_NaN();
                frame.lidar = scan;
            }
            devices_->publish(frame);
            devices_->service(t);
            if (done()) return true;
            std::this_thread::sleep_for(std::chrono::microseconds(2500));
        }
        return false;
    }

    void runIo() {
        runner_ = std::thread([this] { io_.run(); });
    }
    // After the driver's stop(): run() returns once the driver's work is done.
    void joinIo() {
        work_.reset();
        if (runner_.joinable()) runner_.join();
    }

    testing::TempDir dir_{"real-drivers"};
    std::optional<EmulatedDevices> devices_;
    boost::asio::io_context io_;
    std::optional<boost::asio::executor_work_guard<boost::asio::io_context::executor_type>> work_{
        boost::asio::make_work_guard(io_)};
    std::thread runner_;
    Clock::time_point start_ = Clock::now();
    double next_imu_ = 0;
    double next_lidar_ = 0;
    sim::LidarConfig lidar_;
};

TEST_F(RealDriversTest, XbusDriverConfiguresTheEmulatedMtiAndReconnectsAfterAnUnplug) {
    std::mutex m;
    std::vector<sensors::ImuSample> samples;
    std::atomic<int> connected{0};
    drivers::xbus::XbusSerialConfig config;
    config.path = devices_->paths().imu;
    config.reconnect_period = 0.1;
    drivers::xbus::XbusCallbacks callbacks;
    callbacks.on_sample = [&](const sensors::ImuSample& s) {
        std::lock_guard lock(m);
        samples.push_back(s);
    };
    callbacks.on_event = [&](const drivers::xbus::XbusEvent& e) {
        if (e.kind == drivers::xbus::XbusEventKind::Connected) ++connected;
    };
    drivers::xbus::XbusSerialDevice imu(io_, config, clock(), callbacks);
    ASSERT_FALSE(imu.start());
    runIo();
    auto count = [&] {
        std::lock_guard lock(m);
        return samples.size();
    };
    ASSERT_TRUE(runUntil([&] { return count() >= 10; }, 3.0))
        << "connected " << connected << ", samples " << count();
    {
        std::lock_guard lock(m);
        const auto& s = samples.back();
        EXPECT_NEAR(s.roll, 0.1, 1e-6);
        EXPECT_NEAR(s.pitch, -0.05, 1e-6);
        EXPECT_NEAR(s.yaw, 1.0, 1e-6);
        EXPECT_NEAR(s.az, 9.81, 1e-5);
        EXPECT_NEAR(s.gz, 0.3, 1e-6);
    }
    EXPECT_EQ(connected, 1);
    devices_->fault(Device::Imu, FaultKind::Unplug, 0.3, now());
    const std::size_t before = count();
    ASSERT_TRUE(runUntil([&] { return connected >= 2 && count() >= before + 10; }, 3.0))
        << "connected " << connected << ", samples " << count() - before << " after the replug";
    EXPECT_EQ(devices_->counters(Device::Imu).unplugs, 1u);
    imu.stop();
    joinIo();
}

TEST_F(RealDriversTest, XbusDriverAtTheWrongBaudGetsNoAnswer) {
    // The emulated MTi runs at 115200; the driver opens the port at 921600.
    std::mutex m;
    std::vector<std::string> errors;
    drivers::xbus::XbusSerialConfig config;
    config.path = devices_->paths().imu;
    config.baud = 921600;
    config.sequencer.step_timeout = 0.1;
    drivers::xbus::XbusCallbacks callbacks;
    callbacks.on_event = [&](const drivers::xbus::XbusEvent& e) {
        std::lock_guard lock(m);
        if (e.kind == drivers::xbus::XbusEventKind::Error) errors.push_back(e.text);
    };
    drivers::xbus::XbusSerialDevice imu(io_, config, clock(), callbacks);
    ASSERT_FALSE(imu.start());
    runIo();
    ASSERT_TRUE(runUntil(
        [&] {
            std::lock_guard lock(m);
            return !errors.empty();
        },
        3.0));
    {
        std::lock_guard lock(m);
        EXPECT_NE(errors[0].find("no answer to GoToConfig"), std::string::npos) << errors[0];
        EXPECT_NE(errors[0].find("921600"), std::string::npos) << errors[0];
    }
    EXPECT_FALSE(devices_->baudMatches(Device::Imu));
    EXPECT_EQ(devices_->counters(Device::Imu).commands, 0u);
    EXPECT_FALSE(imu.connected());
    imu.stop();
    joinIo();
}

// The SCIP 2.0 driver's handshake (QT, SCIP2.0, VV, PP, II, BM, MD) and stream, over the pty and
// over TCP: every scan decodes to the sim's sweep, and its host time (ClockAligner on the sensor's
// stamps, then toLidarScan's sweep middle) lands within a few ms of the sweep's instant.
TEST_F(RealDriversTest, Scip2DriverStreamsTheEmulatedUtmOverThePtyAndTcp) {
    for (const std::string& endpoint :
         {devices_->paths().lidar,
          "tcp:127.0.0.1:" + std::to_string(*devices_->paths().tcp_port)}) {
        SCOPED_TRACE(endpoint);
        std::mutex m;
        std::vector<drivers::scip2::DecodedScan> scans;
        std::vector<std::string> problems;
        std::optional<drivers::scip2::Scip2DeviceInfo> info;
        drivers::scip2::Scip2Config config;
        config.endpoint = endpoint;
        drivers::scip2::Scip2Callbacks callbacks;
        callbacks.on_scan = [&](const drivers::scip2::DecodedScan& s) {
            std::lock_guard lock(m);
            scans.push_back(s);
        };
        callbacks.on_event = [&](const drivers::scip2::Scip2Event& e) {
            std::lock_guard lock(m);
            if (e.kind == drivers::scip2::Scip2EventKind::Connected) info = e.device;
            if (e.kind == drivers::scip2::Scip2EventKind::Error ||
                e.kind == drivers::scip2::Scip2EventKind::Warning)
                problems.push_back(std::string(drivers::scip2::eventKindName(e.kind)) + ": " +
                                   e.text);
        };
        drivers::scip2::Scip2Device lidar(io_, config, clock(), callbacks);
        ASSERT_FALSE(lidar.start());
        work_.emplace(boost::asio::make_work_guard(io_));
        io_.restart();
        runIo();
        auto count = [&] {
            std::lock_guard lock(m);
            return scans.size();
        };
        const bool streamed = runUntil([&] { return count() >= 20; }, 3.0);
        lidar.stop();
        joinIo();
        std::lock_guard lock(m);
        std::string all;
        for (const auto& p : problems)
            all += p + "\n";
        ASSERT_TRUE(streamed) << count() << " scans\n" << all;
        EXPECT_TRUE(problems.empty()) << all;
        ASSERT_TRUE(info);
        EXPECT_EQ(info->geometry.ares, 1440);
        EXPECT_EQ(info->version.product, "SOKUIKI Sensor TOP-URG UTM-30LX");
        for (std::size_t i = 10; i < scans.size(); ++i) {  // the aligner has settled
            const auto& s = scans[i].scan;
            ASSERT_EQ(s.range.size(), 1080u);
            EXPECT_NEAR(s.first_bearing, lidar_.first_bearing, 1e-12);
            EXPECT_TRUE(std::isnan(s.range[100]));
            // The sweep's instant from its ranges (to 1 ms), and from the driver's stamp: the
            // aligner's lower envelope leaves the service step (2.5 ms) and the pty's latency.
            const double taken = static_cast<double>(s.range[0]) - 1.0;
            EXPECT_NEAR(s.t, taken, 0.006) << i;
        }
    }
}

TEST_F(RealDriversTest, Srf02DriverPollsTheEmulatedSonar) {
    std::mutex m;
    std::vector<sensors::SonarSample> samples;
    drivers::srf02::Srf02SerialConfig config;
    config.path = devices_->paths().sonar;
    drivers::srf02::Srf02Callbacks callbacks;
    callbacks.on_sample = [&](const sensors::SonarSample& s) {
        std::lock_guard lock(m);
        samples.push_back(s);
    };
    drivers::srf02::Srf02SerialDevice sonar(io_, config, clock(), callbacks);
    ASSERT_FALSE(sonar.start());
    runIo();
    auto count = [&] {
        std::lock_guard lock(m);
        return samples.size();
    };
    ASSERT_TRUE(runUntil([&] { return count() >= 3; }, 3.0)) << count();
    {
        std::lock_guard lock(m);
        for (const auto& s : samples)
            EXPECT_NEAR(s.range, 1.42, 1e-9);
    }
    EXPECT_EQ(sonar.stats().missed, 0u);
    EXPECT_TRUE(devices_->baudMatches(Device::Sonar));
    sonar.stop();
    joinIo();
}

}  // namespace
}  // namespace kestrel::sim::devices
