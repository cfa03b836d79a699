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
    if (!(c.gate_chi2 >= 0)) return "estimator gate_chi2 must be >= 0";
    if (!(c.min_fix_sigma > 0) || !(c.degenerate_sigma > c.min_fix_sigma))
        return "estimator needs 0 < min_fix_sigma < degenerate_sigma";
    if (!(c.reacquire_after > 0) || c.reacquire_fixes < 1)
        return "estimator reacquire_after must be > 0 and reacquire_fixes >= 1";
    if (!(c.yaw_gain >= 0 && c.yaw_gain <= 1)) return "estimator yaw_gain must be in [0, 1]";
    if (!(c.yaw_gate > 0)) return "estimator yaw_gate must be > 0";
    if (!(c.initial_position_sigma > 0) || !(c.initial_velocity_sigma > 0) ||
        !(c.initial_bias_sigma > 0))
        return "estimator initial sigmas must be > 0";
    if (!(c.max_imu_gap > 0) || !(c.gap_speed > 0))
        return "estimator max_imu_gap and gap_speed must be > 0";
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
    est_.fixes_partial = old.fixes_partial;
    est_.fixes_held = old.fixes_held;
    est_.relocalisations = old.relocalisations;
    held_.clear();
    reset_t_ = t;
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

void Estimator::propagate(const State& x, const Cov& p, double dt, const Eigen::Vector3d& accel,
                          State& x_out, Cov& p_out) const {
    if (dt <= config_.max_imu_gap) {
        predict(x, p, dt, accel, x_out, p_out);
        return;
    }
    // No inertial data across the gap: keep the position, forget the velocity, and widen both
    // by what an unobserved vehicle could have done (see EstimatorConfig::max_imu_gap).
    x_out = x;
    x_out.segment<3>(3).setZero();
    p_out = p;
    const double drift = config_.gap_speed * dt;
    p_out.block<3, 3>(0, 0) += Eigen::Matrix3d::Identity() * drift * drift;
    p_out.block<9, 3>(0, 3).setZero();
    p_out.block<3, 9>(3, 0).setZero();
    p_out.block<3, 3>(3, 3) = Eigen::Matrix3d::Identity() * config_.gap_speed * config_.gap_speed;
}

bool Estimator::apply(const Measurement& m, State& x, Cov& p, bool gate, double* d2) const {
    const auto n = m.h.rows();
    if (n == 0) return true;
    Eigen::MatrixXd h = Eigen::MatrixXd::Zero(n, 9);
    h.leftCols<3>() = m.h;
    const Eigen::VectorXd innov = m.z - m.h * x.head<3>();
    const Eigen::MatrixXd s = h * p * h.transpose() + m.r;
    const Eigen::LDLT<Eigen::MatrixXd> ldlt(s);
    if (ldlt.info() != Eigen::Success) return false;
    const double dist = innov.dot(ldlt.solve(innov));
    if (d2) *d2 = dist;
    if (gate && config_.gate_chi2 > 0 && !(dist <= config_.gate_chi2)) return false;
    const Eigen::MatrixXd k = p * h.transpose() * ldlt.solve(Eigen::MatrixXd::Identity(n, n));
    x += k * innov;
    const Cov ikh = Cov::Identity() - k * h;
    p = ikh * p * ikh.transpose() + k * m.r * k.transpose();  // Joseph form: stays symmetric PSD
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
    propagate(last.x, last.p, dt, e.accel, e.x_pred, e.p_pred);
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
    m.h = Eigen::MatrixXd::Zero(1, 3);
    m.h(0, 2) = 1.0;
    m.z = Eigen::VectorXd::Constant(1, z);
    m.r = Eigen::MatrixXd::Constant(1, 1, variance);
    Entry& e = history_.back();
    if (apply(m, e.x, e.p, false)) e.meas.push_back(m);
    publish();
}

std::size_t Estimator::entryAt(double t) const {
    std::size_t k = history_.size() - 1;
    while (k > 0 && history_[k].t > t)
        --k;
    if (k + 1 < history_.size() && history_[k + 1].t - t < t - history_[k].t) ++k;
    return k;
}

Estimator::Measurement Estimator::measurementOf(const PositionFix& fix, bool* partial) const {
    // xy: eigen-directions of the covariance, σ floored; a degenerate fix keeps only the
    // directions its geometry constrains.
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(
        0.5 *
        (fix.covariance.topLeftCorner<2, 2>() + fix.covariance.topLeftCorner<2, 2>().transpose()));
    const double floor = config_.min_fix_sigma * config_.min_fix_sigma;
    const double loose = config_.degenerate_sigma * config_.degenerate_sigma;
    std::vector<int> keep;
    for (int i = 0; i < 2; ++i)
        if (!fix.degenerate || eig.eigenvalues()(i) <= loose) keep.push_back(i);
    // Degenerate, but the covariance does not say which direction is loose: nothing in it can
    // be trusted — unless the loose direction is the heading, which the xy block leaves out.
    if (fix.degenerate && !fix.heading_free && keep.size() == 2) keep.clear();
    const bool use_z = fix.z.has_value() && !fix.degenerate;
    const int n = static_cast<int>(keep.size()) + (use_z ? 1 : 0);
    Measurement m;
    m.h = Eigen::MatrixXd::Zero(n, 3);
    m.z = Eigen::VectorXd::Zero(n);
    m.r = Eigen::MatrixXd::Zero(n, n);
    const Eigen::Vector2d xy(fix.x, fix.y);
    int row = 0;
    for (int i : keep) {
        const Eigen::Vector2d u = eig.eigenvectors().col(i);
        m.h.block<1, 2>(row, 0) = u.transpose();
        m.z(row) = u.dot(xy);
        m.r(row, row) = std::max(eig.eigenvalues()(i), floor);
        ++row;
    }
    if (use_z) {
        m.h(row, 2) = 1.0;
        m.z(row) = *fix.z;
        m.r(row, row) = std::max(fix.covariance(2, 2), floor);
    }
    if (partial) *partial = fix.degenerate && n > 0;
    return m;
}

// Applies an already gated fix at history entry k and re-propagates to now.
bool Estimator::useFix(const PositionFix& fix, const Measurement& m, std::size_t k) {
    Entry& e = history_[k];
    State x = e.x;
    Cov p = e.p;
    if (!apply(m, x, p, true, &est_.last_gate_d2)) return false;
    e.meas.push_back(m);
    e.x = x;
    e.p = p;
    if (fix.yaw && !fix.degenerate && std::isfinite(*fix.yaw)) {
        const double offset = wrapAngle(*fix.yaw - e.imu_yaw);
        const double d = wrapAngle(offset - yaw_offset_);
        if (std::abs(d) <= config_.yaw_gate)
            yaw_offset_ = wrapAngle(yaw_offset_ + config_.yaw_gain * d);
    }
    replayFrom(k + 1);
    ++est_.fixes_accepted;
    est_.last_fix_t = std::max(est_.last_fix_t, fix.t);
    return true;
}

// Two held fixes agree when their xy innovations against the INS (the INS's own drift between
// them is common to both) differ, along the directions the newer one constrains, by no more
// than the gate allows for two such fixes.
bool Estimator::consistent(const Held& older, const Held& newer) const {
    const Eigen::Vector2d d = newer.innovation - older.innovation;
    const Eigen::MatrixXd h = newer.m.h.leftCols<2>();
    const Eigen::VectorXd dd = h * d;
    const Eigen::MatrixXd s = 2.0 * newer.m.r;
    const Eigen::LDLT<Eigen::MatrixXd> ldlt(s);
    if (ldlt.info() != Eigen::Success) return false;
    return dd.dot(ldlt.solve(dd)) <= std::max(config_.gate_chi2, 1.0);
}

bool Estimator::addFix(const PositionFix& fix, std::string* why, bool* partial) {
    if (partial) *partial = false;
    auto refuse = [&](const std::string& text) {
        if (why) *why = text;
        return false;
    };
    if (!std::isfinite(fix.x) || !std::isfinite(fix.y) || (fix.z && !std::isfinite(*fix.z)) ||
        !fix.covariance.allFinite())
        return refuse("fix has non-finite values");
    if (!fix.matched) {
        ++est_.fixes_rejected;
        return refuse(
            "fix unmatched (the source could not localise the scan): coasting on the "
            "IMU");
    }
    if (fix.t < history_.front().t - 1e-9) {
        ++est_.fixes_too_old;
        return refuse("fix older than the estimator's history");
    }
    bool part = false;
    const Measurement m = measurementOf(fix, &part);
    if (m.h.rows() == 0) {
        ++est_.fixes_rejected;
        return refuse(
            "fix degenerate and no direction constrained by its covariance: coasting on the IMU");
    }
    const std::size_t k = entryAt(fix.t);
    const Entry& e = history_[k];
    // The gate against the prediction at the fix's time.
    double d2 = 0;
    bool pass = false;
    {
        State x = e.x;
        Cov p = e.p;
        pass = apply(m, x, p, true, &d2);
        est_.last_gate_d2 = d2;
    }
    char buf[160];
    // Re-acquiring: after an outage; or, from reset() on, once fixes keep failing the gate (a
    // first fix that passes it is simply used).
    const double now = history_.back().t;
    const bool outage = est_.last_fix_t >= 0 && now - est_.last_fix_t > config_.reacquire_after;
    const bool never = est_.last_fix_t < 0 && now - reset_t_ > config_.reacquire_after;
    const bool reacquiring = config_.reacquire_fixes > 1 && (outage || (never && !pass));
    if (!reacquiring) {
        held_.clear();
        if (!pass || !useFix(fix, m, k)) {
            ++est_.fixes_rejected;
            std::snprintf(buf, sizeof buf,
                          "fix rejected by the innovation gate (Mahalanobis² %.1f > %.1f)", d2,
                          config_.gate_chi2);
            return refuse(buf);
        }
        publish();
    } else {
        // Re-acquiring after an outage: every fix is held until reacquire_fixes consecutive
        // ones agree with each other. If they all pass the gate they are applied. If they do not
        // (the INS itself has drifted beyond its covariance, or was mis-initialised), agreeing
        // fixes over at least reacquire_after are the evidence that the prediction is wrong: the
        // position and velocity covariance is widened by the disagreement, then they are applied.
        Held h{fix, m, Eigen::Vector2d(fix.x, fix.y) - e.x.head<2>(), pass};
        if (!held_.empty() && !consistent(held_.back(), h)) held_.clear();
        held_.push_back(std::move(h));
        bool all_pass = true;
        for (const auto& c : held_)
            all_pass = all_pass && c.passed;
        const double span = held_.back().fix.t - held_.front().fix.t;
        const bool enough = static_cast<int>(held_.size()) >= config_.reacquire_fixes &&
                            (all_pass || span >= config_.reacquire_after);
        if (!enough) {
            ++est_.fixes_held;
            std::snprintf(buf, sizeof buf,
                          "fix held: re-acquiring (%zu consistent, Mahalanobis² %.1f)",
                          held_.size(), d2);
            return refuse(buf);
        }
        std::vector<Held> confirmed;
        confirmed.swap(held_);
        if (!all_pass) {
            // The innovations' common drift is a velocity error of the INS; a slide that
            // agrees with itself shows up as one too, but faster than the INS's velocity
            // covariance allows: then it is the fixes that are wrong.
            const Held& a0 = confirmed.front();
            const Held& a1 = confirmed.back();
            const double span_t = std::max(a1.fix.t - a0.fix.t, 1e-3);
            const Eigen::Vector2d slope = (a1.innovation - a0.innovation) / span_t;
            const Eigen::Matrix2d sv = history_.back().p.block<2, 2>(3, 3) +
                                       Eigen::Matrix2d::Identity() * 2.0 * config_.min_fix_sigma *
                                           config_.min_fix_sigma / (span_t * span_t);
            const double slope_d2 = slope.dot(sv.ldlt().solve(slope));
            if (!(slope_d2 <= config_.gate_chi2)) {
                ++est_.fixes_rejected;
                std::snprintf(buf, sizeof buf,
                              "fixes rejected: they agree with each other but drift %.2f m/s "
                              "from the INS (a slide)",
                              slope.norm());
                confirmed.erase(confirmed.begin());  // keep watching the newer ones
                held_.swap(confirmed);
                return refuse(buf);
            }
            // Widen P at the oldest held fix still in the history by what the fixes say.
            std::size_t first = 0;
            while (first < confirmed.size() && confirmed[first].fix.t < history_.front().t - 1e-9)
                ++first;
            if (first == confirmed.size()) return refuse("fix held: re-acquisition too old");
            const Held& last = confirmed.back();
            const Held& from = confirmed[first];
            const std::size_t kf = entryAt(from.fix.t);
            Entry& ef = history_[kf];
            const Eigen::Vector2d nu = Eigen::Vector2d(from.fix.x, from.fix.y) - ef.x.head<2>();
            const double dt = std::max(last.fix.t - from.fix.t, 0.05);
            const Eigen::Vector2d dv = (last.innovation - from.innovation) / dt;
            ef.p.block<2, 2>(0, 0) +=
                nu * nu.transpose() * 4.0 + Eigen::Matrix2d::Identity() * 0.01;
            ef.p.block<2, 2>(3, 3) +=
                dv * dv.transpose() * 4.0 + Eigen::Matrix2d::Identity() * 0.01;
            replayFrom(kf + 1);
            ++est_.relocalisations;
        }
        bool any = false;
        for (const auto& c : confirmed) {
            if (c.fix.t < history_.front().t - 1e-9) continue;
            any = useFix(c.fix, c.m, entryAt(c.fix.t)) || any;
        }
        publish();
        if (!any) return refuse("fix rejected by the innovation gate while re-acquiring");
    }
    if (part) ++est_.fixes_partial;
    if (partial) *partial = part;
    return true;
}

// Re-propagates entries k.. from entry k−1 with their stored inputs, re-applying their stored
// measurements.
void Estimator::replayFrom(std::size_t k) {
    for (; k < history_.size(); ++k) {
        Entry& prev = history_[k - 1];
        Entry& e = history_[k];
        propagate(prev.x, prev.p, e.dt, e.accel, e.x_pred, e.p_pred);
        e.x = e.x_pred;
        e.p = e.p_pred;
        for (const auto& m : e.meas)
            apply(m, e.x, e.p, false);  // gated when they were added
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
