// The physics' Euler helpers agree with the environment library's attitude convention
// (attitude.h: bodyToWorld), which the LiDAR model uses.
#include <gtest/gtest.h>

#include <numbers>

#include "kestrel/sim/attitude.h"
#include "kestrel/sim/euler.h"

namespace kestrel::sim {
namespace {

TEST(Euler, RotationMatchesBodyToWorld) {
    for (const double r : {-0.7, 0.0, 0.3})
        for (const double p : {-0.4, 0.0, 0.5})
            for (const double y : {-3.0, 0.0, 1.2})
                EXPECT_TRUE(rotationFromEuler(r, p, y).isApprox(bodyToWorld(r, p, y), 1e-12));
}

TEST(Euler, SignConventions) {
    // Positive pitch tilts thrust (body +z) to world +x; positive roll tilts it to world -y.
    EXPECT_GT(rotationFromEuler(0, 0.1, 0).col(2).x(), 0);
    EXPECT_LT(rotationFromEuler(0.1, 0, 0).col(2).y(), 0);
}

TEST(Euler, BodyRatesOfPureYawWhenTiltedMixIntoBodyAxes) {
    const Eigen::Vector3d w = bodyRatesFromEulerRates(0.0, 0.5, 0, 0, 1.0);
    EXPECT_NEAR(w.x(), -std::sin(0.5), 1e-12);
    EXPECT_NEAR(w.z(), std::cos(0.5), 1e-12);
}

TEST(Euler, WrapAngleIntoHalfOpenInterval) {
    EXPECT_NEAR(wrapAngle(3 * std::numbers::pi / 2), -std::numbers::pi / 2, 1e-12);
    EXPECT_NEAR(wrapAngle(-std::numbers::pi), std::numbers::pi, 1e-12);
    EXPECT_NEAR(wrapAngle(0.25), 0.25, 1e-15);
}

}  // namespace
}  // namespace kestrel::sim
