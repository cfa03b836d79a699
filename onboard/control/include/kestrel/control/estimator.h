// Position and velocity estimator (thesis §5.3.4, §6.3): a Kalman filter at the IMU rate over a
// short state history, fusing world-frame acceleration with DELAYED position fixes.
//
// State (9): position p, velocity v (world, m, m/s) and an accelerometer bias b (world, m/s²).
// Predict, every IMU sample: a = R(roll, pitch, yaw + yaw_offset) · f_body − (0, 0, g) − b;
//   p += v dt + ½ a dt², v += a dt; process noise from accel_noise (white acceleration) and
//   bias_walk. yaw_offset aligns the IMU's drifting heading with the fixes' world heading.
// Delayed fix at t_fix (in the past): rewind to the history entry nearest t_fix, apply the
//   update there (R = the fix covariance, gated by a Mahalanobis test), and re-propagate the later
//   entries with their stored inputs and measurements — so the current estimate carries the fix
//   without phase lag (unlike the seed's low-pass filters, Figure 6.8). Timestamp quantisation:
//   at most half an IMU period.
// Height: addHeight() is a z measurement at the current time (the height estimator's output), kept
//   in the history so a later rewind replays it.
// Coasting: degenerate fixes (or none for fix_timeout) → INS only; `coasting` is reported and the
//   covariance grows.
// Time: the samples' t (s). Pure, not thread-safe.
#pragma once

#include <Eigen/Core>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "kestrel/control/position_fix.h"
#include "kestrel/sensors/samples.h"

namespace kestrel::control {

struct EstimatorConfig {
    double gravity = 9.81;      // m/s²
    double accel_noise = 0.05;  // m/s² /√Hz, white acceleration (IMU noise + attitude error)
    double bias_walk = 0.005;   // m/s² /√s, accelerometer bias random walk
    double history = 1.0;       // s of state history kept for delayed fixes
    double fix_timeout = 0.5;   // s without an accepted fix → coasting
    double gate_chi2 = 25.0;    // Mahalanobis² gate for fixes (0 = no gate)
    int gate_max_rejects = 5;   // after this many rejections in a row, accept (re-localised)
    double yaw_gain = 0.2;      // per fix, weight of the fix heading in the yaw offset
    double initial_position_sigma = 0.05;  // m
    double initial_velocity_sigma = 0.05;  // m/s
    double initial_bias_sigma = 0.1;       // m/s²
};

std::optional<std::string> validate(const EstimatorConfig& c);

struct Estimate {
    double t = 0;
    Eigen::Vector3d position{0, 0, 0};      // m, world
    Eigen::Vector3d velocity{0, 0, 0};      // m/s, world
    Eigen::Vector3d acceleration{0, 0, 0};  // m/s², world, bias-corrected (last IMU sample)
    Eigen::Vector3d accel_bias{0, 0, 0};    // m/s², world
    Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Identity();  // p, v
    double yaw = 0;          // rad, world heading (IMU yaw + offset)
    double yaw_offset = 0;   // rad
    bool coasting = true;    // no accepted fix for fix_timeout / degenerate
    double last_fix_t = -1;  // s, validity time of the last accepted fix
    int fixes_accepted = 0, fixes_rejected = 0, fixes_too_old = 0;
};

class Estimator {
  public:
    using State = Eigen::Matrix<double, 9, 1>;
    using Cov = Eigen::Matrix<double, 9, 9>;

    explicit Estimator(const EstimatorConfig& config = {});

    // Restarts at `position` at rest (take-off mark, or a re-localisation).
    void reset(double t, const Eigen::Vector3d& position, double yaw_offset = 0);
    // One IMU sample: predicts to imu.t.
    void addImu(const sensors::ImuSample& imu);
    // A fix valid at fix.t ≤ now. Returns false (and says why in *why) when it was not used.
    bool addFix(const PositionFix& fix, std::string* why = nullptr);
    // Height above the take-off floor (world z) now, with its variance (m²).
    void addHeight(double z, double variance);

    const Estimate& estimate() const { return est_; }
    const EstimatorConfig& config() const { return config_; }

  private:
    struct Measurement {
        Eigen::Vector3d z{0, 0, 0};
        Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
        bool axis[3] = {false, false, false};
    };
    struct Entry {
        double t = 0;
        double dt = 0;                   // s, propagation step into this entry
        Eigen::Vector3d accel{0, 0, 0};  // m/s², world, before bias
        double imu_yaw = 0;
        State x_pred = State::Zero();
        Cov p_pred = Cov::Identity();
        std::vector<Measurement> meas;
        State x = State::Zero();
        Cov p = Cov::Identity();
    };
    void predict(const State& x, const Cov& p, double dt, const Eigen::Vector3d& accel,
                 State& x_out, Cov& p_out) const;
    bool apply(const Measurement& m, State& x, Cov& p, bool gate) const;
    void replayFrom(std::size_t k);
    void publish();

    EstimatorConfig config_;
    std::deque<Entry> history_;
    Estimate est_;
    double yaw_offset_ = 0;
    int rejects_in_row_ = 0;
    double last_fix_arrival_t_ = -1e9;
};

}  // namespace kestrel::control
