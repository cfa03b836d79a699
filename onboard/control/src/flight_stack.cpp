#include "kestrel/control/flight_stack.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "kestrel/control/frames.h"

namespace kestrel::control {
namespace {

std::string fmt(const char* f, double a, double b = 0) {
    char buf[160];
    std::snprintf(buf, sizeof buf, f, a, b);
    return buf;
}

}  // namespace

std::optional<std::string> validate(const FlightStackConfig& c) {
    if (auto e = validate(c.height)) return e;
    if (auto e = validate(c.estimator)) return e;
    if (auto e = validate(c.planner)) return e;
    if (auto e = validate(c.controller)) return e;
    if (auto e = validate(c.pie_eye)) return e;
    if (auto e = validate(c.imu_validator)) return e;
    if (c.geofence && !(c.geofence->min.array() < c.geofence->max.array()).all())
        return "flight geofence min must be < max on every axis";
    if (!(c.max_goto_distance > 0)) return "flight max_goto_distance must be > 0";
    if (!(c.speed_limit_slew > 0)) return "flight speed_limit_slew must be > 0";
    if (!(c.min_takeoff_height > 0 && c.min_takeoff_height < c.max_takeoff_height))
        return "flight needs 0 < min_takeoff_height < max_takeoff_height";
    if (!(c.vel_timeout > 0) || !(c.imu_timeout > 0)) return "flight timeouts must be > 0";
    if (!(c.failsafe_throttle_drop >= 0 && c.failsafe_throttle_drop < 0.3))
        return "flight failsafe_throttle_drop must be in [0, 0.3)";
    if (!(c.gear_height > 0) || !(c.touchdown_margin > 0) || !(c.touchdown_time >= 0) ||
        !(c.land_below_ground >= 0) || !(c.land_retarget > 0))
        return "flight gear_height, touchdown_margin, land_retarget must be > 0, touchdown_time, "
               "land_below_ground >= 0";
    if (!(c.blind_landing_height > 0) || !(c.blind_landing_drop > 0 && c.blind_landing_drop < 0.2))
        return "flight blind_landing_height must be > 0 and blind_landing_drop in (0, 0.2)";
    if (!(c.sonar_height_sigma > 0) || !(c.baro_height_sigma > 0))
        return "flight height sigmas must be > 0";
    return std::nullopt;
}

const char* flightStateName(FlightState s) {
    switch (s) {
        case FlightState::Landed:
            return "landed";
        case FlightState::TakeOff:
            return "takeoff";
        case FlightState::Hold:
            return "hold";
        case FlightState::Goto:
            return "goto";
        case FlightState::Vel:
            return "vel";
        case FlightState::Land:
            return "land";
        case FlightState::EStop:
            return "estop";
    }
    return "?";
}

FlightStack::FlightStack(const FlightStackConfig& config)
    : config_(config),
      height_(config.height),
      estimator_(config.estimator),
      planner_(config.planner),
      controller_(config.controller),
      pie_eye_(config.pie_eye),
      imu_check_(config.imu_validator) {
    if (auto e = validate(config)) throw std::invalid_argument(*e);
    last_cmd_ = disarmed();
}

bool FlightStack::airborne() const {
    return state_ == FlightState::TakeOff || state_ == FlightState::Hold ||
           state_ == FlightState::Goto || state_ == FlightState::Vel || state_ == FlightState::Land;
}

void FlightStack::emit(EventLevel level, std::string text) {
    events_.push_back({now_, level, std::move(text)});
}

std::vector<FlightEvent> FlightStack::takeEvents() {
    std::vector<FlightEvent> out;
    out.swap(events_);
    return out;
}

void FlightStack::setState(FlightState s) {
    if (s != FlightState::Goto) route_.clear();
    if (s == state_) return;
    state_ = s;
    status_.state = s;
}

sensors::VehicleCommand FlightStack::disarmed() const {
    sensors::VehicleCommand c;
    c.t = now_;
    c.armed = false;
    return c;
}

// Table 5.2: level trim, throttle slightly below hover: a slow, controlled descent.
sensors::VehicleCommand FlightStack::failsafeCommand() const {
    sensors::VehicleCommand c;
    c.t = now_;
    c.armed = true;
    c.throttle = std::max(0.0, controller_.hover() - config_.failsafe_throttle_drop);
    return c;
}

double FlightStack::groundZ() const {
    const HeightEstimate& h = status_.height;
    if (std::isfinite(h.above_ground)) return estimator_.estimate().position.z() - h.above_ground;
    return h.floor_offset;
}

void FlightStack::setObstaclePoints(std::vector<Eigen::Vector3d> points) {
    obstacle_points_ = std::move(points);
}

sensors::VehicleCommand FlightStack::update(const sensors::SensorFrame& frame,
                                            const std::optional<PositionFix>& fix) {
    now_ = frame.t;
    status_.t = now_;
    const Estimate& est = estimator_.estimate();
    const double roll = last_imu_ ? last_imu_->roll : 0.0;
    const double pitch = last_imu_ ? last_imu_->pitch : 0.0;
    if (frame.sonar) {
        // Where the floor below is seen, while the position is held by fixes (floor memory).
        std::optional<Eigen::Vector2d> place;
        if (!est.coasting) place = est.position.head<2>();
        height_.addSonar(*frame.sonar, roll, pitch, est.velocity.z(), est.velocity.head<2>().norm(),
                         place);
    }
    if (frame.baro) height_.addBaro(*frame.baro);
    const bool height_was_healthy = status_.height.healthy;
    const HeightSource source_before = status_.height.source;
    status_.height = height_.update(now_);
    if (airborne() && source_before == HeightSource::Sonar &&
        status_.height.source == HeightSource::Baro)
        emit(EventLevel::Warning, status_.height.ramp ? "ramped floor: height from barometer"
                                                      : "sonar out of range or lost: height from "
                                                        "barometer");
    if (airborne() && source_before == HeightSource::Baro &&
        status_.height.source == HeightSource::Sonar)
        emit(EventLevel::Info, "height from sonar again");
    if (airborne() && height_was_healthy && !status_.height.healthy)
        emit(EventLevel::Error, "height lost (sonar and barometer): descending below hover");
    if (airborne() && !height_was_healthy && status_.height.healthy && status_.height.t > 0)
        emit(EventLevel::Info,
             std::string("height restored from ") + heightSourceName(status_.height.source));
    status_.failsafes.height_lost = !status_.height.healthy;

    status_.fix_arrived = fix.has_value();
    status_.fix_used = false;
    if (fix) {
        PositionFix f = *fix;
        if (!config_.use_fix_z) f.z.reset();
        std::string why;
        bool partial = false;
        const bool used = estimator_.addFix(f, &why, &partial);
        status_.fix_used = used;
        status_.fix_note = used ? (partial ? "partial: degenerate direction dropped" : "") : why;
        // Table 5.2 "Localisation Error": a fix that cannot be used (degenerate, unmatched, or
        // disagreeing with the INS beyond the gate) → INS only. Announced once.
        if (!used && !fix_degenerate_reported_ && airborne()) {
            emit(EventLevel::Warning, "localisation error: INS only (" + why + ")");
            fix_degenerate_reported_ = true;
        }
        if (used && partial && !partial_reported_ && airborne()) {
            emit(EventLevel::Warning,
                 "localisation degraded: degenerate geometry, updating only along the "
                 "constrained direction");
            partial_reported_ = true;
        }
        if (used && !partial) partial_reported_ = false;
        // Restored only after usable fixes for localisation_restore_time: a flapping source
        // (some scans matched, most not) stays one error, not a message per scan.
        if (!used) loc_good_since_.reset();
        if (used && fix_degenerate_reported_) {
            if (!loc_good_since_) loc_good_since_ = now_;
            if (now_ - *loc_good_since_ >= config_.localisation_restore_time) {
                emit(EventLevel::Info, "localisation restored");
                fix_degenerate_reported_ = false;
                loc_good_since_.reset();
            }
        }
    }
    if (frame.lidar) {
        status_.pie_eye = pie_eye_.update(*frame.lidar, pieEyeContext());
        if (airborne() && state_ != FlightState::Land) {
            for (auto& w : status_.pie_eye.warnings)
                emit(EventLevel::Warning, std::move(w));
            const PieEyeEvent e = status_.pie_eye.event;
            // The motion a push interrupts: on Clear, that one is given up (the seed's rule); a
            // goal commanded since the push began (the operator's answer to it) stands.
            if (e == PieEyeEvent::Breach) pushed_goal_ = {state_, planner_.target()};
            const bool same_goal = pushed_goal_ && pushed_goal_->first == state_ &&
                                   pushed_goal_->second == planner_.target();
            // Stop: the commanded motion is blocked, or avoidance has nowhere known to go.
            const bool moving = state_ == FlightState::Goto || state_ == FlightState::Vel;
            if ((e == PieEyeEvent::Clear && same_goal) || (e == PieEyeEvent::Stop && moving))
                handleAvoidance();
            if (e == PieEyeEvent::Clear) pushed_goal_.reset();
        }
        status_.pie_eye.warnings.clear();
    }
    status_.vertical = verticalGuard(config_.vertical_guard, est.position, obstacle_points_);

    // Height into the estimator once per new sonar/baro sample (not once per IMU step: the same
    // sample repeated would be over-trusted).
    if ((frame.sonar || frame.baro) && status_.height.healthy) {
        const double sigma = status_.height.source == HeightSource::Sonar
                                 ? config_.sonar_height_sigma
                                 : config_.baro_height_sigma;
        estimator_.addHeight(status_.height.height, sigma * sigma);
    }
    std::optional<std::string> imu_bad;
    if (frame.imu) imu_bad = imu_check_.check(*frame.imu);
    if (frame.imu && imu_bad) {
        // Table 5.2 orientation-sensor fault: the sample is dropped like a missing one, so the
        // IMU timeout below levels the trim if the garbage lasts.
        if (!status_.failsafes.imu_implausible && airborne())
            emit(EventLevel::Warning, "orientation sensor implausible (" + *imu_bad +
                                          "): sample dropped, level trim if it lasts");
        status_.failsafes.imu_implausible = true;
    }
    if (frame.imu && !imu_bad) {
        status_.failsafes.imu_implausible = false;
        if (last_imu_t_ && now_ - *last_imu_t_ > config_.imu_timeout && airborne())
            emit(EventLevel::Info, "IMU restored");
        last_imu_ = *frame.imu;
        last_imu_t_ = frame.imu->t;
        // The height's baro-inertial reference: the specific force's world z minus g (yaw
        // does not enter), independent of the estimator, which is fused with the height.
        const sensors::ImuSample& m = *frame.imu;
        const double az =
            (bodyToWorld(m.roll, m.pitch, 0.0) * Eigen::Vector3d(m.ax, m.ay, m.az)).z() -
            config_.estimator.gravity;
        height_.addAccel(m.t, az, status_.command.armed, est.velocity.z());
        estimator_.addImu(*frame.imu);
        controlStep(now_, *frame.imu);
        status_.failsafes.imu_lost = false;
    }
    status_.estimate = estimator_.estimate();
    status_.failsafes.localisation_lost = airborne() && status_.estimate.coasting;

    sensors::VehicleCommand cmd;
    if (state_ == FlightState::Landed || state_ == FlightState::EStop) {
        cmd = disarmed();
    } else if (!last_imu_t_ || now_ - last_cmd_t_ > config_.imu_timeout) {
        if (!status_.failsafes.imu_lost)
            emit(EventLevel::Error, "IMU timeout: level trim, throttle below hover");
        status_.failsafes.imu_lost = true;
        cmd = failsafeCommand();
    } else if (!status_.height.healthy) {
        cmd = last_cmd_;  // attitude from the loops, but no height: descend slowly
        cmd.throttle = failsafeCommand().throttle;
        cmd.t = now_;
    } else {
        cmd = last_cmd_;  // computed at the last IMU sample, younger than imu_timeout
        cmd.t = now_;
    }
    status_.command = cmd;
    return cmd;
}

// The landing target comes from the ground known when LAND came: the floor offset when the
// sonar was out. When the sonar then sees the ground elsewhere (it came back after a blind
// start; a regained lock re-seated the floor offset on a baro height that was off by the
// ground effect), the descent follows the measured ground. Otherwise the vehicle reaches the
// stale target, well above the real floor, and hovers there until the battery is gone (the
// fault campaign's sonar timeout cleared mid-descent did exactly that).
void FlightStack::retargetLanding(double t) {
    if (!std::isfinite(status_.height.above_ground)) return;
    const double want = groundZ() + config_.gear_height - config_.land_below_ground;
    if (std::abs(want - land_target_z_) <= config_.land_retarget) return;
    land_target_z_ = want;
    const Setpoint& now = planner_.current();
    planner_.goTo(t, Eigen::Vector3d(now.position.x(), now.position.y(), want));
    if (land_retargeted_) return;  // once per landing: the estimate settling moves it again
    land_retargeted_ = true;
    emit(EventLevel::Info, fmt("landing: the sonar sees the ground at %.2f m, descending to it",
                               want + config_.land_below_ground - config_.gear_height));
}

PieEyeContext FlightStack::pieEyeContext() const {
    // The map is in the world frame, PieEye in the heading frame: shift to the estimate and
    // turn by the estimated yaw (an error in either is an error in the map-filled slices).
    PieEyeContext c;
    const Estimate& est = estimator_.estimate();
    const double cy = std::cos(est.yaw), sy = std::sin(est.yaw);
    c.map_points.reserve(obstacle_points_.size());
    for (const Eigen::Vector3d& p : obstacle_points_) {
        const Eigen::Vector3d d = p - est.position;
        c.map_points.emplace_back(cy * d.x() + sy * d.y(), -sy * d.x() + cy * d.y(), d.z());
    }
    // The commanded motion: a GOTO's way to its target (from the first instant, before the ramp
    // has any speed), VEL's setpoint velocity.
    Eigen::Vector2d v = status_.setpoint.velocity.head<2>();
    std::optional<Eigen::Vector3d> end = planner_.target();
    std::size_t legs_after = route_.size();
    // At a route's corner the leg just flown has no way left: the motion is the next leg's (a
    // vehicle between two legs is not holding, and the seed's push for a holding vehicle would
    // fire at every corner near an obstacle — a doorway's jambs).
    if (state_ == FlightState::Goto && end && !route_.empty() &&
        (*end - planner_.current().position).head<2>().norm() <= 0.05) {
        end = route_.front();
        legs_after = route_.size() - 1;
    }
    if (state_ == FlightState::Goto && end) v = (*end - planner_.current().position).head<2>();
    if ((state_ == FlightState::Goto || state_ == FlightState::Vel) && v.norm() > 0.05)
        c.intent = Eigen::Vector2d(cy * v.x() + sy * v.y(), -sy * v.x() + cy * v.y()).normalized();
    // A leg that ends at a corner (the vehicle turns there, on to the next): what lies beyond
    // the corner is not in its way. The last leg, and any GOTO, ends where the vehicle then
    // holds, and a holding vehicle inside PieEye's first level is pushed out of it: such a
    // target is stopped short as before (the motion's way is unbounded for PieEye).
    if (state_ == FlightState::Goto && end && legs_after > 0)
        c.remaining = (*end - est.position).head<2>().norm();
    return c;
}

Setpoint FlightStack::scaledSetpoint(double t) {
    Setpoint sp = planner_.update(plan_t_);
    sp.t = t;
    // d/dt of rate · v(plan time): rate² · a + d(rate)/dt · v, so slowing down is fed forward.
    sp.acceleration = plan_rate_ * plan_rate_ * sp.acceleration + plan_rate_dot_ * sp.velocity;
    sp.velocity *= plan_rate_;
    sp.yaw_rate *= plan_rate_;
    return sp;
}

void FlightStack::handleAvoidance() {
    // Clear: the new waypoint is where the vehicle is now, not where it was going.
    const Estimate& est = estimator_.estimate();
    planner_.holdAt(plan_t_, est.position, planner_.current().yaw);
    controller_.reset();
    if (state_ == FlightState::Goto || state_ == FlightState::Vel || state_ == FlightState::TakeOff)
        setState(FlightState::Hold);
}

void FlightStack::advancePlanClock(double t) {
    // PieEye's speed limit towards Unknown space: the planner runs on its own clock, slowed by
    // plan_rate_ (velocity × rate, acceleration × rate²), so the move keeps its path and its
    // ramps and is only flown slower; the rate slews, so the velocity never steps.
    double want = 1.0;
    const PieEyeResult& pe = status_.pie_eye;
    const double v = planner_.current().velocity.head<2>().norm();
    if (airborne() && pe.speed_limit && now_ - pe.t < 0.2 && v > *pe.speed_limit)
        want = *pe.speed_limit / v;
    const double dt = plan_real_t_ > -1e8 ? std::max(0.0, t - plan_real_t_) : 0.0;
    if (plan_real_t_ < -1e8) plan_t_ = t;
    const double step = config_.speed_limit_slew * dt;
    const double rate = std::clamp(want, plan_rate_ - step, plan_rate_ + step);
    plan_rate_dot_ = dt > 0 ? (rate - plan_rate_) / dt : 0.0;
    plan_rate_ = rate;
    plan_t_ += plan_rate_ * dt;
    plan_real_t_ = t;
}

void FlightStack::controlStep(double t, const sensors::ImuSample& imu) {
    advancePlanClock(t);
    const double pt = plan_t_;  // the planner's clock (advancePlanClock)
    if (!airborne()) {
        // On the ground (or estopped): keep the setpoint on the vehicle, loops at rest.
        planner_.holdAt(pt, estimator_.estimate().position, estimator_.estimate().yaw);
        controller_.reset();
        status_.setpoint = planner_.current();
        return;
    }
    const Estimate& est = estimator_.estimate();
    if (state_ == FlightState::Vel && t - last_vel_t_ > config_.vel_timeout) {
        planner_.hold(pt);
        setState(FlightState::Hold);
        emit(EventLevel::Warning, "VEL timeout: holding");
    }
    if (state_ == FlightState::Land) {
        // The blind part of a landing runs open loop (throttle just below hover), so the
        // planner's descent is no measure of where the vehicle is: when the sonar comes back,
        // a setpoint still above the vehicle would make it climb back up to it (it did, 0.4 m,
        // from the floor). The descent restarts from the estimate.
        const bool blind = blindLanding();
        const Setpoint& now = planner_.current();
        if (was_blind_landing_ && !blind && now.position.z() > est.position.z()) {
            planner_.holdAt(
                pt, Eigen::Vector3d(now.position.x(), now.position.y(), est.position.z()), now.yaw);
            planner_.goTo(pt, Eigen::Vector3d(now.position.x(), now.position.y(), land_target_z_));
        }
        was_blind_landing_ = blind;
        retargetLanding(pt);
    } else {
        was_blind_landing_ = false;
    }
    Setpoint sp = scaledSetpoint(t);
    status_.failsafes.vertical_guard = false;
    // Vertical guard: stop a climb or descent into an obstacle.
    const bool climbing = sp.velocity.z() > 0.02;
    const bool descending = sp.velocity.z() < -0.02 && state_ != FlightState::Land;
    if ((climbing && status_.vertical.climb_blocked) ||
        (descending && status_.vertical.descent_blocked)) {
        // Stop the setpoint where it is (not a 5 s ramp-down into the obstacle).
        planner_.holdAt(pt, sp.position, sp.yaw);
        status_.failsafes.vertical_guard = true;
        if (state_ != FlightState::Hold) setState(FlightState::Hold);
        emit(EventLevel::Warning,
             climbing
                 ? fmt("climb blocked: obstacle %.2f m above", status_.vertical.clearance_above)
                 : fmt("descent blocked: obstacle %.2f m below", status_.vertical.clearance_below));
        sp = scaledSetpoint(t);
    }
    if (state_ == FlightState::Goto && !sp.moving && !route_.empty()) {
        // The next leg starts at rest here: its first setpoint is not "moving" yet.
        planner_.goTo(pt, route_.front());
        route_.pop_front();
        sp = scaledSetpoint(t);
    } else if ((state_ == FlightState::TakeOff || state_ == FlightState::Goto) && !sp.moving) {
        setState(FlightState::Hold);
        emit(EventLevel::Info, "target reached");
    }
    const HeightEstimate& h = status_.height;
    const bool on_ground = std::isfinite(h.above_ground) &&
                           h.above_ground < config_.gear_height + config_.touchdown_margin;
    if (state_ == FlightState::Land) {
        // Touch-down: the sonar reads the gear height; or, landing blind (below), the vehicle
        // stops descending although the throttle is below hover: the floor carries it.
        const bool down = std::isfinite(h.above_ground)
                              ? on_ground && std::abs(est.velocity.z()) < 0.2
                              : blindLanding() && std::abs(est.velocity.z()) < 0.1;
        if (down) {
            if (!touchdown_since_) touchdown_since_ = t;
            const double need =
                std::isfinite(h.above_ground) ? config_.touchdown_time : 3 * config_.touchdown_time;
            if (t - *touchdown_since_ >= need) {
                setState(FlightState::Landed);
                emit(EventLevel::Info, "landed: motors off");
                touchdown_since_.reset();
                last_cmd_ = disarmed();
                last_cmd_t_ = t;
                status_.setpoint = sp;
                return;
            }
        } else {
            touchdown_since_.reset();
        }
    }
    ControlInput in;
    in.t = t;
    in.dt = last_cmd_t_ > -1e8 ? std::clamp(t - last_cmd_t_, 0.0, 0.05) : 0.0;
    in.position = est.position;
    in.velocity = est.velocity;
    in.acceleration = est.acceleration;
    in.specific_force = std::sqrt(imu.ax * imu.ax + imu.ay * imu.ay + imu.az * imu.az);
    in.roll = imu.roll;
    in.pitch = imu.pitch;
    in.yaw = est.yaw;
    in.height = h.height;
    // Hover learning needs the vehicle off the floor; landing blind we cannot tell, so stop.
    in.airborne = !on_ground && !blindLanding();
    in.setpoint = sp;
    const PieEyeResult& pe = status_.pie_eye;
    status_.failsafes.avoidance = false;
    if (pe.mode == PieEyeMode::Centre && state_ != FlightState::Land &&
        state_ != FlightState::TakeOff && t - pe.t < 0.2) {
        // A passage: the setpoint's across-axis part moves to the passage's centre (measured
        // from the estimate, so SLAM's offset does not enter); along the axis the planner's
        // motion goes on. The loops fly it, damped, instead of a tilt override.
        const double a = est.yaw + pe.axis_bearing + 0.5 * std::numbers::pi;
        const Eigen::Vector2d across(std::cos(a), std::sin(a));  // world, left of the axis
        const double want = across.dot(est.position.head<2>()) + pe.centre_offset;
        in.setpoint.position.head<2>() += (want - across.dot(sp.position.head<2>())) * across;
        in.setpoint.velocity.head<2>() -= across.dot(sp.velocity.head<2>()) * across;
        in.setpoint.acceleration.head<2>() -= across.dot(sp.acceleration.head<2>()) * across;
    }
    if (pe.active && state_ != FlightState::Land && state_ != FlightState::TakeOff &&
        t - pe.t < 0.2) {
        // Body-frame push (roll/pitch) → world tilt for the controller's angular stage, eased
        // to nothing as the speed along it reaches push_max_speed and braking beyond.
        const double fwd = pe.pitch, left = -pe.roll;
        Eigen::Vector2d tilt(std::cos(est.yaw) * fwd - std::sin(est.yaw) * left,
                             std::sin(est.yaw) * fwd + std::cos(est.yaw) * left);
        if (tilt.norm() > 0) {
            const double vmax = config_.pie_eye.push_max_speed;
            const double along = tilt.normalized().dot(est.velocity.head<2>());
            tilt *= std::clamp((vmax - along) / vmax, -1.0, 1.0);
        }
        in.avoidance_tilt = tilt;
        status_.failsafes.avoidance = true;
    }
    last_cmd_ = controller_.update(in);
    if (blindLanding()) {
        // No sonar near the floor: the baro's ground effect (Figure 6.1) would make the height
        // loop bounce. Table 5.2's answer: throttle just below hover, a slow steady descent.
        last_cmd_.throttle = controller_.hover() * (1.0 - config_.blind_landing_drop);
    }
    last_cmd_t_ = t;
    status_.setpoint = sp;
    status_.terms = controller_.terms();
}

bool FlightStack::blindLanding() const {
    return state_ == FlightState::Land && !std::isfinite(status_.height.above_ground) &&
           estimator_.estimate().position.z() - groundZ() < config_.blind_landing_height;
}

CommandResult FlightStack::requireAirborne() const {
    if (state_ == FlightState::EStop) return CommandResult::refuse("state estopped");
    if (!airborne()) return CommandResult::refuse("state not airborne");
    return CommandResult::ok();
}

CommandResult FlightStack::checkTarget(const Eigen::Vector3d& target, const char* verb) const {
    if (!target.allFinite()) return CommandResult::refuse("range target is not a number");
    if (config_.geofence && !config_.geofence->contains(target))
        return CommandResult::refuse("range outside geofence");
    const double d = (target - estimator_.estimate().position).norm();
    if (d > config_.max_goto_distance)
        return CommandResult::refuse(
            std::string("range ") + verb +
            fmt(" distance %.1f m exceeds the %.1f m limit", d, config_.max_goto_distance));
    if (target.z() > estimator_.estimate().position.z() + 0.1 && status_.vertical.climb_blocked)
        return CommandResult::refuse(
            fmt("blocked climb: obstacle %.2f m above", status_.vertical.clearance_above));
    if (target.z() < estimator_.estimate().position.z() - 0.1 && status_.vertical.descent_blocked)
        return CommandResult::refuse(
            fmt("blocked descent: obstacle %.2f m below", status_.vertical.clearance_below));
    return CommandResult::ok();
}

CommandResult FlightStack::takeoff(double height) {
    if (state_ == FlightState::EStop) return CommandResult::refuse("state estopped");
    if (state_ != FlightState::Landed) return CommandResult::refuse("state already airborne");
    if (!std::isfinite(height) || height < config_.min_takeoff_height ||
        height > config_.max_takeoff_height)
        return CommandResult::refuse(fmt("range takeoff height must be %.1f..%.1f m",
                                         config_.min_takeoff_height, config_.max_takeoff_height));
    if (!last_imu_t_ || now_ - *last_imu_t_ > config_.imu_timeout)
        return CommandResult::refuse("sensor imu not ready");
    if (!status_.height.healthy) return CommandResult::refuse("sensor height not ready");
    const Estimate& est = estimator_.estimate();
    const Eigen::Vector3d target(est.position.x(), est.position.y(), groundZ() + height);
    if (config_.geofence && !config_.geofence->contains(target))
        return CommandResult::refuse("range outside geofence");
    if (status_.vertical.climb_blocked)
        return CommandResult::refuse(
            fmt("blocked climb: obstacle %.2f m above", status_.vertical.clearance_above));
    controller_.reset();
    planner_.holdAt(plan_t_, est.position, est.yaw);
    planner_.goTo(plan_t_, target);
    last_cmd_t_ = now_;  // the first control step integrates from here
    setState(FlightState::TakeOff);
    emit(EventLevel::Info, fmt("taking off to %.2f m", height));
    return CommandResult::ok();
}

CommandResult FlightStack::land() {
    if (auto r = requireAirborne(); !r) return r;
    land_target_z_ = groundZ() + config_.gear_height - config_.land_below_ground;
    land_retargeted_ = false;
    const Eigen::Vector3d target(planner_.current().position.x(), planner_.current().position.y(),
                                 land_target_z_);
    planner_.goTo(plan_t_, target);
    setState(FlightState::Land);
    emit(EventLevel::Info, "landing");
    return CommandResult::ok();
}

CommandResult FlightStack::hold() {
    if (auto r = requireAirborne(); !r) return r;
    planner_.hold(plan_t_);
    setState(FlightState::Hold);
    return CommandResult::ok();
}

CommandResult FlightStack::goTo(const Eigen::Vector3d& target) {
    if (auto r = requireAirborne(); !r) return r;
    if (state_ == FlightState::Land || state_ == FlightState::TakeOff)
        return CommandResult::refuse(std::string("state ") + flightStateName(state_) +
                                     " in progress");
    if (auto r = checkTarget(target, "GOTO"); !r) return r;
    planner_.goTo(plan_t_, target);
    setState(FlightState::Goto);
    route_.clear();
    return CommandResult::ok();
}

CommandResult FlightStack::followRoute(const std::vector<Eigen::Vector3d>& waypoints) {
    if (auto r = requireAirborne(); !r) return r;
    if (state_ == FlightState::Land || state_ == FlightState::TakeOff)
        return CommandResult::refuse(std::string("state ") + flightStateName(state_) +
                                     " in progress");
    if (waypoints.empty()) return CommandResult::refuse("range the route has no waypoints");
    if (auto r = checkTarget(waypoints.front(), "GOTO"); !r) return r;
    for (std::size_t k = 1; k < waypoints.size(); ++k) {
        const Eigen::Vector3d& p = waypoints[k];
        if (!p.allFinite()) return CommandResult::refuse("range target is not a number");
        if (config_.geofence && !config_.geofence->contains(p))
            return CommandResult::refuse("range outside geofence");
        const double d = (p - waypoints[k - 1]).norm();
        if (d > config_.max_goto_distance)
            return CommandResult::refuse(
                "range route leg " + std::to_string(k + 1) +
                fmt(" is %.1f m, over the %.1f m limit", d, config_.max_goto_distance));
    }
    planner_.goTo(plan_t_, waypoints.front());
    setState(FlightState::Goto);
    route_.assign(waypoints.begin() + 1, waypoints.end());
    return CommandResult::ok();
}

CommandResult FlightStack::move(const Eigen::Vector3d& delta) {
    if (auto r = requireAirborne(); !r) return r;
    if (state_ == FlightState::Land || state_ == FlightState::TakeOff)
        return CommandResult::refuse(std::string("state ") + flightStateName(state_) +
                                     " in progress");
    const Eigen::Vector3d from = planner_.target().value_or(planner_.current().position);
    const Eigen::Vector3d target = from + delta;
    if (auto r = checkTarget(target, "MOVE"); !r) return r;
    planner_.goTo(plan_t_, target);
    setState(FlightState::Goto);
    route_.clear();
    return CommandResult::ok();
}

CommandResult FlightStack::yaw(double heading) {
    if (auto r = requireAirborne(); !r) return r;
    if (!std::isfinite(heading)) return CommandResult::refuse("range heading is not a number");
    planner_.yawTo(plan_t_, heading);
    return CommandResult::ok();
}

CommandResult FlightStack::rotate(double delta) {
    if (auto r = requireAirborne(); !r) return r;
    if (!std::isfinite(delta)) return CommandResult::refuse("range angle is not a number");
    planner_.rotateBy(plan_t_, delta);
    return CommandResult::ok();
}

CommandResult FlightStack::vel(double vx, double vy, double vz, double yaw_rate) {
    if (auto r = requireAirborne(); !r) return r;
    if (state_ == FlightState::Land || state_ == FlightState::TakeOff)
        return CommandResult::refuse(std::string("state ") + flightStateName(state_) +
                                     " in progress");
    if (!std::isfinite(vx) || !std::isfinite(vy) || !std::isfinite(vz) || !std::isfinite(yaw_rate))
        return CommandResult::refuse("range velocity is not a number");
    const double y = estimator_.estimate().yaw;
    Eigen::Vector3d v(std::cos(y) * vx - std::sin(y) * vy, std::sin(y) * vx + std::cos(y) * vy, vz);
    if (v.z() > 0 && status_.vertical.climb_blocked) v.z() = 0;
    if (v.z() < 0 && status_.vertical.descent_blocked) v.z() = 0;
    planner_.velocity(plan_t_, v, yaw_rate);
    last_vel_t_ = now_;
    setState(FlightState::Vel);
    return CommandResult::ok();
}

CommandResult FlightStack::estop() {
    setState(FlightState::EStop);
    last_cmd_ = disarmed();
    emit(EventLevel::Error, "emergency stop: motors off");
    return CommandResult::ok();
}

CommandResult FlightStack::clearEstop() {
    if (state_ != FlightState::EStop) return CommandResult::refuse("state not estopped");
    setState(FlightState::Landed);
    emit(EventLevel::Info, "emergency stop cleared");
    return CommandResult::ok();
}

CommandResult FlightStack::setController(ControllerMode mode) {
    controller_.setMode(mode);
    emit(EventLevel::Info, std::string("controller ") + controllerModeName(mode));
    return CommandResult::ok();
}

}  // namespace kestrel::control
