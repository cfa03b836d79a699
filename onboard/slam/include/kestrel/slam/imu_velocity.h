// The accelerometer's horizontal velocity change between two LiDAR sweeps: the sensor-only
// motion input of ScanInput::imu_delta_v (slam.h), which the kestrel engine propagates its
// velocity with, so that along a direction the scans do not constrain (a corridor's axis) the
// prediction follows the vehicle's actual acceleration instead of assuming hover or repeating a
// stale velocity.
//
//   ImuVelocityIntegrator imu;
//   on every orientation-sensor sample:  imu.add(sample);
//   on every sweep at time t:            input.imu_delta_v = imu.take(t);
//
// Per sample, the specific force f (body frame, m/s²) is rotated into the heading input's frame
// with the sample's own attitude, R = Rz(yaw)·Ry(pitch)·Rx(roll) (projection.h): a = R·f. Gravity
// is vertical, so the horizontal acceleration is a's x-y part exactly (no gravity constant is
// needed); an attitude error ε leaks about g·ε into it (0.2° → 0.034 m/s²). Each sample's
// acceleration holds from its time until the next sample's (zero-order hold), and is cut at the
// sweep times given to take().
//
// Frame: world x-y as the orientation sensor sees it — the world frame of samples.h rotated by
// the heading input's error (its drift). The engine rotates the increment into its own frame by
// its estimate of that error (kestrel_slam.h, step 3).
// Units: seconds, m/s², m/s. Not thread-safe: one owner feeds and takes (the daemon's control
// thread, a tool's replay loop). Pure: no clock, no I/O.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "kestrel/sensors/samples.h"

namespace kestrel::slam {

// Horizontal specific force of one sample in the heading input's frame (m/s²), as above.
Eigen::Vector2d horizontalAcceleration(const sensors::ImuSample& sample);

class ImuVelocityIntegrator {
  public:
    // s; two samples further apart than this leave a gap: the increment across it is unknown.
    explicit ImuVelocityIntegrator(double max_gap_s = 0.1) : max_gap_s_(max_gap_s) {}

    // Samples in time order (one older than the last is ignored). Non-finite values are the
    // caller's to reject (the daemon's ImuValidator); here they would poison the sum, so a sample
    // with a non-finite attitude or force counts as a gap.
    void add(const sensors::ImuSample& sample);
    // The velocity change (m/s) from the previous take() to `t`, and restarts the sum at `t`.
    // nullopt for the first call, after reset(), and when the samples did not cover the whole
    // interval without a gap (then the engine predicts without it).
    std::optional<Eigen::Vector2d> take(double t);
    void reset();

  private:
    double max_gap_s_;
    bool have_sample_ = false;
    Eigen::Vector2d last_a_ = Eigen::Vector2d::Zero();  // the held acceleration
    double last_sample_t_ = 0;                          // s, the held sample's time
    double cursor_ = 0;                                 // s, integrated up to here
    bool have_take_ = false;                            // an interval start exists
    bool covered_ = false;  // the interval since the last take() has no gap so far
    Eigen::Vector2d sum_ = Eigen::Vector2d::Zero();  // m/s, since the last take()
};

}  // namespace kestrel::slam
