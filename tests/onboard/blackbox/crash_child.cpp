// Helper for the kill -9 test: records like a flight in real time (IMU 100 Hz, 1080-beam scans
// 40 Hz, plus a command per IMU step) into DIR with the default recorder settings, and after each
// IMU record() prints its flight time t on stdout, so the parent knows the last record handed to
// the recorder when it kills this process. Runs until killed (or 20 s).
//   usage: blackbox_crash_child DIR
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

#include "kestrel/blackbox/recorder.h"

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: blackbox_crash_child DIR\n");
        return 2;
    }
    kestrel::onboard::SteadyClock clock;
    kestrel::blackbox::RecorderConfig config;
    config.directory = argv[1];
    kestrel::blackbox::Recorder recorder(
        config, {}, clock, [](const std::string& e) { std::fprintf(stderr, "%s\n", e.c_str()); });
    if (!recorder.recording()) return 1;
    std::printf("log %s\n", recorder.path().c_str());
    std::fflush(stdout);
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < 2000; ++i) {
        std::this_thread::sleep_until(start + std::chrono::milliseconds(10 * i));
        const double t = clock.now();
        kestrel::sensors::ImuSample imu;
        imu.t = t;
        imu.az = 9.81;
        imu.yaw = 0.001 * i;
        recorder.record(imu);
        recorder.record(kestrel::sensors::VehicleCommand{t, 0, 0, 0, 0.5, true});
        if (i % 5 == 0 || i % 5 == 2) {  // 40 Hz on average (every 25 ms)
            kestrel::sensors::LidarScan scan;
            scan.t = t;
            scan.first_bearing = -2.356;
            scan.bearing_step = 0.00436;
            scan.range.assign(1080, static_cast<float>(2.0 + 0.001 * i));
            recorder.record(scan);
        }
        std::printf("%.6f\n", t - recorder.startTime());
        std::fflush(stdout);
    }
    return 0;
}
