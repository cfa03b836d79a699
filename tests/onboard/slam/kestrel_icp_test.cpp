// Mode `kestrel` on synthetic clouds: it recovers known translation and yaw offsets (heading input
// deliberately wrong), stops on convergence, and flags degenerate geometry — a corridor, a ramp, a
// round tiered room — but not a box room.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "kestrel/slam/kestrel_slam.h"
#include "synthetic_clouds.h"

namespace {

using namespace kestrel::slam;
using namespace kestrel::slam::test;
constexpr double kDeg = std::numbers::pi / 180.0;

ScanInput input(const PointCloud& body, double t, double heading = 0, double height = 0) {
    ScanInput in;
    in.t = t;
    in.body_points = body;
    in.heading = heading;
    in.height = height;
    return in;
}

// Map from the room seen at the origin; then the room seen from `truth`, with the heading input
// still saying 0 (a drifted orientation sensor) and no odometry.
SlamFix secondFix(const PointCloud& room, double x, double y, double yaw, SlamConfig config = {}) {
    KestrelSlam slam(config);
    EXPECT_TRUE(slam.process(input(room, 0)).accepted);
    return slam.process(input(seenFrom(room, x, y, 0.0, yaw), 0.1));
}

TEST(KestrelIcp, RecoversTranslationAndYaw) {
    const PointCloud room = boxRoom(4, 3, -1, 1, 0.05);
    struct Case {
        double x, y, yaw;
    };
    for (const Case c :
         {Case{0.2, -0.1, 0.0}, Case{-0.15, 0.25, 3 * kDeg}, Case{0.1, 0.1, -4 * kDeg}}) {
        const SlamFix fix = secondFix(room, c.x, c.y, c.yaw);
        EXPECT_TRUE(fix.accepted);
        EXPECT_NEAR(fix.x, c.x, 0.005) << c.x << " " << c.y << " " << c.yaw;
        EXPECT_NEAR(fix.y, c.y, 0.005);
        EXPECT_NEAR(fix.yaw, c.yaw, 0.1 * kDeg);
        EXPECT_FALSE(fix.degenerate);
        EXPECT_GT(fix.inlier_ratio, 0.9);
        EXPECT_LT(fix.rms, 0.03);  // exact data; corners and the pillar's edges fit planes badly
        // The covariance is a real, small, positive-definite matrix.
        ASSERT_TRUE(fix.covariance.allFinite());
        EXPECT_GT(fix.covariance(0, 0), 0);
        EXPECT_LT(fix.covariance(0, 0), 1e-4);
    }
}

TEST(KestrelIcp, StopsOnConvergenceBeforeTheCap) {
    // This room's scans are large enough for the bounded-cost path (its own cap); both caps set.
    SlamConfig config;
    config.kestrel.max_iterations = config.kestrel.bounded_max_iterations = 50;
    const SlamFix fix = secondFix(boxRoom(4, 3, -1, 1, 0.05), 0.1, 0.05, 2 * kDeg, config);
    EXPECT_GT(fix.iterations, 1);
    EXPECT_LT(fix.iterations, 20);
    // And with a cap of 2 it uses exactly 2 (and is then not yet exact).
    config.kestrel.max_iterations = config.kestrel.bounded_max_iterations = 2;
    const SlamFix capped = secondFix(boxRoom(4, 3, -1, 1, 0.05), 0.1, 0.05, 2 * kDeg, config);
    EXPECT_EQ(capped.iterations, 2);
    // The bounded path's cap alone applies to these scans.
    config.kestrel.max_iterations = 50;
    config.kestrel.bounded_max_iterations = 3;
    const SlamFix bounded = secondFix(boxRoom(4, 3, -1, 1, 0.05), 0.1, 0.05, 2 * kDeg, config);
    EXPECT_EQ(bounded.iterations, 3);
    EXPECT_GT(bounded.scan_points, config.kestrel.max_register_points / 2);
}

TEST(KestrelIcp, OdometryIncrementIsTheMotionPrior) {
    const PointCloud room = boxRoom(4, 3, -1, 1, 0.05);
    KestrelSlam slam(SlamConfig{});
    ScanInput first = input(room, 0);
    first.odometry = Pose2D{10, 20, 1.0};  // an odometry frame unrelated to the map's
    slam.process(first);
    // Truth moved 0.6 m forward and turned 8°: beyond the first threshold without a prior.
    ScanInput second = input(seenFrom(room, 0.6, 0.0, 0.0, 8 * kDeg), 0.1);
    second.odometry = compose(*first.odometry, Pose2D{0.58, 0.01, 7.5 * kDeg});
    const SlamFix fix = slam.process(second);
    EXPECT_TRUE(fix.accepted);
    EXPECT_NEAR(fix.x, 0.6, 0.005);
    EXPECT_NEAR(fix.y, 0.0, 0.005);
    EXPECT_NEAR(fix.yaw, 8 * kDeg, 0.1 * kDeg);
}

TEST(KestrelIcp, CorridorIsDegenerateBoxRoomIsNot) {
    const SlamFix corridor_fix = secondFix(corridor(60, 1.2, -1, 1, 0.05), 0.0, 0.05, 0.0);
    EXPECT_TRUE(corridor_fix.degenerate);
    const SlamFix room_fix = secondFix(boxRoom(4, 3, -1, 1, 0.05), 0.0, 0.05, 0.0);
    EXPECT_FALSE(room_fix.degenerate);
}

TEST(KestrelIcp, RampAndRoundTieredRoomAreDegenerate) {
    // A shallow ramp's normal is nearly vertical: it does not constrain x, the walls only y.
    const SlamFix ramp = secondFix(rampCorridor(8, 1.2, 0.05), 0.0, 0.05, 0.0);
    EXPECT_TRUE(ramp.degenerate);
    // An auditorium-like round room with tiered (sloping) walls: yaw is unconstrained. Checked on
    // the full-cost path (every decimated point registers). KNOWN LIMITATION: on the bounded-cost
    // path's subsample the flag sits on the threshold — measured on this 22 000-point room,
    // subsamples of 272 / 409 / 802 / 1459 points are flagged no / yes / no / yes.
    SlamConfig full;
    full.kestrel.max_register_points = 0;
    const SlamFix round = secondFix(auditorium(5, 0.6, -1, 1, 0.05), 0.05, 0.0, 0.0, full);
    EXPECT_TRUE(round.degenerate);
}

// Solution remapping (Zhang, Kaess & Singh 2016). A corridor with a 15° ramp: the ramp's normal
// has a horizontal part of 0.26, so it constrains x, but weakly (normalised eigenvalue ≈ 0.01,
// most points being on the 6 m high walls).
// The second scan is taken from the same x-y with a height input 5 cm low (a sonar step): the
// ramp then appears 5 cm / tan 15° = 0.19 m further along x — a confident wrong fix unless x, the
// degenerate direction, keeps the prior. y (the walls) is still estimated.
TEST(KestrelIcp, DegenerateDirectionKeepsThePriorAndTheCovarianceSaysSo) {
    const PointCloud ramp = steepRampCorridor(8, 1.2, 15, 0.05);
    const auto run = [&](bool remap) {
        SlamConfig config;
        config.kestrel.max_register_points = 0;
        config.kestrel.remap_degenerate = remap;
        KestrelSlam slam(config);
        EXPECT_TRUE(slam.process(input(ramp, 0)).accepted);
        return slam.process(input(seenFrom(ramp, 0.0, 0.05, 0.05, 0.0), 0.1, 0, 0.0));
    };
    const SlamFix fix = run(true);
    EXPECT_TRUE(fix.accepted);
    EXPECT_TRUE(fix.degenerate);
    ASSERT_EQ(fix.degenerate_directions, 1);
    EXPECT_LT(fix.constraint(0), SlamConfig{}.kestrel.degeneracy_threshold);
    // The degenerate direction is x (u space: x, y, lever·yaw).
    EXPECT_GT(std::abs(fix.constraint_directions(0, 0)), 0.9);
    // Near the prior (no motion yet): the first iterations, before the direction falls below the
    // threshold, move it a little.
    EXPECT_LT(std::abs(fix.x), 0.06);
    EXPECT_NEAR(fix.y, 0.05, 0.01);
    // Covariance: the prior's uncertainty along x (initial σ = initial_threshold / 3 = 0.17 m),
    // millimetres along y.
    ASSERT_TRUE(fix.covariance.allFinite());
    EXPECT_GT(std::sqrt(fix.covariance(0, 0)), 0.1);
    EXPECT_LT(std::sqrt(fix.covariance(1, 1)), 0.01);
    // Without remapping the same scan slides along the ramp (the flag still fires).
    const SlamFix free = run(false);
    EXPECT_TRUE(free.degenerate);
    EXPECT_GT(std::abs(free.x), 0.15);
}

// A vehicle hovering in a corridor after one noisy fix: the constant-velocity prediction must not
// turn a 3 cm error into a runaway along the unobservable direction (seed-1 mission, t = 32 s:
// 0.25 m per scan). First scans see the corridor's end walls (x observable), then only the side
// walls (x degenerate: the ends out of sight) while the vehicle stays put.
TEST(KestrelIcp, DegenerateStretchDoesNotRunAwayOnTheMotionPrior) {
    const PointCloud closed = closedCorridor(8, 1.2, -1, 1, 0.05);
    const PointCloud open = corridor(20, 1.2, -1, 1, 0.05);
    KestrelSlam slam(SlamConfig{});
    double t = 0;
    for (int i = 0; i < 5; ++i)
        slam.process(input(closed, t += 0.025));
    const SlamFix glitch = slam.process(input(seenFrom(closed, 0.03, 0, 0, 0), t += 0.025));
    EXPECT_NEAR(glitch.x, 0.03, 0.005);
    SlamFix fix;
    for (int i = 0; i < 40; ++i) {
        fix = slam.process(input(open, t += 0.025));
        EXPECT_TRUE(fix.degenerate) << i;
    }
    EXPECT_LT(std::abs(fix.x), 0.1);  // a 3 cm/scan velocity kept for 40 scans: 1.2 m
    EXPECT_NEAR(fix.y, 0.0, 0.01);
    // And the covariance along x has grown with the stretch (a random walk on the prior).
    EXPECT_GT(fix.covariance(0, 0), 10 * fix.covariance(1, 1));
}

// The yaw prediction without odometry (heading_offset_smoothing, kestrel_slam.h step 3): the
// heading input plus its offset from the scans' yaw, averaged over well-constrained fixes. A
// round room is degenerate in yaw at its centre (every normal is radial), so a fix there keeps
// the prediction's yaw. The orientation sensor reads 0.5° off (drift) and spikes by 0.5° on the
// last scan that still sees the pillars: the first version (last yaw + heading increment) then
// carries the spike into every degenerate fix (−0.5°); the offset-based prediction does not
// (−0.05°). (Larger offsets leave the pillars' correspondences outside the robust kernel.)
TEST(KestrelIcp, YawDegenerateFixKeepsTheHeadingPlusItsOffsetNotASpike) {
    const PointCloud round = auditorium(4, 0.0, -1, 1, 0.1);
    PointCloud pillars = round;
    const double h = 0.4;  // half side of a square pillar, m
    for (const auto& [cx, cy] : {std::pair{2.0, 1.5}, {-2.0, 1.0}, {0.5, -2.5}, {-1.5, -2.0}})
        for (double z = -1; z <= 1; z += 0.05)
            for (double d = -h; d <= h; d += 0.05) {
                const auto f = [](double v) { return static_cast<float>(v); };
                pillars.emplace_back(f(cx + d), f(cy - h), f(z));
                pillars.emplace_back(f(cx + d), f(cy + h), f(z));
                pillars.emplace_back(f(cx - h), f(cy + d), f(z));
                pillars.emplace_back(f(cx + h), f(cy + d), f(z));
            }
    const auto run = [&](double smoothing) {
        SlamConfig config;
        config.kestrel.max_register_points = 0;  // every point registers (as in the tests above)
        config.kestrel.heading_offset_smoothing = smoothing;
        // A wide robust kernel (κ = τ/9 ≥ 3 cm), so that the pillars' correspondences recover a
        // yaw offset of 0.5° (2 cm at their 2.5 m) instead of leaving yaw near-degenerate.
        config.kestrel.min_threshold = 0.3;
        KestrelSlam slam(config);
        double t = 0;
        EXPECT_TRUE(slam.process(input(pillars, t)).accepted);  // the frame: heading input 0
        for (int i = 0; i < 60; ++i) {
            const SlamFix fix = slam.process(input(pillars, t += 0.025, 0.5 * kDeg));
            EXPECT_FALSE(fix.degenerate) << i;
            EXPECT_NEAR(fix.yaw, 0.0, 0.1 * kDeg) << i;  // the scans say 0, not the sensor's 0.5°
        }
        const SlamFix spike = slam.process(input(pillars, t += 0.025, 1.0 * kDeg));
        EXPECT_NEAR(spike.yaw, 0.0, 0.1 * kDeg)
            << smoothing << " deg " << spike.degenerate << " it " << spike.iterations << " l "
            << spike.constraint.transpose() << " n " << spike.correspondences;
        double worst = 0;
        for (int i = 0; i < 10; ++i) {
            const SlamFix fix = slam.process(input(round, t += 0.025, 0.5 * kDeg));
            EXPECT_TRUE(fix.degenerate) << i;
            EXPECT_GT(std::abs(fix.constraint_directions(2, 0)), 0.9) << i;  // the yaw direction
            worst = std::max(worst, std::abs(fix.yaw));
        }
        return worst / kDeg;
    };
    EXPECT_LT(run(SlamConfig{}.kestrel.heading_offset_smoothing), 0.2);  // the default (0.1)
    EXPECT_GT(run(0.0), 0.4);  // the first version: the spike is kept (−0.5°)
}

// insert_degenerate = 0 keeps degenerate fixes out of the map (an experiment switch: measured in
// the hall, README round 6, a map that never grows); the default inserts them.
TEST(KestrelIcp, InsertDegenerateSwitch) {
    const PointCloud open = corridor(20, 1.2, -1, 1, 0.05);
    for (const bool insert : {true, false}) {
        SlamConfig config;
        config.kestrel.insert_degenerate = insert;
        KestrelSlam slam(config);
        EXPECT_TRUE(slam.process(input(open, 0)).inserted);  // the first scan starts the map
        const SlamFix fix = slam.process(input(seenFrom(open, 0.0, 0.05, 0.0, 0.0), 0.025));
        EXPECT_TRUE(fix.accepted);
        EXPECT_TRUE(fix.degenerate);
        EXPECT_EQ(fix.inserted, insert);
    }
    SlamConfig c;
    EXPECT_EQ(setConfigValue(c, "kestrel.insert_degenerate", "0"), "");
    EXPECT_FALSE(c.kestrel.insert_degenerate);
    EXPECT_NE(setConfigValue(c, "kestrel.insert_degenerate", "2"), "");
    EXPECT_EQ(setConfigValue(c, "kestrel.heading_offset_smoothing", "0.3"), "");
    EXPECT_EQ(c.kestrel.heading_offset_smoothing, 0.3);
    c.kestrel.heading_offset_smoothing = 1.5;
    EXPECT_NE(validate(c).find("kestrel.heading_offset_smoothing"), std::string::npos);
}

TEST(KestrelIcp, ResetStartsANewMap) {
    KestrelSlam slam(SlamConfig{});
    slam.process(input(boxRoom(4, 3, -1, 1, 0.1), 0));
    EXPECT_GT(slam.mapSize(), 0u);
    slam.reset();
    EXPECT_EQ(slam.mapSize(), 0u);
    const SlamFix fix = slam.process(input(boxRoom(4, 3, -1, 1, 0.1), 1, 0.3));
    EXPECT_TRUE(fix.inserted);
    EXPECT_DOUBLE_EQ(fix.x, 0.0);
    EXPECT_DOUBLE_EQ(fix.yaw, 0.3);  // a new map takes the heading input as its frame
}

TEST(KestrelIcp, FactoryKnowsBothModesAndRejectsOthers) {
    EXPECT_EQ(makeSlam("kestrel")->mode(), "kestrel");
    EXPECT_EQ(makeSlam("thesis")->mode(), "thesis");
    EXPECT_THROW(makeSlam("magic"), std::invalid_argument);
    SlamConfig bad;
    bad.kestrel.map_voxel = 0;
    EXPECT_THROW(makeSlam("kestrel", bad), std::invalid_argument);
    EXPECT_NE(validate(bad).find("kestrel.map_voxel"), std::string::npos);
    SlamConfig c;
    EXPECT_EQ(setConfigValue(c, "kestrel.map_voxel", "0.3"), "");
    EXPECT_DOUBLE_EQ(c.kestrel.map_voxel, 0.3);
    EXPECT_NE(setConfigValue(c, "kestrel.nope", "1"), "");
    EXPECT_NE(setConfigValue(c, "kestrel.max_iterations", "2.5"), "");
    EXPECT_NE(setConfigValue(c, "kestrel.map_voxel", "abc"), "");
}

}  // namespace
