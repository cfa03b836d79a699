// Estimator: delayed fixes rewound into the history (no lag), coasting, gating, yaw alignment.
// Synthetic truth: 1D motion along world x, level attitude, IMU at 100 Hz with noise.
#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <random>

#include "kestrel/control/estimator.h"

namespace kestrel::control {
namespace {

struct Truth {
    double x, v, a;
};

// A stop-and-go trajectory: accelerate, cruise, brake, repeat (period 8 s). It starts at rest,
// as Estimator::reset() assumes (a filter told "at rest, σv 5 cm/s" while moving at 1.2 m/s
// rightly rejects the first fixes and has to re-acquire).
Truth truthAt(double t) {
    const double w = 2 * 3.141592653589793 / 8.0;
    return {1.5 * (1 - std::cos(w * t)), 1.5 * w * std::sin(w * t), 1.5 * w * w * std::cos(w * t)};
}

// Flies `seconds`; fixes valid at t − delay arrive at t (every 0.05 s). `rewind`=false stamps the
// fix with its arrival time instead (what a filter without a history has to do). Returns the RMS
// position error over the last half.
double fly(double delay, bool rewind, double seconds = 16.0, Truth (*truth)(double) = truthAt,
           double* mean_error = nullptr) {
    Estimator est;
    std::mt19937_64 rng(3);
    std::normal_distribution<double> n(0.0, 1.0);
    std::deque<std::pair<double, double>> pending;  // (valid t, x)
    double sq = 0, sum = 0;
    int count = 0;
    est.reset(0, {truth(0).x, 0, 1}, 0);
    for (int k = 1; k <= static_cast<int>(seconds * 100); ++k) {
        const double t = k * 0.01;
        const Truth tr = truth(t);
        sensors::ImuSample imu;
        imu.t = t;
        imu.ax = tr.a + 0.05 * n(rng);
        imu.az = 9.81 + 0.05 * n(rng);
        est.addImu(imu);
        est.addHeight(1.0, 0.01 * 0.01);
        if (k % 5 == 0) pending.emplace_back(t, tr.x + 0.01 * n(rng));
        while (!pending.empty() && pending.front().first + delay <= t + 1e-9) {
            PositionFix f;
            f.t = rewind ? pending.front().first : t;
            f.x = pending.front().second;
            f.y = 0;
            f.covariance = Eigen::Matrix3d::Identity() * 1e-4;
            est.addFix(f);
            pending.pop_front();
        }
        if (t > seconds / 2) {
            const double e = est.estimate().position.x() - tr.x;
            sq += e * e;
            sum += e;
            ++count;
        }
    }
    if (mean_error) *mean_error = sum / count;
    return std::sqrt(sq / count);
}

TEST(Estimator, DelayedFixesAreRewoundSoTheErrorIsSmallerThanWithoutRewind) {
    const double with = fly(0.10, true);
    const double without = fly(0.10, false);
    std::printf("[estimator] 100 ms delayed fixes: rmse with rewind %.4f m, without %.4f m\n", with,
                without);
    EXPECT_LT(with, 0.02);
    EXPECT_LT(with, 0.5 * without);
}

Truth ramp(double t) {
    return {0.5 * t, 0.5, 0.0};
}

TEST(Estimator, NoLagOnARamp) {
    double mean_with = 0, mean_without = 0;
    fly(0.10, true, 10.0, ramp, &mean_with);
    fly(0.10, false, 10.0, ramp, &mean_without);
    // A filter that treats a 100 ms old fix as current lags by v·delay = 5 cm.
    EXPECT_LT(std::abs(mean_with), 0.005);
    EXPECT_LT(mean_without, -0.02);
}

TEST(Estimator, CoastsOnTheImuWhenFixesAreDegenerate) {
    Estimator est;
    est.reset(0, {0, 0, 1});
    auto fix = [](double t, bool degenerate) {
        PositionFix f;
        f.t = t;
        f.degenerate = degenerate;
        f.covariance = Eigen::Matrix3d::Identity() * 1e-4;
        return f;
    };
    for (int k = 1; k <= 100; ++k) {
        sensors::ImuSample imu;
        imu.t = k * 0.01;
        imu.az = 9.81;
        est.addImu(imu);
        if (k % 5 == 0) est.addFix(fix(imu.t, false));
    }
    EXPECT_FALSE(est.estimate().coasting);
    const double var_before = est.estimate().covariance(0, 0);
    std::string why;
    for (int k = 101; k <= 300; ++k) {
        sensors::ImuSample imu;
        imu.t = k * 0.01;
        imu.az = 9.81;
        est.addImu(imu);
        if (k % 5 == 0) {
            EXPECT_FALSE(est.addFix(fix(imu.t, true), &why));
        }
    }
    EXPECT_NE(why.find("degenerate"), std::string::npos);
    EXPECT_TRUE(est.estimate().coasting);
    EXPECT_GT(est.estimate().covariance(0, 0), 10 * var_before);
    // After 2 s without a usable fix the first good ones are held until three agree.
    EXPECT_FALSE(est.addFix(fix(2.96, false), &why));
    EXPECT_NE(why.find("held"), std::string::npos);
    EXPECT_FALSE(est.addFix(fix(2.98, false)));
    EXPECT_TRUE(est.addFix(fix(3.0, false)));
    EXPECT_FALSE(est.estimate().coasting);
}

TEST(Estimator, AnImuGapIsNotDeadReckonedAndTheNextFixesReLocalise) {
    // An orientation-sensor timeout: 6 s without IMU samples while the vehicle sinks 2.5 m and
    // drifts 1 m. One sample's acceleration must not be integrated over the gap (it once sent
    // the estimate kilometres below the floor); the estimate stays put, its σ covers the gap,
    // and the first heights and fixes afterwards bring it back.
    Estimator est;
    est.reset(0, {0, 0, 3});
    sensors::ImuSample imu;
    for (int k = 1; k <= 100; ++k) {
        imu.t = k * 0.01;
        imu.az = 9.81;
        est.addImu(imu);
        est.addHeight(3.0, 0.01 * 0.01);
    }
    imu.t = 7.0;  // the first sample after the gap, with a climb's specific force
    imu.az = 12.0;
    est.addImu(imu);
    const Estimate& after = est.estimate();
    EXPECT_LT((after.position - Eigen::Vector3d(0, 0, 3)).norm(), 0.05);
    EXPECT_LT(after.velocity.norm(), 1e-9);
    EXPECT_GT(std::sqrt(after.covariance(0, 0)), 5.0);  // σ ≥ gap_speed · 6 s ≈ 12 m
    EXPECT_GT(std::sqrt(after.covariance(3, 3)), 1.0);
    for (int k = 1; k <= 100; ++k) {
        imu.t = 7.0 + k * 0.01;
        imu.az = 9.81;
        est.addImu(imu);
        est.addHeight(0.5, 0.01 * 0.01);
        if (k % 5 == 0) {
            PositionFix f;
            f.t = imu.t;
            f.x = 1.0;
            f.y = 0.0;
            f.covariance = Eigen::Matrix3d::Identity() * 1e-4;
            est.addFix(f);
        }
    }
    EXPECT_NEAR(est.estimate().position.z(), 0.5, 0.05);
    EXPECT_NEAR(est.estimate().position.x(), 1.0, 0.05);
    EXPECT_LT(std::abs(est.estimate().velocity.z()), 0.3);
}

TEST(Estimator, RejectsFixesOlderThanTheHistoryAndGatesOutliers) {
    Estimator est;
    est.reset(0, {0, 0, 1});
    for (int k = 1; k <= 200; ++k) {
        sensors::ImuSample imu;
        imu.t = k * 0.01;
        imu.az = 9.81;
        est.addImu(imu);
    }
    PositionFix old;
    old.t = 0.5;  // history is 1 s, now is 2 s
    std::string why;
    EXPECT_FALSE(est.addFix(old, &why));
    EXPECT_NE(why.find("older"), std::string::npos);
    PositionFix good;
    good.t = 1.95;
    good.covariance = Eigen::Matrix3d::Identity() * 1e-4;
    EXPECT_TRUE(est.addFix(good));
    PositionFix jump = good;
    jump.x = 5.0;  // a 5 m jump with 1 cm sigma
    EXPECT_FALSE(est.addFix(jump, &why));
    EXPECT_NE(why.find("gate"), std::string::npos);
    EXPECT_NEAR(est.estimate().position.x(), 0.0, 0.01);
}

TEST(Estimator, AlignsTheImuHeadingWithTheFixes) {
    Estimator est;
    est.reset(0, {0, 0, 1});
    for (int k = 1; k <= 300; ++k) {
        sensors::ImuSample imu;
        imu.t = k * 0.01;
        imu.yaw = 0.3;  // the IMU's drifted heading; the world heading is 0.2
        imu.az = 9.81;
        est.addImu(imu);
        if (k % 5 == 0) {
            PositionFix f;
            f.t = imu.t;
            f.yaw = 0.2;
            est.addFix(f);
        }
    }
    EXPECT_NEAR(est.estimate().yaw, 0.2, 1e-3);
    EXPECT_NEAR(est.estimate().yaw_offset, -0.1, 1e-3);
}

// Hovers at the origin with 40 Hz fixes delayed 50 ms; from t = 2 s the fixes slide away along x
// at `slide` m/s (what a scan matcher does in a featureless direction), flagged or not; from
// t = 5 s they are right again. Returns the largest |estimate − truth| and fills the estimator.
double hoverWithSlidingFixes(Estimator& est, double slide, bool flagged, double slide_sigma,
                             std::vector<std::string>* reasons = nullptr) {
    std::mt19937_64 rng(11);
    std::normal_distribution<double> n(0.0, 1.0);
    std::deque<PositionFix> pending;
    double worst = 0;
    est.reset(0, {0, 0, 1});
    for (int k = 1; k <= 800; ++k) {
        const double t = k * 0.01;
        sensors::ImuSample imu;
        imu.t = t;
        imu.ax = 0.05 * n(rng);
        imu.ay = 0.05 * n(rng);
        imu.az = 9.81 + 0.05 * n(rng);
        est.addImu(imu);
        est.addHeight(1.0, 0.01 * 0.01);
        if (k % 25 == 0 || (k % 25 == 12)) {  // ~8 Hz per phase, 40 Hz would only be denser
            PositionFix f;
            f.t = t;
            const bool sliding = t >= 2.0 && t < 5.0;
            f.x = 0.01 * n(rng) + (sliding ? slide * (t - 2.0) : 0.0);
            f.y = 0.01 * n(rng);
            f.covariance = Eigen::Matrix3d::Identity() * 1e-5;  // a matcher's optimistic σ 3 mm
            if (sliding && flagged) {
                f.degenerate = true;
                f.covariance(0, 0) = slide_sigma * slide_sigma;  // loose along x
            }
            pending.push_back(f);
        }
        while (!pending.empty() && pending.front().t + 0.05 <= t + 1e-9) {
            std::string why;
            if (!est.addFix(pending.front(), &why) && reasons) reasons->push_back(why);
            pending.pop_front();
        }
        worst = std::max(worst, est.estimate().position.head<2>().norm());
    }
    return worst;
}

// The seed-1 failure: SLAM slides metres along x with a confident (unflagged) covariance. The
// gate rejects every sliding fix however often it repeats; the filter coasts and comes back.
TEST(Estimator, ASlidingConfidentFixIsRejectedNotFollowed) {
    Estimator est;
    std::vector<std::string> why;
    const double worst = hoverWithSlidingFixes(est, 1.2, false, 0, &why);
    EXPECT_LT(worst, 0.15) << "the estimate followed the slide";
    EXPECT_GT(est.estimate().fixes_rejected + est.estimate().fixes_held, 15);
    bool gated = false;
    for (const auto& w : why)
        gated = gated || w.find("innovation gate") != std::string::npos;
    EXPECT_TRUE(gated);
    // Right again from t = 5 s: re-acquired (held, then applied), not coasting at the end.
    EXPECT_FALSE(est.estimate().coasting);
    EXPECT_GT(est.estimate().fixes_held, 0);
    EXPECT_NEAR(est.estimate().position.x(), 0.0, 0.05);
}

// A round shaft: the fixes are degenerate in the heading only, their x-y tight. They keep
// correcting the position (an INS started 0.3 m off comes back), unlike the same fixes without
// heading_free, whose covariance does not say what is loose and which are all refused.
TEST(Estimator, AFixDegenerateOnlyInHeadingStillCorrectsThePosition) {
    for (const bool heading_free : {true, false}) {
        Estimator est;
        est.reset(0, {0.3, -0.2, 1});
        int used = 0;
        std::string why;
        for (int k = 1; k <= 400; ++k) {
            sensors::ImuSample imu;
            imu.t = k * 0.01;
            imu.az = 9.81;
            est.addImu(imu);
            if (k % 4 == 0) {
                PositionFix f;
                f.t = imu.t;
                f.degenerate = true;
                f.heading_free = heading_free;
                f.yaw = 0.15;  // the free heading, within yaw_gate: must not move the offset
                f.yaw_variance = 0.04;
                f.covariance = Eigen::Matrix3d::Identity() * 4e-4;
                used += est.addFix(f, &why) ? 1 : 0;
            }
        }
        if (heading_free) {
            // All but the first ones, held while re-acquiring (the INS starts 0.36 m off):
            // 79 of 100 here.
            EXPECT_GT(used, 60);
            EXPECT_FALSE(est.estimate().coasting);
            EXPECT_NEAR(est.estimate().position.x(), 0.0, 0.03);
            EXPECT_NEAR(est.estimate().position.y(), 0.0, 0.03);
            EXPECT_EQ(est.estimate().yaw_offset, 0.0);
        } else {
            EXPECT_EQ(used, 0);
            EXPECT_NE(why.find("no direction constrained"), std::string::npos);
            EXPECT_NEAR(est.estimate().position.x(), 0.3, 1e-6);
        }
    }
}

// Flagged degenerate with a loose x: y keeps being corrected, x is not pulled by the slide.
TEST(Estimator, ADegenerateFixUpdatesOnlyAlongItsConstrainedDirection) {
    Estimator est;
    const double worst = hoverWithSlidingFixes(est, 1.2, true, 1.0);
    EXPECT_LT(worst, 0.15);
    EXPECT_GT(est.estimate().fixes_partial, 10);
    EXPECT_NEAR(est.estimate().position.x(), 0.0, 0.05);
    EXPECT_NEAR(est.estimate().position.y(), 0.0, 0.03);
}

// A lucky fix among garbage after an outage does not pull the estimate: re-acquisition needs
// consecutive fixes that agree with each other.
TEST(Estimator, ReacquisitionNeedsConsecutiveAgreeingFixes) {
    Estimator est;
    est.reset(0, {0, 0, 1});
    auto imuStep = [&](double t) {
        sensors::ImuSample imu;
        imu.t = t;
        imu.az = 9.81;
        est.addImu(imu);
    };
    for (int k = 1; k <= 100; ++k) {
        imuStep(k * 0.01);
        if (k % 5 == 0) {
            PositionFix f;
            f.t = k * 0.01;
            est.addFix(f);
        }
    }
    for (int k = 101; k <= 300; ++k)  // 2 s without fixes
        imuStep(k * 0.01);
    // Alternating fixes 0.3 m apart, each within the grown gate, never agree with the previous.
    int used = 0;
    for (int k = 301; k <= 400; ++k) {
        imuStep(k * 0.01);
        if (k % 5 == 0) {
            PositionFix f;
            f.t = k * 0.01;
            f.x = (k / 5) % 2 ? 0.3 : 0.0;
            f.covariance = Eigen::Matrix3d::Identity() * 1e-4;
            used += est.addFix(f) ? 1 : 0;
        }
    }
    EXPECT_EQ(used, 0);
    EXPECT_TRUE(est.estimate().coasting);
    // Three agreeing fixes (0.15 m: agreeing with neither of the alternating ones): accepted on
    // the third.
    auto agreeing = [](double t) {
        PositionFix f;
        f.t = t;
        f.x = 0.15;
        f.covariance = Eigen::Matrix3d::Identity() * 1e-4;
        return f;
    };
    std::string why;
    EXPECT_FALSE(est.addFix(agreeing(3.96), &why));
    EXPECT_NE(why.find("held"), std::string::npos);
    EXPECT_FALSE(est.addFix(agreeing(3.98)));
    EXPECT_TRUE(est.addFix(agreeing(4.0)));
    EXPECT_FALSE(est.estimate().coasting);
    EXPECT_NEAR(est.estimate().position.x(), 0.15, 0.03);
}

// The prediction itself is wrong: the filter was started at the take-off mark (2 m off) while
// the vehicle hovers elsewhere. Fixes that agree with each other for reacquire_after are the
// evidence (no velocity error between them): the filter re-localises onto them.
TEST(Estimator, AgreeingFixesReLocaliseAWrongPrediction) {
    Estimator est;
    est.reset(0, {2, 0, 1});
    std::string why;
    int held = 0;
    for (int k = 1; k <= 300; ++k) {
        const double t = k * 0.01;
        sensors::ImuSample imu;
        imu.t = t;
        imu.az = 9.81;
        est.addImu(imu);
        if (k % 5 == 0) {
            PositionFix f;
            f.t = t;
            f.covariance = Eigen::Matrix3d::Identity() * 1e-4;
            if (!est.addFix(f, &why) && why.find("held") != std::string::npos) ++held;
        }
    }
    EXPECT_GT(held, 3);
    EXPECT_GE(est.estimate().relocalisations, 1);
    EXPECT_NEAR(est.estimate().position.x(), 0.0, 0.05);
    EXPECT_FALSE(est.estimate().coasting);
}

}  // namespace
}  // namespace kestrel::control
