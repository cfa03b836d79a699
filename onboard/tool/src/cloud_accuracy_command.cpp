#include "cloud_accuracy_command.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <ostream>

#include "command_line.h"
#include "kestrel/onboard/json_figure.h"
#include "kestrel/protocol/percentile.h"
#include "kestrel/sim/scenario.h"

namespace kestrel::tool {

CloudAccuracy measureCloudAccuracy(const sim::ShapeWorld& world, const cloud::Points& points,
                                   double beyond_m) {
    CloudAccuracy r;
    r.points = points.size();
    r.beyond_m = beyond_m;
    r.distance_m.reserve(points.size());
    double sum = 0, max = 0;
    std::size_t beyond = 0;
    for (const auto& p : points) {
        const double d = world.distanceToSurface(Eigen::Vector3d(p[0], p[1], p[2]));
        r.distance_m.push_back(d);
        sum += d;
        max = std::max(max, d);
        if (d > beyond_m) ++beyond;
    }
    constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    const bool measured = r.points > 0 && std::isfinite(sum);
    const double n = static_cast<double>(r.points);
    r.mean_m = measured ? sum / n : kNaN;
    r.max_m = measured ? max : kNaN;
    r.beyond_share = measured ? static_cast<double>(beyond) / n : kNaN;
    r.median_m = measured ? protocol::median(r.distance_m) : kNaN;
    r.p95_m = measured ? protocol::percentile(r.distance_m, 95) : kNaN;
    return r;
}

namespace {

struct AccuracyArguments {
    std::string cloud, scenario, distances;
    double beyond_m = 0.05;
    bool json = false;
};

std::unique_ptr<CLI::App> accuracyApp(AccuracyArguments& a) {
    auto app = commandApp(
        "cloud-accuracy",
        "Measures a cloud (PLY, PCD or XYZ, in the scenario's world frame: what postprocess "
        "writes)\nagainst the scenario's true surfaces: the exact distance of every point to "
        "the nearest\nsurface of any shape or mesh (a point inside a solid counts its depth "
        "below the nearest\nface). Prints the point count, mean, median, p95 (nearest rank), "
        "maximum, and the share\nof points beyond a threshold.\n");
    app->add_option("CLOUD", a.cloud, "the cloud to measure (.ply, .pcd or .xyz)")
        ->type_name("CLOUD")
        ->required();
    app->add_option("--scenario", a.scenario,
                    "a built-in name (see `kestrel-tool scenarios`) or a .scn file path")
        ->type_name("SCENARIO")
        ->required();
    app->add_option("--beyond", a.beyond_m,
                    "metres: count the share of points farther than this (default 0.05)")
        ->type_name("M")
        ->check(number([](double m) { return m > 0; }, "must be positive"));
    app->add_option("--distances", a.distances,
                    "also write the cloud with each point's distance (.ply or .pcd: x y z\n"
                    "label, label = distance in mm, rounded; CloudCompare shows it as a\n"
                    "scalar field)")
        ->type_name("OUT");
    app->add_flag("--json", a.json,
                  "print one JSON object on one line: cloud, scenario, points, mean_m,\n"
                  "median_m, p95_m, max_m, beyond_m, beyond_share (a fraction); a figure\n"
                  "not measured is null");
    return app;
}

}  // namespace

std::string cloudAccuracyUsage() {
    AccuracyArguments unused;
    return accuracyApp(unused)->help();
}

int runCloudAccuracy(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    AccuracyArguments a;
    const auto app = accuracyApp(a);
    if (const auto status = parseCommandLine(*app, args, out, err)) return *status;

    std::string error;
    const auto scenario = sim::loadScenario(a.scenario, &error);
    if (!scenario) {
        err << "kestrel-tool cloud-accuracy: " << error << "\n";
        return 1;
    }
    const auto points = cloud::loadCloud(a.cloud, &error);
    if (!points) {
        err << "kestrel-tool cloud-accuracy: " << error << "\n";
        return 1;
    }
    const auto world = sim::buildShapeWorld(*scenario);
    const CloudAccuracy r = measureCloudAccuracy(*world, *points, a.beyond_m);

    if (!a.distances.empty()) {
        std::vector<std::uint32_t> mm;
        mm.reserve(r.distance_m.size());
        for (const double d : r.distance_m)
            mm.push_back(std::isfinite(d)
                             ? static_cast<std::uint32_t>(std::lround(std::min(d * 1000.0, 4.0e9)))
                             : std::numeric_limits<std::uint32_t>::max());
        if (!cloud::saveLabelledCloud(a.distances, *points, mm, &error)) {
            err << "kestrel-tool cloud-accuracy: " << error << "\n";
            return 1;
        }
    }

    if (a.json) {
        const onboard::Json j{{"cloud", a.cloud},
                              {"scenario", a.scenario},
                              {"points", r.points},
                              {"mean_m", onboard::figure(r.mean_m, 5)},
                              {"median_m", onboard::figure(r.median_m, 5)},
                              {"p95_m", onboard::figure(r.p95_m, 5)},
                              {"max_m", onboard::figure(r.max_m, 5)},
                              {"beyond_m", onboard::figure(r.beyond_m)},
                              {"beyond_share", onboard::figure(r.beyond_share, 5)}};
        out << onboard::dump(j) << "\n";
        return 0;
    }
    // Centimetres, the figures' natural unit here; "n/a" for one not measured.
    auto cm = [](double m) {
        char buf[32];
        if (!std::isfinite(m)) return std::string("n/a");
        std::snprintf(buf, sizeof buf, "%.2f cm", m * 100);
        return std::string(buf);
    };
    char share[32] = "n/a";
    if (std::isfinite(r.beyond_share))
        std::snprintf(share, sizeof share, "%.1f %%", r.beyond_share * 100);
    out << "cloud-accuracy: " << a.cloud << " against " << a.scenario << "\n"
        << "points:  " << r.points << "\n"
        << "mean:    " << cm(r.mean_m) << "\n"
        << "median:  " << cm(r.median_m) << "\n"
        << "p95:     " << cm(r.p95_m) << "\n"
        << "max:     " << cm(r.max_m) << "\n"
        << "beyond " << cm(r.beyond_m) << ": " << share << "\n";
    return 0;
}

}  // namespace kestrel::tool
