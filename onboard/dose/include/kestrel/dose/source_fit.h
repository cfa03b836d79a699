// fitSources: point radiation sources located from dose readings and the vehicle's positions —
// a maximum-likelihood fit of dose_model.h (Poisson counts) with its uncertainty, for 0, 1, …,
// max_sources sources, the number chosen by QBIC (step 4) and significance (step 6). README.md
// states the model and its assumptions.
//
// Steps (source_fit.cpp):
//   1. the search volume: the map's solid cells (or the positions, when nothing is mapped),
//      grown by `margin_m` in plan, z from the floor to `margin_above_m` above the highest
//      reading or return (a planar LiDAR maps nothing higher);
//   2. K = 0: the background alone (closed form);
//   3. K = 1 … max_sources: a grid over the volume (`grid_m`, shielding left out, nothing within
//      `standoff_m` of a reading) scores a new
//      source added to the K−1 fitted ones (its activity by Newton's method on the Poisson
//      likelihood); the `starts` best grid points at least `start_separation_m` apart each start
//      a joint fit of all K positions and activities, the background and τ (Ceres, bounded,
//      iteratively reweighted least squares, whose fixed point is the Poisson MLE; the crossings
//      recounted at every outer iteration); the best start is model K;
//   4. the model with the lowest QBIC = objective / ĉ + p·ln N wins (p = 1 + 4K, +1 when τ is
//      fitted; the objective is the Poisson deviance, or with robust_scale > 0 its Cauchy-robust
//      Pearson form, ≈ the deviance where the model explains the readings; ĉ ≥ 1 the
//      dispersion of the most complex model fitted); the search stops early once BIC (ĉ = 1)
//      rose twice in a row;
//   5. the winner's covariance (Ceres, the inverse Fisher information), times ĉ when the
//      readings scatter more than counting does (quasi-Poisson): each source's position
//      ellipsoid (1σ, 95 %) and activity interval;
//   6. a winner whose weakest source has activity < z σ (not told from none at 95 %
//      family-wise over the search volume, z from detection_cell_m3: the look-elsewhere
//      effect) gives way to the best model with fewer sources (steps 5-6 again); such a source
//      still above 1.96 σ is listed as faint.
// Each reading's variance is λ + (κλ)², κ the relative model error (relative_error): estimated
// after step 3 from the most complex model's inliers, every model then refitted with it from
// its optimum before step 4 (README.md, step 6 there).
// Units: m, s, µSv/h; τ a factor. Pure: no I/O; one call at a time per thread (Ceres is
// thread-safe, the map is only read).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "kestrel/dose/dose_model.h"
#include "kestrel/dose/shield_map.h"

namespace kestrel::dose {

struct SourceFitConfig {
    DoseModelConstants model;
    int max_sources = 3;
    double grid_m = 0.5;              // m, grid spacing of the start search
    int starts = 6;                   // grid points each model K starts a joint fit from
    double start_separation_m = 1.5;  // m, between two starts
    double margin_m = 1.0;            // m, the volume beyond the mapped geometry
    double margin_above_m = 2.0;      // m, the volume's top above the highest reading or return
    double transmission = 0.5;        // τ's start (or fixed value), per surface
    bool fit_transmission = true;     // fit τ when some reading is shielded by the map
    double min_transmission = 0.01;   // τ's lower bound
    int outer_iterations = 12;        // reweighting / recounting iterations per joint fit
    // σ; each reading's Pearson residual (k − λ)/√λ goes through Cauchy's loss at this scale, so
    // that readings the model cannot explain (a shield the map got wrong) do not drag the fit;
    // 0: the plain Poisson likelihood.
    double robust_scale = 3.0;
    // m; no source within this of a reading's position: the vehicle flew there, so it is free
    // space, and a source sits in matter (a grid point there starts no fit, a fit that ends
    // there is refused). Without it a faint "source" beside the path explains a few readings
    // the shield map gets wrong (a shield's smeared corner).
    double standoff_m = 0.5;
    // Every variance is scaled by the dispersion ĉ (SourceFit::dispersion, at least 1): the
    // quasi-Poisson uncertainty, for readings that scatter more than counting does (a model
    // error: a shield mapped wrong, the pose error). Off: the Poisson information alone.
    bool scale_by_dispersion = true;
    // κ, the relative model error: each reading's variance is λ + (κλ)² (counting plus an error
    // that grows with the rate, as a shield or a pose slightly wrong makes it: the readings near
    // a source, the most informative, carry the most of it). NaN: estimated from the readings
    // (the method of moments on the most complex model's inliers, then every model fitted again
    // with it); 0: counting alone.
    double relative_error = NAN;
    // m³: the search volume's independent places for step 6's look-elsewhere threshold (a
    // dose field's detail is about a metre at the 1–3 m a survey keeps from a source; the
    // sellafield volume is ≈ 5·10³ of them: 4.4 σ). Infinite: one place, 1.96 σ.
    double detection_cell_m3 = 1.0;
};

struct SourceEstimate {
    PointSource source;
    Eigen::Matrix3d position_cov = Eigen::Matrix3d::Constant(NAN);  // m²
    double activity_sigma = NAN;                                    // µSv/h at 1 m
    // Position ellipsoid: semi-axes (m, descending) along the columns of `axes`.
    Eigen::Vector3d semi_axes_1sigma = Eigen::Vector3d::Constant(NAN);
    Eigen::Vector3d semi_axes_95 = Eigen::Vector3d::Constant(NAN);
    Eigen::Matrix3d axes = Eigen::Matrix3d::Constant(NAN);
    double activity_95_low = NAN, activity_95_high = NAN;  // µSv/h at 1 m, ±1.96σ, ≥ 0
    int shielded_readings = 0;  // readings the map puts at least one surface in front of
};

struct ModelCandidate {
    int sources = 0;
    int parameters = 0;
    double deviance = NAN;  // Poisson deviance, 2·(NLL − NLL of the saturated model)
    double bic = NAN;       // the fit's objective (robust_scale) + parameters·ln(readings)
    // The criterion: the objective / max(1, SourceFit::dispersion) + parameters·ln(readings).
    double qbic = NAN;
};

struct SourceFit {
    std::vector<SourceEstimate> sources;                  // the chosen model's, strongest first
    double background = NAN, background_sigma = NAN;      // µSv/h
    double transmission = NAN, transmission_sigma = NAN;  // per surface; sigma NaN when fixed
    bool transmission_fitted = false;
    std::vector<ModelCandidate> candidates;  // every model tried, K = 0, 1, …
    int chosen = 0;                          // index into candidates
    std::size_t readings = 0;
    double deviance_per_dof = NAN;  // ≈ 1 when the model explains the counting noise
    // ĉ: the most complex model's objective (the robust Pearson χ², so a few readings missed by
    // many σ count only ≈ ln of it) per degree of freedom; ≈ 1 when the readings scatter as
    // counting does. It divides every objective in the model choice (QBIC), and with
    // scale_by_dispersion every σ below is √max(1, ĉ) times the Poisson one.
    double dispersion = NAN;
    double relative_error = 0;       // κ the fit used (SourceFitConfig::relative_error)
    double detection_sigmas = 1.96;  // step 6's z: every source reported has A ≥ z σ
    // Sources of a model step 6 turned down that are told from none where they were found
    // (1.96 σ ≤ A < z σ), with their figures in that model: places to survey again, not sources.
    std::vector<SourceEstimate> faint_sources;
    int downweighted = 0;  // readings the chosen model misses by more than 2·robust_scale σ
    std::optional<std::string> covariance_error;  // the covariance could not be computed
};

// nullopt and *error when there is nothing to fit (no readings).
std::optional<SourceFit> fitSources(const std::vector<DoseObservation>& readings,
                                    const ShieldMap& map, const SourceFitConfig& config,
                                    std::string* error);

}  // namespace kestrel::dose
