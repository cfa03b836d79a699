// Barometric altimeter model: noise, quantisation, drift, ground effect.
#include <gtest/gtest.h>

#include <cmath>

#include "kestrel/sim/baro_model.h"
#include "kestrel/sim/rng_streams.h"
#include "stats.h"

namespace kestrel::sim {
namespace {

VehicleState atZ(double z) {
    VehicleState s;
    s.position = {0, 0, z};
    return s;
}

TEST(BaroModel, HeightAboveTakeoffWithConfiguredNoise) {
    BaroConfig c;
    c.drift_sigma = 0;
    BaroModel baro(c, 0.3, makeStream(5, "baro"));
    test::Stats st;
    for (int i = 0; i < 20000; ++i)
        st.add(baro.sample(i * 0.04, atZ(3.3), 3.0, 1.0).height);
    EXPECT_NEAR(st.mean(), 3.0, 0.005);
    EXPECT_NEAR(st.sigma(),
                std::sqrt(c.noise_sigma * c.noise_sigma + c.resolution * c.resolution / 12), 0.005);
}

TEST(BaroModel, IsQuantised) {
    BaroModel baro(BaroConfig{}, 0.0, makeStream(5, "baro"));
    for (int i = 0; i < 100; ++i) {
        const double h = baro.sample(i * 0.04, atZ(1.234), 1.0, 1.0).height;
        EXPECT_NEAR(h / 0.1, std::round(h / 0.1), 1e-6);
    }
}

TEST(BaroModel, DriftIsARandomWalk) {
    BaroConfig c;
    c.noise_sigma = 0;
    c.resolution = 1e-6;
    test::Stats end;
    for (int run = 0; run < 400; ++run) {
        BaroModel baro(c, 0.0, makeStream(static_cast<std::uint64_t>(run), "baro"));
        double h = 0;
        for (int i = 0; i <= 25 * 100; ++i)
            h = baro.sample(i * 0.04, atZ(2.0), 1.0, 1.0).height;
        end.add(h - 2.0);
    }
    // After 100 s: std = drift_sigma · sqrt(100) = 0.2 m.
    EXPECT_NEAR(end.mean(), 0.0, 0.04);
    EXPECT_NEAR(end.sigma(), c.drift_sigma * 10.0, 0.03);
}

TEST(BaroModel, GroundEffectReadsLowNearTheGroundWithMotorsRunning) {
    BaroConfig c;
    c.noise_sigma = 0;
    c.drift_sigma = 0;
    c.resolution = 0.001;
    BaroModel baro(c, 0.3, makeStream(5, "baro"));
    EXPECT_NEAR(baro.sample(0, atZ(1.3), 1.0, 1.0).height, 1.0, 1e-3);         // well above: exact
    EXPECT_NEAR(baro.sample(0, atZ(0.5), 0.2, 1.0).height, 0.2, 1e-3);         // at 20 cm: none yet
    EXPECT_NEAR(baro.sample(0, atZ(0.4), 0.1, 1.0).height, 0.1 - 0.25, 1e-3);  // half the bias
    EXPECT_NEAR(baro.sample(0, atZ(0.3), 0.0, 1.0).height, -0.5, 1e-3);        // full bias
    EXPECT_NEAR(baro.sample(0, atZ(0.3), 0.0, 0.0).height, 0.0, 1e-3);         // motors off: none
}

TEST(BaroModel, RejectsInvalidConfig) {
    BaroConfig c;
    c.resolution = 0;
    EXPECT_NE(validate(c)->find("baro.resolution"), std::string::npos);
}

}  // namespace
}  // namespace kestrel::sim
