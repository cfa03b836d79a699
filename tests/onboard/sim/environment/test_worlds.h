// Worlds with known geometry for the environment tests.
#pragma once

#include <memory>
#include <vector>

#include "kestrel/sim/shape_world.h"

namespace kestrel::sim::test {

// A closed room with interior x in [-hx, hx], y in [-hy, hy], z in [0, h]; walls 0.3 m thick.
inline std::vector<std::unique_ptr<Shape>> roomShapes(double hx, double hy, double h) {
    const double t = 0.3;
    std::vector<std::unique_ptr<Shape>> s;
    s.push_back(std::make_unique<Box>(Eigen::Vector3d(0, 0, -t / 2),
                                      Eigen::Vector3d(2 * hx + 2 * t, 2 * hy + 2 * t, t)));
    s.push_back(std::make_unique<Box>(Eigen::Vector3d(0, 0, h + t / 2),
                                      Eigen::Vector3d(2 * hx + 2 * t, 2 * hy + 2 * t, t)));
    s.push_back(std::make_unique<Box>(Eigen::Vector3d(hx + t / 2, 0, h / 2),
                                      Eigen::Vector3d(t, 2 * hy + 2 * t, h)));
    s.push_back(std::make_unique<Box>(Eigen::Vector3d(-hx - t / 2, 0, h / 2),
                                      Eigen::Vector3d(t, 2 * hy + 2 * t, h)));
    s.push_back(std::make_unique<Box>(Eigen::Vector3d(0, hy + t / 2, h / 2),
                                      Eigen::Vector3d(2 * hx, t, h)));
    s.push_back(std::make_unique<Box>(Eigen::Vector3d(0, -hy - t / 2, h / 2),
                                      Eigen::Vector3d(2 * hx, t, h)));
    return s;
}

inline ShapeWorld roomWorld(double hx, double hy, double h) {
    return ShapeWorld(roomShapes(hx, hy, h));
}

inline ShapeWorld single(std::unique_ptr<Shape> shape) {
    std::vector<std::unique_ptr<Shape>> s;
    s.push_back(std::move(shape));
    return ShapeWorld(std::move(s));
}

}  // namespace kestrel::sim::test
