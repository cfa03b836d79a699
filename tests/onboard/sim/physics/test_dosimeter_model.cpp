// Dosimeter model: inverse square, shielding behind a wall, counting noise.
#include <gtest/gtest.h>

#include <cmath>

#include "kestrel/sim/dosimeter_model.h"
#include "kestrel/sim/rng_streams.h"
#include "stats.h"
#include "test_worlds.h"

namespace kestrel::sim {
namespace {

DosimeterConfig oneSource(double rate_at_1m) {
    DosimeterConfig c;
    c.enabled = true;
    c.background = 0;
    c.sources.push_back({{0, 0, 1}, rate_at_1m});
    return c;
}

TEST(DosimeterModel, InverseSquareFalloff) {
    test::BoxesWorld world;
    DosimeterModel dose(oneSource(100), makeStream(9, "dosimeter"));
    EXPECT_NEAR(dose.trueRate({1, 0, 1}, world), 100.0, 1e-9);
    EXPECT_NEAR(dose.trueRate({2, 0, 1}, world), 25.0, 1e-9);
    EXPECT_NEAR(dose.trueRate({0, 4, 1}, world), 100.0 / 16, 1e-9);
    EXPECT_NEAR(dose.trueRate({0, 0, 1}, world), 100.0 / (0.1 * 0.1), 1e-6);  // capped
}

TEST(DosimeterModel, AttenuatedBehindAWall) {
    test::BoxesWorld world;
    world.addBox({1, -5, 0}, {1.2, 5, 5});
    DosimeterConfig c = oneSource(100);
    DosimeterModel dose(c, makeStream(9, "dosimeter"));
    const double open = dose.trueRate({0, 2, 1}, world);  // same distance, no wall between
    const double shielded = dose.trueRate({2, 0, 1}, world);
    EXPECT_NEAR(open, 25.0, 1e-9);
    // Two faces crossed: 0.5².
    EXPECT_NEAR(shielded, 25.0 * 0.25, 1e-6);
}

TEST(DosimeterModel, PoissonCountingNoise) {
    test::BoxesWorld world;
    DosimeterConfig c = oneSource(4.0);
    DosimeterModel dose(c, makeStream(9, "dosimeter"));
    test::Stats st;
    for (int i = 0; i < 5000; ++i)
        st.add(dose.sample(i, {1, 0, 1}, world).rate);
    // counts ~ Poisson(4 · 100): mean 4 µSv/h, sigma sqrt(400) / 100 = 0.2 µSv/h.
    EXPECT_NEAR(st.mean(), 4.0, 0.02);
    EXPECT_NEAR(st.sigma(), 0.2, 0.015);
}

TEST(DosimeterModel, BackgroundOnlyWithoutSources) {
    test::BoxesWorld world;
    DosimeterConfig c;
    c.enabled = true;
    DosimeterModel dose(c, makeStream(9, "dosimeter"));
    EXPECT_NEAR(dose.trueRate({3, 3, 3}, world), c.background, 1e-12);
    c.background = 0;
    DosimeterModel silent(c, makeStream(9, "dosimeter"));
    EXPECT_EQ(silent.sample(1, {0, 0, 1}, world).rate, 0.0);
}

TEST(DosimeterModel, RejectsInvalidConfig) {
    DosimeterConfig c;
    c.transmission_per_surface = 0;
    EXPECT_NE(validate(c)->find("transmission_per_surface"), std::string::npos);
    c = DosimeterConfig{};
    c.sources.push_back({{0, 0, 0}, -1});
    EXPECT_NE(validate(c)->find("sources[0]"), std::string::npos);
}

}  // namespace
}  // namespace kestrel::sim
