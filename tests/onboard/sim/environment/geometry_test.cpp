// Ray casting and sphere overlap of each primitive against analytic answers.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "test_worlds.h"

namespace kestrel::sim {
namespace {

using Eigen::Vector3d;
using test::roomWorld;
using test::single;
constexpr double kDeg = std::numbers::pi / 180.0;

Vector3d horizontal(double bearing_deg) {
    return {std::cos(bearing_deg * kDeg), std::sin(bearing_deg * kDeg), 0};
}

TEST(BoxRoom, DistancesToWallsFromTheCentre) {
    const ShapeWorld w = roomWorld(5, 3, 4);
    const Vector3d o(0, 0, 1);
    struct Case {
        double bearing, expected;
    };
    for (const Case c :
         {Case{0, 5}, Case{90, 3}, Case{180, 5}, Case{-90, 3}, Case{45, 3 * std::sqrt(2.0)},
          Case{30, 5 / std::cos(30 * kDeg)}, Case{-150, 5 / std::cos(30 * kDeg)}}) {
        const auto hit = w.cast(o, horizontal(c.bearing), 30);
        ASSERT_TRUE(hit) << c.bearing;
        EXPECT_NEAR(hit->distance, c.expected, 1e-9) << c.bearing;
        EXPECT_NEAR((hit->point - (o + c.expected * horizontal(c.bearing))).norm(), 0, 1e-9);
        EXPECT_LT(hit->normal.dot(horizontal(c.bearing)), 0) << "normal faces the origin";
    }
    const auto up = w.cast(o, Vector3d::UnitZ(), 30);
    ASSERT_TRUE(up);
    EXPECT_NEAR(up->distance, 3, 1e-9);
    EXPECT_NEAR(up->normal.z(), -1, 1e-12);
    EXPECT_FALSE(w.cast(o, horizontal(0), 4.9)) << "max_range limits the search";
}

TEST(BoxRoom, BoundsCoverTheShell) {
    const auto b = roomWorld(5, 3, 4).bounds();
    EXPECT_NEAR(b.min().x(), -5.3, 1e-12);
    EXPECT_NEAR(b.max().y(), 3.3, 1e-12);
    EXPECT_NEAR(b.max().z(), 4.3, 1e-12);
}

TEST(Box, RotatedBoxIsADiamond) {
    // Yaw 45°: the 2x2 box centred at (5,0,0) is the diamond |x-5| + |y| <= sqrt(2).
    const ShapeWorld w =
        single(std::make_unique<Box>(Vector3d(5, 0, 0), Vector3d(2, 2, 2), 45 * kDeg));
    const auto hit = w.cast(Vector3d(0, 0.3, 0), Vector3d::UnitX(), 30);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->distance, 5 + 0.3 - std::sqrt(2.0), 1e-9);
    EXPECT_NEAR(hit->normal.x(), -std::sqrt(0.5), 1e-9);
    EXPECT_NEAR(hit->normal.y(), std::sqrt(0.5), 1e-9);
    EXPECT_FALSE(w.cast(Vector3d(0, 1.5, 0), Vector3d::UnitX(), 30));
    // The unrotated box would overlap a sphere at (6.1, 0.9, 0) r 0.1; the diamond does not.
    EXPECT_FALSE(w.intersectsSphere(Vector3d(6.1, 0.9, 0), 0.1));
    EXPECT_TRUE(w.intersectsSphere(Vector3d(5, 0, 0), 0.01)) << "sphere inside the solid";
    EXPECT_TRUE(w.intersectsSphere(Vector3d(5 + std::sqrt(2.0) + 0.09, 0, 0), 0.1));
    EXPECT_FALSE(w.intersectsSphere(Vector3d(5 + std::sqrt(2.0) + 0.11, 0, 0), 0.1));
}

TEST(Box, RayFromInsideFindsTheExitFace) {
    const ShapeWorld w = single(std::make_unique<Box>(Vector3d(0, 0, 0), Vector3d(2, 4, 6)));
    const auto hit = w.cast(Vector3d(0.5, 0, 0), Vector3d::UnitX(), 30);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->distance, 0.5, 1e-12);
    EXPECT_NEAR(hit->normal.x(), -1, 1e-12) << "turned towards the ray's origin";
}

TEST(Cylinder, SolidFromOutside) {
    const ShapeWorld w = single(std::make_unique<Cylinder>(Vector3d(5, 0, 0), 1, 3));
    auto hit = w.cast(Vector3d(0, 0, 1), Vector3d::UnitX(), 30);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->distance, 4, 1e-9);
    hit = w.cast(Vector3d(0, 0.6, 1), Vector3d::UnitX(), 30);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->distance, 4.2, 1e-9);
    EXPECT_NEAR(hit->normal.x(), -0.8, 1e-9);
    EXPECT_NEAR(hit->normal.y(), 0.6, 1e-9);
    hit = w.cast(Vector3d(5, 0.2, 10), -Vector3d::UnitZ(), 30);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->distance, 7, 1e-9) << "top cap";
    EXPECT_FALSE(w.cast(Vector3d(0, 0, 3.5), Vector3d::UnitX(), 30)) << "passes above it";
    EXPECT_FALSE(w.cast(Vector3d(0, 1.01, 1), Vector3d::UnitX(), 30));
    EXPECT_TRUE(w.intersectsSphere(Vector3d(5, 1.4, 1), 0.41));
    EXPECT_FALSE(w.intersectsSphere(Vector3d(5, 1.4, 1), 0.39));
    EXPECT_FALSE(w.intersectsSphere(Vector3d(5.8, 0.8, 3.3), 0.29)) << "beyond the rim";
}

TEST(Cylinder, HollowChimneyFromInside) {
    const ShapeWorld w = single(std::make_unique<Cylinder>(Vector3d::Zero(), 8, 125, 7.5));
    for (const double bearing : {0.0, 37.0, 90.0, 200.0, -75.0}) {
        const auto hit = w.cast(Vector3d(0, 0, 10), horizontal(bearing), 30);
        ASSERT_TRUE(hit) << bearing;
        EXPECT_NEAR(hit->distance, 7.5, 1e-9) << "the inner wall, not the outer";
        EXPECT_NEAR(hit->normal.dot(horizontal(bearing)), -1, 1e-9);
    }
    auto hit = w.cast(Vector3d(3, 0, 10), Vector3d::UnitX(), 30);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->distance, 4.5, 1e-9);
    hit = w.cast(Vector3d(3, 0, 10), -Vector3d::UnitX(), 30);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->distance, 10.5, 1e-9);
    EXPECT_FALSE(w.cast(Vector3d(0, 0, 10), Vector3d::UnitZ(), 200)) << "open at the top";
    hit = w.cast(Vector3d(20, 0, 10), -Vector3d::UnitX(), 30);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->distance, 12, 1e-9) << "outer wall from outside";
    hit = w.cast(Vector3d(7.75, 0, 10), Vector3d::UnitX(), 30);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->distance, 0.25, 1e-9) << "from within the wall";
    hit = w.cast(Vector3d(7.75, 0, 130), -Vector3d::UnitZ(), 30);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->distance, 5, 1e-9) << "the annular top";
    EXPECT_FALSE(w.intersectsSphere(Vector3d(0, 0, 10), 7.4));
    EXPECT_FALSE(w.intersectsSphere(Vector3d(7, 0, 10), 0.45));
    EXPECT_TRUE(w.intersectsSphere(Vector3d(7, 0, 10), 0.55));
    EXPECT_FALSE(w.intersectsSphere(Vector3d(0, 7.75, 126), 0.9));
    EXPECT_TRUE(w.intersectsSphere(Vector3d(0, 7.75, 126), 1.1));
}

TEST(Wedge, RampSurfaces) {
    // Slope from x=3 (z=0) to x=7 (z=2), width 2.
    const ShapeWorld w = single(std::make_unique<Wedge>(Vector3d(5, 0, 0), Vector3d(4, 2, 2)));
    auto hit = w.cast(Vector3d(0, 0, 0.5), Vector3d::UnitX(), 30);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->distance, 4, 1e-9);
    EXPECT_NEAR(hit->normal.x(), -1 / std::sqrt(5.0), 1e-9);
    EXPECT_NEAR(hit->normal.z(), 2 / std::sqrt(5.0), 1e-9);
    hit = w.cast(Vector3d(6, 0.5, 5), -Vector3d::UnitZ(), 30);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->distance, 3.5, 1e-9);
    hit = w.cast(Vector3d(10, 0, 1), -Vector3d::UnitX(), 30);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->distance, 3, 1e-9) << "vertical back face";
    EXPECT_FALSE(w.cast(Vector3d(0, 0, 2.1), Vector3d::UnitX(), 30));
    EXPECT_FALSE(w.cast(Vector3d(0, 1.1, 0.5), Vector3d::UnitX(), 30));
    // Distance from (4, 0, 1.2) to the slope is (−1 + 2·1.2)/√5 = 0.626.
    EXPECT_FALSE(w.intersectsSphere(Vector3d(4, 0, 1.2), 0.6));
    EXPECT_TRUE(w.intersectsSphere(Vector3d(4, 0, 1.2), 0.65));
    EXPECT_TRUE(w.intersectsSphere(Vector3d(6, 0, 0.5), 0.01)) << "inside the solid";
}

TEST(Wedge, YawTurnsTheRamp) {
    // Yaw 90°: rises along +y.
    const ShapeWorld w =
        single(std::make_unique<Wedge>(Vector3d(0, 5, 0), Vector3d(4, 2, 2), 90 * kDeg));
    const auto hit = w.cast(Vector3d(0, 0, 0.5), Vector3d::UnitY(), 30);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->distance, 4, 1e-9);
}

TEST(Rectangle, SlopedPlane) {
    const ShapeWorld flat =
        single(std::make_unique<Rectangle>(Vector3d(0, 0, 3), Eigen::Vector2d(4, 4)));
    auto hit = flat.cast(Vector3d(0.5, 0.5, 1), Vector3d::UnitZ(), 30);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->distance, 2, 1e-12);
    EXPECT_NEAR(hit->normal.z(), -1, 1e-12);
    const ShapeWorld sloped =
        single(std::make_unique<Rectangle>(Vector3d(0, 0, 3), Eigen::Vector2d(4, 4), 0, 30 * kDeg));
    hit = sloped.cast(Vector3d(1, 0, 0), Vector3d::UnitZ(), 30);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->distance, 3 + std::tan(30 * kDeg), 1e-9) << "+x edge raised";
    EXPECT_FALSE(sloped.cast(Vector3d(0, 2.5, 0), Vector3d::UnitZ(), 30));
    EXPECT_FALSE(sloped.cast(Vector3d(1.9, 0, 0), Vector3d::UnitZ(), 30))
        << "x=1.9 lies beyond the 2·cos30 = 1.73 m half-footprint";
    EXPECT_TRUE(flat.intersectsSphere(Vector3d(1, 1, 3.4), 0.41));
    EXPECT_FALSE(flat.intersectsSphere(Vector3d(1, 1, 3.4), 0.39));
    EXPECT_FALSE(flat.intersectsSphere(Vector3d(2.3, 0, 3), 0.29)) << "beyond the edge";
}

TEST(Capsule, ThinCable) {
    const ShapeWorld w =
        single(std::make_unique<Capsule>(Vector3d(5, -1, 1), Vector3d(5, 1, 1), 0.05));
    auto hit = w.cast(Vector3d(0, 0, 1), Vector3d::UnitX(), 30);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->distance, 4.95, 1e-9);
    hit = w.cast(Vector3d(0, 0, 1.04), Vector3d::UnitX(), 30);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->distance, 4.97, 1e-9);
    hit = w.cast(Vector3d(0, 1.03, 1), Vector3d::UnitX(), 30);
    ASSERT_TRUE(hit) << "rounded end";
    EXPECT_NEAR(hit->distance, 4.96, 1e-9);
    EXPECT_FALSE(w.cast(Vector3d(0, 1.06, 1), Vector3d::UnitX(), 30));
    EXPECT_FALSE(w.cast(Vector3d(0, 0, 1.06), Vector3d::UnitX(), 30));
    EXPECT_FALSE(w.intersectsSphere(Vector3d(5, 0, 1.5), 0.44));
    EXPECT_TRUE(w.intersectsSphere(Vector3d(5, 0, 1.5), 0.46));
}

TEST(Capsule, SlantedCable) {
    // A cable from (0,0,0) to (0,0,10) tilted: from (3,0,0) to (3,4,8); ray along x at y=2, z=4
    // meets the axis point (3,2,4) minus the radius.
    const ShapeWorld w =
        single(std::make_unique<Capsule>(Vector3d(3, 0, 0), Vector3d(3, 4, 8), 0.02));
    const auto hit = w.cast(Vector3d(0, 2, 4), Vector3d::UnitX(), 30);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->distance, 3 - 0.02, 1e-9);
}

TEST(TriangleShape, MollerTrumbore) {
    const ShapeWorld w = single(
        std::make_unique<Triangle>(Vector3d(2, -1, -1), Vector3d(2, 1, -1), Vector3d(2, 0, 1)));
    auto hit = w.cast(Vector3d::Zero(), Vector3d::UnitX(), 30);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->distance, 2, 1e-12);
    hit = w.cast(Vector3d(4, 0, 0), -Vector3d::UnitX(), 30);
    ASSERT_TRUE(hit) << "double-sided";
    EXPECT_NEAR(hit->normal.x(), 1, 1e-12);
    EXPECT_FALSE(w.cast(Vector3d(0, 0.9, 0.5), Vector3d::UnitX(), 30));
    EXPECT_TRUE(w.intersectsSphere(Vector3d(2.3, 0, 0), 0.31));
    EXPECT_FALSE(w.intersectsSphere(Vector3d(2.3, 0, 0), 0.29));
    EXPECT_FALSE(w.intersectsSphere(Vector3d(2, 0, 1.5), 0.49)) << "nearest is the apex";
    EXPECT_TRUE(w.intersectsSphere(Vector3d(2, 0, 1.5), 0.51));
}

TEST(ShapeWorldQueries, NearestOfManyShapes) {
    // A row of 200 thin boxes along x; the BVH must return the nearest one from either side.
    std::vector<std::unique_ptr<Shape>> shapes;
    for (int i = 0; i < 200; ++i)
        shapes.push_back(std::make_unique<Box>(Vector3d(1 + i * 0.5, 0, 0), Vector3d(0.1, 1, 1)));
    const ShapeWorld w(std::move(shapes));
    EXPECT_EQ(w.shapeCount(), 200u);
    EXPECT_GT(w.nodeCount(), 1u);
    auto hit = w.cast(Vector3d(0, 0, 0), Vector3d::UnitX(), 300);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->distance, 0.95, 1e-9);
    hit = w.cast(Vector3d(200, 0, 0), -Vector3d::UnitX(), 300);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->distance, 200 - (1 + 199 * 0.5 + 0.05), 1e-9);
    hit = w.cast(Vector3d(50.25, 0, 0), Vector3d::UnitX(), 300);
    ASSERT_TRUE(hit) << "between two boxes";
    EXPECT_NEAR(hit->distance, 0.2, 1e-9);
    EXPECT_TRUE(w.intersectsSphere(Vector3d(50.25, 0, 0), 0.21));
    EXPECT_FALSE(w.intersectsSphere(Vector3d(50.25, 0, 0), 0.19));
    EXPECT_FALSE(ShapeWorld({}).cast(Vector3d::Zero(), Vector3d::UnitX(), 10));
}

TEST(ShapeWorldQueries, SurfaceCrossingsCountWalls) {
    const ShapeWorld w = roomWorld(5, 3, 4);
    EXPECT_EQ(w.surfaceCrossings(Vector3d(0, 0, 1), Vector3d(2, 1, 2)), 0);
    EXPECT_EQ(w.surfaceCrossings(Vector3d(0, 0, 1), Vector3d(20, 0, 1)), 2) << "one solid wall";
    EXPECT_EQ(w.surfaceCrossings(Vector3d(-20, 0, 1), Vector3d(20, 0, 1)), 4);
    EXPECT_EQ(w.surfaceCrossings(Vector3d(0, 0, 1), Vector3d(5.1, 0, 1)), 1) << "ends in the wall";
}

}  // namespace
}  // namespace kestrel::sim
