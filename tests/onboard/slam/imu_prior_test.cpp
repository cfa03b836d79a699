// The inertial prior (kestrel/slam/imu_velocity.h, KestrelConfig::imu_prior): the integrator's
// frame, zero-order hold, gaps and epochs; the engine keeping x on track along a corridor (x
// unobservable) while the vehicle accelerates — where the constant-velocity prior (the hall's
// take-off corridor, README round 6) holds x still; and the map frame's one-off alignment with
// the mean heading input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "kestrel/slam/imu_velocity.h"
#include "kestrel/slam/kestrel_slam.h"
#include "synthetic_clouds.h"

namespace {

using namespace kestrel::slam;
using namespace kestrel::slam::test;
using kestrel::sensors::ImuSample;
constexpr double kG = 9.81;

ImuSample level(double t, double ax, double ay = 0, double yaw = 0) {
    ImuSample s;
    s.t = t;
    s.yaw = yaw;
    s.ax = ax;
    s.ay = ay;
    s.az = kG;
    return s;
}

TEST(ImuVelocity, RotatesTheSpecificForceWithTheAttitude) {
    // Heading 90°: body +x is world +y.
    EXPECT_NEAR(horizontalAcceleration(level(0, 1.0, 0, std::numbers::pi / 2)).y(), 1.0, 1e-12);
    EXPECT_NEAR(horizontalAcceleration(level(0, 1.0, 0, std::numbers::pi / 2)).x(), 0.0, 1e-12);
    // Hovering nose-down (pitch θ, Z-Y-X): the thrust tilts forward; the specific force is
    // (0, 0, g/cos θ) in the body, its horizontal part g·tan θ forward — the acceleration.
    ImuSample tilted = level(0, 0);
    tilted.pitch = 0.1;
    tilted.az = kG / std::cos(0.1);
    EXPECT_NEAR(horizontalAcceleration(tilted).x(), kG * std::tan(0.1), 1e-9);
    EXPECT_NEAR(horizontalAcceleration(tilted).y(), 0.0, 1e-12);
    // The heading rate: level, the body z rate; rolled by φ, ψ̇ = (gy·sin φ + gz·cos φ) / cos θ.
    ImuSample turning = level(0, 0);
    turning.gz = 0.5;
    EXPECT_NEAR(headingRate(turning), 0.5, 1e-12);
    turning.roll = 0.2;
    turning.gy = 0.1;
    EXPECT_NEAR(headingRate(turning), 0.1 * std::sin(0.2) + 0.5 * std::cos(0.2), 1e-12);
    ImuVelocityIntegrator imu;
    turning = level(0, 0);
    turning.gz = 1.0;
    imu.add(turning);
    turning.t = 0.01;
    imu.add(turning);
    EXPECT_NEAR(imu.at(0.02)->yaw_integral, 0.02, 1e-12);
}

TEST(ImuVelocity, IntegratesWithAZeroOrderHoldAndStartsAnEpochAfterAGap) {
    ImuVelocityIntegrator imu(0.1);
    EXPECT_FALSE(imu.at(0.0));  // no sample yet
    imu.add(level(0.00, 1.0));
    imu.add(level(0.01, 2.0));     // 1 m/s² held for 10 ms
    const auto a = imu.at(0.015);  // + 2 m/s² for 5 ms
    ASSERT_TRUE(a);
    EXPECT_NEAR(a->integral.x(), 0.01 + 0.01, 1e-12);
    imu.add(level(0.02, 0.0));  // the held 2 m/s² up to here: + 0.01
    const auto b = imu.at(0.02);
    ASSERT_TRUE(b);
    EXPECT_EQ(b->epoch, a->epoch);
    EXPECT_NEAR(b->integral.x() - a->integral.x(), 0.01, 1e-12);
    EXPECT_FALSE(imu.at(0.5));  // the last sample is 0.48 s old: stale
    imu.add(level(0.5, 1.0));   // after a 0.48 s gap: a new epoch, the sum restarts
    const auto c = imu.at(0.5);
    ASSERT_TRUE(c);
    EXPECT_NE(c->epoch, b->epoch);
    EXPECT_EQ(c->integral.x(), 0.0);
    ImuSample bad = level(0.51, 1.0);
    bad.ax = std::nan("");
    imu.add(bad);  // non-finite: a gap
    EXPECT_FALSE(imu.at(0.51));
}

// The hall's failure in miniature: the map is made at rest in a closed corridor (x observable),
// then the end walls are out of sight (x degenerate) while the vehicle accelerates along x at
// 1 m/s² for 0.4 s and goes on at 0.4 m/s: 0.32 m in 1 s. The accelerometer (level, no noise)
// says so; without it the degenerate fixes keep a zeroed velocity (degenerate_velocity_decay 0)
// and x stays where the end walls were last seen. Out of sight with the end walls go their
// corners: the scan then holds the side walls to 0.5 m short of where the ends were. (A 20 m
// open corridor put side-wall points behind the mapped end walls — seen through a wall — and
// the end walls' voxels, in which they lie, rightly took them, constraining x.)
TEST(ImuPrior, KeepsXOnTrackAlongADegenerateCorridorWhileAccelerating) {
    const PointCloud closed = closedCorridor(8, 1.2, -1, 1, 0.05);
    const PointCloud open = corridor(7, 1.2, -1, 1, 0.05);
    const auto run = [&](bool imu_prior) {
        SlamConfig config;
        config.kestrel.imu_prior = imu_prior;
        KestrelSlam slam(config);
        ImuVelocityIntegrator imu;
        const double scan_dt = 0.025, imu_dt = 0.01;
        double t = 0, t_imu = 0;
        const auto accel = [](double at) { return at >= 0.25 && at < 0.65 ? 1.0 : 0.0; };
        const auto truth = [](double at) {  // x(t): 1 m/s² from 0.25 s to 0.65 s, then 0.4 m/s
            const double a = std::clamp(at - 0.25, 0.0, 0.4);
            return 0.5 * a * a + 0.4 * std::max(at - 0.65, 0.0);
        };
        double worst = 0;
        SlamFix fix;
        for (int i = 0; i < 50; ++i, t += scan_dt) {
            for (; t_imu <= t + 1e-9; t_imu += imu_dt)
                imu.add(level(t_imu, accel(t_imu)));
            const double x = truth(t);
            ScanInput in;
            in.t = t;
            in.body_points = seenFrom(t < 0.25 ? closed : open, x, 0, 0, 0);
            in.imu_velocity = imu.at(t);
            fix = slam.process(in);
            EXPECT_TRUE(fix.accepted) << i;
            if (t >= 0.25) {
                EXPECT_TRUE(fix.degenerate) << i;  // the end walls are out of sight
            }
            worst = std::max(worst, std::abs(fix.x - x));
            EXPECT_NEAR(fix.y, 0.0, 0.01) << i;
        }
        EXPECT_GT(truth(t - scan_dt), 0.3);
        return worst;
    };
    EXPECT_LT(run(true), 0.01);   // zero-order hold at 100 Hz: millimetres
    EXPECT_GT(run(false), 0.25);  // x held at the last observable position
}

// An accelerometer bias of 0.04 m/s² (2σ of the MTi's bias stability) along body y, the vehicle
// yawed 86° (body y close to the corridor's axis, world −x): 20 s at rest in the closed
// corridor (x observable), then 3 s with the end walls out of sight (x degenerate). With the bias
// among the filter's states it is learnt while x is observed and the degenerate stretch stays on
// the spot; without, the bias integrates along the axis (½·0.04·3² = 0.18 m, plus the velocity
// error it left behind). 20 s: with the default velocity noise (imu_accel_noise, sized for a
// vibrating accelerometer) the filter lays a constant error on the bias only slowly — after
// 6 s it has learnt about half of it (0.07 m of drift in the 3 s).
TEST(ImuPrior, LearnsTheAccelerometerBiasWhileObservedAndHoldsADegenerateCorridor) {
    const PointCloud closed = closedCorridor(8, 1.2, -1, 1, 0.05);
    const PointCloud open = corridor(20, 1.2, -1, 1, 0.05);
    const double yaw = 1.5;           // rad
    constexpr double kObserved = 20;  // s
    const auto run = [&](double bias_sigma) {
        SlamConfig config;
        config.kestrel.imu_accel_bias_sigma = bias_sigma;
        KestrelSlam slam(config);
        ImuVelocityIntegrator imu;
        double t_imu = 0, worst = 0;
        for (int i = 0; i < (kObserved + 3) * 40; ++i) {
            const double t = 0.025 * i;
            for (; t_imu <= t + 1e-9; t_imu += 0.01)
                imu.add(level(t_imu, 0.0, 0.04, yaw));
            ScanInput in;
            in.t = t;
            in.heading = yaw;
            in.body_points = seenFrom(t < kObserved ? closed : open, 0, 0, 0, yaw);
            in.imu_velocity = imu.at(t);
            const SlamFix fix = slam.process(in);
            EXPECT_TRUE(fix.accepted) << i;
            if (t >= kObserved) {
                EXPECT_TRUE(fix.degenerate) << i;
                worst = std::max(worst, std::hypot(fix.x, fix.y));
            }
        }
        return worst;
    };
    EXPECT_LT(run(SlamConfig{}.kestrel.imu_accel_bias_sigma), 0.03);
    EXPECT_GT(run(0), 0.15);
}

// The LiDAR out for 4 s (a frozen scan is dropped, the daemon's Table 5.2 hold) while the
// vehicle drifts 0.1 m at hover: the first fix after the gap spans 4 s of motion, not one scan's.
// Taken as one scan's step it became a 4 m/s velocity, and the inertial prior then carried the
// fixes away at 0.8 m/s while the vehicle hovered (fault campaign, lidar-freeze: a collision).
TEST(ImuPrior, AScanGapIsNotTakenAsOneScansMotion) {
    const PointCloud room = boxRoom(4, 3, -1, 1, 0.1);
    KestrelSlam slam(SlamConfig{});
    ImuVelocityIntegrator imu;
    double t_imu = 0, worst = 0;
    const auto scan = [&](double t, double x) {
        for (; t_imu <= t + 1e-9; t_imu += 0.01)
            imu.add(level(t_imu, 0.0));
        ScanInput in;
        in.t = t;
        in.body_points = seenFrom(room, x, 0, 0, 0);
        in.imu_velocity = imu.at(t);
        return slam.process(in);
    };
    for (int i = 0; i < 40; ++i)
        scan(0.025 * i, 0.0);
    for (int i = 0; i < 80; ++i) {  // after the gap: 5.0 s on, at rest 0.1 m further on
        const SlamFix fix = scan(5.0 + 0.025 * i, 0.1);
        worst = std::max(worst, std::abs(fix.x - 0.1));
    }
    EXPECT_LT(worst, 0.02);
}

// With the gyro predicting yaw, the map frame's yaw is set by the first heading input alone —
// here 0.3° off (one noisy sample) while every later input reads the truth, 0. The frame is
// re-aligned with the mean heading input after frame_heading_scans well-constrained fixes;
// without that, every fix keeps the first sample's 0.3°.
TEST(ImuPrior, FrameAlignsWithTheMeanHeadingInputNotTheFirstSample) {
    constexpr double kDeg = std::numbers::pi / 180;
    const PointCloud room = boxRoom(4, 3, -1, 1, 0.1);
    const auto run = [&](int frame_scans) {
        SlamConfig config;
        config.kestrel.frame_heading_scans = frame_scans;
        KestrelSlam slam(config);
        ImuVelocityIntegrator imu;
        SlamFix fix;
        double t_imu = 0;
        for (int i = 0; i < 60; ++i) {
            const double t = 0.025 * i;
            for (; t_imu <= t + 1e-9; t_imu += 0.01)
                imu.add(level(t_imu, 0.0));
            ScanInput in;
            in.t = t;
            in.body_points = room;
            in.heading = i == 0 ? 0.3 * kDeg : 0.0;
            in.imu_velocity = imu.at(t);
            fix = slam.process(in);
            EXPECT_TRUE(fix.accepted) << i;
        }
        EXPECT_NEAR(fix.x, 0.0, 0.005);
        EXPECT_NEAR(fix.y, 0.0, 0.005);
        return std::abs(fix.yaw) / kDeg;
    };
    EXPECT_LT(run(SlamConfig{}.kestrel.frame_heading_scans), 0.05);  // default 40
    EXPECT_GT(run(0), 0.25);
}

TEST(ImuPrior, ConfigKeysAndValidation) {
    SlamConfig c;
    EXPECT_EQ(setConfigValue(c, "kestrel.imu_prior", "0"), "");
    EXPECT_FALSE(c.kestrel.imu_prior);
    EXPECT_NE(setConfigValue(c, "kestrel.imu_prior", "0.5"), "");
    EXPECT_EQ(setConfigValue(c, "kestrel.imu_velocity_gain", "0.5"), "");
    EXPECT_EQ(c.kestrel.imu_velocity_gain, 0.5);
    EXPECT_EQ(setConfigValue(c, "kestrel.imu_prior_sigma_xy", "0.01"), "");
    EXPECT_EQ(c.kestrel.imu_prior_sigma_xy, 0.01);
    c.kestrel.imu_velocity_gain = -1;
    EXPECT_NE(validate(c).find("kestrel.imu_velocity_gain"), std::string::npos);
    c.kestrel.imu_velocity_gain = 1;
    c.kestrel.imu_prior_sigma_xy = -0.1;
    EXPECT_NE(validate(c).find("kestrel.imu_prior_sigma_xy"), std::string::npos);
    c.kestrel.imu_prior_sigma_xy = 0.003;
    EXPECT_EQ(setConfigValue(c, "kestrel.imu_filter", "2"), "kestrel.imu_filter must be 0 or 1");
    EXPECT_EQ(setConfigValue(c, "kestrel.imu_accel_noise", "0.05"), "");
    EXPECT_EQ(setConfigValue(c, "kestrel.imu_accel_bias_sigma", "0.1"), "");
    EXPECT_EQ(c.kestrel.imu_accel_bias_sigma, 0.1);
    EXPECT_EQ(setConfigValue(c, "kestrel.imu_accel_bias_walk", "0.002"), "");
    EXPECT_EQ(c.kestrel.imu_accel_bias_walk, 0.002);
    EXPECT_EQ(setConfigValue(c, "kestrel.frame_heading_scans", "1.5"),
              "kestrel.frame_heading_scans must be a whole number");
    c.kestrel.imu_scan_noise_scale = 0.5;
    EXPECT_NE(validate(c).find("kestrel.imu_scan_noise_scale"), std::string::npos);
    c.kestrel.imu_scan_noise_scale = 4;
    c.kestrel.imu_accel_bias_walk = -1e-3;
    EXPECT_NE(validate(c).find("kestrel.imu_accel_bias_walk"), std::string::npos);
}

}  // namespace
