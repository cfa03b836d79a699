// Wind: constant mean plus Ornstein–Uhlenbeck gusts with the configured statistics.
#include <gtest/gtest.h>

#include <cmath>

#include "kestrel/sim/rng_streams.h"
#include "kestrel/sim/wind.h"
#include "stats.h"

namespace kestrel::sim {
namespace {

TEST(Wind, ConstantWithoutGusts) {
    WindConfig c;
    c.mean = {1.0, -0.5, 0.0};
    Wind w(c, makeStream(1, "wind"));
    for (int i = 0; i < 100; ++i)
        w.advance(0.01);
    EXPECT_EQ(w.velocity(), c.mean);
}

TEST(Wind, GustsHaveTheConfiguredSigmaAndCorrelationTime) {
    WindConfig c;
    c.mean = {2.0, 0, 0};
    c.gust_sigma = {0.8, 0.4, 0.0};
    c.gust_time_constant = 1.0;
    Wind w(c, makeStream(1, "wind"));
    constexpr double dt = 0.01;
    for (int i = 0; i < 1000; ++i)
        w.advance(dt);  // forget the zero start
    test::Stats x, y, z;
    double lag_sum = 0;
    std::vector<double> xs;
    for (int i = 0; i < 200000; ++i) {
        w.advance(dt);
        const Eigen::Vector3d v = w.velocity();
        x.add(v.x());
        y.add(v.y());
        z.add(v.z());
        xs.push_back(v.x() - 2.0);
    }
    EXPECT_NEAR(x.mean(), 2.0, 0.05);
    EXPECT_NEAR(x.sigma(), 0.8, 0.05);
    EXPECT_NEAR(y.sigma(), 0.4, 0.025);
    EXPECT_EQ(z.sigma(), 0.0);
    // Autocorrelation at one time constant: e^-1.
    const std::size_t lag = 100;
    for (std::size_t i = 0; i + lag < xs.size(); ++i)
        lag_sum += xs[i] * xs[i + lag];
    const double rho = lag_sum / static_cast<double>(xs.size() - lag) / (0.8 * 0.8);
    EXPECT_NEAR(rho, std::exp(-1.0), 0.06);
}

TEST(Wind, RejectsInvalidConfig) {
    WindConfig c;
    c.gust_time_constant = 0;
    EXPECT_NE(validate(c)->find("gust_time_constant"), std::string::npos);
}

}  // namespace
}  // namespace kestrel::sim
