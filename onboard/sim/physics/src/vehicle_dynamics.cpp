#include "kestrel/sim/vehicle_dynamics.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "kestrel/sensors/frames.h"

namespace kestrel::sim {

std::optional<std::string> validate(const VehicleConfig& c) {
    if (!(c.mass > 0)) return "vehicle.mass must be > 0";
    if (!(c.gravity > 0)) return "vehicle.gravity must be > 0";
    if (!(c.hover_throttle > 0 && c.hover_throttle <= 1))
        return "vehicle.hover_throttle must be in (0, 1]";
    if (!(c.attitude_time_constant > 0)) return "vehicle.attitude_time_constant must be > 0";
    if (!(c.max_tilt > 0 && c.max_tilt < std::numbers::pi / 2))
        return "vehicle.max_tilt must be in (0, pi/2)";
    if (!(c.max_tilt_rate > 0)) return "vehicle.max_tilt_rate must be > 0";
    if (!(c.yaw_rate_time_constant > 0)) return "vehicle.yaw_rate_time_constant must be > 0";
    if (!(c.max_yaw_rate > 0)) return "vehicle.max_yaw_rate must be > 0";
    if (!(c.motor_time_constant > 0)) return "vehicle.motor_time_constant must be > 0";
    if (!(c.drag_coefficient >= 0)) return "vehicle.drag_coefficient must be >= 0";
    if (!(c.gear_height > 0)) return "vehicle.gear_height must be > 0";
    if (!(c.rotor_radius > 0 && c.rotor_radius < c.gear_height))
        return "vehicle.rotor_radius must be in (0, gear_height)";
    if (!(c.radius >= c.rotor_radius)) return "vehicle.radius must be >= rotor_radius";
    if (c.rotors < 1) return "vehicle.rotors must be >= 1";
    if (!(c.max_landing_speed > 0)) return "vehicle.max_landing_speed must be > 0";
    if (!(c.ground_probe_range > 0)) return "vehicle.ground_probe_range must be > 0";
    if (!(c.initial_height >= 0)) return "vehicle.initial_height must be >= 0";
    return std::nullopt;
}

VehicleDynamics::VehicleDynamics(const VehicleConfig& config, const BatteryConfig& battery,
                                 const World& world, const Eigen::Vector3d& feet_position,
                                 double yaw)
    : config_(config), world_(world), battery_(battery) {
    if (auto err = validate(config)) throw std::invalid_argument(*err);
    if (auto err = validate(battery)) throw std::invalid_argument(*err);
    max_thrust_ = config_.mass * config_.gravity / config_.hover_throttle;
    const auto ground = groundBelow(feet_position + Eigen::Vector3d(0, 0, config_.gear_height));
    if (!ground) {
        std::ostringstream os;
        os << "no ground below the take-off position (" << feet_position.x() << ", "
           << feet_position.y() << ", " << feet_position.z() << ")";
        throw std::invalid_argument(os.str());
    }
    state_.position = {feet_position.x(), feet_position.y(),
                       *ground + config_.gear_height + config_.initial_height};
    if (config_.initial_height > 0) {
        state_.landed = false;
        state_.thrust = weight();
    }
    state_.ground_z = ground;
    state_.yaw = frames::wrapAngle(yaw);
}

std::optional<double> VehicleDynamics::groundBelow(const Eigen::Vector3d& centre) const {
    const auto hit = world_.cast(centre, Eigen::Vector3d(0, 0, -1), config_.ground_probe_range);
    if (!hit) return std::nullopt;
    return hit->point.z();
}

std::optional<double> VehicleDynamics::clearance() const {
    if (!state_.ground_z) return std::nullopt;
    return std::max(0.0, state_.position.z() - config_.gear_height - *state_.ground_z);
}

bool VehicleDynamics::touchesEnvironment(const Eigen::Matrix3d& r, double margin) const {
    const Eigen::Vector3d& p = state_.position;
    const double sphere = config_.rotor_radius + margin;
    if (world_.intersectsSphere(p, sphere)) return true;
    const double arm = config_.radius - config_.rotor_radius;
    if (arm <= 0) return false;
    for (int i = 0; i < config_.rotors; ++i) {
        // Rotors of a hexacopter in "+"-less (x) layout: first one 30° off the nose.
        const double a = (i + 0.5) * 2.0 * std::numbers::pi / config_.rotors;
        const Eigen::Vector3d rotor =
            p + r * Eigen::Vector3d(arm * std::cos(a), arm * std::sin(a), 0);
        if (world_.intersectsSphere(rotor, sphere)) return true;
    }
    return false;
}

bool VehicleDynamics::touchesWithin(double margin) const {
    return touchesEnvironment(frames::bodyToWorld(state_.roll, state_.pitch, state_.yaw), margin);
}

double VehicleDynamics::extentClearance(double at_most, double tolerance) const {
    const Eigen::Matrix3d r = frames::bodyToWorld(state_.roll, state_.pitch, state_.yaw);
    if (!touchesEnvironment(r, at_most)) return at_most;
    // Bisection on the margin: `lo` never touches (or is 0), `hi` always does.
    double lo = 0, hi = at_most;
    if (touchesEnvironment(r, 0)) return 0;
    while (hi - lo > tolerance) {
        const double mid = 0.5 * (lo + hi);
        (touchesEnvironment(r, mid) ? hi : lo) = mid;
    }
    return lo;
}

void VehicleDynamics::step(double dt, double t_end, const sensors::VehicleCommand& command,
                           const Eigen::Vector3d& wind, std::vector<SimEvent>& events) {
    VehicleState& s = state_;

    // 1. Motors: armed, battery left, not crashed.
    s.motors_on = command.armed && !battery_.empty() && !s.crashed;
    const bool flying_commands = s.motors_on && !s.landed;
    const double throttle = s.motors_on ? std::clamp(command.throttle, 0.0, 1.0) : 0.0;
    s.thrust +=
        (throttle * max_thrust_ - s.thrust) * (1.0 - std::exp(-dt / config_.motor_time_constant));
    if (!s.motors_on && s.thrust < 1e-6) s.thrust = 0;

    // 2. Attitude: the flight controller's response, limited first-order lag. On the ground the
    //    vehicle sits level on its feet; with motors off it no longer tracks commands.
    if (s.landed) {
        s.roll = s.pitch = 0;
        s.roll_rate = s.pitch_rate = s.yaw_rate = 0;
    } else {
        const double roll_target =
            flying_commands ? std::clamp(command.roll, -config_.max_tilt, config_.max_tilt)
                            : s.roll;
        const double pitch_target =
            flying_commands ? std::clamp(command.pitch, -config_.max_tilt, config_.max_tilt)
                            : s.pitch;
        const double yaw_target =
            flying_commands
                ? std::clamp(command.yaw_rate, -config_.max_yaw_rate, config_.max_yaw_rate)
                : 0.0;
        // Exact first-order step (unlimited), then the flight controller's rate limit.
        const double k = (1.0 - std::exp(-dt / config_.attitude_time_constant)) / dt;
        const auto rate = [&](double target, double angle) {
            return std::clamp(k * (target - angle), -config_.max_tilt_rate, config_.max_tilt_rate);
        };
        s.roll_rate = rate(roll_target, s.roll);
        s.pitch_rate = rate(pitch_target, s.pitch);
        s.roll += s.roll_rate * dt;
        s.pitch += s.pitch_rate * dt;
        s.yaw_rate +=
            (yaw_target - s.yaw_rate) * (1.0 - std::exp(-dt / config_.yaw_rate_time_constant));
        s.yaw = frames::wrapAngle(s.yaw + s.yaw_rate * dt);
    }
    const Eigen::Matrix3d r = frames::bodyToWorld(s.roll, s.pitch, s.yaw);

    // 3. Forces.
    const Eigen::Vector3d thrust = r.col(2) * s.thrust;
    const Eigen::Vector3d air = s.velocity - wind;
    const Eigen::Vector3d drag = -config_.drag_coefficient * air.norm() * air;
    const Eigen::Vector3d gravity(0, 0, -weight());
    const Eigen::Vector3d force = thrust + gravity + drag;

    // 4. Landed: stays put until the vertical thrust lifts the weight.
    if (s.landed && thrust.z() <= weight()) {
        s.velocity.setZero();
        s.acceleration.setZero();
    } else {
        s.landed = false;
        s.acceleration = force / config_.mass;
        s.velocity += s.acceleration * dt;
        s.position += s.velocity * dt;
    }

    // 5. Ground contact with whatever lies below (platforms and pits included).
    s.ground_z = groundBelow(s.position + Eigen::Vector3d(0, 0, config_.gear_height));
    if (s.ground_z && s.position.z() - config_.gear_height <= *s.ground_z) {
        const double impact = -s.velocity.z();
        s.position.z() = *s.ground_z + config_.gear_height;
        if (s.velocity.z() < 0) s.velocity.z() = 0;
        if (!s.landed && !s.crashed && impact > config_.max_landing_speed) {
            s.crashed = true;
            std::ostringstream os;
            os.precision(3);
            os << "hard landing at " << impact << " m/s at (" << s.position.x() << ", "
               << s.position.y() << ", " << s.position.z() << "): motors stopped";
            events.push_back({t_end, EventKind::Collision, EventLevel::Fatal, os.str()});
        }
        if (r.col(2).z() * s.thrust <= weight() || s.crashed || !s.motors_on) {
            s.landed = true;
            s.velocity.setZero();
            s.acceleration.setZero();
            s.roll = s.pitch = 0;
            s.roll_rate = s.pitch_rate = s.yaw_rate = 0;
        }
    }

    // 6. Collision with the environment while airborne.
    if (!s.landed && !s.crashed && touchesEnvironment(r)) {
        s.crashed = true;
        s.motors_on = false;
        s.velocity.x() = s.velocity.y() = 0;
        s.velocity.z() = std::min(0.0, s.velocity.z());
        std::ostringstream os;
        os.precision(3);
        os << "collision at (" << s.position.x() << ", " << s.position.y() << ", " << s.position.z()
           << "): motors stopped";
        events.push_back({t_end, EventKind::Collision, EventLevel::Fatal, os.str()});
    }

    // 7. Battery.
    battery_.drain(dt, s.thrust / weight());
    if (battery_.empty() && !battery_reported_) {
        battery_reported_ = true;
        events.push_back(
            {t_end, EventKind::BatteryEmpty, EventLevel::Fatal, "battery empty: motors stopped"});
    }
}

}  // namespace kestrel::sim
