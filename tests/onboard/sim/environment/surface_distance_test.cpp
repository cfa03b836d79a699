// Shape::distanceToSurface and ShapeWorld::distanceToSurface against hand-computed cases: outside
// and inside each solid, off each sheet, and ShapeWorld's hierarchy search against brute force.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "kestrel/sim/shape_world.h"
#include "test_worlds.h"

namespace kestrel::sim {
namespace {

using Eigen::Vector3d;
constexpr double kEps = 1e-12;

TEST(SurfaceDistance, BoxOutsideEdgeCornerAndInside) {
    const Box box(Vector3d(0, 0, 0), Vector3d(2, 4, 6));                  // half extents 1, 2, 3
    EXPECT_NEAR(box.distanceToSurface({3, 0, 0}), 2, kEps);               // off a face
    EXPECT_NEAR(box.distanceToSurface({2, 3, 0}), std::sqrt(2.0), kEps);  // off an edge
    EXPECT_NEAR(box.distanceToSurface({2, 3, 4}), std::sqrt(3.0), kEps);  // off a corner
    EXPECT_NEAR(box.distanceToSurface({1, 0, 0}), 0, kEps);               // on a face
    EXPECT_NEAR(box.distanceToSurface({0.5, 0, 0}), 0.5, kEps);           // inside: nearest face
    EXPECT_NEAR(box.distanceToSurface({0, 0, 0}), 1, kEps);               // the centre
    EXPECT_NEAR(box.distanceToSurface({0, 1.9, -2.5}), 0.1, kEps);
}

TEST(SurfaceDistance, YawedBox) {
    const double c = std::cos(std::numbers::pi / 4);
    const Box box(Vector3d(1, 1, 0), Vector3d(2, 2, 2), std::numbers::pi / 4);
    // 3 m along the box's own x axis: 2 m beyond its face.
    EXPECT_NEAR(box.distanceToSurface(Vector3d(1, 1, 0) + 3 * Vector3d(c, c, 0)), 2, kEps);
    // 1.2 m along world x from the centre: local (0.6 √2, -0.6 √2), inside.
    EXPECT_NEAR(box.distanceToSurface({2.2, 1, 0}), 1 - 0.6 * std::sqrt(2.0), kEps);
}

TEST(SurfaceDistance, SolidCylinder) {
    const Cylinder cyl(Vector3d(0, 0, 0), 1, 2);
    EXPECT_NEAR(cyl.distanceToSurface({3, 0, 1}), 2, kEps);
    EXPECT_NEAR(cyl.distanceToSurface({0, 3, 1}), 2, kEps);
    EXPECT_NEAR(cyl.distanceToSurface({2, 0, 3}), std::sqrt(2.0), kEps);  // off the rim
    EXPECT_NEAR(cyl.distanceToSurface({0, 0, -0.5}), 0.5, kEps);          // below the cap
    EXPECT_NEAR(cyl.distanceToSurface({0, 0, 1}), 1, kEps);  // on the axis: the axis is no surface
    EXPECT_NEAR(cyl.distanceToSurface({0.5, 0, 1.8}), 0.2, kEps);  // inside, under the top cap
    EXPECT_NEAR(cyl.distanceToSurface({0, -0.7, 1}), 0.3, kEps);   // inside, by the side
}

TEST(SurfaceDistance, HollowTube) {
    const Cylinder tube(Vector3d(1, 2, 0), 1, 2, 0.8);
    EXPECT_NEAR(tube.distanceToSurface({1, 2, 1}), 0.8, kEps);      // on the axis: inner wall
    EXPECT_NEAR(tube.distanceToSurface({1.9, 2, 1}), 0.1, kEps);    // inside the wall
    EXPECT_NEAR(tube.distanceToSurface({1, 2.85, 1}), 0.05, kEps);  // nearer the inner face
    EXPECT_NEAR(tube.distanceToSurface({1.5, 2, 2.3}), 0.3 * std::sqrt(2.0), kEps);  // above
    EXPECT_NEAR(tube.distanceToSurface({1.9, 2, 2.4}), 0.4, kEps);  // above the annulus
}

TEST(SurfaceDistance, RectangleFlatAndTilted) {
    const Rectangle flat(Vector3d(0, 0, 0), Eigen::Vector2d(2, 1));
    EXPECT_NEAR(flat.distanceToSurface({0.3, 0.2, 0.3}), 0.3, kEps);
    EXPECT_NEAR(flat.distanceToSurface({0.3, 0.2, -0.3}), 0.3, kEps);  // either side
    EXPECT_NEAR(flat.distanceToSurface({2, 0, 0}), 1, kEps);
    EXPECT_NEAR(flat.distanceToSurface({2, 1.5, 1}), std::sqrt(3.0), kEps);
    const double c = std::cos(std::numbers::pi / 4);
    const Rectangle tilted(Vector3d(0, 0, 1), Eigen::Vector2d(2, 2), 0, std::numbers::pi / 4);
    // Its normal is (-c, 0, c): half a metre along it.
    EXPECT_NEAR(tilted.distanceToSurface(Vector3d(0, 0, 1) + 0.5 * Vector3d(-c, 0, c)), 0.5, kEps);
}

TEST(SurfaceDistance, WedgeOutsideAndInside) {
    // x in [-1, 1], y in [-0.5, 0.5]; top z = (x + 1) / 2, vertical face at x = 1.
    const Wedge w(Vector3d(0, 0, 0), Vector3d(2, 1, 1));
    EXPECT_NEAR(w.distanceToSurface({0, 0, -0.2}), 0.2, kEps);              // under the floor face
    EXPECT_NEAR(w.distanceToSurface({2, 0, 0.5}), 1, kEps);                 // off the vertical face
    EXPECT_NEAR(w.distanceToSurface({0, 0, 2}), 3 / std::sqrt(5.0), kEps);  // above the slope
    EXPECT_NEAR(w.distanceToSurface({0.8, 0, 0.15}), 0.15, kEps);           // inside: the floor
    EXPECT_NEAR(w.distanceToSurface({0.9, 0.1, 0.5}), 0.1, kEps);  // inside: the vertical face
    EXPECT_NEAR(w.distanceToSurface({-0.6, 0, 0.1}), 0.2 / std::sqrt(5.0),
                kEps);  // under the slope
}

TEST(SurfaceDistance, Capsule) {
    const Capsule cap(Vector3d(0, 0, 0), Vector3d(2, 0, 0), 0.5);
    EXPECT_NEAR(cap.distanceToSurface({1, 1, 0}), 0.5, kEps);
    EXPECT_NEAR(cap.distanceToSurface({1, 0, 0.2}), 0.3, kEps);  // inside
    EXPECT_NEAR(cap.distanceToSurface({3, 0, 0}), 0.5, kEps);    // off the end cap
    EXPECT_NEAR(cap.distanceToSurface({-1, 1, 0}), std::sqrt(2.0) - 0.5, kEps);
}

TEST(SurfaceDistance, Triangle) {
    const Triangle t(Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(0, 1, 0));
    EXPECT_NEAR(t.distanceToSurface({0.2, 0.2, 0.5}), 0.5, kEps);
    EXPECT_NEAR(t.distanceToSurface({0.2, 0.2, -0.5}), 0.5, kEps);
    EXPECT_NEAR(t.distanceToSurface({2, 0, 0}), 1, kEps);
    EXPECT_NEAR(t.distanceToSurface({1, 1, 0}), std::sqrt(0.5), kEps);  // off the hypotenuse
}

TEST(SurfaceDistance, EmptyWorldIsInfinitelyFar) {
    const ShapeWorld w({});
    EXPECT_EQ(w.distanceToSurface({0, 0, 0}), std::numeric_limits<double>::infinity());
}

TEST(SurfaceDistance, RoomFromInside) {
    // Interior x in [-5, 5], y in [-3, 3], z in [0, 4], walls 0.3 m thick.
    const ShapeWorld w = test::roomWorld(5, 3, 4);
    EXPECT_NEAR(w.distanceToSurface({0, 0, 1}), 1, kEps);      // the floor
    EXPECT_NEAR(w.distanceToSurface({4.5, 0, 2}), 0.5, kEps);  // the +x wall
    EXPECT_NEAR(w.distanceToSurface({0, 0, 3.9}), 0.1, kEps);  // the ceiling
    EXPECT_NEAR(w.distanceToSurface({5.1, 0, 2}), 0.1, kEps);  // inside the +x wall
}

// The hierarchy's pruning never changes the answer: many shapes of every kind, many points, the
// brute-force minimum over the shapes (to rounding).
TEST(SurfaceDistance, HierarchyEqualsBruteForce) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> pos(-10, 10), size(0.1, 2), angle(-3, 3);
    auto point = [&] { return Vector3d(pos(rng), pos(rng), pos(rng) / 4 + 2); };
    std::vector<std::unique_ptr<Shape>> shapes, copies;
    for (int i = 0; i < 60; ++i) {
        const Vector3d c = point();
        const Vector3d s(size(rng), size(rng), size(rng));
        const double yaw = angle(rng), tilt = angle(rng);
        for (auto* list : {&shapes, &copies}) {
            switch (i % 6) {
                case 0:
                    list->push_back(std::make_unique<Box>(c, s, yaw));
                    break;
                case 1:
                    list->push_back(std::make_unique<Cylinder>(c, s.x(), s.z(), s.x() / 3));
                    break;
                case 2:
                    list->push_back(
                        std::make_unique<Rectangle>(c, Eigen::Vector2d(s.x(), s.y()), yaw, tilt));
                    break;
                case 3:
                    list->push_back(std::make_unique<Wedge>(c, s, yaw));
                    break;
                case 4:
                    list->push_back(std::make_unique<Capsule>(c, c + s, s.x() / 4));
                    break;
                default:
                    list->push_back(std::make_unique<Triangle>(c, c + s, c + s.cross(c)));
            }
        }
    }
    const ShapeWorld w(std::move(shapes));
    for (int k = 0; k < 2000; ++k) {
        const Vector3d p = point();
        double brute = std::numeric_limits<double>::infinity();
        for (const auto& s : copies)
            brute = std::min(brute, s->distanceToSurface(p));
        ASSERT_NEAR(w.distanceToSurface(p), brute, kEps) << p.transpose();
    }
}

}  // namespace
}  // namespace kestrel::sim
