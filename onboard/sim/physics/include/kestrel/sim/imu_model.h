// Orientation sensor like the XSens MTi (thesis Table 4.2): attitude, specific force and body
// rates at 100 Hz.
//
// Noise model (all white Gaussian, independent per axis, own random stream):
//   roll, pitch, yaw: truth + N(0, attitude_sigma); yaw additionally drifts linearly at
//   heading_drift_deg_per_min from t = 0 (the seed's "few degrees per minute", §7; 0 = none)
//   ax, ay, az: specific force R^T (a - g) in the body frame + N(0, accel_sigma); hover: az ≈ +g
//   gx, gy, gz: body rates + N(0, gyro_sigma)
// Not thread-safe.
#pragma once

#include <optional>
#include <random>
#include <string>

#include "kestrel/sensors/samples.h"
#include "kestrel/sim/vehicle_dynamics.h"

namespace kestrel::sim {

struct ImuConfig {
    double rate_hz = 100;                    // Hz
    double attitude_sigma = 0.0035;          // rad (0.2°), per angle
    double heading_drift_deg_per_min = 3.0;  // deg/min, signed; 0 = no drift
    double accel_sigma = 0.05;               // m/s²
    double gyro_sigma = 0.005;               // rad/s
};

std::optional<std::string> validate(const ImuConfig& c);

class ImuModel {
  public:
    ImuModel(const ImuConfig& config, double gravity, std::mt19937_64 rng);
    sensors::ImuSample sample(double t, const VehicleState& s);
    const ImuConfig& config() const { return config_; }

  private:
    ImuConfig config_;
    double gravity_;
    std::mt19937_64 rng_;
    std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace kestrel::sim
