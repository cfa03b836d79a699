// How long record() holds the calling (control) thread while the writer thread commits with
// fsync: latency percentiles of record() over SECONDS of a real-time flight load (every 1 ms: an
// IMU sample and a command; every 25 ms a 1080-beam scan). Not a test; prints figures.
//   usage: bench_recorder [SECONDS=5] [DIR=/tmp]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "kestrel/blackbox/recorder.h"

int main(int argc, char** argv) {
    const int seconds = argc > 1 ? std::atoi(argv[1]) : 5;
    const std::string dir =
        (argc > 2 ? std::filesystem::path(argv[2]) : std::filesystem::temp_directory_path()) /
        "kestrel-bench-recorder";
    std::filesystem::remove_all(dir);
    kestrel::onboard::SteadyClock clock;
    kestrel::blackbox::RecorderConfig config;
    config.directory = dir;
    kestrel::blackbox::Recorder rec(
        config, {}, clock, [](const std::string& e) { std::fprintf(stderr, "%s\n", e.c_str()); });
    std::vector<double> us;
    us.reserve(static_cast<std::size_t>(seconds) * 2100);
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < seconds * 1000; ++i) {
        std::this_thread::sleep_until(start + std::chrono::milliseconds(i));
        const double t = clock.now();
        auto timed = [&](auto&& sample) {
            const auto a = std::chrono::steady_clock::now();
            rec.record(sample);
            us.push_back(
                std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - a)
                    .count());
        };
        timed(kestrel::sensors::ImuSample{t, 0, 0, 0, 0, 0, 9.81, 0, 0, 0});
        timed(kestrel::sensors::VehicleCommand{t, 0, 0, 0, 0.5, true});
        if (i % 25 == 0)
            timed(kestrel::sensors::LidarScan{t, -2.356, 0.00436, std::vector<float>(1080, 2.0f)});
    }
    rec.stop();
    std::sort(us.begin(), us.end());
    auto pct = [&](double p) {
        return us[static_cast<std::size_t>(p * static_cast<double>(us.size() - 1))];
    };
    const auto st = rec.stats();
    std::printf(
        "record(): %zu calls, p50 %.1f us, p99 %.1f us, p99.9 %.1f us, max %.1f us; "
        "%llu transactions, %llu written, %llu dropped\n",
        us.size(), pct(0.5), pct(0.99), pct(0.999), us.back(),
        static_cast<unsigned long long>(st.transactions),
        static_cast<unsigned long long>(st.written),
        static_cast<unsigned long long>(st.dropped_sensor + st.dropped_other));
    std::filesystem::remove_all(dir);
    return 0;
}
