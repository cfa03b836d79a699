#include "synthetic_clouds.h"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace kestrel::slam::test {

namespace {

void wall(PointCloud& out, Eigen::Vector2d a, Eigen::Vector2d b, double z0, double z1,
          double step) {
    const double len = (b - a).norm();
    for (double s = 0; s <= len; s += step)
        for (double z = z0; z <= z1 + 1e-9; z += step) {
            const Eigen::Vector2d p = a + (b - a) * (s / len);
            out.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()),
                             static_cast<float>(z));
        }
}

}  // namespace

PointCloud boxRoom(double a, double b, double z0, double z1, double step) {
    PointCloud out;
    wall(out, {-a, -b}, {a, -b}, z0, z1, step);
    wall(out, {a, -b}, {a, b}, z0, z1, step);
    wall(out, {a, b}, {-a, b}, z0, z1, step);
    wall(out, {-a, b}, {-a, -b}, z0, z1, step);
    // A pillar (0.4 m square) off-centre.
    const Eigen::Vector2d c(0.4 * a, -0.3 * b);
    wall(out, c + Eigen::Vector2d(-0.2, -0.2), c + Eigen::Vector2d(0.2, -0.2), z0, z1, step);
    wall(out, c + Eigen::Vector2d(0.2, -0.2), c + Eigen::Vector2d(0.2, 0.2), z0, z1, step);
    wall(out, c + Eigen::Vector2d(0.2, 0.2), c + Eigen::Vector2d(-0.2, 0.2), z0, z1, step);
    wall(out, c + Eigen::Vector2d(-0.2, 0.2), c + Eigen::Vector2d(-0.2, -0.2), z0, z1, step);
    return out;
}

PointCloud corridor(double length, double w, double z0, double z1, double step) {
    PointCloud out;
    wall(out, {-length / 2, -w}, {length / 2, -w}, z0, z1, step);
    wall(out, {-length / 2, w}, {length / 2, w}, z0, z1, step);
    return out;
}

PointCloud closedCorridor(double length, double w, double z0, double z1, double step) {
    PointCloud out = corridor(length, w, z0, z1, step);
    for (const double end : {-length / 2, length / 2})
        for (double y = -w; y <= w; y += step)
            for (double z = z0; z <= z1; z += step)
                out.emplace_back(static_cast<float>(end), static_cast<float>(y),
                                 static_cast<float>(z));
    return out;
}

PointCloud auditorium(double r0, double slope, double z0, double z1, double step) {
    PointCloud out;
    for (double z = z0; z <= z1 + 1e-9; z += step) {
        const double r = r0 + slope * z;
        const int n = static_cast<int>(2 * std::numbers::pi * r / step);
        for (int i = 0; i < n; ++i) {
            const double a = 2 * std::numbers::pi * i / n;
            out.emplace_back(static_cast<float>(r * std::cos(a)),
                             static_cast<float>(r * std::sin(a)), static_cast<float>(z));
        }
    }
    return out;
}

PointCloud rampCorridor(double length, double w, double step) {
    PointCloud out = corridor(length, w, -1.0, 5.0, step);
    const double slope = std::tan(10.0 * std::numbers::pi / 180.0);
    for (double x = -length / 2; x <= length / 2; x += step)
        for (double y = -w; y <= w; y += step)
            out.emplace_back(static_cast<float>(x), static_cast<float>(y),
                             static_cast<float>(-1.0 + slope * (x + length / 2)));
    return out;
}

PointCloud steepRampCorridor(double length, double w, double slope_deg, double step) {
    PointCloud out = corridor(length, w, -1.0, 5.0, step);
    const double slope = std::tan(slope_deg * std::numbers::pi / 180.0);
    for (double x = -length / 2; x <= length / 2; x += step)
        for (double y = -w; y <= w; y += step)
            out.emplace_back(static_cast<float>(x), static_cast<float>(y),
                             static_cast<float>(-1.0 + slope * (x + length / 2)));
    return out;
}

PointCloud seenFrom(const PointCloud& world, double x, double y, double z, double yaw) {
    const Eigen::Matrix3f r =
        Eigen::AngleAxisf(static_cast<float>(-yaw), Eigen::Vector3f::UnitZ()).toRotationMatrix();
    const Eigen::Vector3f t(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
    PointCloud out;
    out.reserve(world.size());
    for (const auto& p : world)
        out.push_back(r * (p - t));
    return out;
}

}  // namespace kestrel::slam::test
