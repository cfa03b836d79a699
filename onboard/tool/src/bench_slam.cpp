// kestrel-tool bench-slam [--json] [--scenario S] [--seconds N] [--seed N] [--dense-map]
#include "bench_slam.h"

#include <chrono>
#include <cmath>
#include <ctime>
#include <iomanip>
#include <limits>
#include <numeric>
#include <ostream>
#include <sstream>

#include "arguments.h"
#include "bench_slam_pcl_icp.h"
#include "command_line.h"
#include "kestrel/onboard/json_figure.h"
#include "kestrel/protocol/percentile.h"
#include "kestrel/slam/slam.h"
#include "slam_eval_flight.h"

namespace kestrel::tool {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();  // not measured: null

struct Result {
    std::string name;  // empty: not run (--no-pcl, --kestrel-only)
    SimRunScore score;
    double peak_mb = kNaN;
    double median_ms = kNaN, p99_ms = kNaN, insert_median_ms = kNaN;
    double cpu_median_ms = kNaN, cpu_p99_ms = kNaN;
    double mean_ms = kNaN, cpu_mean_ms = kNaN;
    // Over the scans processed while the mode's map already held ≥ kLargeMap points (the
    // target's map size): how many, and their latency.
    std::size_t large_scans = 0;
    double large_median_ms = kNaN, large_p99_ms = kNaN, large_cpu_median_ms = kNaN,
           large_cpu_p99_ms = kNaN;
};

constexpr std::size_t kLargeMap = 100000;

// The mean, NaN (null) over no values.
double mean(const std::vector<double>& v) {
    return v.empty() ? kNaN
                     : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

// a / b, NaN (null) when either was not measured or b is not positive.
double ratio(double a, double b) {
    return std::isfinite(a) && b > 0 ? a / b : kNaN;
}

// A ratio in the text output: "n/a" where the JSON has null.
std::string ratioText(double v) {
    if (!std::isfinite(v)) return "n/a";
    std::ostringstream o;
    o << std::fixed << std::setprecision(1) << v;
    return o.str();
}

// CPU time of the calling thread: unlike wall time, not inflated when other processes share
// the core (the development machine's 2 cores are shared).
double threadCpuMs() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

Result measure(const std::string& name, slam::SlamEngine& engine, const SimFlight& flight) {
    Result r;
    r.name = name;
    // Peak map memory: the engine's mapBytes() after every scan, through this thin wrapper
    // (outside the timed process() call). runSimFlight() resets the engine first.
    struct Peak final : slam::SlamEngine {
        slam::SlamEngine& inner;
        std::size_t peak = 0;
        explicit Peak(slam::SlamEngine& e) : inner(e) {}
        std::string_view mode() const override { return inner.mode(); }
        std::vector<double> cpu_ms;                  // this thread's CPU time per process() call
        std::vector<double> large_ms, large_cpu_ms;  // the same, map ≥ kLargeMap before the scan
        slam::SlamFix process(const slam::ScanInput& in) override {
            const bool large = inner.mapSize() >= kLargeMap;
            const double t0 = threadCpuMs();
            slam::SlamFix f = inner.process(in);
            cpu_ms.push_back(threadCpuMs() - t0);
            if (large) {
                large_ms.push_back(f.time_ms);
                large_cpu_ms.push_back(cpu_ms.back());
            }
            peak = std::max(peak, inner.mapBytes());
            return f;
        }
        std::size_t mapSize() const override { return inner.mapSize(); }
        slam::PointCloud mapPoints() const override { return inner.mapPoints(); }
        std::size_t mapBytes() const override { return inner.mapBytes(); }
        void reset() override { inner.reset(); }
    } peak(engine);
    r.score = runSimFlight(flight, peak);
    r.peak_mb = static_cast<double>(peak.peak) / (1024.0 * 1024.0);
    r.median_ms = protocol::percentile(r.score.scan_ms, 50);
    r.p99_ms = protocol::percentile(r.score.scan_ms, 99);
    r.insert_median_ms = protocol::percentile(r.score.insert_ms, 50);
    r.cpu_median_ms = protocol::percentile(peak.cpu_ms, 50);
    r.cpu_p99_ms = protocol::percentile(peak.cpu_ms, 99);
    r.mean_ms = mean(r.score.scan_ms);
    r.cpu_mean_ms = mean(peak.cpu_ms);
    r.large_scans = peak.large_ms.size();
    r.large_median_ms = protocol::percentile(peak.large_ms, 50);
    r.large_p99_ms = protocol::percentile(peak.large_ms, 99);
    r.large_cpu_median_ms = protocol::percentile(peak.large_cpu_ms, 50);
    r.large_cpu_p99_ms = protocol::percentile(peak.large_cpu_ms, 99);
    return r;
}

onboard::Json json(const Result& r) {
    using onboard::figure;
    onboard::Json j{{"median_ms", figure(r.median_ms)},
                    {"p99_ms", figure(r.p99_ms)},
                    {"cpu_median_ms", figure(r.cpu_median_ms)},
                    {"cpu_p99_ms", figure(r.cpu_p99_ms)},
                    {"mean_ms", figure(r.mean_ms)},
                    {"cpu_mean_ms", figure(r.cpu_mean_ms)},
                    {"large_map_scans", r.large_scans},
                    {"large_map_median_ms", figure(r.large_median_ms)},
                    {"large_map_p99_ms", figure(r.large_p99_ms)},
                    {"large_map_cpu_median_ms", figure(r.large_cpu_median_ms)},
                    {"large_map_cpu_p99_ms", figure(r.large_cpu_p99_ms)},
                    {"insert_median_ms", figure(r.insert_median_ms)},
                    {"peak_mb", figure(r.peak_mb)},
                    {"ate_rmse_m", figure(r.score.ate_rmse_m)},
                    {"heading_err_deg", figure(r.score.final_heading_err_deg)},
                    {"accepted", r.score.accepted},
                    {"degenerate", r.score.degenerate},
                    {"inserted", r.score.inserted},
                    {"map_points", r.score.map_points}};
    // A mode not run keeps its keys (readers index them) with nothing measured: counts too.
    if (r.name.empty())
        for (auto& [key, value] : j.items())
            value = nullptr;
    return j;
}

}  // namespace

namespace {

struct BenchArguments {
    SimFlightPlan plan;
    slam::SlamConfig config;
    bool as_json = false, kestrel_only = false, no_pcl = false;
};

std::unique_ptr<CLI::App> benchSlamApp(BenchArguments& a) {
    auto app = commandApp(
        "bench-slam",
        "Flies one simulated flight (the simulator and the flight stack on a scripted loop, "
        "localised\nby a ground-truth stand-in; full 1080-beam scans at 40 Hz) and runs, on "
        "exactly the same\nrecorded sweeps, one after the other on this thread: thesis (the "
        "seed's ICP), kestrel (the\ndefault) and PCL's pcl::IterativeClosestPoint (as a PCL user "
        "sets it up:\n6-DoF SVD ICP of the voxel-filtered scan against the voxel-filtered map, "
        "its kd-tree kept\nbetween insertions, the thesis's insertion rule; bench_slam_pcl_icp.h)."
        "\nFor each: per-scan latency median and p99 "
        "(process() wall time), the median insertion cost\n(map update incl. index rebuilds, "
        "inserting scans only), peak map memory (the map's own\ncontainers: points, hash table or "
        "kd-tree, from their sizes; not the process's RSS), ATE RMSE\nof x-y against ground "
        "truth, final heading error; and the ratios of the medians. Latency\nis wall time "
        "(median_ms, p99_ms) and this thread's CPU time (cpu_median_ms, cpu_p99_ms:\nnot inflated "
        "when other processes share the core).\n");
    app->add_option("--scenario", a.plan.scenario, "built-in name or .scn path (default arena)")
        ->type_name("S");
    app->add_option("--seconds", a.plan.seconds, "flight length after take-off (default 60)")
        ->type_name("N")
        ->check(number([](double s) { return s > 0; }, "must be > 0"));
    app->add_option("--seed", a.plan.seed, "simulator seed (default 1)")
        ->type_name("N")
        ->check(wholeNumber());
    app->add_option("--heading-drift", a.plan.heading_drift_deg_per_min,
                    "orientation sensor heading drift, deg/min (default 3)")
        ->type_name("D")
        ->check(number());
    // --dense-map and --set apply in command-line order (a later --set wins): on parse.
    app->add_option_function<std::string>(
           "--set",
           [&a](const std::string& kv) {
               const auto eq = kv.find('=');
               if (eq == std::string::npos)
                   throw CLI::ValidationError("--set needs KEY=VALUE, got '" + kv + "'");
               if (const auto e =
                       slam::setConfigValue(a.config, kv.substr(0, eq), kv.substr(eq + 1));
                   !e.empty())
                   throw CLI::ValidationError(e);
           },
           "override a SLAM config field for all modes (kestrel/slam/slam.h)")
        ->type_name("K=V")
        ->trigger_on_parse()
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    app->add_flag_callback(
           "--dense-map",
           [&a] {
               a.config.kestrel.min_point_spacing = 0.02;
               a.config.kestrel.max_points_per_voxel = 64;
           },
           "kestrel keeps a denser map (kestrel.min_point_spacing=0.02,\n"
           "kestrel.max_points_per_voxel=64; later --set wins): > 10^5 points on\n"
           "the arena, whose surfaces fill the default map at ~34 000. thesis keeps\n"
           "its own rule (216 points per 0.5 m moved), so its map reaches 10^5\n"
           "points only on a long flight (about --seconds 900 on the arena)")
        ->trigger_on_parse();
    app->add_flag("--no-pcl", a.no_pcl,
                  "skip PCL ICP (long flights; its figures and ratio are then null)");
    app->add_flag("--kestrel-only", a.kestrel_only,
                  "run kestrel alone (for tuning; the others and the ratios are then null)");
    app->add_flag("--json", a.as_json,
                  "one JSON object: map_points (kestrel's final map), scans, kestrel, thesis,\n"
                  "pcl_icp (each: median_ms, p99_ms, insert_median_ms, peak_mb, ate_rmse_m,\n"
                  "heading_err_deg, accepted, map_points, mean_ms, cpu_mean_ms — the mean\n"
                  "includes the scans that rebuild an index), speedup_vs_thesis,\n"
                  "speedup_vs_pcl_icp (medians), mean_speedup_vs_thesis; large_map_*:\n"
                  "the same over the scans processed while that mode's map held >= 10^5\n"
                  "points, large_map_speedup_vs_thesis the ratio of those medians. A figure\n"
                  "not measured (a mode not run, no such scans) is null");
    return app;
}

}  // namespace

std::string benchSlamUsage() {
    BenchArguments unused;
    return benchSlamApp(unused)->help();
}

int runBenchSlam(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    BenchArguments a;
    const auto app = benchSlamApp(a);
    if (const auto status = parseCommandLine(*app, args, out, err)) return *status;
    const SimFlightPlan& plan = a.plan;
    const slam::SlamConfig& config = a.config;
    const bool as_json = a.as_json, kestrel_only = a.kestrel_only, no_pcl = a.no_pcl;

    SimFlight flight;
    try {
        flight = recordSimFlight(plan);
    } catch (const std::exception& e) {
        err << "kestrel-tool bench-slam: " << e.what() << "\n";
        return 1;
    }
    if (flight.scans.empty()) {
        err << "kestrel-tool bench-slam: the flight recorded no scans\n";
        return 1;
    }
    if (flight.collided) err << "kestrel-tool bench-slam: note: the flight ended in a collision\n";

    std::unique_ptr<slam::SlamEngine> thesis, kestrel;
    try {
        thesis = slam::makeSlam("thesis", config);
        kestrel = slam::makeSlam("kestrel", config);
    } catch (const std::invalid_argument& e) {
        err << "kestrel-tool bench-slam: " << e.what() << "\n";
        return 2;
    }
    const auto pcl_icp = makePclIcpSlam(config);
    const Result k = measure("kestrel", *kestrel, flight);
    const Result t = kestrel_only ? Result{} : measure("thesis", *thesis, flight);
    const Result p = kestrel_only || no_pcl ? Result{} : measure("pcl_icp", *pcl_icp, flight);
    const double vs_thesis = ratio(t.median_ms, k.median_ms);
    const double vs_pcl = ratio(p.median_ms, k.median_ms);
    const double cpu_vs_thesis = ratio(t.cpu_median_ms, k.cpu_median_ms);
    const double cpu_vs_pcl = ratio(p.cpu_median_ms, k.cpu_median_ms);
    const double mean_vs_thesis = ratio(t.mean_ms, k.mean_ms);
    const double large_vs_thesis = ratio(t.large_median_ms, k.large_median_ms);

    if (as_json) {
        using onboard::figure;
        const onboard::Json j{
            {"scenario", plan.scenario},
            {"seed", plan.seed},
            {"flight_s", figure(flight.flight_seconds)},
            {"collided", flight.collided},
            {"map_points", k.score.map_points},
            {"scans", flight.scans.size()},
            {"kestrel", json(k)},
            {"thesis", json(t)},
            {"pcl_icp", json(p)},
            {"speedup_vs_thesis", figure(vs_thesis)},
            {"speedup_vs_pcl_icp", figure(vs_pcl)},
            {"cpu_speedup_vs_thesis", figure(cpu_vs_thesis)},
            {"cpu_speedup_vs_pcl_icp", figure(cpu_vs_pcl)},
            {"mean_speedup_vs_thesis", figure(mean_vs_thesis)},
            {"large_map_speedup_vs_thesis", figure(large_vs_thesis)},
            {"thesis_map_points",
             t.name.empty() ? onboard::Json(nullptr) : onboard::Json(t.score.map_points)}};
        out << onboard::dump(j) << "\n";  // one line, as before
        return 0;
    }
    out << "bench-slam: " << plan.scenario << ", seed " << plan.seed << ", " << std::fixed
        << std::setprecision(1) << flight.flight_seconds << " s flight, " << flight.scans.size()
        << " scans of 1080 beams\n";
    out << "mode       median ms   p99 ms  cpu med  cpu p99  insert ms  peak MB  ATE m   "
           "heading deg  map points  degenerate\n";
    for (const Result* r : {&k, &t, &p}) {
        if (r->name.empty()) continue;  // not run (--no-pcl, --kestrel-only)
        out << std::left << std::setw(9) << r->name << std::right << std::setprecision(3)
            << std::setw(10) << r->median_ms << std::setw(9) << r->p99_ms << std::setw(9)
            << r->cpu_median_ms << std::setw(9) << r->cpu_p99_ms << std::setw(11)
            << r->insert_median_ms << std::setw(9) << std::setprecision(2) << r->peak_mb
            << std::setw(8) << std::setprecision(3) << r->score.ate_rmse_m << std::setw(12)
            << std::setprecision(2) << r->score.final_heading_err_deg << std::setw(12)
            << r->score.map_points << std::setw(12) << r->score.degenerate << "\n";
    }
    out << "kestrel is " << ratioText(vs_thesis) << "x faster than thesis and " << ratioText(vs_pcl)
        << "x faster than PCL ICP (median per-scan latency, same run); CPU time: "
        << ratioText(cpu_vs_thesis) << "x and " << ratioText(cpu_vs_pcl)
        << "x; mean per-scan latency: " << ratioText(mean_vs_thesis) << "x thesis\n";
    if (k.large_scans > 0 || t.large_scans > 0)
        out << "map >= 10^5 points: kestrel " << k.large_scans << " scans, median "
            << std::setprecision(3) << k.large_median_ms << " ms / p99 " << k.large_p99_ms
            << " ms (CPU " << k.large_cpu_median_ms << " / " << k.large_cpu_p99_ms << "); thesis "
            << t.large_scans << " scans, median " << t.large_median_ms << " ms / p99 "
            << t.large_p99_ms << " ms (CPU " << t.large_cpu_median_ms << " / " << t.large_cpu_p99_ms
            << "); ratio of medians " << ratioText(large_vs_thesis) << "x\n";
    return 0;
}

}  // namespace kestrel::tool
