// Level of detail: the stride keeps the drawn points within the budget, is a power of two, and
// is 1 when everything fits.
#include <gtest/gtest.h>

#include "kestrel/widgets/cloud_lod.h"

using kestrel::widgets::lodStride;

TEST(CloudLod, StrideKeepsTheDrawnPointsWithinTheBudget) {
    EXPECT_EQ(lodStride(0, 10), 1u);
    EXPECT_EQ(lodStride(10, 10), 1u);
    EXPECT_EQ(lodStride(11, 10), 2u);
    EXPECT_EQ(lodStride(20, 10), 2u);
    EXPECT_EQ(lodStride(21, 10), 4u);
    EXPECT_EQ(lodStride(5'000'000, 1'000'000), 8u);  // 625 000 drawn
    EXPECT_EQ(lodStride(3, 0), 4u);                  // budget 0 acts as 1
    for (std::size_t n : {1u, 7u, 1000u, 123457u}) {
        for (std::size_t b : {1u, 3u, 100u}) {
            const std::size_t s = lodStride(n, b);
            EXPECT_EQ(s & (s - 1), 0u);     // a power of two
            EXPECT_LE((n + s - 1) / s, b);  // within budget
            if (s > 1) {
                EXPECT_GT((n + s / 2 - 1) / (s / 2), b);  // and the smallest such
            }
        }
    }
}
