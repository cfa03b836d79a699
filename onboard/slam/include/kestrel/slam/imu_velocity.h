// The accelerometer's horizontal velocity integral: the sensor-only motion input of
// ScanInput::imu_velocity (slam.h), with which the kestrel engine propagates its velocity, so that
// along a direction the scans do not constrain (a corridor's axis) the prediction follows the
// vehicle's actual acceleration instead of assuming hover or repeating a stale velocity.
//
//   ImuVelocityIntegrator imu;
//   on every orientation-sensor sample:  imu.add(sample);
//   on every sweep at time t:            input.imu_velocity = imu.at(t);
//
// The engine differences the integrals of two consecutive scans it processes (same epoch): the
// velocity change between them. A running integral rather than per-scan increments, so that a
// scan dropped between the integrator and the engine (the daemon's newest-wins queue) loses
// nothing.
//
// Per sample, the specific force f (body frame, m/s²) is rotated into the heading input's frame
// with the sample's own attitude, R = Rz(yaw)·Ry(pitch)·Rx(roll) (projection.h): a = R·f. Gravity
// is vertical, so the horizontal acceleration is a's x-y part exactly (no gravity constant is
// needed); an attitude error ε leaks about g·ε into it (0.2° → 0.034 m/s²). Each sample's
// acceleration holds from its time until the next sample's (zero-order hold); at() integrates the
// held one up to its t.
//
// Frame: world x-y as the orientation sensor sees it — the world frame of samples.h rotated by
// the heading input's error (its drift). The engine rotates the velocity change into its own frame
// by its estimate of that error (kestrel_slam.h, step 3).
// Units: seconds, m/s², m/s. Not thread-safe: one owner feeds and reads (the daemon's control
// thread, a tool's replay loop). Pure: no clock, no I/O.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>

#include "kestrel/sensors/samples.h"

namespace kestrel::slam {

// The integral of the horizontal acceleration since the start of its epoch (m/s). Integrals of
// different epochs are unrelated (a gap in the samples lies between them).
struct ImuVelocity {
    Eigen::Vector2d integral = Eigen::Vector2d::Zero();
    // rad: the integral of the heading rate (gyro body rates → Euler yaw rate,
    // ψ̇ = (gy·sin φ + gz·cos φ) / cos θ), same hold and epoch.
    double yaw_integral = 0;
    // s: the integral of (cos ψ, sin ψ), ψ the heading input, same hold and epoch. A constant
    // body-frame bias b of the horizontal specific force adds Rz(ψ)·b to every sample's
    // acceleration, so it adds [[c, −s], [s, c]]·b to `integral` (c, s this integral's
    // components): how the engine subtracts its estimate of the accelerometer's bias.
    Eigen::Vector2d heading_integral = Eigen::Vector2d::Zero();
    std::uint64_t epoch = 0;
};

// Horizontal specific force of one sample in the heading input's frame (m/s²), as above.
Eigen::Vector2d horizontalAcceleration(const sensors::ImuSample& sample);
// The sample's heading rate (rad/s) from its body rates and attitude, as above.
double headingRate(const sensors::ImuSample& sample);

class ImuVelocityIntegrator {
  public:
    // s; two samples further apart than this leave a gap: a new epoch starts at the later one.
    explicit ImuVelocityIntegrator(double max_gap_s = 0.1) : max_gap_s_(max_gap_s) {}

    // Samples in time order (one older than the last is ignored). Implausible samples are the
    // caller's to reject (the daemon's ImuValidator); a non-finite one would poison the integral,
    // so it counts as a gap.
    void add(const sensors::ImuSample& sample);
    // The integral up to `t` (integrating the held sample from the last time reached; a `t` before
    // that returns the integral reached so far). nullopt before the first sample and when the
    // last sample is more than max_gap_s before `t`.
    std::optional<ImuVelocity> at(double t);
    void reset();

  private:
    double max_gap_s_;
    bool have_sample_ = false;
    Eigen::Vector2d last_a_ = Eigen::Vector2d::Zero();         // the held acceleration
    double last_yaw_rate_ = 0;                                 // rad/s, the held heading rate
    Eigen::Vector2d last_heading_ = Eigen::Vector2d::UnitX();  // the held (cos ψ, sin ψ)
    double last_sample_t_ = 0;                                 // s, the held sample's time
    double cursor_ = 0;                                        // s, integrated up to here
    ImuVelocity value_;
};

}  // namespace kestrel::slam
