// Position and velocity estimator (thesis §5.3.4, §6.3): a Kalman filter at the IMU rate over a
// short state history, fusing world-frame acceleration with DELAYED position fixes.
//
// State (9): position p, velocity v (world, m, m/s) and an accelerometer bias b (world, m/s²).
// Predict, every IMU sample: a = R(roll, pitch, yaw + yaw_offset) · f_body − (0, 0, g) − b;
//   p += v dt + ½ a dt², v += a dt; process noise from accel_noise (white acceleration) and
//   bias_walk. yaw_offset aligns the IMU's drifting heading with the fixes' world heading.
// Delayed fix at t_fix (in the past): rewind to the history entry nearest t_fix, apply the
//   update there, and re-propagate the later entries with their stored inputs and measurements —
//   so the current estimate carries the fix without phase lag (unlike the seed's low-pass
//   filters, Figure 6.8). Timestamp quantisation: at most half an IMU period.
// Gating against the INS prediction (a fix is evidence, never an order):
//   - R = the fix covariance with its eigenvalues floored at min_fix_sigma² (a scan matcher's
//     Hessian covariance is optimistic: a few mm where the true error is 1–3 cm).
//   - Mahalanobis gate: innovation ν, S = H P Hᵀ + R, accepted only if νᵀ S⁻¹ ν ≤ gate_chi2.
//     There is no "accept after N rejections": a fix that disagrees with the prediction by more
//     than the prediction's own uncertainty allows is rejected however often it repeats (a
//     sliding SLAM repeats its error). While rejecting, the filter coasts on the IMU and P grows
//     (accel_noise, bias_walk), so the gate opens exactly as far as the INS may have drifted.
//   - Degenerate fixes (a direction the geometry leaves unconstrained): the xy covariance's
//     eigen-directions with σ ≤ degenerate_sigma are used (one gated update along them), the
//     others dropped; a degenerate fix whose covariance has no loose direction (so it does not
//     say which one is unconstrained) or no tight one is rejected — unless it is heading_free
//     (position_fix.h: the loose direction is the heading, a round shaft), when its tight x-y
//     are used. Its heading is not used.
//   - Re-acquisition: after more than reacquire_after s without an accepted fix, a fix that
//     passes the gate is held, not applied, until reacquire_fixes consecutive ones pass it AND
//     agree with each other (their innovations against the INS differ by less than the gate
//     allows for their covariances): one lucky fix among garbage does not pull the estimate.
//     Held fixes still inside the history are then applied in time order. While re-acquiring,
//     fixes failing the gate are held too: reacquire_fixes consecutive, mutually agreeing ones
//     spanning reacquire_after are the evidence that the PREDICTION is wrong (INS drift beyond
//     its covariance, a mis-initialised filter): P is widened by their disagreement and they are
//     applied (`relocalisations`) — unless their common drift against the INS is a velocity
//     the INS's velocity covariance does not allow (a slide that agrees with itself).
//     Re-acquisition also applies from reset() on until the first fix is accepted.
//   - Heading: a fix's yaw moves the yaw offset (yaw_gain per fix) only when its position was
//     fully accepted and it is within yaw_gate of the current offset.
// Height: addHeight() is a z measurement at the current time (the height estimator's output), kept
//   in the history so a later rewind replays it.
// Coasting: no accepted fix for fix_timeout → INS only; `coasting` is reported and the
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
    double gravity = 9.81;        // m/s²
    double accel_noise = 0.05;    // m/s² /√Hz, white acceleration (IMU noise + attitude error)
    double bias_walk = 0.005;     // m/s² /√s, accelerometer bias random walk
    double history = 1.0;         // s of state history kept for delayed fixes
    double fix_timeout = 0.5;     // s without an accepted fix → coasting
    double gate_chi2 = 20.0;      // Mahalanobis² gate for fixes (0 = no gate)
    double min_fix_sigma = 0.02;  // m, floor of the fix covariance's eigenvalues (σ)
    double degenerate_sigma = 0.10;  // m, a degenerate fix's directions with σ above: dropped
    double reacquire_after = 1.0;    // s without an accepted fix → re-acquisition needs
    int reacquire_fixes = 3;         //   this many consecutive, mutually consistent fixes
    double yaw_gain = 0.2;           // per fix, weight of the fix heading in the yaw offset
    double yaw_gate = 0.2;           // rad, a fix heading further than this from the offset: unused
    double initial_position_sigma = 0.05;  // m
    double initial_velocity_sigma = 0.05;  // m/s
    double initial_bias_sigma = 0.1;       // m/s²
    // An IMU gap longer than max_imu_gap (s) is not dead-reckoned: one sample's acceleration
    // over seconds is meaningless (an orientation-sensor timeout once sent the estimate 9 km
    // below the floor). The position is kept, the velocity becomes unknown (0 ± gap_speed) and
    // the position's σ grows by gap_speed·gap, so the next fixes and heights re-localise.
    double max_imu_gap = 0.25;  // s
    double gap_speed = 2.0;     // m/s, the fastest the vehicle can drift unobserved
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
    int fixes_partial = 0;    // of the accepted: degenerate, used along the constrained directions
    int fixes_held = 0;       // held for re-acquisition (counted again when applied)
    int relocalisations = 0;  // re-acquisitions that widened P (the INS had drifted off)
    double last_gate_d2 = 0;  // Mahalanobis² of the last gated fix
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
    // A fix valid at fix.t ≤ now. Returns false (and says why in *why) when it was not used
    // (rejected, or held for re-acquisition). *partial: used along some directions only.
    bool addFix(const PositionFix& fix, std::string* why = nullptr, bool* partial = nullptr);
    // Height above the take-off floor (world z) now, with its variance (m²).
    void addHeight(double z, double variance);

    const Estimate& estimate() const { return est_; }
    const EstimatorConfig& config() const { return config_; }

  private:
    // n rows of a position measurement: z = h · p + noise(r); h is n×3 over the position.
    struct Measurement {
        Eigen::MatrixXd h;
        Eigen::VectorXd z;
        Eigen::MatrixXd r;
    };
    // A fix that passed the gate while re-acquiring, waiting for confirmation.
    struct Held {
        PositionFix fix;
        Measurement m;
        Eigen::Vector2d innovation;  // m, fix xy − the INS's xy at the fix's time
        bool passed = false;         // within the gate against the INS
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
    // predict() for an IMU step; across a gap longer than max_imu_gap, the widening instead.
    void propagate(const State& x, const Cov& p, double dt, const Eigen::Vector3d& accel,
                   State& x_out, Cov& p_out) const;
    // Applies m to (x, p); with `gate`, refuses (returns false) beyond gate_chi2; *d2 = νᵀS⁻¹ν.
    bool apply(const Measurement& m, State& x, Cov& p, bool gate, double* d2 = nullptr) const;
    std::size_t entryAt(double t) const;
    // The fix as measurement rows (floored covariance; degenerate: constrained directions only).
    // Empty h: nothing usable.
    Measurement measurementOf(const PositionFix& fix, bool* partial) const;
    bool useFix(const PositionFix& fix, const Measurement& m, std::size_t k);
    bool consistent(const Held& older, const Held& newer) const;
    void replayFrom(std::size_t k);
    void publish();

    EstimatorConfig config_;
    std::deque<Entry> history_;
    Estimate est_;
    double yaw_offset_ = 0;
    std::vector<Held> held_;  // re-acquisition candidates, oldest first
    double reset_t_ = 0;      // s, time of the last reset()
};

}  // namespace kestrel::control
