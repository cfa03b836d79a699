// Wind acting on the vehicle: a constant mean vector plus gusts.
//
// Gust model: each axis is an independent Ornstein–Uhlenbeck process (first-order Gauss–Markov,
// the simplest Dryden-like turbulence) with stationary standard deviation gust_sigma[axis] and
// correlation time gust_time_constant, discretised exactly, so its statistics do not depend on
// the step. Seeded by its own stream. Units: m/s, s, world frame.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <random>
#include <string>

namespace kestrel::sim {

struct WindConfig {
    Eigen::Vector3d mean{0, 0, 0};        // m/s, constant wind (indoors: usually zero)
    Eigen::Vector3d gust_sigma{0, 0, 0};  // m/s, stationary std of the gusts per axis
    double gust_time_constant = 2.0;      // s, correlation time of the gusts
};

std::optional<std::string> validate(const WindConfig& c);

class Wind {
  public:
    Wind(const WindConfig& config, std::mt19937_64 rng);

    void advance(double dt);
    Eigen::Vector3d velocity() const { return config_.mean + gust_; }  // m/s, world

  private:
    WindConfig config_;
    std::mt19937_64 rng_;
    std::normal_distribution<double> normal_{0.0, 1.0};
    Eigen::Vector3d gust_{0, 0, 0};
};

}  // namespace kestrel::sim
