// The LiDAR's honest error model: range noise by range band, mixed pixels at depth edges,
// dropouts on glancing incidence and dark surfaces, time-stamp jitter, and its validation.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "kestrel/sensors/frames.h"
#include "kestrel/sim/lidar.h"
#include "test_worlds.h"

namespace kestrel::sim {
namespace {

using Eigen::Vector3d;
constexpr double kDeg = std::numbers::pi / 180.0;

// A hollow cylinder around the origin: every horizontal beam meets its wall head on at `radius`,
// with the given reflectivity (< 0: not given).
ShapeWorld ring(double radius, double reflectivity = -1) {
    std::vector<std::unique_ptr<Shape>> s;
    s.push_back(std::make_unique<Cylinder>(Vector3d(0, 0, -50), radius + 1, 100, radius));
    return ShapeWorld(std::move(s), {reflectivity});
}

// Every artefact that loses returns off, to look at one at a time.
LidarConfig honestWithoutLosses() {
    LidarConfig c = honest(LidarConfig{});
    c.dropout_probability = 0;
    c.detection_range = 0;
    c.glancing_onset = c.max_incidence;
    c.mixed_pixel_dropout_probability = 0;
    return c;
}

double rangeSigma(const LidarConfig& c, double radius) {
    const LidarModel lidar(c);
    const ShapeWorld w = ring(radius);
    std::mt19937_64 rng(42);
    double sum = 0, sum2 = 0;
    int n = 0;
    for (int k = 0; k < 10; ++k)
        for (const float r :
             lidar.scan(w, Vector3d::Zero(), Eigen::Matrix3d::Identity(), 0, rng).range) {
            const double e = r - radius;
            sum += e;
            sum2 += e * e;
            ++n;
        }
    return std::sqrt(sum2 / n - (sum / n) * (sum / n));
}

TEST(LidarErrors, RangeNoiseSigmaStepsAtTenMetres) {
    // Datasheet ±30 mm to 10 m, ±50 mm beyond, each read as 2 sigma.
    const LidarConfig c = honestWithoutLosses();
    EXPECT_NEAR(rangeSigma(c, 2.0), 0.015, 0.1 * 0.015);
    EXPECT_NEAR(rangeSigma(c, 9.5), 0.015, 0.1 * 0.015);
    EXPECT_NEAR(rangeSigma(c, 10.5), 0.025, 0.1 * 0.025);
    EXPECT_NEAR(rangeSigma(c, 25.0), 0.025, 0.1 * 0.025);
}

// A far wall 8 m ahead (a ring) and a near box whose left edge is at bearing 0: beams to the right
// of the edge meet the box 2 m ahead, beams to the left the wall.
ShapeWorld edgeWorld() {
    std::vector<std::unique_ptr<Shape>> s;
    s.push_back(std::make_unique<Cylinder>(Vector3d(0, 0, -50), 9, 100, 8));
    s.push_back(std::make_unique<Box>(Vector3d(2.5, -2.0, 0), Vector3d(1, 4, 4)));
    return ShapeWorld(std::move(s));
}

// Beams near bearing 0 (the edge) whose range lies clearly between the two surfaces.
int floatingBetween(const sensors::LidarScan& scan, double near, double far) {
    int n = 0;
    for (std::size_t i = 520; i <= 560; ++i)
        n += scan.range[i] > near + 0.2 && scan.range[i] < far - 0.2;
    return n;
}

TEST(LidarErrors, MixedPixelFloatsBetweenTheSurfacesAtADepthEdge) {
    LidarConfig c = honestWithoutLosses();
    c.sigma_near = c.sigma_far = 0;  // exact ranges: only the mixing moves them
    const ShapeWorld w = edgeWorld();
    std::mt19937_64 rng(1);
    // Sweep the edge across the beams (yaw in fractions of a beam step) so every phase is seen.
    int mixed = 0;
    for (int k = 0; k < 20; ++k) {
        const Eigen::Matrix3d r = frames::bodyToWorld(0, 0, k * 0.0125 * kDeg);
        mixed += floatingBetween(LidarModel(c).scan(w, Vector3d::Zero(), r, 0, rng), 2.0, 8.0);
    }
    EXPECT_GE(mixed, 10) << "about one mixed pixel per scan at the edge";
    EXPECT_LE(mixed, 60) << "only beams straddling the edge";
    // The simple model (no footprint) never does.
    LidarConfig simple = c;
    simple.beam_divergence = 0;
    int none = 0;
    for (int k = 0; k < 20; ++k) {
        const Eigen::Matrix3d r = frames::bodyToWorld(0, 0, k * 0.0125 * kDeg);
        none += floatingBetween(LidarModel(simple).scan(w, Vector3d::Zero(), r, 0, rng), 2.0, 8.0);
    }
    EXPECT_EQ(none, 0);
}

TEST(LidarErrors, MixedPixelCanDropOutInstead) {
    LidarConfig c = honestWithoutLosses();
    c.sigma_near = c.sigma_far = 0;
    c.mixed_pixel_dropout_probability = 1;
    const ShapeWorld w = edgeWorld();
    std::mt19937_64 rng(1);
    int mixed = 0, lost_near_edge = 0;
    for (int k = 0; k < 20; ++k) {
        const auto scan = LidarModel(c).scan(w, Vector3d::Zero(),
                                             frames::bodyToWorld(0, 0, k * 0.0125 * kDeg), 0, rng);
        mixed += floatingBetween(scan, 2.0, 8.0);
        for (int i = 530; i <= 550; ++i)
            lost_near_edge += std::isnan(scan.range[static_cast<std::size_t>(i)]);
    }
    EXPECT_EQ(mixed, 0);
    EXPECT_GE(lost_near_edge, 10);
}

// Share of returns among beams meeting a flat wall 3 m ahead at incidence in [lo, hi) degrees.
double returnShare(const LidarConfig& c, double lo, double hi) {
    std::vector<std::unique_ptr<Shape>> s;
    s.push_back(std::make_unique<Box>(Vector3d(3.5, 0, 0), Vector3d(1, 400, 10)));
    const ShapeWorld wall(std::move(s));
    std::mt19937_64 rng(9);
    int returned = 0, n = 0;
    for (int k = 0; k < 20; ++k) {
        const auto scan =
            LidarModel(c).scan(wall, Vector3d::Zero(), Eigen::Matrix3d::Identity(), 0, rng);
        for (std::size_t i = 0; i < scan.range.size(); ++i) {
            const double incidence = std::abs(scan.first_bearing + double(i) * scan.bearing_step);
            if (incidence < lo * kDeg || incidence >= hi * kDeg) continue;
            returned += !std::isnan(scan.range[i]);
            ++n;
        }
    }
    return double(returned) / n;
}

TEST(LidarErrors, AGlancingBeamDropsOutMoreOften) {
    const LidarConfig c = honestWithoutLosses();
    LidarConfig glancing = c;
    glancing.glancing_onset = honest(LidarConfig{}).glancing_onset;  // 70°, cut-off 85°
    EXPECT_EQ(returnShare(glancing, 0, 60), 1.0);
    EXPECT_NEAR(returnShare(glancing, 72, 74), 1 - 3.0 / 15, 0.08);  // mid-band: p = 3/15
    EXPECT_NEAR(returnShare(glancing, 82, 84), 1 - 13.0 / 15, 0.06);
    EXPECT_EQ(returnShare(glancing, 86, 90), 0.0);
    EXPECT_EQ(returnShare(c, 82, 84), 1.0) << "without the ramp only the hard cut-off";
}

double darkShare(const LidarConfig& c, double radius, double reflectivity) {
    const ShapeWorld w = ring(radius, reflectivity);
    std::mt19937_64 rng(5);
    int returned = 0, n = 0;
    for (int k = 0; k < 5; ++k)
        for (const float r :
             LidarModel(c).scan(w, Vector3d::Zero(), Eigen::Matrix3d::Identity(), 0, rng).range) {
            returned += !std::isnan(r);
            ++n;
        }
    return double(returned) / n;
}

TEST(LidarErrors, DarkAndFarSurfacesDropOut) {
    LidarConfig c = honestWithoutLosses();
    c.detection_range = honest(LidarConfig{}).detection_range;  // white (0.9) just seen at 30 m
    EXPECT_EQ(darkShare(c, 12, 0.9), 1.0);
    // 5 % at 12 m: m = (0.05 / 144) / (0.9 / 900) = 0.347, returns m^2 = 12 %.
    EXPECT_NEAR(darkShare(c, 12, 0.05), 0.347 * 0.347, 0.02);
    // A 10 % target is seen out to 10 m (the datasheet's dark-target range).
    EXPECT_EQ(darkShare(c, 9.9, 0.1), 1.0);
    EXPECT_LT(darkShare(c, 14, 0.1), 0.3);
    // Unspecified surfaces use default_reflectivity (0.5): all back at 20 m, m = 1.125.
    EXPECT_EQ(darkShare(c, 20, -1), 1.0);
}

TEST(LidarErrors, TimeStampLagsTheSweepByAJitter) {
    LidarConfig c = honestWithoutLosses();
    const LidarModel lidar(c);
    const ShapeWorld w = ring(5);
    std::mt19937_64 rng(3);
    double sum = 0, sum2 = 0;
    const int n = 400;
    for (int k = 0; k < n; ++k) {
        const double t = 10 + k * 0.025;
        const auto scan = lidar.scan(w, Vector3d::Zero(), Eigen::Matrix3d::Identity(), t, rng);
        ASSERT_LE(scan.t, t) << "never stamped after the host received it";
        sum += t - scan.t;
        sum2 += (t - scan.t) * (t - scan.t);
    }
    // |N(0, s)|: mean s sqrt(2 / pi), mean square s^2.
    EXPECT_NEAR(sum / n, c.stamp_jitter_sigma * std::sqrt(2 / std::numbers::pi),
                0.1 * c.stamp_jitter_sigma);
    EXPECT_NEAR(std::sqrt(sum2 / n), c.stamp_jitter_sigma, 0.1 * c.stamp_jitter_sigma);
}

TEST(LidarErrors, RejectsEachInvalidParameterByName) {
    const auto error = [](auto&& mutate) {
        LidarConfig c = honest(LidarConfig{});
        mutate(c);
        return validate(c);
    };
    EXPECT_EQ(validate(honest(LidarConfig{})), "");
    const auto names = [&](auto&& mutate, const std::string& field) {
        EXPECT_NE(error(mutate).find(field), std::string::npos) << field;
    };
    names([](LidarConfig& c) { c.sigma_near = -1; }, "lidar.sigma_near");
    names([](LidarConfig& c) { c.sigma_far = NAN; }, "lidar.sigma_far");
    names([](LidarConfig& c) { c.band_range = -1; }, "lidar.band_range");
    names([](LidarConfig& c) { c.glancing_onset = 1.6; }, "lidar.glancing_onset");
    names([](LidarConfig& c) { c.detection_range = -1; }, "lidar.detection_range");
    names([](LidarConfig& c) { c.reference_reflectivity = 0; }, "lidar.reference_reflectivity");
    names([](LidarConfig& c) { c.default_reflectivity = 2; }, "lidar.default_reflectivity");
    names([](LidarConfig& c) { c.detection_falloff = 0; }, "lidar.detection_falloff");
    names([](LidarConfig& c) { c.beam_divergence = -1; }, "lidar.beam_divergence");
    names([](LidarConfig& c) { c.mixed_pixel_min_separation = 0; },
          "lidar.mixed_pixel_min_separation");
    names([](LidarConfig& c) { c.mixed_pixel_dropout_probability = 2; },
          "lidar.mixed_pixel_dropout_probability");
    names([](LidarConfig& c) { c.stamp_jitter_sigma = 0.1; }, "lidar.stamp_jitter_sigma");
}

}  // namespace
}  // namespace kestrel::sim
