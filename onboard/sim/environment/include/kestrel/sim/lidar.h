// Simulated 2D scanning LiDAR like the Hokuyo UTM-30LX.
//
// Geometry: the scan plane is the body x-y plane. Beam i leaves the sensor (vehicle position +
// body_to_world * mount_offset) along body direction (cos b, sin b, 0) with bearing
// b = first_bearing + i * bearing_step (0 = body +x, positive anticlockwise seen from above),
// turned into the world by the vehicle's attitude (kestrel/sensors/frames.h: Z-Y-X). So the plane tilts with
// roll and pitch. The sweep is taken at one instant (no motion distortion within a sweep).
//
// Defaults: 1080 beams at 0.25° from -135° to +134.75° (the real sensor's 1081st beam at +135° is
// dropped so that beam 540 points straight ahead), 40 Hz, 0.1-30 m.
//
// Returns and noise, per beam, in this order:
//   1. no surface within max_range -> NaN;
//   2. mixed pixel (beam_divergence > 0, noise on): where the beam's footprint (beam_divergence
//      wide, in the scan plane; 5 rays across it) straddles a depth discontinuity — hits more
//      than mixed_pixel_min_separation off the nearest hit's tangent plane — the echo merges both
//      surfaces: with probability mixed_pixel_dropout_probability it is lost (NaN), else the range
//      is the footprint-weighted mean of the near and far surface (a point floating between
//      them). A footprint partly on nothing returns the near surface with less power (5.). Only
//      beams whose neighbour's axis meets another surface (or none) are examined, so a steep but
//      continuous slant is no edge.
//   3. incidence angle (between the ray and the surface normal) > max_incidence -> NaN (the
//      grazing beam's echo is too weak / smeared); above glancing_onset (< max_incidence) the
//      return is lost with a probability rising linearly from 0 to 1 at max_incidence;
//   4. true range < min_range -> NaN;
//   5. received power (detection_range > 0, noise on): a Lambertian echo's power relative to the
//      datasheet's reference target, m = (rho cos(incidence) / r^2) / (reference_reflectivity /
//      detection_range^2), rho the surface's reflectivity (RayHit) or default_reflectivity;
//      m < 1 -> lost with probability 1 - m^detection_falloff (dark, far or glancing surfaces);
//   6. with noise on: range += N(0, sigma), sigma = sigma_fixed + sigma_proportional * range
//      + (range <= band_range ? sigma_near : sigma_far); then, with probability
//      dropout_probability, the return is lost (NaN). With noise off, none of 2, 5, 6 happens.
//   Time stamp (noise on, stamp_jitter_sigma > 0): t - |N(0, stamp_jitter_sigma)|, the host's
//   stamp lagging the true sweep time by an unknown amount, never later than t.
// The defaults are the simple model (no mixed pixels, hard incidence cut-off, no power budget,
// no jitter); honest() switches on the datasheet models (onboard/sim/physics/README.md).
// Noise draws come from the caller's generator, so a seeded generator gives identical scans; the
// simple model draws exactly two numbers (gauss, uniform) per returned beam.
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
    // Honest model (0 / off by default; honest() sets the README's values):
    double sigma_near = 0;                                    // m, range noise up to band_range
    double sigma_far = 0;                                     // m, range noise beyond band_range
    double band_range = 10.0;                                 // m
    double glancing_onset = 85.0 * std::numbers::pi / 180.0;  // rad, <= max_incidence
    double detection_range = 0;           // m, reference target seen at m = 1; 0 = no power budget
    double reference_reflectivity = 0.9;  // of the reference target (white Kent sheet)
    double default_reflectivity = 0.5;    // surfaces the scenario does not describe
    double detection_falloff = 2;         // exponent of m below 1
    double beam_divergence = 0;           // rad, full footprint width; 0 = no mixed pixels
    double mixed_pixel_min_separation = 0.1;     // m
    double mixed_pixel_dropout_probability = 0;  // of a mixed pixel
    double stamp_jitter_sigma = 0;               // s
};

// `base` with the honest error models switched on (values and sources:
// onboard/sim/physics/README.md, "Honest sensors"); geometry, rate and `noise` stay.
LidarConfig honest(LidarConfig base);

// Empty if `config` is usable, else what is wrong with it (e.g. "lidar.min_range (0.5 m) must be
// below lidar.max_range (0.2 m)"). scan() does not check; callers validate once at start-up.
std::string validate(const LidarConfig& config);

class LidarModel {
  public:
    explicit LidarModel(LidarConfig config = {}) : config_(std::move(config)) {}
    const LidarConfig& config() const { return config_; }

    // One sweep at time t (s) from a vehicle at `position` (m, world) with attitude
    // `body_to_world` (frames::bodyToWorld). `rng` is used only when config().noise is true.
    sensors::LidarScan scan(const World& world, const Eigen::Vector3d& position,
                            const Eigen::Matrix3d& body_to_world, double t,
                            std::mt19937_64& rng) const;

  private:
    LidarConfig config_;
};

}  // namespace kestrel::sim
