#include "kestrel/protocol/percentile.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

using kestrel::protocol::median;
using kestrel::protocol::percentile;

TEST(Percentile, TheMedianOfAnEvenCountIsTheLowerMiddleValue) {
    EXPECT_EQ(median({4, 1, 3, 2}), 2);
    EXPECT_EQ(median({5, 1, 3}), 3);
    EXPECT_EQ(median({7}), 7);
}

TEST(Percentile, NearestRankIsAValueOfTheSample) {
    std::vector<double> v;
    for (int i = 1; i <= 200; ++i)
        v.push_back(i);  // 1 … 200, shuffled order does not matter
    std::reverse(v.begin(), v.end());
    EXPECT_EQ(percentile(v, 99), 198);  // rank ceil(0.99 · 200) = 198
    EXPECT_EQ(percentile(v, 100), 200);
    EXPECT_EQ(percentile(v, 0), 1);
    EXPECT_EQ(percentile(v, 0.1), 1);  // rank ceil(0.2) = 1
    EXPECT_EQ(percentile(v, 50.1), 101);
    EXPECT_EQ(percentile({10, 20, 30}, 99), 30);
}

TEST(Percentile, NoValuesIsNotMeasuredRatherThanZero) {
    EXPECT_TRUE(std::isnan(percentile({}, 50)));
    EXPECT_TRUE(std::isnan(median({NAN, NAN})));
    EXPECT_EQ(median({NAN, 3, NAN, 1}), 1);  // NaN (not measured) is no sample
}

TEST(Percentile, AnOutOfRangePIsClamped) {
    EXPECT_EQ(percentile({1, 2, 3}, -5), 1);
    EXPECT_EQ(percentile({1, 2, 3}, 250), 3);
}
