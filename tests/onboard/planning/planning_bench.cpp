// planning_bench: what the free-space map and the route planner cost on board, next to the
// kestrel SLAM engine's per-scan CPU time in the same run (the baseline: both run on the SLAM
// thread, slam_worker.h). On the recorded simulated arena flight of `kestrel-tool bench-slam`
// (--seconds, default 60 s):
//   1. per scan: scanRays (every 2nd beam, cut at 10 m) + FreeSpaceMap::insert + markBody at the
//      true pose, CPU time of this thread;
//   2. per plan, once the whole flight is in the map: planRoute between waypoints two apart on
//      the flight's own route (some straight, some around), CPU time.
// Never run by ctest; `./kestrel bench` runs it. Lands in build/bench/.
#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "kestrel/planning/free_space_map.h"
#include "kestrel/planning/route_planner.h"
#include "kestrel/protocol/percentile.h"
#include "kestrel/slam/slam.h"
#include "scan_rays.h"
#include "slam_eval_flight.h"
#include "slam_worker.h"

namespace {

using namespace kestrel;

double threadCpuUs() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) * 1e6 + static_cast<double>(ts.tv_nsec) * 1e-3;
}

using kestrel::protocol::percentile;

double argValue(int argc, char** argv, const char* name, double fallback) {
    for (int i = 1; i + 1 < argc; ++i)
        if (std::strcmp(argv[i], name) == 0) return std::atof(argv[i + 1]);
    return fallback;
}

}  // namespace

int main(int argc, char** argv) {
    tool::SimFlightPlan plan;
    plan.seconds = argValue(argc, argv, "--seconds", 60);
    tool::SimFlight flight;
    try {
        flight = tool::recordSimFlight(plan);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "planning_bench: %s\n", e.what());
        return 1;
    }
    if (flight.scans.empty()) {
        std::fprintf(stderr, "planning_bench: the flight recorded no scans\n");
        return 1;
    }
    // Baseline: the kestrel SLAM engine per scan.
    std::vector<double> slam_us;
    {
        const auto engine = slam::makeSlam("kestrel");
        for (const auto& s : flight.scans) {
            const double t0 = threadCpuUs();
            (void)engine->process(s.input);
            slam_us.push_back(threadCpuUs() - t0);
        }
    }
    // 1. The free-space map, with the daemon's settings.
    const daemon::SlamWorkerConfig::FreeSpace fs;
    planning::FreeSpaceMap map(fs.map);
    std::vector<double> map_us;
    std::size_t rays = 0;
    const slam::ProjectionConfig projection;
    for (std::size_t k = 0; k < flight.scans.size(); ++k) {
        if (k % static_cast<std::size_t>(fs.scan_stride) != 0) continue;
        const auto& s = flight.scans[k];
        const double t0 = threadCpuUs();
        const daemon::ScanRays r =
            daemon::scanRays(s.input.scan, projection, s.input.roll, s.input.pitch, s.truth_yaw,
                             s.truth_position, fs.beam_stride, fs.range);
        map.insert(r.origin, r.rays);
        map.markBody(s.truth_position, fs.body_radius, fs.body_half_height);
        map_us.push_back(threadCpuUs() - t0);
        rays += r.rays.size();
    }
    double map_total = 0;
    for (double u : map_us)
        map_total += u;
    const double map_mean = map_total / static_cast<double>(flight.scans.size());
    // 2. Plans between the flight's own waypoints, two apart.
    std::vector<double> plan_us;
    std::size_t ok = 0, straight = 0;
    for (std::size_t i = 0; i + 2 < flight.route.size(); ++i) {
        const double t0 = threadCpuUs();
        const planning::RoutePlan p =
            planning::planRoute(map, flight.route[i], flight.route[i + 2]);
        plan_us.push_back(threadCpuUs() - t0);
        ok += p.ok;
        straight += p.ok && p.straight;
    }
    const double slam_med = percentile(slam_us, 50);
    std::printf(
        "arena, %zu scans of a recorded %.0f s flight (same run, CPU time of this thread):\n",
        flight.scans.size(), plan.seconds);
    std::printf("  SLAM (kestrel) per scan: median %.1f us, p99 %.1f us\n", slam_med,
                percentile(slam_us, 99));
    std::printf(
        "  free-space map per scan added: median %.1f us, p99 %.1f us (%zu of %zu scans, "
        "%.0f rays each)\n",
        percentile(map_us, 50), percentile(map_us, 99), map_us.size(), flight.scans.size(),
        static_cast<double>(rays) / static_cast<double>(map_us.size()));
    std::printf(
        "  free-space map, mean over all scans: %.1f us = %.2fx SLAM's median (%zu tiles, "
        "%.1f MiB)\n",
        map_mean, map_mean / slam_med, map.tiles(),
        static_cast<double>(map.tiles()) * 16384.0 / 1048576.0);
    std::printf("  route plan (%zu plans: %zu found, %zu straight): median %.0f us, max %.0f us\n",
                plan_us.size(), ok, straight, percentile(plan_us, 50),
                plan_us.empty() ? std::nan("") : *std::max_element(plan_us.begin(), plan_us.end()));
    return 0;
}
