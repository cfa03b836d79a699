// Dosimeter for the radiation requirement the seed's vehicle could not meet (thesis §3.2.2.4).
//
// Dose rate at the vehicle centre = background + Σ sources rate_at_1m / max(d, min_distance)²,
// each source's term multiplied by `transmission_per_surface` for every surface of the World
// crossed on the straight line between source and vehicle (World::surfaceCrossings: a solid
// wall counts twice, a thin sheet once — a simple build-up-free model of
// shielding, documented rather than physical). Noise: Poisson counting statistics over the
// integration window: counts ~ Poisson(rate · counts_per_usvh · window), reported as
// counts / (counts_per_usvh · window). Rate 1 Hz. Units: µSv/h, m, s. Not thread-safe.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "kestrel/sensors/samples.h"
#include "kestrel/sim/world.h"

namespace kestrel::sim {

struct DosePointSource {
    Eigen::Vector3d position{0, 0, 0};  // m, world
    double rate_at_1m = 0;              // µSv/h at 1 m, unshielded
};

struct DosimeterConfig {
    bool enabled = false;  // on when the scenario has sources
    std::vector<DosePointSource> sources;
    double rate_hz = 1;                     // Hz
    double background = 0.1;                // µSv/h
    double min_distance = 0.1;              // m, inverse square is capped inside this
    double transmission_per_surface = 0.5;  // factor per surface crossed, in (0, 1]
    double counts_per_usvh = 100;           // counts per second per µSv/h (sensitivity)
    int max_surfaces = 32;                  // crossings counted at most (deeper: same factor)
};

std::optional<std::string> validate(const DosimeterConfig& c);

class DosimeterModel {
  public:
    DosimeterModel(const DosimeterConfig& config, std::mt19937_64 rng);

    // Noise-free dose rate at `position` (µSv/h).
    double trueRate(const Eigen::Vector3d& position, const World& world) const;
    sensors::DoseSample sample(double t, const Eigen::Vector3d& position, const World& world);

  private:
    DosimeterConfig config_;
    std::mt19937_64 rng_;
};

}  // namespace kestrel::sim
