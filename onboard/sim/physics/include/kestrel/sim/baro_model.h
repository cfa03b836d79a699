// Barometric altimeter like the Freescale MPX4115A on the MikroKopter flight controller (thesis
// Table 4.2, §6.1.1, Figure 6.1), reported as height above the take-off point.
//
// Noise model, in this order:
//   drift: a random walk (room pressure changes), std drift_sigma · sqrt(elapsed s)
//   ground effect: within ground_effect_height of the ground (feet clearance) the rotor wash
//     forms a cushion of higher pressure, read as lower altitude: a bias of
//     ground_effect_bias · (1 - clearance / ground_effect_height) · min(1, thrust / weight)
//     (none with the motors off)
//   white noise N(0, noise_sigma), then quantised to `resolution` (the ADC step)
// Rate 25 Hz. Not thread-safe.
#pragma once

#include <optional>
#include <random>
#include <string>

#include "kestrel/sensors/samples.h"
#include "kestrel/sim/vehicle_dynamics.h"

namespace kestrel::sim {

struct BaroConfig {
    double rate_hz = 25;                // Hz
    double noise_sigma = 0.08;          // m, white
    double resolution = 0.1;            // m, quantisation step
    double drift_sigma = 0.02;          // m / sqrt(s), random walk
    double ground_effect_height = 0.2;  // m of feet clearance where the ground effect starts
    double ground_effect_bias = -0.5;   // m, bias at zero clearance and hover thrust
};

std::optional<std::string> validate(const BaroConfig& c);

class BaroModel {
  public:
    // `reference_z`: the centre's z at take-off, the altimeter's zero.
    BaroModel(const BaroConfig& config, double reference_z, std::mt19937_64 rng);

    // clearance: feet above ground (none: no ground below); thrust_ratio: thrust / weight.
    sensors::BaroSample sample(double t, const VehicleState& s, std::optional<double> clearance,
                               double thrust_ratio);
    double drift() const { return drift_; }  // m, current random-walk offset

  private:
    BaroConfig config_;
    double reference_z_;
    std::mt19937_64 rng_;
    std::normal_distribution<double> normal_{0.0, 1.0};
    double drift_ = 0;
    std::optional<double> last_t_;
};

}  // namespace kestrel::sim
