// Downward sonar like the Devantech SRF02 (thesis Table 4.2, §3.2.2.1, Figure 6.2).
//
// Geometry: a cone of full angle cone_angle around body -z from the vehicle centre (it tilts with
// the vehicle). It is sampled by World::cast rays (the axis plus rings of rays at half and full
// cone half-angle); the echo is the nearest hit among them (slant range), as an ultrasonic ping
// returns first from the nearest object anywhere in its beam.
// Range: nearest < min_range reads min_range (the echo overlaps the ping); nearest > max_range or
// no echo → NaN and the lock is lost. Lock hysteresis (Figure 6.2): once lost, the sonar reports
// NaN until the nearest echo is below relock_range, well under max_range.
// Noise: truth + N(0, range_sigma), then quantised to `resolution` (1 cm). Rate ≤ 10 Hz.
// Not thread-safe.
#pragma once

#include <optional>
#include <random>
#include <string>

#include "kestrel/sensors/samples.h"
#include "kestrel/sim/vehicle_dynamics.h"
#include "kestrel/sim/world.h"

namespace kestrel::sim {

struct SonarConfig {
    double rate_hz = 10;        // Hz (the SRF02 needs ~65 ms per ping)
    double min_range = 0.10;    // m
    double max_range = 6.0;     // m
    double relock_range = 4.5;  // m, after losing lock the echo must come below this to re-lock
    double cone_angle = 0.349;  // rad, full cone angle (20°)
    int rays_per_ring = 8;      // rays on each of the two rings around the axis
    double range_sigma = 0.01;  // m
    double resolution = 0.01;   // m
};

std::optional<std::string> validate(const SonarConfig& c);

class SonarModel {
  public:
    SonarModel(const SonarConfig& config, std::mt19937_64 rng);

    // Nearest echo in the cone without noise or lock logic (m); none beyond max_range.
    std::optional<double> nearestEcho(const VehicleState& s, const World& world) const;
    sensors::SonarSample sample(double t, const VehicleState& s, const World& world);
    bool locked() const { return locked_; }

  private:
    SonarConfig config_;
    std::mt19937_64 rng_;
    std::normal_distribution<double> normal_{0.0, 1.0};
    std::vector<Eigen::Vector3d> rays_body_;  // unit, body frame
    bool locked_ = true;
};

}  // namespace kestrel::sim
