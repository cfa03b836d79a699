#include "kestrel/control/motion_planner.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "kestrel/control/frames.h"

namespace kestrel::control {
namespace {

std::optional<std::string> validateRamp(const RampLimits& r, const char* name) {
    if (!(r.vmax > 0) || !(r.ramp_up_time > 0) || !(r.ramp_down_time > 0))
        return std::string("planner ") + name + ": vmax, ramp_up_time, ramp_down_time must be > 0";
    return std::nullopt;
}

}  // namespace

std::optional<std::string> validate(const MotionPlannerConfig& c) {
    if (auto e = validateRamp(c.linear, "linear")) return e;
    if (auto e = validateRamp(c.yaw, "yaw")) return e;
    if (!(c.velocity_accel > 0) || !(c.velocity_max > 0) || !(c.yaw_rate_accel > 0) ||
        !(c.yaw_rate_max > 0))
        return "planner velocity_accel, velocity_max, yaw_rate_accel, yaw_rate_max must be > 0";
    return std::nullopt;
}

MotionPlanner::MotionPlanner(const MotionPlannerConfig& config) : config_(config) {}

void MotionPlanner::holdAt(double t, const Eigen::Vector3d& position, double yaw) {
    sp_ = Setpoint{};
    sp_.t = t;
    sp_.position = position;
    sp_.yaw = wrapAngle(yaw);
    move_.reset();
    yaw_move_.reset();
    target_ = position;
    velocity_mode_ = false;
}

void MotionPlanner::hold(double t) {
    update(t);
    velocity_mode_ = false;
    const double a_rd = config_.linear.vmax / config_.linear.ramp_down_time;
    const double speed = sp_.velocity.norm();
    startLinear(t, sp_.position + sp_.velocity * (speed / (2 * a_rd)));
    const double ay_rd = config_.yaw.vmax / config_.yaw.ramp_down_time;
    startYaw(t, sp_.yaw_rate * std::abs(sp_.yaw_rate) / (2 * ay_rd));
}

void MotionPlanner::goTo(double t, const Eigen::Vector3d& target) {
    update(t);
    velocity_mode_ = false;
    startLinear(t, target);
}

void MotionPlanner::yawTo(double t, double yaw) {
    update(t);
    startYaw(t, wrapAngle(yaw - sp_.yaw));
}

void MotionPlanner::rotateBy(double t, double delta) {
    update(t);
    startYaw(t, delta);
}

void MotionPlanner::velocity(double t, const Eigen::Vector3d& v, double yaw_rate) {
    update(t);
    if (!velocity_mode_) {
        // Hand over from a move: keep the current setpoint velocity, integrate from here on.
        move_.reset();
        yaw_move_.reset();
        velocity_mode_ = true;
    }
    vel_request_ = v;
    if (vel_request_.norm() > config_.velocity_max)
        vel_request_ *= config_.velocity_max / vel_request_.norm();
    yaw_rate_request_ = std::clamp(yaw_rate, -config_.yaw_rate_max, config_.yaw_rate_max);
    target_.reset();
}

void MotionPlanner::startLinear(double t, const Eigen::Vector3d& target) {
    target_ = target;
    const double a_rd = config_.linear.vmax / config_.linear.ramp_down_time;
    const Eigen::Vector3d p0 = sp_.position, v0 = sp_.velocity;
    // Aim the line so that the braked cross-track motion plus the line end at the target; the
    // braking offset depends on the line, so iterate (converges in a few steps: the offset is
    // small against the move).
    Eigen::Vector3d aim = target;
    LinearMove m;
    m.t0 = t;
    m.p0 = p0;
    for (int i = 0; i < 8; ++i) {
        const Eigen::Vector3d d = aim - p0;
        const double dist = d.norm();
        m.dir = dist > 1e-9 ? Eigen::Vector3d(d / dist)
                            : (v0.norm() > 1e-9 ? Eigen::Vector3d(v0.normalized()) : m.dir);
        const double u = v0.dot(m.dir);
        m.cross_v0 = v0 - u * m.dir;
        const double w = m.cross_v0.norm();
        const Eigen::Vector3d offset = m.cross_v0 * (w / (2 * a_rd));
        aim = target - offset;
    }
    const Eigen::Vector3d d = aim - p0;
    const double dist = d.dot(m.dir);
    m.cross_decel = a_rd;
    m.along = RampProfile(dist, v0.dot(m.dir), config_.linear);
    move_ = m;
}

void MotionPlanner::startYaw(double t, double delta) {
    YawMove y;
    y.t0 = t;
    y.yaw0 = sp_.yaw;
    y.profile = RampProfile(delta, sp_.yaw_rate, config_.yaw);
    yaw_move_ = y;
}

void MotionPlanner::evalLinear(double t) {
    const LinearMove& m = *move_;
    const double tau = t - m.t0;
    const RampSample s = m.along.at(tau);
    Eigen::Vector3d pos = m.p0 + m.dir * s.s;
    Eigen::Vector3d vel = m.dir * s.v;
    Eigen::Vector3d acc = m.dir * s.a;
    const double w = m.cross_v0.norm();
    if (w > 1e-12) {
        const Eigen::Vector3d e = m.cross_v0 / w;
        const double tb = w / m.cross_decel;
        const double tc = std::min(tau, tb);
        pos += e * (w * tc - 0.5 * m.cross_decel * tc * tc);
        if (tau < tb) {
            vel += e * (w - m.cross_decel * tau);
            acc -= e * m.cross_decel;
        }
    }
    sp_.position = pos;
    sp_.velocity = vel;
    sp_.acceleration = acc;
    if (tau >= m.along.duration() && tau >= w / m.cross_decel) {
        sp_.position = *target_;  // residual of the aiming iteration is < 1 µm
        sp_.velocity.setZero();
        sp_.acceleration.setZero();
        move_.reset();
    }
}

void MotionPlanner::evalYaw(double t) {
    const YawMove& y = *yaw_move_;
    const RampSample s = y.profile.at(t - y.t0);
    sp_.yaw = wrapAngle(y.yaw0 + s.s);
    sp_.yaw_rate = s.v;
    if (t - y.t0 >= y.profile.duration()) yaw_move_.reset();
}

Setpoint MotionPlanner::update(double t) {
    if (t < sp_.t) return sp_;
    const double dt = t - sp_.t;
    if (velocity_mode_) {
        // Slew the velocity towards the request, integrate the position (trapezoidal).
        const Eigen::Vector3d dv = vel_request_ - sp_.velocity;
        const double max_dv = config_.velocity_accel * dt;
        const Eigen::Vector3d step =
            dv.norm() > max_dv ? Eigen::Vector3d(dv * (max_dv / dv.norm())) : dv;
        const Eigen::Vector3d v_old = sp_.velocity;
        sp_.velocity += step;
        sp_.acceleration = dt > 0 ? Eigen::Vector3d(step / dt) : Eigen::Vector3d::Zero();
        sp_.position += 0.5 * (v_old + sp_.velocity) * dt;
        const double dr = std::clamp(yaw_rate_request_ - sp_.yaw_rate, -config_.yaw_rate_accel * dt,
                                     config_.yaw_rate_accel * dt);
        const double r_old = sp_.yaw_rate;
        sp_.yaw_rate += dr;
        sp_.yaw = wrapAngle(sp_.yaw + 0.5 * (r_old + sp_.yaw_rate) * dt);
    } else {
        if (move_) evalLinear(t);
        if (yaw_move_) evalYaw(t);
    }
    sp_.t = t;
    sp_.moving = velocity_mode_ || move_.has_value() || yaw_move_.has_value();
    return sp_;
}

}  // namespace kestrel::control
