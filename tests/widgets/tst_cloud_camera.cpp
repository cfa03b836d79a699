// Cloud camera maths without GL: presets look where the seed's figures look and frame the bounds;
// pixelRay and projectToPixel are inverse; orbit keeps the distance and never crosses the pole;
// dolly and pan move as documented.
#include <gtest/gtest.h>

#include <cmath>

#include "kestrel/widgets/cloud_camera.h"

using namespace kestrel::widgets;

namespace {

CloudBounds hall() {
    CloudBounds b;
    b.add({-10, -6, 0});
    b.add({10, 6, 8});
    return b;
}

void expectNear(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double tol = 1e-9) {
    EXPECT_NEAR((a - b).norm(), 0.0, tol) << a.transpose() << " vs " << b.transpose();
}

}  // namespace

TEST(CloudBounds, EmptyThenGrows) {
    CloudBounds b;
    EXPECT_TRUE(b.empty);
    EXPECT_DOUBLE_EQ(b.radius(), 1.0);
    b.add({1, 2, 3});
    EXPECT_FALSE(b.empty);
    expectNear(b.center(), {1, 2, 3});
    b.add({3, -2, 5});
    expectNear(b.center(), {2, 0, 4});
    EXPECT_NEAR(b.radius(), std::sqrt(4 + 16 + 4) / 2, 1e-12);
}

TEST(CloudCamera, PlanLooksDownWithXUpTheScreen) {
    const CameraPose p = presetPose(CameraPreset::Plan, hall(), 1.0);
    EXPECT_TRUE(p.parallel);
    expectNear(p.forward(), {0, 0, -1});
    expectNear(p.upOrtho(), {1, 0, 0});
    expectNear(p.right(), {0, -1, 0});  // y is left, so screen right is -y
    expectNear(p.focal, {0, 0, 4});
    // The 20 m length fits the height with the 10 % margin.
    EXPECT_NEAR(p.parallel_scale, 11.0, 1e-9);
    // Every corner of the bounds projects inside a 400 × 400 viewport.
    for (double x : {-10.0, 10.0})
        for (double y : {-6.0, 6.0}) {
            const auto px = projectToPixel(p, {x, y, 0}, 400, 400);
            ASSERT_TRUE(px);
            EXPECT_GT(px->x(), 0);
            EXPECT_LT(px->x(), 400);
            EXPECT_GT(px->y(), 0);
            EXPECT_LT(px->y(), 400);
        }
    // +x is towards the top of the screen.
    EXPECT_LT(projectToPixel(p, {5, 0, 0}, 400, 400)->y(), 200);
}

TEST(CloudCamera, SideLooksAlongPlusYWithZUp) {
    const CameraPose p = presetPose(CameraPreset::Side, hall(), 2.0);
    EXPECT_TRUE(p.parallel);
    expectNear(p.forward(), {0, 1, 0});
    expectNear(p.upOrtho(), {0, 0, 1});
    expectNear(p.right(), {1, 0, 0});
    // Wide viewport: the 20 m length needs half-height 5 m at aspect 2, the 8 m height 4 m.
    EXPECT_NEAR(p.parallel_scale, 5.5, 1e-9);
}

TEST(CloudCamera, PerspectiveSeesTheWholeBoundingSphere) {
    const CloudBounds b = hall();
    const CameraPose p = presetPose(CameraPreset::Perspective, b, 1.5);
    EXPECT_FALSE(p.parallel);
    EXPECT_GT(p.position.z(), b.center().z());  // from above
    EXPECT_LT(p.position.x(), 0);               // from behind-left
    EXPECT_LT(p.position.y(), 0);
    EXPECT_NEAR(p.upOrtho().dot(p.forward()), 0.0, 1e-12);
    for (double x : {-10.0, 10.0})
        for (double y : {-6.0, 6.0})
            for (double z : {0.0, 8.0}) {
                const auto px = projectToPixel(p, {x, y, z}, 600, 400);
                ASSERT_TRUE(px);
                EXPECT_GE(px->x(), 0);
                EXPECT_LE(px->x(), 600);
                EXPECT_GE(px->y(), 0);
                EXPECT_LE(px->y(), 400);
            }
}

TEST(CloudCamera, RayAndProjectionAreInverse) {
    for (CameraPreset preset :
         {CameraPreset::Plan, CameraPreset::Side, CameraPreset::Perspective}) {
        const CameraPose p = presetPose(preset, hall(), 640.0 / 480.0);
        for (const Eigen::Vector2d& px : {Eigen::Vector2d(10.5, 20.5), Eigen::Vector2d(320, 240),
                                          Eigen::Vector2d(600.25, 470.75)}) {
            const Ray r = pixelRay(p, px.x(), px.y(), 640, 480);
            EXPECT_NEAR(r.direction.norm(), 1.0, 1e-12);
            const Eigen::Vector3d world = r.origin + 17.0 * r.direction;
            const auto back = projectToPixel(p, world, 640, 480);
            ASSERT_TRUE(back);
            EXPECT_NEAR(back->x(), px.x(), 1e-6);
            EXPECT_NEAR(back->y(), px.y(), 1e-6);
        }
    }
}

TEST(CloudCamera, CentrePixelRayPassesThroughTheFocalPoint) {
    const CameraPose p = presetPose(CameraPreset::Perspective, hall(), 1.0);
    const Ray r = pixelRay(p, 50, 50, 100, 100);
    const Eigen::Vector3d v = p.focal - r.origin;
    EXPECT_NEAR((v - v.dot(r.direction) * r.direction).norm(), 0.0, 1e-9);
}

TEST(CloudCamera, BehindThePerspectiveEyeDoesNotProject) {
    const CameraPose p = presetPose(CameraPreset::Perspective, hall(), 1.0);
    EXPECT_FALSE(projectToPixel(p, p.position - 5 * p.forward(), 100, 100));
}

TEST(CloudCamera, OrbitKeepsDistanceAndStopsShortOfThePole) {
    const CameraPose p = presetPose(CameraPreset::Perspective, hall(), 1.0);
    const double d0 = (p.position - p.focal).norm();
    const CameraPose q = orbit(p, 90, 0);
    EXPECT_NEAR((q.position - q.focal).norm(), d0, 1e-9);
    expectNear(q.focal, p.focal);
    // Azimuth +90°: the horizontal direction of the eye turns anticlockwise by 90°.
    const Eigen::Vector2d a = (p.position - p.focal).head<2>().normalized();
    const Eigen::Vector2d b = (q.position - q.focal).head<2>().normalized();
    EXPECT_NEAR(a.x() * b.y() - a.y() * b.x(), 1.0, 1e-9);
    const CameraPose top = orbit(p, 0, 500);
    const Eigen::Vector3d v = (top.position - top.focal).normalized();
    EXPECT_NEAR(std::asin(v.z()) * 180 / M_PI, 89.0, 1e-9);
    EXPECT_TRUE(top.upOrtho().allFinite());
}

TEST(CloudCamera, DollyAndPan) {
    CameraPose p = presetPose(CameraPreset::Plan, hall(), 1.0);
    EXPECT_NEAR(dolly(p, 2).parallel_scale, p.parallel_scale / 2, 1e-12);
    EXPECT_DOUBLE_EQ(dolly(p, 0).parallel_scale, p.parallel_scale);  // ignored
    // Panning by (dx, dy) pixels moves a world point by the same pixels on screen.
    const Eigen::Vector3d w(3, 2, 0);
    const auto before = projectToPixel(p, w, 400, 300);
    const CameraPose moved = pan(p, 25, -10, 400, 300);
    const auto after = projectToPixel(moved, w, 400, 300);
    EXPECT_NEAR(after->x() - before->x(), 25, 1e-9);
    EXPECT_NEAR(after->y() - before->y(), -10, 1e-9);

    const CameraPose persp = presetPose(CameraPreset::Perspective, hall(), 1.0);
    const CameraPose closer = dolly(persp, 2);
    EXPECT_NEAR((closer.position - closer.focal).norm(), (persp.position - persp.focal).norm() / 2,
                1e-9);
    const auto pf = projectToPixel(persp, persp.focal, 400, 300);
    const auto pm = projectToPixel(pan(persp, -40, 15, 400, 300), persp.focal, 400, 300);
    EXPECT_NEAR(pm->x() - pf->x(), -40, 1e-6);
    EXPECT_NEAR(pm->y() - pf->y(), 15, 1e-6);
}
