#include "kestrel/server/rate_meter.h"

#include <gtest/gtest.h>

namespace kestrel::server {
namespace {

TEST(RateMeter, MeasuresTheTickRate) {
    RateMeter m(2.0);
    EXPECT_EQ(m.rate(0.0), 0.0);
    for (int i = 0; i <= 100; ++i)
        m.tick(i * 0.04);  // 25 Hz for 4 s
    EXPECT_NEAR(m.rate(4.0), 25.0, 1e-9);
    EXPECT_LE(m.ticksInWindow(), 51u);
}

TEST(RateMeter, StalledLoopDecaysToZero) {
    RateMeter m(1.0);
    for (int i = 0; i <= 10; ++i)
        m.tick(i * 0.1);
    EXPECT_NEAR(m.rate(1.0), 10.0, 1e-9);
    EXPECT_EQ(m.rate(5.0), 0.0);
    EXPECT_THROW(RateMeter(0.0), std::invalid_argument);
}

}  // namespace
}  // namespace kestrel::server
