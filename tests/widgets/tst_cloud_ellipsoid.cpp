// The uncertainty ellipsoid's wireframe (cloud_ellipsoid.h): three principal ellipses whose
// vertices lie on the ellipsoid, closed, each in its pair of axes' plane; nothing for bad input.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "kestrel/widgets/cloud_ellipsoid.h"

namespace kestrel::widgets {
namespace {

CloudEllipsoid tilted() {
    CloudEllipsoid e;
    e.centre = {4, -2, 1};
    e.axes = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    e.semi_axes = {1.2, 0.5, 0.1};
    return e;
}

// Σ ((a_j · (p − c)) / s_j)²: 1 on the ellipsoid.
double level(const CloudEllipsoid& e, const Eigen::Vector3d& p) {
    const Eigen::Vector3d q = e.axes.transpose() * (p - e.centre);
    return q.cwiseQuotient(e.semi_axes).squaredNorm();
}

TEST(CloudEllipsoid, ThreeClosedPrincipalEllipsesOnTheSurface) {
    const CloudEllipsoid e = tilted();
    const auto segs = ellipsoidOutline(e, 32);
    ASSERT_EQ(segs.size(), 96u);
    for (const auto& s : segs)
        for (const auto& p : s)
            EXPECT_NEAR(level(e, p), 1.0, 1e-9);
    for (int k = 0; k < 3; ++k) {
        const auto first = segs[static_cast<std::size_t>(32 * k)];
        const auto last = segs[static_cast<std::size_t>(32 * k + 31)];
        EXPECT_LT((first[0] - last[1]).norm(), 1e-9) << "ellipse " << k << " is closed";
        for (int i = 1; i < 32; ++i) {  // consecutive chords join
            EXPECT_LT((segs[static_cast<std::size_t>(32 * k + i)][0] -
                       segs[static_cast<std::size_t>(32 * k + i - 1)][1])
                          .norm(),
                      1e-9);
        }
    }
    // The first ellipse lies in the plane of axes 0 and 1 and reaches 1.2 m along axis 0.
    double reach = 0;
    for (int i = 0; i < 32; ++i) {
        const Eigen::Vector3d d = segs[static_cast<std::size_t>(i)][0] - e.centre;
        EXPECT_NEAR(d.dot(e.axes.col(2)), 0, 1e-9);
        reach = std::max(reach, std::abs(d.dot(e.axes.col(0))));
    }
    EXPECT_NEAR(reach, 1.2, 1e-9);
}

TEST(CloudEllipsoid, BadInputDrawsNothing) {
    CloudEllipsoid e = tilted();
    EXPECT_TRUE(ellipsoidOutline(e, 2).empty());
    e.semi_axes[1] = NAN;
    EXPECT_TRUE(ellipsoidOutline(e).empty());
    e = tilted();
    e.semi_axes[2] = -0.1;
    EXPECT_TRUE(ellipsoidOutline(e).empty());
    e = tilted();
    e.centre.x() = INFINITY;
    EXPECT_TRUE(ellipsoidOutline(e).empty());
    e = tilted();
    e.semi_axes[2] = 0;  // flat: still drawn (one section is a line)
    EXPECT_EQ(ellipsoidOutline(e, 8).size(), 24u);
}

}  // namespace
}  // namespace kestrel::widgets
