// AuthThrottle: the per-address delay before a failed login is answered (RLLC.md §3).
#include <gtest/gtest.h>

#include <stdexcept>

#include "kestrel/server/auth_throttle.h"

namespace kestrel::server {
namespace {

TEST(AuthThrottle, DelayDoublesPerFailureInARowUpToTheCap) {
    AuthThrottle t(AuthThrottleConfig{0.5, 8.0, 600.0, 16});
    const double expected[] = {0.5, 1.0, 2.0, 4.0, 8.0, 8.0, 8.0};
    double now = 100;
    std::uint64_t k = 0;
    for (const double d : expected) {
        const auto f = t.recordFailure("10.0.0.7", now);
        EXPECT_DOUBLE_EQ(f.delay_s, d);
        EXPECT_EQ(f.in_a_row, ++k);
        now += 1;
    }
    EXPECT_EQ(t.failuresInARow("10.0.0.7", now), k);
}

TEST(AuthThrottle, AddressesAreThrottledIndependently) {
    AuthThrottle t;
    t.recordFailure("10.0.0.1", 0);
    t.recordFailure("10.0.0.1", 0);
    EXPECT_DOUBLE_EQ(t.recordFailure("10.0.0.2", 0).delay_s, 0.5);
    EXPECT_DOUBLE_EQ(t.recordFailure("10.0.0.1", 0).delay_s, 2.0);
}

TEST(AuthThrottle, SuccessResetsTheAddress) {
    AuthThrottle t;
    t.recordFailure("::1", 0);
    t.recordFailure("::1", 1);
    t.recordSuccess("::1");
    EXPECT_EQ(t.failuresInARow("::1", 2), 0u);
    EXPECT_DOUBLE_EQ(t.recordFailure("::1", 2).delay_s, 0.5);
}

TEST(AuthThrottle, AnAddressIsForgottenAfterAQuietSpell) {
    AuthThrottle t(AuthThrottleConfig{0.5, 8.0, 60.0, 16});
    for (int i = 0; i < 4; ++i)
        t.recordFailure("10.0.0.1", i);
    EXPECT_EQ(t.failuresInARow("10.0.0.1", 62.9), 4u);
    EXPECT_EQ(t.failuresInARow("10.0.0.1", 63.0), 0u);
    EXPECT_DOUBLE_EQ(t.recordFailure("10.0.0.1", 63.0).delay_s, 0.5);
}

TEST(AuthThrottle, TrackedAddressesAreBoundedOldestEvictedFirst) {
    AuthThrottle t(AuthThrottleConfig{0.5, 8.0, 600.0, 3});
    t.recordFailure("a", 1);
    t.recordFailure("b", 2);
    t.recordFailure("c", 3);
    t.recordFailure("b", 4);
    t.recordFailure("d", 5);  // evicts "a", the oldest failure
    EXPECT_EQ(t.trackedPeers(), 3u);
    EXPECT_EQ(t.failuresInARow("a", 5), 0u);
    EXPECT_EQ(t.failuresInARow("b", 5), 2u);
    EXPECT_EQ(t.failuresInARow("d", 5), 1u);
}

TEST(AuthThrottle, RefusesUnusableConfig) {
    EXPECT_THROW(AuthThrottle(AuthThrottleConfig{-1, 8, 600, 4}), std::invalid_argument);
    EXPECT_THROW(AuthThrottle(AuthThrottleConfig{2, 1, 600, 4}), std::invalid_argument);
    EXPECT_THROW(AuthThrottle(AuthThrottleConfig{0.5, 8, 0, 4}), std::invalid_argument);
    EXPECT_THROW(AuthThrottle(AuthThrottleConfig{0.5, 8, 600, 0}), std::invalid_argument);
}

}  // namespace
}  // namespace kestrel::server
