// The source fit on readings drawn from its own model (dose_model.h) along a lawnmower survey:
// Poisson counts at 100 counts/s per µSv/h, 1 s windows, background 0.1 µSv/h, seeded.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cstdio>
#include <limits>
#include <random>

#include "kestrel/dose/source_fit.h"

namespace kestrel::dose {
namespace {

using Eigen::Vector3d;

// Lanes along x from 0 to 20 m, 2.5 m apart across y −5 … 5, one reading per 0.5 m, at two
// heights (one height alone leaves a source's mirror image in that plane as good a fit).
std::vector<Vector3d> survey() {
    std::vector<Vector3d> path;
    for (double z : {1.5, 3.0})
        for (int lane = 0; lane <= 4; ++lane) {
            const double y = -5 + 2.5 * lane;
            for (int i = 0; i <= 40; ++i)
                path.emplace_back(lane % 2 ? 20 - 0.5 * i : 0.5 * i, y, z);
        }
    return path;
}

// `scatter`: each reading's rate is also off by a factor with mean 1 and this coefficient of
// variation (gamma-distributed: what a model error does, e.g. a shield mapped wrong), on top of
// the counting noise.
std::vector<DoseObservation> readings(const std::vector<PointSource>& sources, const ShieldMap& map,
                                      double transmission, std::uint64_t seed, double scatter = 0) {
    std::mt19937_64 rng(seed);
    std::vector<DoseObservation> out;
    for (const Vector3d& x : survey()) {
        std::vector<int> n;
        for (const auto& s : sources)
            n.push_back(map.crossings(s.position, x));
        double rate = expectedRate(x, 0.1, sources, n, transmission);
        if (scatter > 0) {
            std::gamma_distribution<double> factor(1 / (scatter * scatter), scatter * scatter);
            rate *= factor(rng);
        }
        std::poisson_distribution<long long> counts(rate * 100);
        out.push_back({x, static_cast<double>(counts(rng)) / 100, 1.0});
    }
    return out;
}

// The squared Mahalanobis distance of the truth from the estimate.
double mahalanobis2(const SourceEstimate& e, const Vector3d& truth) {
    const Vector3d d = truth - e.source.position;
    return d.dot(e.position_cov.inverse() * d);
}

TEST(SourceFit, OneSourceIsLocatedWithAnEllipsoidThatHoldsIt) {
    const ShieldMap empty;
    const PointSource truth{{6.3, 1.2, 0.7}, 300};
    std::string error;
    const auto fit = fitSources(readings({truth}, empty, 1, 1), empty, {}, &error);
    ASSERT_TRUE(fit) << error;
    ASSERT_EQ(fit->sources.size(), 1u);
    const SourceEstimate& e = fit->sources[0];
    EXPECT_LT((e.source.position - truth.position).norm(), 0.2);
    EXPECT_NEAR(e.source.activity, 300, 30);
    EXPECT_NEAR(fit->background, 0.1, 0.03);
    EXPECT_LT(mahalanobis2(e, truth.position), 7.81) << "outside the 95 % ellipsoid";
    EXPECT_GT(e.semi_axes_1sigma[0], 0);
    EXPECT_LE(e.activity_95_low, 300);
    EXPECT_GE(e.activity_95_high, 300);
    EXPECT_NEAR(fit->deviance_per_dof, 1.0, 0.3);
    EXPECT_NEAR(fit->dispersion, 1.0, 0.3);
    EXPECT_FALSE(fit->covariance_error);
}

// Readings that scatter more than counting does (a model error, 10 % per reading): the Poisson
// likelihood rewards ghost sources and its σ leave the truth outside the 95 % regions. With the
// relative error κ off, QBIC keeps one source and the σ widen by √ĉ, so the truth is inside more
// often — though still far less often than 95 %: this scatter grows with the rate, not with its
// square root as ĉ assumes, and the robust loss gives the readings near the source, where it is
// largest, the least weight (1 of 5 here). With κ estimated (the default) each reading's
// variance is λ + (κλ)²: κ comes out at 0.085–0.15 and the regions hold the truth in 5 of 5.
TEST(SourceFit, ReadingsThatScatterMoreThanCountingAreNotTakenForSources) {
    const ShieldMap empty;
    const PointSource truth{{6.3, 1.2, 0.7}, 300};
    SourceFitConfig poisson_only, dispersion_only;
    poisson_only.scale_by_dispersion = false;
    poisson_only.relative_error = 0;
    dispersion_only.relative_error = 0;
    int held = 0, held_dispersion = 0, held_poisson = 0, bic_would_add = 0;
    const auto inside = [&](const SourceEstimate& s) {
        return mahalanobis2(s, truth.position) < 7.81 && s.activity_95_low <= 300 &&
               s.activity_95_high >= 300;
    };
    for (std::uint64_t seed = 11; seed <= 15; ++seed) {
        const auto data = readings({truth}, empty, 1, seed, 0.1);
        std::string error;
        const auto fit = fitSources(data, empty, {}, &error);
        const auto quasi = fitSources(data, empty, dispersion_only, &error);
        const auto raw = fitSources(data, empty, poisson_only, &error);
        ASSERT_TRUE(fit && quasi && raw) << error;
        ASSERT_EQ(fit->sources.size(), 1u) << seed;
        ASSERT_EQ(quasi->sources.size(), 1u) << seed;
        // Within a factor of 2 of the 10 % drawn: a few readings near the source carry κ.
        EXPECT_GT(fit->relative_error, 0.05) << seed;
        EXPECT_LT(fit->relative_error, 0.2) << seed;
        EXPECT_EQ(quasi->relative_error, 0.0);
        const SourceEstimate& q = quasi->sources[0];
        const SourceEstimate& p = raw->sources[0];
        EXPECT_GT(quasi->dispersion, 2) << seed;
        EXPECT_NEAR(q.activity_sigma, p.activity_sigma * std::sqrt(quasi->dispersion),
                    1e-9 * q.activity_sigma)
            << seed;
        EXPECT_NEAR(q.semi_axes_95[0], p.semi_axes_95[0] * std::sqrt(quasi->dispersion),
                    1e-9 * q.semi_axes_95[0])
            << seed;
        std::size_t by_bic = 0;
        for (std::size_t i = 1; i < quasi->candidates.size(); ++i)
            if (quasi->candidates[i].bic < quasi->candidates[by_bic].bic) by_bic = i;
        bic_would_add += quasi->candidates[by_bic].sources > 1;
        held += inside(fit->sources[0]);
        held_dispersion += inside(q);
        held_poisson += inside(p);
        std::printf(
            "[dose] seed %d: kappa %.3f, truth inside the 95 %% regions: kappa %d, "
            "dispersion %d, poisson %d\n",
            static_cast<int>(seed), fit->relative_error, inside(fit->sources[0]), inside(q),
            inside(p));
    }
    EXPECT_GE(bic_would_add, 3) << "of 5: the Poisson BIC takes the scatter for sources";
    EXPECT_GT(held_dispersion, held_poisson) << "the truth inside the 95 % regions, of 5";
    EXPECT_GE(held, 4) << "the truth inside the 95 % regions with kappa, of 5";
}

// A faint source (0.5 µSv/h at 1 m, 1.5 m beside the survey's edge: 3.6 σ where it is found) is
// told from none at one place (1.96 σ) but not over the whole volume searched, where chance
// alone would give a 3.6 σ bump somewhere (the look-elsewhere threshold here: ≈ 4.1 σ). It is not
// reported as a source; it is listed as faint, where it is.
TEST(SourceFit, AFaintSourceIsListedApartNotReported) {
    const ShieldMap empty;
    const PointSource truth{{10.2, 6.5, 0.5}, 0.5};
    const auto data = readings({truth}, empty, 1, 1);
    SourceFitConfig one_place;
    one_place.detection_cell_m3 = std::numeric_limits<double>::infinity();
    std::string error;
    const auto fit = fitSources(data, empty, {}, &error);
    const auto local = fitSources(data, empty, one_place, &error);
    ASSERT_TRUE(fit && local) << error;
    EXPECT_NEAR(local->detection_sigmas, 1.96, 0.01);
    ASSERT_EQ(local->sources.size(), 1u);
    EXPECT_TRUE(local->faint_sources.empty());
    EXPECT_GT(fit->detection_sigmas, 4.0);
    EXPECT_TRUE(fit->sources.empty());
    ASSERT_EQ(fit->faint_sources.size(), 1u);
    const SourceEstimate& f = fit->faint_sources[0];
    EXPECT_LT((f.source.position - truth.position).norm(), 1.0);
    const double z = f.source.activity / f.activity_sigma;
    EXPECT_GE(z, 1.96);
    EXPECT_LT(z, fit->detection_sigmas);
}

TEST(SourceFit, TwoSourcesAreBothFoundAndBicPrefersTwo) {
    const ShieldMap empty;
    const std::vector<PointSource> truth{{{4, 2, 0.5}, 300}, {{15, -3, 1}, 120}};
    std::string error;
    const auto fit = fitSources(readings(truth, empty, 1, 2), empty, {}, &error);
    ASSERT_TRUE(fit) << error;
    ASSERT_EQ(fit->sources.size(), 2u);
    EXPECT_EQ(fit->candidates[static_cast<std::size_t>(fit->chosen)].sources, 2);
    ASSERT_GE(fit->candidates.size(), 3u) << "models 0, 1, 2 and more were tried";
    EXPECT_LT(fit->candidates[2].bic, fit->candidates[1].bic);
    for (std::size_t k = 0; k < 2; ++k) {  // strongest first
        EXPECT_LT((fit->sources[k].source.position - truth[k].position).norm(), 0.3) << k;
        EXPECT_NEAR(fit->sources[k].source.activity, truth[k].activity, 0.1 * truth[k].activity);
    }
}

TEST(SourceFit, BackgroundAloneGivesNoSource) {
    const ShieldMap empty;
    std::string error;
    const auto fit = fitSources(readings({}, empty, 1, 3), empty, {}, &error);
    ASSERT_TRUE(fit) << error;
    EXPECT_EQ(fit->chosen, 0);
    EXPECT_TRUE(fit->sources.empty());
    EXPECT_NEAR(fit->background, 0.1, 0.005);
    EXPECT_GT(fit->background_sigma, 0);
    EXPECT_TRUE(std::isnan(fit->transmission));
}

TEST(SourceFit, AShieldInTheMapIsAccountedForAndItsTransmissionFitted) {
    // A block (both faces mapped, 2 m high) between the source and half the survey.
    ShieldMap map;
    for (double y = -1; y <= 5; y += 0.02)
        for (double x : {10.05, 10.65})
            for (double z = 1.9; z <= 2.0; z += 0.05)
                map.insert({x, y, z});
    const PointSource truth{{12, 2, 1}, 300};
    std::string error;
    const auto data = readings({truth}, map, 0.5, 4);
    const auto fit = fitSources(data, map, {}, &error);
    ASSERT_TRUE(fit) << error;
    ASSERT_EQ(fit->sources.size(), 1u);
    EXPECT_GT(fit->sources[0].shielded_readings, 20);
    EXPECT_TRUE(fit->transmission_fitted);
    EXPECT_NEAR(fit->transmission, 0.5, 0.05);
    EXPECT_LT((fit->sources[0].source.position - truth.position).norm(), 0.2);
    EXPECT_NEAR(fit->sources[0].source.activity, 300, 30);

    // The same readings with the shield left out of the model fit worse.
    const auto blind = fitSources(data, ShieldMap{}, {}, &error);
    ASSERT_TRUE(blind) << error;
    EXPECT_GT(blind->candidates[1].deviance, fit->candidates[1].deviance + 100);
}

TEST(SourceFit, NoReadingIsAnError) {
    std::string error;
    EXPECT_FALSE(fitSources({}, ShieldMap{}, {}, &error));
    EXPECT_NE(error.find("no dose reading"), std::string::npos);
}

}  // namespace
}  // namespace kestrel::dose
