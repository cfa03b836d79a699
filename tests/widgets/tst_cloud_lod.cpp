// Level of detail: the class drawing order is a permutation whose prefixes on class boundaries
// are uniform subsamples, prefix lengths and the class choice respect the budget, and the frame
// budget settles where a modelled frame takes the target time (or falls to its floor when the
// frame's fixed cost alone exceeds the target).
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <set>

#include "kestrel/widgets/cloud_lod.h"

using namespace kestrel::widgets;

TEST(CloudLod, ClassResiduesAreTheBitReversalOfTheirPosition) {
    EXPECT_EQ(lodClassResidue(0), 0u);
    EXPECT_EQ(lodClassResidue(1), 128u);
    EXPECT_EQ(lodClassResidue(2), 64u);
    EXPECT_EQ(lodClassResidue(3), 192u);
    EXPECT_EQ(lodClassResidue(255), 255u);
    std::set<std::uint32_t> all;
    for (std::uint32_t p = 0; p < kLodClasses; ++p)
        all.insert(lodClassResidue(p));
    EXPECT_EQ(all.size(), kLodClasses);  // a permutation of the residues
}

TEST(CloudLod, OrderIsAPermutationWithUniformPrefixes) {
    for (std::uint32_t n : {0u, 1u, 3u, 255u, 256u, 257u, 1000u, 70'001u}) {
        const LodOrder lod = lodOrder(n);
        ASSERT_EQ(lod.order.size(), n);
        EXPECT_EQ(lod.ends[0], 0u);
        EXPECT_EQ(lod.ends[kLodClasses], n);
        std::vector<std::uint32_t> sorted = lod.order;
        std::sort(sorted.begin(), sorted.end());
        std::vector<std::uint32_t> iota(n);
        std::iota(iota.begin(), iota.end(), 0u);
        EXPECT_EQ(sorted, iota) << n;
        for (std::size_t m = 0; m <= kLodClasses; ++m)
            EXPECT_EQ(lodPrefixLength(n, m), lod.ends[m]) << n << " " << m;
    }
    // 2^k classes = exactly every (256 / 2^k)-th point: a prefix of 64 classes of 1024 points
    // is the points 0, 4, 8, …
    const LodOrder lod = lodOrder(1024);
    std::vector<std::uint32_t> prefix(lod.order.begin(), lod.order.begin() + lod.ends[64]);
    std::sort(prefix.begin(), prefix.end());
    ASSERT_EQ(prefix.size(), 256u);
    for (std::size_t k = 0; k < prefix.size(); ++k)
        EXPECT_EQ(prefix[k], 4 * k);
    // Any class boundary spreads evenly: in every window of 256 consecutive points of a
    // 25 600-point chunk, the first m classes hold exactly m points.
    const LodOrder big = lodOrder(25'600);
    for (std::size_t m : {1u, 5u, 77u, 200u}) {
        std::vector<int> per_window(100, 0);
        for (std::size_t k = 0; k < big.ends[m]; ++k)
            ++per_window[big.order[k] / 256];
        for (int c : per_window)
            EXPECT_EQ(c, int(m));
    }
}

TEST(CloudLod, ClassChoiceKeepsTheDrawnPointsWithinTheBudget) {
    EXPECT_EQ(lodClassesWithin({}, 0), kLodClasses);  // nothing to draw: everything fits
    EXPECT_EQ(lodClassesWithin({3}, 3), kLodClasses);
    // Points 1 and 2 are residues 1 and 2, at class positions 128 and 64: the first 64 classes
    // draw point 0 alone.
    EXPECT_EQ(lodClassesWithin({3}, 1), 64u);
    EXPECT_EQ(lodPrefixLength(3, 64), 1u);
    EXPECT_EQ(lodPrefixLength(3, 65), 2u);
    EXPECT_EQ(lodClassesWithin({3}, 0), 1u);  // the coarsest level is always drawn
    const std::vector<std::size_t> chunks{kLodChunkPoints, kLodChunkPoints, 1000};
    for (std::size_t budget : {1u, 5'000u, 100'000u, 262'144u, 400'000u}) {
        const std::size_t m = lodClassesWithin(chunks, budget);
        auto drawn = [&](std::size_t classes) {
            std::size_t n = 0;
            for (std::size_t c : chunks)
                n += lodPrefixLength(c, classes);
            return n;
        };
        if (m > 1) {
            EXPECT_LE(drawn(m), budget);
        }
        if (m < kLodClasses) {
            EXPECT_GT(drawn(m + 1), budget);  // the most that fit
        }
    }
    // 5·10⁶ points within 10⁶: 51 of 256 classes (≈ 996 k points).
    std::vector<std::size_t> five(19, kLodChunkPoints);
    five.push_back(5'000'000 - 19 * kLodChunkPoints);
    EXPECT_EQ(lodClassesWithin(five, 1'000'000), 51u);
}

namespace {
// A modelled frame: fixed cost plus a cost per point (ms).
double frameMs(std::size_t points, double fixed_ms, double per_point_ms) {
    return fixed_ms + per_point_ms * double(points);
}
}  // namespace

TEST(CloudLod, FrameBudgetSettlesOnTheTargetFrameTime) {
    FrameBudgetConfig cfg;
    cfg.target_frame_ms = 33.3;
    cfg.initial_points = 100'000;
    FrameBudget b(cfg);
    // 5 ms fixed, 10 ns per point: the target is met at 2.83·10⁶ points.
    for (int k = 0; k < 60; ++k)
        b.frameDrawn(b.budget(), frameMs(b.budget(), 5, 1e-5));
    EXPECT_NEAR(frameMs(b.budget(), 5, 1e-5), 33.3, 1.0);
    // The scene gets slower (another window, a bigger point size): the budget follows down.
    for (int k = 0; k < 60; ++k)
        b.frameDrawn(b.budget(), frameMs(b.budget(), 5, 4e-5));
    EXPECT_NEAR(frameMs(b.budget(), 5, 4e-5), 33.3, 1.0);
}

TEST(CloudLod, FrameBudgetFallsToItsFloorWhenTheFixedCostExceedsTheTarget) {
    FrameBudgetConfig cfg;
    cfg.min_points = 20'000;
    FrameBudget b(cfg);
    for (int k = 0; k < 40; ++k)
        b.frameDrawn(b.budget(), frameMs(b.budget(), 60, 1e-6));
    EXPECT_EQ(b.budget(), 20'000u);
}

TEST(CloudLod, FrameBudgetStepsAreBoundedAndBadTimesIgnored) {
    FrameBudgetConfig cfg;
    cfg.initial_points = 1'000'000;
    cfg.max_step_down = 8.0;
    cfg.max_step_up = 1.5;
    FrameBudget b(cfg);
    b.frameDrawn(b.budget(), 10'000);  // a 10 s hiccup: at most ÷8
    EXPECT_EQ(b.budget(), 125'000u);
    b.frameDrawn(b.budget(), 0.01);  // absurdly fast: at most ×1.5
    EXPECT_EQ(b.budget(), 187'500u);
    b.frameDrawn(b.budget(), std::numeric_limits<double>::quiet_NaN());
    b.frameDrawn(b.budget(), -1);
    EXPECT_EQ(b.budget(), 187'500u);
    // A small cloud drawn whole and fast does not inflate the budget.
    b.frameDrawn(1000, 1.0);
    EXPECT_EQ(b.budget(), 187'500u);
    b.reset();
    EXPECT_EQ(b.budget(), 1'000'000u);
}

TEST(CloudLod, FrameBudgetReachesTheTargetWithinAFewFramesFromFarAbove) {
    // 5·10⁶ points in software rendering: 1.5 µs a point, 30 ms fixed — the initial budget's
    // first frame takes ~0.4 s; a handful of frames later the budget is at its floor.
    FrameBudget b;
    int frames = 0;
    while (b.budget() > b.config().min_points && frames < 100) {
        b.frameDrawn(b.budget(), frameMs(b.budget(), 30, 1.5e-3));
        ++frames;
    }
    EXPECT_EQ(b.budget(), b.config().min_points);
    EXPECT_LE(frames, 6);
}
