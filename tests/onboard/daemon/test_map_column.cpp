// columnPoints: the map points the vertical guard gets, and the guard's verdict on them for the
// seed's Figure 7.22 case (descending over the corner of a ledge whose sides are in the map).
#include <gtest/gtest.h>

#include <numbers>

#include "kestrel/control/pie_eye.h"
#include "map_column.h"

namespace kestrel::daemon {
namespace {

// The sides of a 2 m ledge occupying x >= 6, y >= 3, as the LiDAR maps them while climbing beside
// it: points every 0.1 m along both faces, at heights 1.0 to 2.0 m.
slam::PointCloud ledgeSides() {
    slam::PointCloud map;
    for (double z = 1.0; z <= 2.001; z += 0.1) {
        for (double d = 0; d <= 3.0; d += 0.1) {
            map.emplace_back(6.0f, static_cast<float>(3.0 + d), static_cast<float>(z));
            map.emplace_back(static_cast<float>(6.0 + d), 3.0f, static_cast<float>(z));
        }
    }
    return map;
}

TEST(MapColumn, KeepsThePointsWithinTheRadiusInTheWorldFrame) {
    const slam::PointCloud map{{1.0f, 0.0f, 2.0f}, {0.0f, 1.0f, 0.5f}, {3.0f, 0.0f, 1.0f}};
    // A new map started at (10, 5) turned by 90°: map (1, 0) is world (10, 6).
    const slam::Pose2D tie{10.0, 5.0, std::numbers::pi / 2};
    const auto pts = columnPoints(map, tie, {10.0, 6.2, 1.0}, 0.5);
    ASSERT_EQ(pts.size(), 1u);
    EXPECT_NEAR(pts[0].x(), 10.0, 1e-6);
    EXPECT_NEAR(pts[0].y(), 6.0, 1e-6);
    EXPECT_NEAR(pts[0].z(), 2.0, 1e-6);
    EXPECT_TRUE(columnPoints(map, tie, {0.0, 0.0, 1.0}, 0.5).empty());
}

TEST(MapColumn, DescentOverTheLedgeCornerIsBlockedAboveItNotBeside) {
    const slam::PointCloud map = ledgeSides();
    control::VerticalGuardConfig guard;  // radius 0.7 m, margin 0.5 m, half height 0.3 m
    // Over the corner at 3 m: the ledge top (2 m) is 0.7 m below the feet, clear.
    auto at = Eigen::Vector3d(6.4, 3.4, 3.0);
    auto g = control::verticalGuard(guard, at, columnPoints(map, {}, at, 2.0));
    EXPECT_FALSE(g.descent_blocked);
    EXPECT_NEAR(g.clearance_below, 0.7, 1e-6);
    // 20 cm lower the clearance is under the margin: the descent stops there.
    at.z() = 2.75;
    g = control::verticalGuard(guard, at, columnPoints(map, {}, at, 2.0));
    EXPECT_TRUE(g.descent_blocked);
    EXPECT_FALSE(g.climb_blocked);
    // Beside the ledge (1.5 m from its faces) nothing is in the column.
    at = Eigen::Vector3d(4.5, 1.5, 2.75);
    g = control::verticalGuard(guard, at, columnPoints(map, {}, at, 2.0));
    EXPECT_FALSE(g.descent_blocked);
}

}  // namespace
}  // namespace kestrel::daemon
