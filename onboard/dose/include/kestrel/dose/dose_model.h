// The measurement model the source fit inverts (README.md): point sources, inverse-square law,
// a constant background, a transmission factor per mapped surface crossed, Poisson counts.
//
//   rate(x) = b + Σ_k A_k / max(|x − p_k|, min_distance)² · τ^n_k(x)      (µSv/h)
//   counts  ~ Poisson(rate · sensitivity · exposure)
//
// b background (µSv/h), A_k source k's unshielded dose rate at 1 m (µSv/h at 1 m), p_k its
// position (m, world), τ the transmission per surface (0, 1], n_k(x) the surfaces the mapped
// geometry puts between p_k and x (ShieldMap::crossings). Units: m, s, µSv/h. Pure functions.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace kestrel::dose {

// One dosimeter reading where the vehicle was when it was taken.
struct DoseObservation {
    Eigen::Vector3d position{0, 0, 0};  // m, world: the vehicle's estimated position
    double rate = 0;                    // µSv/h, as reported
    double exposure_s = 1;              // s, the reading's integration window
};

struct PointSource {
    Eigen::Vector3d position{0, 0, 0};  // m, world
    double activity = 0;                // µSv/h at 1 m, unshielded
};

struct DoseModelConstants {
    double min_distance = 0.1;  // m, the inverse square is capped inside this (a source's own size)
    double sensitivity = 100;   // counts per second per µSv/h: the dosimeter's calibration
};

// Expected rate (µSv/h) at `x` given the sources, the crossings per source (n[k]) and τ.
double expectedRate(const Eigen::Vector3d& x, double background, const std::vector<PointSource>& s,
                    const std::vector<int>& n, double transmission,
                    const DoseModelConstants& c = {});

// Counts the reading stands for: rate · sensitivity · exposure, rounded (the dosimeter reports
// counts / (sensitivity · exposure)).
double readingCounts(const DoseObservation& o, const DoseModelConstants& c = {});

}  // namespace kestrel::dose
