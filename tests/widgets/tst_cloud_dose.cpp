// Dose rate on the cloud (cloud_dose.h): each point takes the rate of the nearest dosimeter
// sample within reach and none beyond; the ramp runs from dark red-purple to pale yellow, rising
// in lightness, and the fraction clamps to the range.
#include <gtest/gtest.h>

#include <cmath>

#include "kestrel/widgets/cloud_dose.h"

using kestrel::widgets::DoseField;
using kestrel::widgets::doseFraction;
using kestrel::widgets::doseRampRgb;
using kestrel::widgets::DoseSample;

TEST(CloudDose, PointTakesTheNearestSampleWithinReach) {
    const DoseField field({{{0, 0, 1}, 1.0}, {{4, 0, 1}, 8.0}, {{0, 5, 1}, 0.5}}, 2.0);
    EXPECT_EQ(field.size(), 3u);
    EXPECT_DOUBLE_EQ(field.minRate(), 0.5);
    EXPECT_DOUBLE_EQ(field.maxRate(), 8.0);
    EXPECT_DOUBLE_EQ(field.rateAt({0.5, 0.2, 1}), 1.0);
    EXPECT_DOUBLE_EQ(field.rateAt({2.6, 0, 1}), 8.0);    // nearer the second sample (1.4 vs 2.6)
    EXPECT_DOUBLE_EQ(field.rateAt({1.9, 0, 1}), 1.0);    // nearer the first (1.9 vs 2.1)
    EXPECT_DOUBLE_EQ(field.rateAt({0, 5, 2.9}), 0.5);    // 1.9 m above the third: within reach
    EXPECT_TRUE(std::isnan(field.rateAt({0, 5, 3.1})));  // 2.1 m: beyond reach
    EXPECT_TRUE(std::isnan(field.rateAt({10, 10, 10})));
    EXPECT_TRUE(std::isnan(field.rateAt({NAN, 0, 0})));
}

TEST(CloudDose, EmptyOrInvalidSamplesGiveNoRate) {
    const DoseField empty;
    EXPECT_TRUE(empty.empty());
    EXPECT_TRUE(std::isnan(empty.rateAt({0, 0, 0})));
    EXPECT_TRUE(std::isnan(empty.maxRate()));
    // Non-finite samples are left out; a bad reach falls back to the default.
    const DoseField f({{{NAN, 0, 0}, 3.0}, {{1, 1, 1}, NAN}, {{2, 2, 2}, 4.0}}, -1.0);
    EXPECT_EQ(f.size(), 1u);
    EXPECT_DOUBLE_EQ(f.reach(), DoseField::kDefaultReachM);
    EXPECT_DOUBLE_EQ(f.rateAt({2, 2, 2}), 4.0);
}

TEST(CloudDose, MovedFieldStillAnswers) {
    DoseField a({{{0, 0, 0}, 2.0}}, 1.0);
    DoseField b = std::move(a);
    EXPECT_DOUBLE_EQ(b.rateAt({0.1, 0, 0}), 2.0);
    DoseField c;
    c = std::move(b);
    EXPECT_DOUBLE_EQ(c.rateAt({0, 0.1, 0}), 2.0);
}

TEST(CloudDose, ManySamplesMatchABruteForceNearestNeighbour) {
    std::vector<DoseSample> s;
    for (int i = 0; i < 500; ++i)
        s.push_back({{std::sin(i * 1.3) * 10, std::cos(i * 0.7) * 10, 0.01 * i}, double(i)});
    const DoseField field(s, 1.5);
    for (int k = 0; k < 300; ++k) {
        const Eigen::Vector3d q(std::sin(k * 2.1) * 11, std::cos(k * 0.37) * 11, 0.017 * k);
        double best = 1e300, rate = NAN;
        for (const auto& x : s)
            if ((x.position - q).squaredNorm() < best) {
                best = (x.position - q).squaredNorm();
                rate = x.rate;
            }
        if (best > 1.5 * 1.5) rate = NAN;
        const double got = field.rateAt(q);
        if (std::isnan(rate))
            EXPECT_TRUE(std::isnan(got)) << k;
        else
            EXPECT_DOUBLE_EQ(got, rate) << k;
    }
}

TEST(CloudDose, RampRisesInLightnessFromDarkToPaleYellow) {
    const auto lo = doseRampRgb(0), hi = doseRampRgb(1);
    EXPECT_EQ(lo, (std::array<std::uint8_t, 3>{85, 15, 109}));
    EXPECT_EQ(hi, (std::array<std::uint8_t, 3>{252, 255, 164}));
    EXPECT_EQ(doseRampRgb(-3), lo);
    EXPECT_EQ(doseRampRgb(7), hi);
    EXPECT_EQ(doseRampRgb(NAN), lo);
    auto luma = [](const std::array<std::uint8_t, 3>& c) {
        return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
    };
    double prev = -1;
    for (int i = 0; i <= 100; ++i) {
        const double l = luma(doseRampRgb(i / 100.0));
        EXPECT_GT(l, prev) << i;
        prev = l;
    }
}

TEST(CloudDose, FractionClampsAndRejectsBadInput) {
    EXPECT_DOUBLE_EQ(doseFraction(5, 0, 10), 0.5);
    EXPECT_DOUBLE_EQ(doseFraction(-1, 0, 10), 0.0);
    EXPECT_DOUBLE_EQ(doseFraction(11, 0, 10), 1.0);
    EXPECT_TRUE(std::isnan(doseFraction(NAN, 0, 10)));
    EXPECT_TRUE(std::isnan(doseFraction(1, 10, 10)));
    EXPECT_TRUE(std::isnan(doseFraction(1, 10, 0)));
}

TEST(CloudDose, AutoRangeTopIsTheNextNiceNumber) {
    using kestrel::widgets::autoDoseHigh;
    using kestrel::widgets::kMinAutoDoseHigh;
    EXPECT_DOUBLE_EQ(autoDoseHigh(0.73), 1.0);
    EXPECT_DOUBLE_EQ(autoDoseHigh(1.0), 1.0);
    EXPECT_DOUBLE_EQ(autoDoseHigh(1.01), 2.0);
    EXPECT_DOUBLE_EQ(autoDoseHigh(3.2), 5.0);
    EXPECT_DOUBLE_EQ(autoDoseHigh(7.25), 10.0);
    EXPECT_DOUBLE_EQ(autoDoseHigh(12.0), 20.0);
    EXPECT_DOUBLE_EQ(autoDoseHigh(480.0), 500.0);
    EXPECT_DOUBLE_EQ(autoDoseHigh(static_cast<float>(2.0)), 2.0);
    // Background levels and bad input: the floor.
    EXPECT_DOUBLE_EQ(autoDoseHigh(0.02), kMinAutoDoseHigh);
    EXPECT_DOUBLE_EQ(autoDoseHigh(0.0), kMinAutoDoseHigh);
    EXPECT_DOUBLE_EQ(autoDoseHigh(-3.0), kMinAutoDoseHigh);
    EXPECT_DOUBLE_EQ(autoDoseHigh(NAN), kMinAutoDoseHigh);
    EXPECT_DOUBLE_EQ(autoDoseHigh(INFINITY), kMinAutoDoseHigh);
}

TEST(CloudDose, HottestSpotsAreSeparatedAndHottestFirst) {
    using kestrel::widgets::hottestSpots;
    const std::vector<DoseSample> samples = {
        {{0, 0, 1}, 2.0},  {{10, 0, 1}, 9.0}, {{10.5, 0, 1}, 8.5},  // 8.5 lies 0.5 m from 9
        {{20, 0, 1}, 5.0}, {{5, 5, 1}, 9.0},  {{30, 0, 1}, NAN}};
    const auto hot = hottestSpots(samples, 3, 1.0);
    ASSERT_EQ(hot.size(), 3u);
    EXPECT_EQ(hot[0].position, Eigen::Vector3d(10, 0, 1));  // the earlier of the two 9s
    EXPECT_EQ(hot[1].position, Eigen::Vector3d(5, 5, 1));
    EXPECT_DOUBLE_EQ(hot[2].rate, 5.0);  // 8.5 is too near the first spot
    EXPECT_EQ(hottestSpots(samples, 10, 1.0).size(), 4u);
    EXPECT_EQ(hottestSpots(samples, 10, 0.1).size(), 5u);
    EXPECT_TRUE(hottestSpots({}, 3, 1.0).empty());
}
