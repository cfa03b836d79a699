// Simulated 2D scanning LiDAR like the Hokuyo UTM-30LX.
//
// Geometry: the scan plane is the body x-y plane. Beam i leaves the sensor (vehicle position +
// body_to_world * mount_offset) along body direction (cos b, sin b, 0) with bearing
// b = first_bearing + i * bearing_step (0 = body +x, positive anticlockwise seen from above),
// turned into the world by the vehicle's attitude (attitude.h: Z-Y-X). So the plane tilts with
// roll and pitch. The sweep is taken at one instant (no motion distortion within a sweep).
//
// Defaults: 1080 beams at 0.25° from -135° to +134.75° (the real sensor's 1081st beam at +135° is
// dropped so that beam 540 points straight ahead), 40 Hz, 0.1-30 m.
//
// Returns and noise, per beam, in this order:
//   1. no surface within max_range -> NaN;
//   2. incidence angle (between the ray and the surface normal) > max_incidence -> NaN (the
//      grazing beam's echo is too weak / smeared);
//   3. true range < min_range -> NaN;
//   4. with noise on: range += N(0, sigma), sigma = sigma_fixed + sigma_proportional * range
//      (1 cm + 0.1 %: the UTM-30LX's ±30 mm accuracy treated as ~3 sigma); then, with probability
//      dropout_probability, the return is lost (NaN). With noise off, neither happens.
// Noise draws come from the caller's generator, so a seeded generator gives identical scans.
// Thread-safety: scan() is const; give each thread its own generator.
#pragma once

#include <Eigen/Core>
#include <numbers>
#include <random>
#include <string>

#include "kestrel/sensors/samples.h"
#include "kestrel/sim/world.h"

namespace kestrel::sim {

struct LidarConfig {
    int beams = 1080;
    double first_bearing = -135.0 * std::numbers::pi / 180.0;  // rad
    double bearing_step = 0.25 * std::numbers::pi / 180.0;     // rad
    double rate_hz = 40;                                       // sweeps per second
    double min_range = 0.1;                                    // m
    double max_range = 30.0;                                   // m
    double sigma_fixed = 0.01;                                 // m
    double sigma_proportional = 0.001;                         // m per m of range
    double max_incidence = 85.0 * std::numbers::pi / 180.0;    // rad
    double dropout_probability = 0.001;                        // per beam, noise on only
    bool noise = true;
    Eigen::Vector3d mount_offset = Eigen::Vector3d::Zero();  // m, body frame
};

// Empty if `config` is usable, else what is wrong with it (e.g. "lidar.min_range (0.5 m) must be
// below lidar.max_range (0.2 m)"). scan() does not check; callers validate once at start-up.
std::string validate(const LidarConfig& config);

class LidarModel {
  public:
    explicit LidarModel(LidarConfig config = {}) : config_(std::move(config)) {}
    const LidarConfig& config() const { return config_; }

    // One sweep at time t (s) from a vehicle at `position` (m, world) with attitude
    // `body_to_world` (attitude.h). `rng` is used only when config().noise is true.
    sensors::LidarScan scan(const World& world, const Eigen::Vector3d& position,
                            const Eigen::Matrix3d& body_to_world, double t,
                            std::mt19937_64& rng) const;

  private:
    LidarConfig config_;
};

}  // namespace kestrel::sim
