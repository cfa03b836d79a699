// kestrel-tool scan: one simulated LiDAR sweep, for checking scenario geometry by hand.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <ostream>
#include <random>

#include "arguments.h"
#include "command.h"
#include "kestrel/sim/attitude.h"
#include "kestrel/sim/lidar.h"
#include "kestrel/sim/scenario.h"

namespace kestrel::tool {

const char* const kScanUsage =
    "usage: kestrel-tool scan --scenario SCENARIO --pose X Y Z ROLL PITCH YAW\n"
    "                         [--noise on|off] [--seed N]\n"
    "\n"
    "Prints one simulated LiDAR scan (Hokuyo UTM-30LX model: 1080 beams, -135 to +134.75 deg),\n"
    "one line per beam: `bearing_deg range_m`, `nan` for no return. Bearing 0 is straight ahead\n"
    "(body +x), positive anticlockwise seen from above.\n"
    "\n"
    "  --scenario SCENARIO  a built-in name (see `kestrel-tool scenarios`) or a .scn file path\n"
    "  --pose X Y Z ROLL PITCH YAW\n"
    "                       the vehicle's (= the scanner's) position in m, world frame, and\n"
    "                       attitude in degrees (Z-Y-X: yaw, then pitch, then roll)\n"
    "  --noise on|off       range noise and dropouts (default on)\n"
    "  --seed N             noise seed (default 1); the same seed gives the same scan\n";

int runScan(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    std::string scenario_name;
    std::optional<std::array<double, 6>> pose;
    bool noise = true;
    unsigned long long seed = 1;
    try {
        for (std::size_t i = 0; i < args.size(); ++i) {
            const std::string& a = args[i];
            auto value = [&](const char* what) -> const std::string& {
                if (i + 1 >= args.size()) throw UsageError(a + " needs " + what);
                return args[++i];
            };
            if (a == "--scenario") {
                scenario_name = value("a scenario name or path");
            } else if (a == "--pose") {
                if (i + 6 >= args.size()) throw UsageError("--pose needs X Y Z ROLL PITCH YAW");
                std::array<double, 6> p{};
                const char* names[6] = {"X", "Y", "Z", "ROLL", "PITCH", "YAW"};
                for (int k = 0; k < 6; ++k)
                    p[k] = parseDouble(args[++i], names[k]);
                pose = p;
            } else if (a == "--noise") {
                const std::string& v = value("on or off");
                if (v != "on" && v != "off")
                    throw UsageError("--noise takes on or off, got '" + v + "'");
                noise = v == "on";
            } else if (a == "--seed") {
                seed = parseUnsigned(value("a number"), "--seed");
            } else {
                throw UsageError("unknown option '" + a + "'");
            }
        }
        if (scenario_name.empty()) throw UsageError("--scenario is required");
        if (!pose) throw UsageError("--pose is required");
    } catch (const UsageError& e) {
        err << "kestrel-tool scan: " << e.what() << "\n" << kScanUsage;
        return 2;
    }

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
    const auto& p = *pose;
    std::mt19937_64 rng(seed);
    const auto scan = lidar.scan(*world, Eigen::Vector3d(p[0], p[1], p[2]),
                                 sim::bodyToWorld(p[3] * kDeg, p[4] * kDeg, p[5] * kDeg), 0, rng);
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
