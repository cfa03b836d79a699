#include "kestrel/control/controller.h"

#include <algorithm>
#include <cmath>

#include "kestrel/control/frames.h"

namespace kestrel::control {

const char* controllerModeName(ControllerMode m) {
    return m == ControllerMode::Thesis ? "thesis" : "kestrel";
}

std::optional<ControllerMode> parseControllerMode(const std::string& name) {
    if (name == "kestrel") return ControllerMode::Kestrel;
    if (name == "thesis") return ControllerMode::Thesis;
    return std::nullopt;
}

std::optional<std::string> validate(const ControllerConfig& c) {
    if (!(c.gravity > 0)) return "controller gravity must be > 0";
    const ThesisGains& t = c.thesis;
    if (!(t.kp_vel >= 0 && t.kd_acc >= 0 && t.ki_pos >= 0 && t.kii_pos >= 0 && t.ii_limit >= 0))
        return "controller thesis gains must be >= 0";
    if (!(t.max_angle > 0 && t.max_angle < 0.6))
        return "controller thesis max_angle must be in (0, 0.6)";
    if (!(t.hover_throttle > 0 && t.hover_throttle < 1))
        return "controller thesis hover_throttle must be in (0, 1)";
    for (const PidConfig* p : {&t.angle, &t.yaw, &t.height})
        if (auto e = validate(*p)) return "controller thesis " + *e;
    const KestrelGains& k = c.kestrel;
    if (!(k.kp_pos.minCoeff() >= 0) || !(k.max_velocity_correction > 0))
        return "controller kestrel kp_pos must be >= 0 and max_velocity_correction > 0";
    for (const PidConfig* p : {&k.vel_xy, &k.vel_z})
        if (auto e = validate(*p)) return "controller kestrel " + *e;
    if (!(k.max_tilt > 0 && k.max_tilt < 0.6))
        return "controller kestrel max_tilt must be in (0, 0.6)";
    if (!(k.kp_yaw >= 0) || !(k.max_yaw_rate > 0))
        return "controller kestrel kp_yaw must be >= 0 and max_yaw_rate > 0";
    if (!(0 <= k.min_throttle && k.min_throttle < k.max_throttle && k.max_throttle <= 1))
        return "controller kestrel needs 0 <= min_throttle < max_throttle <= 1";
    if (auto e = validate(c.hover)) return "controller " + *e;
    return std::nullopt;
}

Controller::Controller(const ControllerConfig& config) : config_(config), hover_(config.hover) {
    for (int i = 0; i < 2; ++i)
        vel_[i] = Pid(config.kestrel.vel_xy);
    vel_[2] = Pid(config.kestrel.vel_z);
    for (auto& a : angle_)
        a = Pid(config.thesis.angle);
    yaw_ = Pid(config.thesis.yaw);
    height_ = Pid(config.thesis.height);
    terms_.mode = config.mode;
}

void Controller::reset() {
    for (auto& v : vel_)
        v.reset();
    for (auto& a : angle_)
        a.reset();
    yaw_.reset();
    height_.reset();
    ii_integral_[0] = ii_integral_[1] = 0;
    const ControllerMode m = terms_.mode;
    terms_ = ControlTerms{};
    terms_.mode = m;
}

void Controller::setMode(ControllerMode mode) {
    if (mode == config_.mode) return;
    config_.mode = mode;
    reset();
    terms_.mode = mode;
}

double Controller::hover() const {
    return config_.mode == ControllerMode::Thesis ? config_.thesis.hover_throttle : hover_.hover();
}

sensors::VehicleCommand Controller::update(const ControlInput& in) {
    sensors::VehicleCommand cmd =
        config_.mode == ControllerMode::Thesis ? updateThesis(in) : updateKestrel(in);
    cmd.t = in.t;
    cmd.armed = true;
    hover_.update(in.dt, cmd.throttle, in.specific_force, in.airborne);
    last_throttle_ = cmd.throttle;
    return cmd;
}

sensors::VehicleCommand Controller::updateKestrel(const ControlInput& in) {
    const KestrelGains& g = config_.kestrel;
    const Setpoint& sp = in.setpoint;
    Eigen::Vector3d a_cmd;
    for (int i = 0; i < 3; ++i) {
        PidTerms& pt = terms_.pos[i];
        pt = PidTerms{};
        pt.error = sp.position(i) - in.position(i);
        pt.p = g.kp_pos(i) * pt.error;
        pt.out = std::clamp(pt.p, -g.max_velocity_correction, g.max_velocity_correction);
        pt.saturated = pt.out != pt.p;
        const double v_cmd = sp.velocity(i) + pt.out;
        terms_.vel[i] = vel_[i].update(v_cmd - in.velocity(i), in.dt);
        a_cmd(i) = sp.acceleration(i) + terms_.vel[i].out;
    }
    // Thrust vector: what the rotors must provide per unit mass (gravity compensated).
    Eigen::Vector3d thrust = a_cmd + Eigen::Vector3d(0, 0, config_.gravity);
    thrust.z() = std::max(thrust.z(), 0.2 * config_.gravity);  // never ask to fall freely
    double tx = std::atan2(thrust.x(), thrust.z());
    double ty = std::atan2(thrust.y(), thrust.z());
    if (in.avoidance_tilt) {
        // PieEye overrides the horizontal loop through the angular stage.
        tx = in.avoidance_tilt->x();
        ty = in.avoidance_tilt->y();
        for (int i = 0; i < 2; ++i)
            vel_[i].reset();
    }
    const double tilt = std::hypot(tx, ty);
    if (tilt > g.max_tilt) {
        tx *= g.max_tilt / tilt;
        ty *= g.max_tilt / tilt;
    }
    terms_.accel_cmd = a_cmd;
    sensors::VehicleCommand cmd;
    double roll = 0, pitch = 0;
    tiltToRollPitch(tx, ty, in.yaw, roll, pitch);
    cmd.roll = roll;
    cmd.pitch = pitch;
    terms_.target_roll = roll;
    terms_.target_pitch = pitch;
    // The vertical component must stay thrust.z(): |t| = t_z / (cos(tx) cos(ty)) approximately.
    const double vertical = thrust.z() / (std::cos(tx) * std::cos(ty));
    terms_.hover = hover_.hover();
    cmd.throttle =
        std::clamp(terms_.hover * vertical / config_.gravity, g.min_throttle, g.max_throttle);
    cmd.yaw_rate = yawRate(in);
    return cmd;
}

double Controller::yawRate(const ControlInput& in) {
    const double err = wrapAngle(in.setpoint.yaw - in.yaw);
    PidTerms& y = terms_.yaw;
    if (config_.mode == ControllerMode::Thesis) {
        y = yaw_.update(err, in.dt);
        return y.out;
    }
    const KestrelGains& g = config_.kestrel;
    y = PidTerms{};
    y.error = err;
    y.p = g.kp_yaw * err;
    const double raw = in.setpoint.yaw_rate + y.p;
    y.out = std::clamp(raw, -g.max_yaw_rate, g.max_yaw_rate);
    y.saturated = y.out != raw;
    return y.out;
}

sensors::VehicleCommand Controller::updateThesis(const ControlInput& in) {
    const ThesisGains& g = config_.thesis;
    const Setpoint& sp = in.setpoint;
    // Positional P(I+I²)D, eq. 5.1, per world axis → target tilt.
    double tilt[2];
    for (int i = 0; i < 2; ++i) {
        PositionalTerms& t = terms_.positional[i];
        t.vel_error = sp.velocity(i) - in.velocity(i);
        t.acc_error = sp.acceleration(i) - in.acceleration(i);
        t.pos_error = sp.position(i) - in.position(i);
        t.p = g.kp_vel * t.vel_error;
        t.d = g.kd_acc * t.acc_error;
        t.i = g.ki_pos * t.pos_error;
        const double unsat = t.p + t.d + t.i + ii_integral_[i];
        // Clamping anti-windup on the ∫Pos term (the seed capped outputs; without this the
        // I² term winds up during the 5 s ramps).
        if (!(std::abs(unsat) >= g.max_angle && unsat * t.pos_error > 0))
            ii_integral_[i] += g.kii_pos * t.pos_error * in.dt;
        ii_integral_[i] = std::clamp(ii_integral_[i], -g.ii_limit, g.ii_limit);
        t.ii = ii_integral_[i];
        t.out = std::clamp(t.p + t.d + t.i + t.ii, -g.max_angle, g.max_angle);
        tilt[i] = t.out;
    }
    if (in.avoidance_tilt) {
        tilt[0] =
            std::clamp(in.avoidance_tilt->x(), -config_.kestrel.max_tilt, config_.kestrel.max_tilt);
        tilt[1] =
            std::clamp(in.avoidance_tilt->y(), -config_.kestrel.max_tilt, config_.kestrel.max_tilt);
        ii_integral_[0] = ii_integral_[1] = 0;
    }
    double target_roll = 0, target_pitch = 0;
    tiltToRollPitch(tilt[0], tilt[1], in.yaw, target_roll, target_pitch);
    terms_.target_roll = target_roll;
    terms_.target_pitch = target_pitch;
    // Angular PID on the orientation sensor.
    terms_.angle[0] = angle_[0].update(target_roll - in.roll, in.dt);
    terms_.angle[1] = angle_[1].update(target_pitch - in.pitch, in.dt);
    sensors::VehicleCommand cmd;
    cmd.roll = target_roll + terms_.angle[0].out;
    cmd.pitch = target_pitch + terms_.angle[1].out;
    cmd.yaw_rate = yawRate(in);
    // Height PID → throttle around the nominal hover (D on the vertical speed).
    terms_.height =
        height_.update(sp.position.z() - in.height, in.dt, in.velocity.z() - sp.velocity.z());
    cmd.throttle = std::clamp(g.hover_throttle + terms_.height.out, 0.0, 1.0);
    terms_.hover = g.hover_throttle;
    return cmd;
}

}  // namespace kestrel::control
