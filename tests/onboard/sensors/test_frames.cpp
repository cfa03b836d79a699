// kestrel/sensors/frames.h: the Z-Y-X convention of samples.h, checked against its definition
// (the product of the three elementary rotations) and against the signs the rest of the stack
// relies on.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "kestrel/sensors/frames.h"

namespace kestrel::frames {
namespace {

TEST(Frames, BodyToWorldIsRzRyRx) {
    for (const double r : {-0.7, 0.0, 0.3})
        for (const double p : {-0.4, 0.0, 0.5})
            for (const double y : {-3.0, 0.0, 1.2}) {
                const Eigen::Matrix3d product = (Eigen::AngleAxisd(y, Eigen::Vector3d::UnitZ()) *
                                                 Eigen::AngleAxisd(p, Eigen::Vector3d::UnitY()) *
                                                 Eigen::AngleAxisd(r, Eigen::Vector3d::UnitX()))
                                                    .toRotationMatrix();
                EXPECT_LT((bodyToWorld(r, p, y) - product).norm(), 1e-12);
            }
}

TEST(Frames, SignConventions) {
    // Positive pitch tilts thrust (body +z) to world +x; positive roll tilts it to world −y;
    // positive yaw turns body +x towards world +y.
    EXPECT_GT(bodyToWorld(0, 0.1, 0).col(2).x(), 0);
    EXPECT_LT(bodyToWorld(0.1, 0, 0).col(2).y(), 0);
    EXPECT_GT(bodyToWorld(0, 0, 0.1).col(0).y(), 0);
}

TEST(Frames, BodyRatesOfPureYawWhenTiltedMixIntoBodyAxes) {
    const Eigen::Vector3d w = bodyRatesFromEulerRates(0.0, 0.5, 0, 0, 1.0);
    EXPECT_NEAR(w.x(), -std::sin(0.5), 1e-12);
    EXPECT_NEAR(w.y(), 0.0, 1e-12);
    EXPECT_NEAR(w.z(), std::cos(0.5), 1e-12);
}

TEST(Frames, WrapAngleIntoHalfOpenInterval) {
    EXPECT_NEAR(wrapAngle(3 * std::numbers::pi / 2), -std::numbers::pi / 2, 1e-12);
    EXPECT_NEAR(wrapAngle(-std::numbers::pi), std::numbers::pi, 1e-12);
    EXPECT_NEAR(wrapAngle(std::numbers::pi), std::numbers::pi, 1e-12);
    EXPECT_NEAR(wrapAngle(0.25), 0.25, 1e-15);
    EXPECT_NEAR(wrapAngle(-7 * std::numbers::pi + 0.1), -std::numbers::pi + 0.1, 1e-12);
}

TEST(Frames, ABeamLiesAtItsBearingFromTheMount) {
    const LidarMount mount{Eigen::Vector3d(0.1, -0.05, 0.2), std::numbers::pi / 2};
    // Bearing 0 of a sensor turned 90° left points along body +y.
    const Eigen::Vector3d p = beamInBody(mount, 2.0, 0.0);
    EXPECT_NEAR(p.x(), 0.1, 1e-12);
    EXPECT_NEAR(p.y(), 1.95, 1e-12);
    EXPECT_NEAR(p.z(), 0.2, 1e-12);
    EXPECT_NEAR(beamInBody({}, 1.0, -std::numbers::pi / 2).y(), -1.0, 1e-12);
}

}  // namespace
}  // namespace kestrel::frames
