// Picking and measuring without GL: the point under the cursor is found through the same camera
// maths the view uses; the front-most surface wins; nothing is picked off the cloud; distances.
#include <gtest/gtest.h>

#include <vector>

#include "kestrel/widgets/cloud_pick.h"

using namespace kestrel::widgets;

namespace {

std::vector<float> packed(const std::vector<Eigen::Vector3d>& pts) {
    std::vector<float> out;
    for (const auto& p : pts) {
        out.push_back(float(p.x()));
        out.push_back(float(p.y()));
        out.push_back(float(p.z()));
    }
    return out;
}

}  // namespace

TEST(CloudPick, PicksThePointUnderTheCursorInPlanView) {
    CloudBounds b;
    b.add({-5, -5, 0});
    b.add({5, 5, 2});
    const CameraPose cam = presetPose(CameraPreset::Plan, b, 1.0);
    const std::vector<Eigen::Vector3d> pts = {{1, 1, 0}, {-2, 3, 1}, {4, -4, 2}, {0, 0, 0.5}};
    const auto xyz = packed(pts);
    for (std::size_t i = 0; i < pts.size(); ++i) {
        const auto px = projectToPixel(cam, pts[i], 500, 500);
        ASSERT_TRUE(px);
        // Two pixels off: still within the 6 px tolerance.
        const Ray r = pixelRay(cam, px->x() + 2, px->y() - 1, 500, 500);
        const auto hit = pickAlongRay(r, xyz.data(), pts.size(), pixelTolerance(cam, 500, 6));
        ASSERT_TRUE(hit) << i;
        EXPECT_EQ(hit->index, i);
        EXPECT_NEAR((hit->point - pts[i]).norm(), 0.0, 1e-6);
    }
}

TEST(CloudPick, NothingWhenTheCursorIsOffTheCloud) {
    CloudBounds b;
    b.add({-5, -5, 0});
    b.add({5, 5, 2});
    const CameraPose cam = presetPose(CameraPreset::Perspective, b, 1.0);
    const std::vector<Eigen::Vector3d> pts = {{1, 1, 0}};
    const auto xyz = packed(pts);
    const auto px = projectToPixel(cam, pts[0], 400, 400);
    const Ray r = pixelRay(cam, px->x() + 30, px->y(), 400, 400);
    EXPECT_FALSE(pickAlongRay(r, xyz.data(), 1, pixelTolerance(cam, 400, 6)));
    EXPECT_FALSE(pickAlongRay(r, xyz.data(), 0, pixelTolerance(cam, 400, 6)));
}

TEST(CloudPick, FrontMostSurfaceWinsAndPointsBehindTheEyeAreIgnored) {
    // Ray along +x from the origin; points on it at depths 5 (front wall) and 9 (back wall),
    // and one behind the origin.
    const Ray r{{0, 0, 0}, {1, 0, 0}};
    const std::vector<Eigen::Vector3d> pts = {{9, 0, 0}, {5, 0.01, 0}, {-1, 0, 0}};
    const auto xyz = packed(pts);
    const auto hit = pickAlongRay(r, xyz.data(), pts.size(), {0.05, 0});
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->index, 1u);
    EXPECT_NEAR(hit->depth, 5.0, 1e-6);
    EXPECT_NEAR(hit->off_ray_m, 0.01, 1e-6);
    // Only the point behind the eye on the ray: nothing.
    EXPECT_FALSE(pickAlongRay(r, xyz.data() + 6, 1, {0.05, 0}));
}

TEST(CloudPick, OnOneSurfaceTheNearestToTheRayWins) {
    // Two points of the same wall (depth differs by 1 cm, within the band): the one on the ray.
    const Ray r{{0, 0, 0}, {1, 0, 0}};
    const std::vector<Eigen::Vector3d> pts = {{4.99, 0.04, 0}, {5.0, 0.001, 0}};
    const auto xyz = packed(pts);
    const auto hit = pickAlongRay(r, xyz.data(), pts.size(), {0.05, 0});
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->index, 1u);
}

TEST(CloudPick, PerspectiveToleranceGrowsWithDepth) {
    const Ray r{{0, 0, 0}, {1, 0, 0}};
    const PickTolerance tol{0, 0.01};  // 1 cm per metre
    const std::vector<Eigen::Vector3d> near = {{1, 0.02, 0}};
    const std::vector<Eigen::Vector3d> far = {{10, 0.02, 0}};
    EXPECT_FALSE(pickAlongRay(r, packed(near).data(), 1, tol));
    EXPECT_TRUE(pickAlongRay(r, packed(far).data(), 1, tol));
}

TEST(CloudMeasure, DistanceAndComponents) {
    const Measurement m = measure({1, 2, 3}, {4, 6, 15});
    EXPECT_DOUBLE_EQ(m.distance_m, 13.0);
    EXPECT_DOUBLE_EQ(m.horizontal_m, 5.0);
    EXPECT_DOUBLE_EQ(m.vertical_m, 12.0);
    EXPECT_DOUBLE_EQ(measure({0, 0, 0}, {0, 0, 0}).distance_m, 0.0);
}
