// map_view_bench: frames per second of MapView rendered into a QImage (the raster engine the
// offscreen and xcb platforms paint with) with 10^6 map points while a 1080-point LiDAR scan
// changes every frame — issue 6 §7 asks for ≥ 30 fps. Each scenario runs with the tile cache and
// without it (the baseline: every visible point drawn every frame), in the same run.
// Usage: map_view_bench [--points N] [--seconds S] [--size WxH]. Prints figures, asserts nothing.
#include <QApplication>
#include <QElapsedTimer>
#include <QImage>
#include <QPainter>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <random>
#include <vector>

#include "kestrel/widgets/map_view.h"

using kestrel::widgets::MapPoint;
using kestrel::widgets::MapView;

namespace {

struct Options {
    size_t points = 1'000'000;
    double seconds = 2.0;  // per scenario
    int width = 1280, height = 720;
};

struct Scenario {
    const char* name;
    bool heading_up;  // the view turns and follows the vehicle every frame
    bool add_points;  // 1080 new map points arrive per frame (map insertion while flying)
};

// A 40 m × 30 m hall: walls, pillars and clutter, heights 0…3 m.
std::vector<MapPoint> makeMap(size_t n, std::mt19937& rng) {
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    std::vector<MapPoint> pts;
    pts.reserve(n);
    for (size_t k = 0; k < n; ++k) {
        const float r = u(rng);
        float x, y;
        if (r < 0.5f) {  // walls
            const float t = u(rng);
            switch (k % 4) {
                case 0:
                    x = -20 + 40 * t, y = -15;
                    break;
                case 1:
                    x = -20 + 40 * t, y = 15;
                    break;
                case 2:
                    x = -20, y = -15 + 30 * t;
                    break;
                default:
                    x = 20, y = -15 + 30 * t;
                    break;
            }
            x += 0.05f * (u(rng) - 0.5f);
            y += 0.05f * (u(rng) - 0.5f);
        } else {  // clutter anywhere
            x = -20 + 40 * u(rng);
            y = -15 + 30 * u(rng);
        }
        pts.push_back({x, y, 3.0f * u(rng)});
    }
    return pts;
}

struct Result {
    double first_ms = 0;
    double fps = 0;
    int frames = 0;
};

Result run(const Options& o, const std::vector<MapPoint>& map, const Scenario& s, bool cache) {
    MapView view;
    view.resize(o.width, o.height);
    view.setTileCacheEnabled(cache);
    view.setZoom(40.0);  // px/m: 32 m × 18 m visible at 1280 × 720
    view.setNorthUp(!s.heading_up);
    view.setFollowVehicle(s.heading_up);
    view.addMapPoints(map);
    QImage frame(o.width, o.height, QImage::Format_ARGB32_Premultiplied);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> range(1.0, 12.0);
    std::vector<QPointF> scan(1080);
    std::vector<MapPoint> fresh(1080);
    Result r;
    QElapsedTimer clock;
    clock.start();
    qint64 steady_from = 0;
    for (int f = 0;; ++f) {
        // Vehicle on a slow circle; yaw along the path.
        const double t = f / 40.0;
        const double x = 6 * std::cos(0.2 * t), y = 6 * std::sin(0.2 * t);
        const double yaw = 0.2 * t + std::numbers::pi / 2;
        view.setVehiclePose(x, y, yaw);
        for (size_t k = 0; k < scan.size(); ++k) {
            const double a = yaw + (static_cast<double>(k) / 3.0 - 180.0) * std::numbers::pi / 180;
            const double d = range(rng);
            scan[k] = {x + d * std::cos(a), y + d * std::sin(a)};
            fresh[k] = {static_cast<float>(scan[k].x()), static_cast<float>(scan[k].y()),
                        static_cast<float>(1.0 + 0.1 * std::sin(a))};
        }
        view.setScan(scan);
        if (s.add_points) view.addMapPoints(fresh);
        view.render(&frame);
        if (f == 0) {
            r.first_ms = static_cast<double>(clock.nsecsElapsed()) / 1e6;
            steady_from = clock.nsecsElapsed();
            continue;
        }
        const double steady_s = static_cast<double>(clock.nsecsElapsed() - steady_from) / 1e9;
        r.frames = f;
        // The slow baseline stops after a quarter of the time once it has 10 frames.
        if (steady_s >= o.seconds || (!cache && f >= 10 && steady_s >= o.seconds / 4)) {
            r.fps = f / steady_s;
            break;
        }
    }
    return r;
}

}  // namespace

int main(int argc, char** argv) {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    Options o;
    for (int i = 1; i < argc; i += 2) {
        const bool has_value = i + 1 < argc;
        bool ok = has_value;
        if (ok && !std::strcmp(argv[i], "--points")) {
            o.points = std::strtoul(argv[i + 1], nullptr, 10);
            ok = o.points > 0;
        } else if (ok && !std::strcmp(argv[i], "--seconds")) {
            o.seconds = std::strtod(argv[i + 1], nullptr);
            ok = o.seconds > 0;
        } else if (ok && !std::strcmp(argv[i], "--size")) {
            ok = std::sscanf(argv[i + 1], "%dx%d", &o.width, &o.height) == 2 && o.width > 0 &&
                 o.height > 0;
        } else {
            ok = false;
        }
        if (!ok) {
            std::fprintf(stderr,
                         "map_view_bench: bad argument '%s'\nusage: map_view_bench "
                         "[--points N] [--seconds S] [--size WxH]\n",
                         argv[i]);
            return 2;
        }
    }
    QApplication app(argc, argv);
    std::mt19937 rng(42);
    const auto map = makeMap(o.points, rng);
    std::printf(
        "MapView, %zu map points, 1080-point scan changing every frame, %dx%d px, 40 px/m\n",
        map.size(), o.width, o.height);
    std::printf("%-34s %10s %12s %10s\n", "scenario", "cache", "first (ms)", "fps");
    const Scenario scenarios[] = {{"north-up, static view", false, false},
                                  {"heading-up + follow (turning)", true, false},
                                  {"heading-up + 1080 map pts/frame", true, true}};
    for (const Scenario& s : scenarios) {
        for (bool cache : {true, false}) {
            const Result r = run(o, map, s, cache);
            std::printf("%-34s %10s %12.1f %10.1f   (%d frames)\n", s.name,
                        cache ? "tiles" : "none", r.first_ms, r.fps, r.frames);
            std::fflush(stdout);
        }
    }
    return 0;
}
