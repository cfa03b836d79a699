// kestrel-tool scan: one simulated LiDAR sweep, for checking scenario geometry by hand.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <ostream>
#include <random>

#include "arguments.h"
#include "command.h"
#include "command_line.h"
#include "kestrel/sensors/frames.h"
#include "kestrel/sim/lidar.h"
#include "kestrel/sim/scenario.h"

namespace kestrel::tool {

namespace {

struct ScanArguments {
    std::string scenario;
    std::array<double, 6> pose{};
    bool noise = true;
    unsigned long long seed = 1;
};

std::unique_ptr<CLI::App> scanApp(ScanArguments& a) {
    auto app = commandApp(
        "scan",
        "Prints one simulated LiDAR scan (Hokuyo UTM-30LX model: 1080 beams, -135 to +134.75 "
        "deg),\none line per beam: `bearing_deg range_m`, `nan` for no return. Bearing 0 is "
        "straight ahead\n(body +x), positive anticlockwise seen from above.\n");
    app->add_option("--scenario", a.scenario,
                    "a built-in name (see `kestrel-tool scenarios`) or a .scn file path")
        ->type_name("SCENARIO")
        ->required();
    app->add_option_function<std::vector<std::string>>(
           "--pose",
           [&a](const std::vector<std::string>& values) {
               // Fewer than six values arrive padded with "" (CLI11 2.1 completes the set).
               const bool all_six = values.size() == 6 &&
                                    std::none_of(values.begin(), values.end(),
                                                 [](const std::string& v) { return v.empty(); });
               if (!all_six) throw CLI::ValidationError("--pose needs X Y Z ROLL PITCH YAW");
               const char* names[6] = {"X", "Y", "Z", "ROLL", "PITCH", "YAW"};
               try {
                   for (std::size_t k = 0; k < 6; ++k)
                       a.pose[k] = parseDouble(values[k], names[k]);
               } catch (const UsageError& e) {
                   throw CLI::ValidationError(e.what());
               }
           },
           "the vehicle's (= the scanner's) position in m, world frame, and\n"
           "attitude in degrees (Z-Y-X: yaw, then pitch, then roll)")
        ->expected(6)
        ->allow_extra_args(false)
        ->type_name("X Y Z ROLL PITCH YAW")
        ->option_text("X Y Z ROLL PITCH YAW REQUIRED")
        ->required();
    app->add_option_function<std::string>(
           "--noise", [&a](const std::string& v) { a.noise = v == "on"; },
           "range noise and dropouts (default on)")
        ->type_name("on|off")
        ->check(CLI::IsMember({"on", "off"}).description(""));
    app->add_option_function<std::string>(
           "--seed",
           [&a](const std::string& v) {
               try {
                   a.seed = parseUnsigned(v, "--seed");
               } catch (const UsageError& e) {
                   throw CLI::ValidationError(e.what());
               }
           },
           "noise seed (default 1); the same seed gives the same scan")
        ->type_name("N");
    return app;
}

}  // namespace

std::string scanUsage() {
    ScanArguments unused;
    return scanApp(unused)->help();
}

int runScan(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    ScanArguments a;
    const auto app = scanApp(a);
    if (const auto status = parseCommandLine(*app, args, out, err)) return *status;
    const std::string& scenario_name = a.scenario;
    const bool noise = a.noise;
    const unsigned long long seed = a.seed;

    std::string error;
    const auto scenario = sim::loadScenario(scenario_name, &error);
    if (!scenario) {
        err << "kestrel-tool scan: " << error << "\n";
        return 1;
    }
    const auto world = sim::buildWorld(*scenario);
    sim::LidarConfig config;
    config.noise = noise;
    const sim::LidarModel lidar(config);
    constexpr double kDeg = std::numbers::pi / 180.0;
    const auto& p = a.pose;
    std::mt19937_64 rng(seed);
    const auto scan =
        lidar.scan(*world, Eigen::Vector3d(p[0], p[1], p[2]),
                   frames::bodyToWorld(p[3] * kDeg, p[4] * kDeg, p[5] * kDeg), 0, rng);
    char line[64];
    for (std::size_t i = 0; i < scan.range.size(); ++i) {
        const double bearing =
            (scan.first_bearing + static_cast<double>(i) * scan.bearing_step) / kDeg;
        const float r = scan.range[i];
        if (std::isnan(r))
            std::snprintf(line, sizeof line, "%.2f nan\n", bearing);
        else
            std::snprintf(line, sizeof line, "%.2f %.4f\n", bearing, static_cast<double>(r));
        out << line;
    }
    return 0;
}

}  // namespace kestrel::tool
