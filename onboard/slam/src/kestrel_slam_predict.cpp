// KestrelSlam's motion model: the prediction before registration and the motion state's update
// after it (the constant-velocity state, the inertial Kalman filter, the heading offset).
#include "kestrel/slam/kestrel_slam.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>

namespace kestrel::slam {

// The motion prior of this scan (world frame) from pose_ and the motion state: the odometry
// increment, else the constant velocity (m per scan) with yaw from the heading input; with the
// inertial input of one epoch, x-y (and with the gyro, yaw) from the propagated velocity. The
// filter's prediction (imu_velocity_ restarted when it was invalid, imu_cov_ propagated,
// imu_yaw_var_ grown) happens here; the filter's update is updateMotion()'s.
KestrelSlam::Prediction KestrelSlam::predict(const ScanInput& input) {
    const KestrelConfig& c = config_.kestrel;
    Prediction p;
    Pose2D& prior = p.prior;
    p.odometry = input.odometry && last_odometry_;
    const double dt = p.dt = input.t - last_t_;
    // A scan after a pause (the LiDAR out, scans dropped) is not one scan interval on: the motion
    // models say nothing across it. The accelerometer prior needs a velocity change over a sane
    // interval, and the constant-velocity state (m per scan) must not learn the whole pause's
    // displacement as one scan's step (it did: 0.1 m of drift over a 4 s outage became 4 m/s).
    constexpr double kMaxPredictionGap = 0.5;  // s
    p.gap = !(dt > 0 && dt <= kMaxPredictionGap);
    p.use_imu = !p.odometry && c.imu_prior && input.imu_velocity && last_imu_ &&
                input.imu_velocity->epoch == last_imu_->epoch &&
                input.imu_velocity->integral.allFinite() && last_imu_->integral.allFinite() &&
                !p.gap;
    p.bias = c.imu_filter && c.imu_accel_bias_sigma > 0;
    if (p.odometry) {
        prior = compose(pose_, between(*last_odometry_, *input.odometry));
    } else {
        prior = compose(pose_, {velocity_.x(), velocity_.y(), 0.0});
        prior.yaw = c.heading_offset_smoothing > 0
                        ? wrapAngle(input.heading + heading_offset_)
                        : wrapAngle(pose_.yaw + (input.heading - last_heading_));
    }
    if (p.use_imu) {
        // Restart from the constant-velocity state (m per scan, body frame) when the last scan
        // had no velocity change.
        if (!imu_velocity_valid_) {
            imu_velocity_ = Eigen::Rotation2Dd(pose_.yaw) * velocity_ / dt;
            // The bias is the sensor's: what was learnt of it survives the restart (its
            // correlations with the old velocity do not).
            const Eigen::Matrix2d bias_cov =
                accel_bias_started_
                    ? imu_cov_.bottomRightCorner<2, 2>().eval()
                    : Eigen::Matrix2d(c.imu_accel_bias_sigma * c.imu_accel_bias_sigma *
                                      Eigen::Matrix2d::Identity());
            imu_cov_.setZero();
            imu_cov_.diagonal().head<4>() << 1e-4, 1e-4, 1e-2, 1e-2;
            if (p.bias) {
                imu_cov_.bottomRightCorner<2, 2>() = bias_cov;
                accel_bias_started_ = true;
            }
            imu_yaw_var_ = 1e-4;
        }
        if (c.imu_filter && c.imu_gyro_noise > 0) {
            prior.yaw =
                wrapAngle(pose_.yaw + input.imu_velocity->yaw_integral - last_imu_->yaw_integral);
            imu_yaw_var_ += c.imu_gyro_noise * c.imu_gyro_noise * dt;
        }
        // The increment is in the heading input's frame; the map's differs by its yaw offset.
        // The bias estimate comes off it: dv = R·(Δintegral − H·b), H = [[c, −s], [s, c]] from
        // Δheading_integral (imu_velocity.h), so ∂dv/∂b = −R·H.
        const Eigen::Matrix2d to_map =
            Eigen::Rotation2Dd(wrapAngle(prior.yaw - input.heading)).toRotationMatrix();
        Eigen::Matrix2d dv_db = Eigen::Matrix2d::Zero();
        if (p.bias) {
            const Eigen::Vector2d hi =
                input.imu_velocity->heading_integral - last_imu_->heading_integral;
            Eigen::Matrix2d h;
            h << hi.x(), -hi.y(), hi.y(), hi.x();
            dv_db = -to_map * h;
        }
        const Eigen::Vector2d dv =
            to_map * (input.imu_velocity->integral - last_imu_->integral) + dv_db * accel_bias_;
        if (c.imu_filter) {
            // Constant velocity + the integrated acceleration's random walk; the bias a random
            // walk of its own, entering the velocity through dv_db (and the position by half).
            Eigen::Matrix<double, 6, 6> f = Eigen::Matrix<double, 6, 6>::Identity();
            f.block<2, 2>(0, 2) = dt * Eigen::Matrix2d::Identity();
            f.block<2, 2>(0, 4) = 0.5 * dt * dv_db;
            f.block<2, 2>(2, 4) = dv_db;
            const double q = c.imu_accel_noise * c.imu_accel_noise;
            const Eigen::Matrix2d i2 = Eigen::Matrix2d::Identity();
            Eigen::Matrix<double, 6, 6> qm = Eigen::Matrix<double, 6, 6>::Zero();
            qm.block<2, 2>(0, 0) = q * dt * dt * dt / 3 * i2;
            qm.block<2, 2>(0, 2) = q * dt * dt / 2 * i2;
            qm.block<2, 2>(2, 0) = q * dt * dt / 2 * i2;
            qm.block<2, 2>(2, 2) = q * dt * i2;
            if (p.bias)
                qm.block<2, 2>(4, 4) = c.imu_accel_bias_walk * c.imu_accel_bias_walk * dt * i2;
            imu_cov_ = f * imu_cov_ * f.transpose() + qm;
        }
        p.imu_velocity_predicted = imu_velocity_ + dv;
        const Eigen::Vector2d step = (imu_velocity_ + 0.5 * dv) * dt;
        prior.x = pose_.x + step.x();
        prior.y = pose_.y + step.y();
    }
    p.filter = p.use_imu && c.imu_filter;
    if (p.filter) p.filter_info = imu_cov_.topLeftCorner<2, 2>().inverse();
    return p;
}

// The motion state after registration (pose_ is still the previous scan's): the velocity, the
// inertial filter's update and the heading offset, from the fix at r.est (world frame) and the
// prediction. Reads fix.accepted and fix.degenerate.
void KestrelSlam::updateMotion(const ScanInput& input, const Prediction& prediction,
                               const Registration& r, const SlamFix& fix) {
    const KestrelConfig& c = config_.kestrel;
    updateVelocity(prediction, r, fix);
    // The heading input's offset from the scans' heading, averaged over well-constrained fixes:
    // it changes only with the sensor's drift, while the input's own noise is white per sample,
    // so heading + offset predicts yaw with one sample's noise instead of the increment's two
    // plus the last fix's error — what a degenerate fix keeps along a yaw-like direction.
    if (fix.accepted && !fix.degenerate && c.heading_offset_smoothing > 0)
        heading_offset_ =
            wrapAngle(heading_offset_ + c.heading_offset_smoothing *
                                            wrapAngle(r.est.yaw - input.heading - heading_offset_));
}

// The constant-velocity model's velocity: smoothed over scans, since one scan's error (a
// few cm at 40 Hz is 1 m/s) would otherwise be repeated by every following prediction — and
// along a weakly constrained direction nothing corrects it (the seed-1 mission's 0.25 m per
// scan slide). A degenerate fix says nothing about motion along its free direction, so it
// does not update the velocity; the velocity decays instead, towards hover.
void KestrelSlam::updateVelocity(const Prediction& prediction, const Registration& r,
                                 const SlamFix& fix) {
    const KestrelConfig& c = config_.kestrel;
    if (prediction.use_imu) {
        updateImuVelocity(prediction, r, fix);
        return;
    }
    imu_velocity_valid_ = false;
    if (prediction.gap && !prediction.odometry) {  // the step spans the pause: no velocity (hover)
        velocity_.setZero();
        return;
    }
    if (!fix.accepted) return;
    if (fix.degenerate) {
        velocity_ *= c.degenerate_velocity_decay;
        return;
    }
    const Pose2D inc = between(pose_, r.est);
    velocity_ = c.velocity_smoothing * Eigen::Vector2d(inc.x, inc.y) +
                (1 - c.velocity_smoothing) * velocity_;
}

// The inertial propagation, corrected by the fix: imu_filter — the Kalman update with the
// scan's information (the fix's x-y posterior conditions the velocity through their
// covariance); otherwise a fixed gain on the fix's deviation from the prediction. Along
// degenerate directions the deviation is zero (registerScan remaps). The constant-velocity state
// follows, for scans without an inertial input.
void KestrelSlam::updateImuVelocity(const Prediction& prediction, const Registration& r,
                                    const SlamFix& fix) {
    const KestrelConfig& c = config_.kestrel;
    const Pose2D& prior = prediction.prior;
    const Pose2D& next = r.est;
    const Eigen::Matrix3d& h_scan = r.scan.h;
    const Eigen::Matrix2d& filter_info = prediction.filter_info;
    const double kappa2 = r.kappa2;
    imu_velocity_ = prediction.imu_velocity_predicted;
    if (prediction.filter && fix.accepted && h_scan(2, 2) > 0) {
        const Eigen::Matrix2d hs =
            h_scan.topLeftCorner<2, 2>() -
            h_scan.topRightCorner<2, 1>() * h_scan.bottomLeftCorner<1, 2>() / h_scan(2, 2);
        const Eigen::Matrix2d scan_info = hs / (kappa2 * c.imu_scan_noise_scale);
        const Eigen::Matrix2d ppp = imu_cov_.topLeftCorner<2, 2>();
        const Eigen::Matrix2d post = (filter_info + scan_info).inverse();
        const Eigen::Matrix<double, 6, 2> a = imu_cov_.leftCols<2>();
        const Eigen::Vector2d innovation(next.x - prior.x, next.y - prior.y);
        imu_velocity_ += imu_cov_.block<2, 2>(2, 0) * filter_info * innovation;
        if (prediction.bias) accel_bias_ += imu_cov_.block<2, 2>(4, 0) * filter_info * innovation;
        imu_cov_ -= a * filter_info * (ppp - post) * filter_info * a.transpose();
        imu_cov_ = 0.5 * (imu_cov_ + imu_cov_.transpose()).eval();
        if (c.imu_gyro_noise > 0) {  // yaw: the scan's information, x-y marginalised
            const Eigen::Matrix2d hxy = h_scan.topLeftCorner<2, 2>();
            double hyaw = h_scan(2, 2);
            if (std::abs(hxy.determinant()) > 1e-12)
                hyaw -= (h_scan.bottomLeftCorner<1, 2>() * hxy.inverse() *
                         h_scan.topRightCorner<2, 1>())(0, 0);
            imu_yaw_var_ =
                1 / (1 / imu_yaw_var_ + std::max(hyaw, 0.0) / (kappa2 * c.imu_scan_noise_scale));
        }
    } else if (!prediction.filter && fix.accepted) {
        imu_velocity_ += c.imu_velocity_gain * Eigen::Vector2d(next.x - prior.x, next.y - prior.y);
    }
    imu_velocity_valid_ = true;
    velocity_ =
        Eigen::Rotation2Dd(-(fix.accepted ? next.yaw : prior.yaw)) * imu_velocity_ * prediction.dt;
}

}  // namespace kestrel::slam
