#include "kestrel/control/estimator.h"

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>

#include "kestrel/control/frames.h"

namespace kestrel::control {

std::optional<std::string> validate(const EstimatorConfig& c) {
    if (!(c.gravity > 0)) return "estimator gravity must be > 0";
    if (!(c.accel_noise > 0) || !(c.bias_walk >= 0))
        return "estimator accel_noise must be > 0 and bias_walk >= 0";
    if (!(c.history > 0)) return "estimator history must be > 0";
    if (!(c.fix_timeout > 0)) return "estimator fix_timeout must be > 0";
    if (!(c.gate_chi2 >= 0) || c.gate_max_rejects < 0)
        return "estimator gate_chi2 and gate_max_rejects must be >= 0";
    if (!(c.yaw_gain >= 0 && c.yaw_gain <= 1)) return "estimator yaw_gain must be in [0, 1]";
    if (!(c.initial_position_sigma > 0) || !(c.initial_velocity_sigma > 0) ||
        !(c.initial_bias_sigma > 0))
        return "estimator initial sigmas must be > 0";
    return std::nullopt;
}

Estimator::Estimator(const EstimatorConfig& config) : config_(config) {
    reset(0.0, Eigen::Vector3d::Zero());
}

void Estimator::reset(double t, const Eigen::Vector3d& position, double yaw_offset) {
    history_.clear();
    Entry e;
    e.t = t;
    e.x.setZero();
    e.x.head<3>() = position;
    e.p.setZero();
    e.p.block<3, 3>(0, 0).diagonal().setConstant(std::pow(config_.initial_position_sigma, 2));
    e.p.block<3, 3>(3, 3).diagonal().setConstant(std::pow(config_.initial_velocity_sigma, 2));
    e.p.block<3, 3>(6, 6).diagonal().setConstant(std::pow(config_.initial_bias_sigma, 2));
    e.x_pred = e.x;
    e.p_pred = e.p;
    history_.push_back(e);
    yaw_offset_ = yaw_offset;
    const Estimate old = est_;
    est_ = Estimate{};
    est_.fixes_accepted = old.fixes_accepted;
    est_.fixes_rejected = old.fixes_rejected;
    est_.fixes_too_old = old.fixes_too_old;
    rejects_in_row_ = 0;
    publish();
}

void Estimator::predict(const State& x, const Cov& p, double dt, const Eigen::Vector3d& accel,
                        State& x_out, Cov& p_out) const {
    const Eigen::Vector3d a = accel - x.segment<3>(6);
    x_out = x;
    x_out.head<3>() += x.segment<3>(3) * dt + 0.5 * a * dt * dt;
    x_out.segment<3>(3) += a * dt;
    Cov f = Cov::Identity();
    const Eigen::Matrix3d i3 = Eigen::Matrix3d::Identity();
    f.block<3, 3>(0, 3) = i3 * dt;
    f.block<3, 3>(0, 6) = -0.5 * i3 * dt * dt;
    f.block<3, 3>(3, 6) = -i3 * dt;
    const double q = config_.accel_noise * config_.accel_noise;
    const double qb = config_.bias_walk * config_.bias_walk;
    Cov qm = Cov::Zero();
    qm.block<3, 3>(0, 0) = i3 * q * dt * dt * dt / 3.0;
    qm.block<3, 3>(0, 3) = i3 * q * dt * dt / 2.0;
    qm.block<3, 3>(3, 0) = i3 * q * dt * dt / 2.0;
    qm.block<3, 3>(3, 3) = i3 * q * dt;
    qm.block<3, 3>(6, 6) = i3 * qb * dt;
    p_out = f * p * f.transpose() + qm;
}

bool Estimator::apply(const Measurement& m, State& x, Cov& p, bool gate) const {
    int rows[3], n = 0;
    for (int i = 0; i < 3; ++i)
        if (m.axis[i]) rows[n++] = i;
    if (n == 0) return true;
    Eigen::MatrixXd h = Eigen::MatrixXd::Zero(n, 9);
    Eigen::VectorXd innov(n);
    Eigen::MatrixXd r(n, n);
    for (int a = 0; a < n; ++a) {
        h(a, rows[a]) = 1.0;
        innov(a) = m.z(rows[a]) - x(rows[a]);
        for (int b = 0; b < n; ++b)
            r(a, b) = m.r(rows[a], rows[b]);
    }
    const Eigen::MatrixXd s = h * p * h.transpose() + r;
    const Eigen::LDLT<Eigen::MatrixXd> ldlt(s);
    if (ldlt.info() != Eigen::Success) return false;
    if (gate && config_.gate_chi2 > 0) {
        const double d2 = innov.dot(ldlt.solve(innov));
        if (d2 > config_.gate_chi2) return false;
    }
    const Eigen::MatrixXd k = p * h.transpose() * ldlt.solve(Eigen::MatrixXd::Identity(n, n));
    x += k * innov;
    const Cov ikh = Cov::Identity() - k * h;
    p = ikh * p * ikh.transpose() + k * r * k.transpose();  // Joseph form: stays symmetric PSD
    return true;
}

void Estimator::addImu(const sensors::ImuSample& imu) {
    Entry& last = history_.back();
    const double dt = imu.t - last.t;
    if (!(dt > 0)) return;
    const Eigen::Vector3d f(imu.ax, imu.ay, imu.az);
    Entry e;
    e.t = imu.t;
    e.dt = dt;
    e.imu_yaw = imu.yaw;
    e.accel = bodyToWorld(imu.roll, imu.pitch, imu.yaw + yaw_offset_) * f -
              Eigen::Vector3d(0, 0, config_.gravity);
    predict(last.x, last.p, dt, e.accel, e.x_pred, e.p_pred);
    e.x = e.x_pred;
    e.p = e.p_pred;
    history_.push_back(std::move(e));
    while (history_.size() > 2 && history_.back().t - history_.front().t > config_.history)
        history_.pop_front();
    publish();
}

void Estimator::addHeight(double z, double variance) {
    if (!std::isfinite(z) || !(variance > 0)) return;
    Measurement m;
    m.z(2) = z;
    m.r(2, 2) = variance;
    m.axis[2] = true;
    Entry& e = history_.back();
    if (apply(m, e.x, e.p, false)) e.meas.push_back(m);
    publish();
}

bool Estimator::addFix(const PositionFix& fix, std::string* why) {
    auto refuse = [&](const char* text) {
        if (why) *why = text;
        return false;
    };
    if (!std::isfinite(fix.x) || !std::isfinite(fix.y) || (fix.z && !std::isfinite(*fix.z)) ||
        !fix.covariance.allFinite())
        return refuse("fix has non-finite values");
    if (fix.degenerate) {
        ++est_.fixes_rejected;
        return refuse("fix degenerate: coasting on the IMU");
    }
    if (fix.t < history_.front().t - 1e-9) {
        ++est_.fixes_too_old;
        return refuse("fix older than the estimator's history");
    }
    // Nearest history entry to the fix's validity time.
    std::size_t k = history_.size() - 1;
    while (k > 0 && history_[k].t > fix.t)
        --k;
    if (k + 1 < history_.size() && history_[k + 1].t - fix.t < fix.t - history_[k].t) ++k;
    Measurement m;
    m.z = Eigen::Vector3d(fix.x, fix.y, fix.z.value_or(0));
    m.r = fix.covariance;
    m.axis[0] = m.axis[1] = true;
    m.axis[2] = fix.z.has_value();
    Entry& e = history_[k];
    State x = e.x;
    Cov p = e.p;
    const bool gate = rejects_in_row_ < config_.gate_max_rejects;
    if (!apply(m, x, p, gate)) {
        ++rejects_in_row_;
        ++est_.fixes_rejected;
        return refuse("fix rejected by the innovation gate");
    }
    rejects_in_row_ = 0;
    e.meas.push_back(m);
    e.x = x;
    e.p = p;
    if (fix.yaw) {
        const double offset = wrapAngle(*fix.yaw - e.imu_yaw);
        yaw_offset_ = wrapAngle(yaw_offset_ + config_.yaw_gain * wrapAngle(offset - yaw_offset_));
    }
    replayFrom(k + 1);
    ++est_.fixes_accepted;
    est_.last_fix_t = std::max(est_.last_fix_t, fix.t);
    publish();
    return true;
}

// Re-propagates entries k.. from entry k−1 with their stored inputs, re-applying their stored
// measurements.
void Estimator::replayFrom(std::size_t k) {
    for (; k < history_.size(); ++k) {
        Entry& prev = history_[k - 1];
        Entry& e = history_[k];
        predict(prev.x, prev.p, e.dt, e.accel, e.x_pred, e.p_pred);
        e.x = e.x_pred;
        e.p = e.p_pred;
        for (const auto& m : e.meas)
            apply(m, e.x, e.p, false);
    }
}

void Estimator::publish() {
    const Entry& e = history_.back();
    est_.t = e.t;
    est_.position = e.x.head<3>();
    est_.velocity = e.x.segment<3>(3);
    est_.accel_bias = e.x.segment<3>(6);
    est_.acceleration = e.accel - est_.accel_bias;
    est_.covariance = e.p.block<6, 6>(0, 0);
    est_.yaw_offset = yaw_offset_;
    est_.yaw = wrapAngle(e.imu_yaw + yaw_offset_);
    est_.coasting = est_.last_fix_t < 0 || e.t - est_.last_fix_t > config_.fix_timeout;
}

}  // namespace kestrel::control
