// Prints how long a 1080-beam LiDAR scan takes in a cluttered scenario (the workshop) with a
// 10 000-triangle mesh added (a tessellated sphere standing in for a scanned machine), and a
// collision query. Figures only; no assertion.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "kestrel/sensors/frames.h"
#include "kestrel/sim/lidar.h"
#include "kestrel/sim/scenario.h"

using namespace kestrel::sim;

int main() {
    std::string error;
    auto scenario = loadScenario("workshop", &error);
    if (!scenario) {
        std::fprintf(stderr, "%s\n", error.c_str());
        return 1;
    }
    // UV sphere of radius 0.8 m at (11, -1, 1.5): 50 rings x 100 segments x 2 = 10 000 triangles.
    MeshSpec mesh;
    mesh.file = "(generated sphere)";
    const int rings = 50, segments = 100;
    const Eigen::Vector3d c(11, -1, 1.5);
    auto point = [&](int i, int j) {
        const double th = std::numbers::pi * i / rings, ph = 2 * std::numbers::pi * j / segments;
        return Eigen::Vector3d(c + 0.8 * Eigen::Vector3d(std::sin(th) * std::cos(ph),
                                                         std::sin(th) * std::sin(ph),
                                                         std::cos(th)));
    };
    for (int i = 0; i < rings; ++i)
        for (int j = 0; j < segments; ++j) {
            const auto a = point(i, j), b = point(i + 1, j), d = point(i, j + 1),
                       e = point(i + 1, j + 1);
            for (const auto& v : {a, b, e, a, e, d})
                mesh.vertices.push_back(v);
        }
    scenario->shapes.push_back(mesh);
    const auto t0 = std::chrono::steady_clock::now();
    const auto world = buildWorld(*scenario);
    const auto t1 = std::chrono::steady_clock::now();

    const LidarModel lidar;
    std::mt19937_64 rng(1);
    const int scans = 200;
    std::size_t returns = 0;
    const auto t2 = std::chrono::steady_clock::now();
    for (int k = 0; k < scans; ++k) {
        const double yaw = 2 * std::numbers::pi * k / scans;
        const auto scan = lidar.scan(*world, Eigen::Vector3d(6, -1, 1.5),
                                     kestrel::frames::bodyToWorld(0.05, -0.03, yaw), k / 40.0, rng);
        for (const float r : scan.range)
            returns += !std::isnan(r);
    }
    const auto t3 = std::chrono::steady_clock::now();
    int collisions = 0;
    const int spheres = 100000;
    for (int k = 0; k < spheres; ++k)
        collisions += world->intersectsSphere(Eigen::Vector3d(-2 + 0.00018 * k, 0.5, 1.5), 0.45);
    const auto t4 = std::chrono::steady_clock::now();

    auto ms = [](auto a, auto b) {
        return std::chrono::duration<double, std::milli>(b - a).count();
    };
    std::printf("world: %zu shapes (incl. 10000 mesh triangles), BVH built in %.1f ms\n",
                scenario->shapes.size() - 1 + 10000, ms(t0, t1));
    std::printf("scan: %.3f ms per 1080-beam scan (%d scans, %.1f%% returns)\n", ms(t2, t3) / scans,
                scans, 100.0 * returns / (scans * 1080.0));
    std::printf("collision: %.2f us per sphere query (%d queries, %d hits)\n",
                1000 * ms(t3, t4) / spheres, spheres, collisions);
    return 0;
}
