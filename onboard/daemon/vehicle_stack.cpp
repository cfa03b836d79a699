#include "vehicle_stack.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "kestrel/protocol/message.h"
#include "kestrel/slam/projection.h"

namespace kestrel::daemon {

namespace {

// m: the estimate this close to the goal, holding, is at the goal (WAIT reached).
constexpr double kReachedRadius = 0.15;

std::string seconds(double s) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.1f s", s);
    return buf;
}

SlamWorkerConfig workerConfig(const VehicleStackConfig& c) {
    SlamWorkerConfig w;
    w.threaded = c.slam_timing != SlamTiming::Lockstep;
    w.max_pending = 1;
    w.map_publish_voxel = c.map_publish_voxel;
    w.projection = c.slam.projection;
    w.extra_delay_s = c.slam_extra_delay_s;
    return w;
}

}  // namespace

VehicleStack::VehicleStack(VehicleStackConfig config)
    : VehicleStack(config, slam::makeSlam(config.slam_mode, config.slam)) {}

VehicleStack::VehicleStack(VehicleStackConfig config, std::unique_ptr<slam::SlamEngine> engine)
    : config_(std::move(config)),
      slam_(std::move(engine), workerConfig(config_)),
      flight_(config_.flight),
      safety_(config_.safety),
      battery_(config_.battery) {
    if (!(config_.slam_latency_s >= 0))
        throw std::invalid_argument("slam_latency_s must be >= 0 s");
    if (!(config_.slam_wait_limit_s > 0))
        throw std::invalid_argument("slam_wait_limit_s must be > 0 s");
    buildChecklist();
}

// The SLAM thread stops first (a scan in flight finishes); nothing of it touches the rest.
VehicleStack::~VehicleStack() = default;

void VehicleStack::buildChecklist() {
    // Each check runs under mutex_ (from process() or refusal()), at the last frame's time.
    auto fresh = [this](safety::Sensor s) -> std::optional<std::string> {
        const auto age = safety_.age(s, now_);
        if (!age) return std::string("no data");
        if (safety_.timedOut(s, now_)) return "no data for " + seconds(*age);
        return std::nullopt;
    };
    checklist_.add("IMU", [fresh] { return fresh(safety::Sensor::Imu); });
    checklist_.add("LiDAR", [fresh] { return fresh(safety::Sensor::Lidar); });
    checklist_.add("sonar", [this, fresh]() -> std::optional<std::string> {
        if (auto why = fresh(safety::Sensor::Sonar)) return why;
        if (!std::isfinite(flight_.status().height.above_ground)) return std::string("no echo");
        return std::nullopt;
    });
    checklist_.add("barometer", [fresh] { return fresh(safety::Sensor::Baro); });
    checklist_.add("height", [this]() -> std::optional<std::string> {
        if (!flight_.status().height.healthy) return std::string("no height source");
        return std::nullopt;
    });
    checklist_.add("SLAM", [this]() -> std::optional<std::string> {
        if (!last_fix_) return std::string("not initialised (no scan matched yet)");
        if (!last_fix_->accepted) return std::string("last scan not matched");
        return std::nullopt;
    });
    checklist_.add("battery", [this]() -> std::optional<std::string> {
        if (auto why = battery_.problem(now_)) return why;
        const std::optional<double> percent = battery_.percent();
        if (!percent) return std::nullopt;  // no monitor: nothing to check
        if (*percent <= config_.safety.low_battery_percent) {
            char buf[96];
            std::snprintf(buf, sizeof buf, "%.1f %% (low-battery level %.0f %%)", *percent,
                          config_.safety.low_battery_percent);
            return std::string(buf);
        }
        return std::nullopt;
    });
}

sensors::VehicleCommand VehicleStack::process(const sensors::SensorFrame& frame) {
    const bool imu_plausible = frame.imu && !imu_check_.check(*frame.imu);
    {
        std::lock_guard lock(mutex_);
        if (reset_requested_) {
            reset_requested_ = false;
            slam_.reset();  // between two scans, on the SLAM thread
            reset_pending_ = true;
        }
        // SLAM's attitude; snapshot() reads it for TEL from another thread (TSan found the
        // unlocked write).
        if (imu_plausible) last_imu_ = frame.imu;
    }
    // A frozen LiDAR (the driver repeating its last scan) is treated as a missing one: matched
    // as if the vehicle stood still, it once flew the vehicle into a wall. The safety monitor's
    // LiDAR timeout then holds, notifies and re-initialises (Table 5.2).
    const sensors::SensorFrame* in_frame = &frame;
    std::optional<sensors::SensorFrame> thawed;
    if (frame.lidar && lidarFrozen(*frame.lidar)) {
        thawed = frame;
        thawed->lidar.reset();
        in_frame = &*thawed;
    }
    if (imu_plausible) slam_.addImu(*frame.imu);  // the accelerometer prior (slam_worker.h)
    if (in_frame->lidar && last_imu_) submitScan(*in_frame->lidar);

    // Fixes whose latency has passed reach the estimator, stamped with their scan's time.
    const std::optional<control::PositionFix> fix = collectSlam(frame.t);
    refreshGuard(frame.t);

    std::lock_guard lock(mutex_);
    now_ = frame.t;
    battery_.update(frame.t, frame.battery);
    for (auto& e : battery_.takeEvents())
        events_.push_back({"Safety", std::move(e)});
    flight_.setBatteryVoltage(battery_.voltage());
    ++frames_;
    const control::FlightState state_before = flight_.state();
    const std::optional<Eigen::Vector3d> goal_before = flight_.goal();
    const sensors::VehicleCommand cmd = flight_.update(*in_frame, fix);
    for (auto& e : flight_.takeEvents())
        events_.push_back({"Control", std::move(e)});
    if (in_frame->lidar) noteAbandonedGoal(state_before, goal_before);  // PieEye ran

    safety::SafetyInput in;
    const control::FlightStatus& s = flight_.status();
    in.state = s.state;
    in.position = s.estimate.position;
    in.fix_arrived = fix.has_value();
    in.fix_good = fix && s.fix_used;  // the estimator used it (gated against the INS)
    in.pilot_present = pilot_present_;
    in.battery_percent = battery_.percent();
    in.target_reached = goalReached();
    in.target_abandoned = abandoned_;
    applySafety(safety_.update(*in_frame, in));
    if (s.state == control::FlightState::Landed) {
        for (auto& e : checklist_.update(now_))
            events_.push_back({"Safety", std::move(e)});
    }
    return cmd;
}

bool VehicleStack::lidarFrozen(const sensors::LidarScan& scan) {
    // Bit for bit (NaN no-returns included): a real scan's range noise never repeats 1080 beams.
    // A scan with almost no returns (open space beyond range) repeats legitimately: not judged.
    const std::size_t returns = static_cast<std::size_t>(std::count_if(
        scan.range.begin(), scan.range.end(), [](float r) { return std::isfinite(r); }));
    const bool same = returns >= 10 && scan.range.size() == last_scan_ranges_.size() &&
                      std::memcmp(scan.range.data(), last_scan_ranges_.data(),
                                  scan.range.size() * sizeof(float)) == 0;
    last_scan_ranges_ = scan.range;
    if (same && !lidar_frozen_) {
        std::lock_guard lock(mutex_);
        events_.push_back({"Safety",
                           {scan.t, control::EventLevel::Error,
                            "LiDAR frozen: the scan repeats bit for bit; treated as missing"}});
    }
    lidar_frozen_ = same;
    return same;
}

void VehicleStack::applySafety(const safety::SafetyOutput& out) {
    for (const auto& e : out.events)
        events_.push_back({"Safety", e});
    failsafes_.insert(failsafes_.end(), out.failsafes.begin(), out.failsafes.end());
    auto note = [this](const control::CommandResult& r, const char* what) {
        if (!r)
            events_.push_back(
                {"Safety",
                 {now_, control::EventLevel::Error, std::string(what) + " refused: " + r.error}});
        return static_cast<bool>(r);
    };
    for (const auto& c : out.commands) {
        switch (c.action) {
            case safety::SafetyAction::Hold: {
                const control::FlightState state_before = flight_.state();
                const std::optional<Eigen::Vector3d> goal_before = flight_.goal();
                if (note(flight_.hold(), "failsafe HOLD") && !c.cause.empty())
                    abandon(c.cause, "Safety", state_before, goal_before);
                break;
            }
            case safety::SafetyAction::Land:
                note(flight_.land(), "failsafe LAND");
                break;
            case safety::SafetyAction::ReturnHome: {
                // A take-off or move in progress is stopped first: the return starts from here.
                if (flight_.state() != control::FlightState::Hold) flight_.hold();
                const bool going = note(flight_.goTo(c.target), "return to the take-off point");
                if (going) newGoal();  // the return is the goal now, not an old GOTO
                if (!going) {
                    events_.push_back({"Safety",
                                       {now_, control::EventLevel::Warning,
                                        "battery low: landing where the vehicle is"}});
                    flight_.land();
                }
                break;
            }
            case safety::SafetyAction::ResetSlam:
                reset_requested_ = true;  // process() resets SLAM before the next scan
                ++slam_resets_;
                break;
            case safety::SafetyAction::ReinitSensor:
                reinit_requests_.push_back(c.sensor);
                break;
        }
    }
    for (auto& e : flight_.takeEvents())
        events_.push_back({"Control", std::move(e)});
}

void VehicleStack::refreshGuard(double t) {
    Eigen::Vector3d at;
    bool up;
    {
        std::lock_guard lock(mutex_);
        up = flight_.airborne();
        at = flight_.status().estimate.position;
    }
    if (!up) {
        guard_query_.reset();  // an answer still to come is for a flight that ended
        if (!guard_points_.empty()) {
            guard_points_.clear();
            std::lock_guard lock(mutex_);
            flight_.setObstaclePoints({});
        }
        guard_t_ = -1e9;
        return;
    }
    auto apply = [this](std::vector<Eigen::Vector3d> points) {
        guard_points_ = std::move(points);
        std::lock_guard lock(mutex_);
        flight_.setObstaclePoints(guard_points_);
    };
    if (guard_query_) {
        if (auto points = slam_.takeColumn(*guard_query_)) {
            guard_query_.reset();
            apply(std::move(*points));
        }
    }
    if (t - guard_t_ < config_.guard_refresh_s &&
        (at - guard_at_).head<2>().norm() < config_.guard_refresh_move)
        return;
    if (guard_query_) return;  // one query at a time (real time: the SLAM thread is behind)
    guard_t_ = t;
    guard_at_ = at;
    // The map's points in the vehicle's column (a radius wider than the guard's, so the set stays
    // valid until the next refresh), in the world frame; the SLAM thread reads its map between
    // scans. Deterministic: the answer includes every scan submitted so far, as in lockstep.
    guard_query_ = slam_.requestColumn(at, config_.guard_query_radius);
    if (config_.slam_timing == SlamTiming::RealTime) return;  // applied when it comes
    if (!slam_.waitForColumn(*guard_query_, config_.slam_wait_limit_s)) {
        error(t, "SLAM map query not answered within " + seconds(config_.slam_wait_limit_s) +
                     ": the vertical guard keeps its previous map points");
        std::lock_guard lock(mutex_);
        ++slam_stats_.wait_timeouts;
        return;
    }
    if (auto points = slam_.takeColumn(*guard_query_)) apply(std::move(*points));
    guard_query_.reset();
}

void VehicleStack::error(double t, const std::string& text) {
    std::lock_guard lock(mutex_);
    events_.push_back({"Safety", {t, control::EventLevel::Error, text}});
}

void VehicleStack::submitScan(const sensors::LidarScan& scan) {
    SlamJob job;
    slam::ScanInput& in = job.input;
    in.t = scan.t;
    in.scan = scan;
    in.roll = last_imu_->roll;
    in.pitch = last_imu_->pitch;
    in.heading = last_imu_->yaw;
    {
        std::lock_guard lock(mutex_);
        in.height = flight_.status().height.height;
        if (reset_pending_) {
            // Table 5.2's new map: it starts at the body pose of this scan with the heading input
            // as its yaw; tie that pose to the INS estimate so the world frame stays one frame.
            const control::Estimate& e = flight_.status().estimate;
            const double d = slam::wrapAngle(e.yaw - in.heading);
            map_to_world_ = {e.position.x(), e.position.y(), d};
            reset_pending_ = false;
        }
    }
    job.map_to_world = map_to_world_;
    // Real time: never wait (the newest scan wins). Deterministic: wait for room rather than
    // drop (the SLAM thread is at most one scan behind; the limit only guards against a hang).
    const bool wait = config_.slam_timing == SlamTiming::Deterministic;
    const std::uint64_t seq = slam_.submit(
        std::move(job), wait ? SlamWorker::Submit::WaitForRoom : SlamWorker::Submit::NewestWins,
        wait ? config_.slam_wait_limit_s : 0.0);
    in_flight_.push_back({seq, scan.t + config_.slam_latency_s});
}

control::PositionFix VehicleStack::positionFix(const slam::SlamFix& f) const {
    control::PositionFix fix;
    fix.t = f.t;
    fix.x = f.x;
    fix.y = f.y;
    fix.yaw = f.yaw;
    if (std::isfinite(f.covariance(0, 0))) {
        fix.covariance = Eigen::Matrix3d::Identity();
        fix.covariance.topLeftCorner<2, 2>() = f.covariance.topLeftCorner<2, 2>();
        fix.yaw_variance = f.covariance(2, 2);
    } else {
        fix.covariance =
            Eigen::Matrix3d::Identity() * config_.thesis_fix_sigma * config_.thesis_fix_sigma;
        fix.yaw = std::nullopt;  // thesis mode: heading is the orientation sensor's, not a fix
    }
    fix.degenerate = f.degenerate;
    // One degenerate direction, mostly rotation (in SLAM's scaled coordinates, yaw as metres at
    // the points' lever arm): a round shaft, whose walls fix x and y but not the heading.
    fix.heading_free = f.degenerate && f.degenerate_directions == 1 &&
                       f.constraint_directions(2, 0) * f.constraint_directions(2, 0) >= 0.5;
    fix.matched = f.accepted;  // a skipped scan's pose is only SLAM's own prediction
    return fix;
}

std::optional<control::PositionFix> VehicleStack::collectSlam(double t) {
    if (config_.slam_timing == SlamTiming::Deterministic) {
        // The fix of every scan due by now must be there: wait for it (never in real time).
        for (auto it = in_flight_.begin(); it != in_flight_.end() && it->due <= t;) {
            if (finished_.contains(it->seq) || slam_.waitForResult(it->seq, 0)) {
                ++it;
                continue;
            }
            if (slam_.waitForResult(it->seq, config_.slam_wait_limit_s)) {
                ++it;
                continue;
            }
            error(t, "SLAM fix of the scan at " + seconds(it->due - config_.slam_latency_s) +
                         " not ready within " + seconds(config_.slam_wait_limit_s) +
                         ": flying on without it");
            {
                std::lock_guard lock(mutex_);
                ++slam_stats_.wait_timeouts;
            }
            it = in_flight_.erase(it);
        }
    }
    for (auto& r : slam_.takeResults()) {
        const auto f = std::find_if(in_flight_.begin(), in_flight_.end(),
                                    [&](const InFlight& i) { return i.seq == r.seq; });
        if (f == in_flight_.end()) continue;  // given up on (wait limit)
        if (r.dropped) {
            // Never matched: nothing reaches the estimator; counted at once (STATUS slam).
            in_flight_.erase(f);
            std::lock_guard lock(mutex_);
            ++slam_stats_.dropped;
            continue;
        }
        finished_.emplace(r.seq, std::move(r));
    }
    // Apply the finished results in scan order, each once its latency has passed.
    std::optional<control::PositionFix> fix;
    while (!in_flight_.empty()) {
        const InFlight f = in_flight_.front();
        const auto it = finished_.find(f.seq);
        if (it == finished_.end() || f.due > t) break;
        const SlamResult& r = it->second;
        fix = positionFix(r.fix);  // the newest due one wins
        {
            std::lock_guard lock(mutex_);
            const slam::SlamFix& w = r.fix;
            // Late: it was due at the previous frame already (now_ is still that frame's time)
            // but not finished then (SLAM slower than the latency).
            if (frames_ > 0 && f.due <= now_) ++slam_stats_.late;
            last_fix_ = w;
            new_fixes_.push_back(w);
            ++slam_stats_.scans;
            slam_stats_.update_ms.push_back(w.time_ms);
            if (w.accepted) ++slam_stats_.accepted;
            if (w.degenerate) ++slam_stats_.degenerate;
            if (w.inserted) ++slam_stats_.inserted;
            slam_stats_.map_points = w.map_points;
            new_map_points_.insert(new_map_points_.end(), r.new_map_points.begin(),
                                   r.new_map_points.end());
        }
        finished_.erase(it);
        in_flight_.pop_front();
    }
    return fix;
}

planning::RoutePlan VehicleStack::planRoute(const Eigen::Vector3d& target) {
    Eigen::Vector3d start;
    {
        std::lock_guard lock(mutex_);
        const control::Estimate& est = flight_.status().estimate;
        if (est.coasting) {
            planning::RoutePlan r;
            r.why = "the vehicle's position is not known (no SLAM fix: the estimate coasts)";
            return r;
        }
        start = est.position;
    }
    const std::uint64_t id = slam_.requestPlan(start, target, config_.route);
    if (!slam_.waitForPlan(id, config_.slam_wait_limit_s)) {
        planning::RoutePlan r;
        r.why = "the planner did not answer within " +
                rllc::formatNumber(config_.slam_wait_limit_s, 0) + " s";
        return r;
    }
    return slam_.takePlan(id).value_or(planning::RoutePlan{});
}

control::CommandResult VehicleStack::command(
    const std::function<control::CommandResult(control::FlightStack&)>& action) {
    std::lock_guard lock(mutex_);
    const control::FlightState state_before = flight_.state();
    const std::optional<Eigen::Vector3d> goal_before = flight_.goal();
    const control::CommandResult r = action(flight_);
    if (r) {
        // A new goal (or a new kind of motion) replaces the one collision avoidance abandoned;
        // a command that changes neither (a gain, a mode) leaves the abandonment standing.
        if (flight_.state() != state_before || flight_.goal() != goal_before) newGoal();
        // An accepted command came from the pilot, so a pilot is present now. The presence flag
        // is sampled once per simulation batch (up to 1 s at --speed max); without this, a stale
        // "absent" taken before the pilot claimed the seat would restart the link-loss countdown
        // right after this command cancelled it.
        if (pilot_present_) pilot_present_ = true;
        for (auto& e : safety_.onPilotCommand(now_))
            events_.push_back({"Safety", std::move(e)});
    }
    return r;
}

std::optional<std::string> VehicleStack::refusal(const std::string& verb) const {
    std::lock_guard lock(mutex_);
    if (verb == "TAKEOFF" && flight_.state() == control::FlightState::Landed) {
        if (auto why = checklist_.firstFailure()) return "state preflight " + *why;
    }
    if (safety_.returningHome() && verb != "LAND" && verb != "ESTOP")
        return "state battery low: returning to the take-off point (only LAND and ESTOP "
               "accepted)";
    const control::FlightState state = flight_.state();
    const bool airborne =
        state != control::FlightState::Landed && state != control::FlightState::EStop;
    if (safety_.batteryCritical() && airborne && verb != "LAND" && verb != "ESTOP")
        return "state battery critical: landing (only LAND and ESTOP accepted)";
    return std::nullopt;
}

void VehicleStack::describeDevice(const std::string& item, std::string description) {
    std::lock_guard lock(mutex_);
    checklist_.setDetail(item, std::move(description));
}

std::vector<safety::PreflightChecklist::Result> VehicleStack::checklist() const {
    std::lock_guard lock(mutex_);
    return checklist_.evaluate();
}

std::optional<double> VehicleStack::batteryPercent() const {
    std::lock_guard lock(mutex_);
    return battery_.percent();
}

std::string VehicleStack::batteryState() const {
    std::lock_guard lock(mutex_);
    return battery_.state();
}

void VehicleStack::setPilotPresent(std::optional<bool> present) {
    std::lock_guard lock(mutex_);
    pilot_present_ = present;
}

VehicleSnapshot VehicleStack::snapshot() const {
    std::lock_guard lock(mutex_);
    const control::FlightStatus& s = flight_.status();
    VehicleSnapshot v;
    v.t = s.t;
    v.state = s.state;
    v.position = s.estimate.position;
    v.velocity = s.estimate.velocity;
    if (last_imu_) {
        v.roll = last_imu_->roll;
        v.pitch = last_imu_->pitch;
    }
    v.yaw = s.estimate.yaw;
    v.setpoint = s.setpoint.position;
    v.setpoint_velocity = s.setpoint.velocity;
    v.setpoint_yaw = s.setpoint.yaw;
    v.setpoint_moving = s.setpoint.moving;
    v.target = flight_.planner().target().value_or(s.setpoint.position);
    v.coasting = s.estimate.coasting;
    v.failsafes = s.failsafes;
    v.pie_eye_level = s.pie_eye.level;
    v.pie_severity = s.pie_eye.severity;
    v.pie_sources.clear();
    for (const control::SliceSource src : s.pie_eye.source)
        v.pie_sources.push_back(src == control::SliceSource::Scan  ? 's'
                                : src == control::SliceSource::Map ? 'm'
                                                                   : 'u');
    v.pie_mode = control::pieEyeModeName(s.pie_eye.mode);
    v.pie_push_bearing = s.pie_eye.active && s.pie_eye.mode == control::PieEyeMode::Push
                             ? std::optional<double>(s.pie_eye.push_bearing)
                             : std::nullopt;
    v.height = s.height.height;
    v.height_source = control::heightSourceName(s.height.source);
    v.controller = control::controllerModeName(s.terms.mode);
    if (last_fix_) {
        v.slam_degenerate = last_fix_->degenerate;
        v.slam_rms = last_fix_->rms;
    }
    return v;
}

bool VehicleStack::holdingAtTarget() const {
    const control::FlightStatus& s = flight_.status();
    if (s.state != control::FlightState::Hold || s.setpoint.moving) return false;
    const Eigen::Vector3d goal = flight_.planner().target().value_or(s.setpoint.position);
    return (s.estimate.position - goal).norm() < kReachedRadius && s.estimate.velocity.norm() < 0.1;
}

void VehicleStack::noteAbandonedGoal(control::FlightState state_before,
                                     const std::optional<Eigen::Vector3d>& goal_before) {
    // PieEye's Clear (the seed's rule) and Stop make the vehicle hold where it is, so the flight
    // stack's target becomes the current position and "holding at the target" would read as
    // arrival.
    const control::FlightStatus& s = flight_.status();
    if (s.pie_eye.event != control::PieEyeEvent::Clear &&
        s.pie_eye.event != control::PieEyeEvent::Stop)
        return;
    abandon("collision avoidance", "Control", state_before, goal_before);
}

void VehicleStack::abandon(const std::string& cause, const char* component,
                           control::FlightState state_before,
                           const std::optional<Eigen::Vector3d>& goal_before) {
    const control::FlightStatus& s = flight_.status();
    const bool moving_before = state_before == control::FlightState::Goto ||
                               state_before == control::FlightState::TakeOff ||
                               state_before == control::FlightState::Vel;
    if (!moving_before || s.state != control::FlightState::Hold) return;
    const char* verb = state_before == control::FlightState::Goto      ? "GOTO"
                       : state_before == control::FlightState::TakeOff ? "TAKEOFF"
                                                                       : "VEL";
    const Eigen::Vector3d at = s.estimate.position;
    // Stopped within the radius in which a hold counts as arrival: the goal is reached, and stays
    // so when PieEye then pushes the vehicle off it (the hold target moves with the push, so
    // "holding at the target" would otherwise say reached wherever the push ends).
    if (goal_before && (*goal_before - at).norm() < kReachedRadius) {
        reached_at_stop_ = true;
        return;
    }
    std::string why = cause + " stopped the " + std::string(verb) + " at (" +
                      rllc::formatNumber(at.x(), 2) + ", " + rllc::formatNumber(at.y(), 2) + ", " +
                      rllc::formatNumber(at.z(), 2) + ")";
    if (goal_before) {
        why += ", " + rllc::formatNumber((*goal_before - at).norm(), 2) + " m short of (" +
               rllc::formatNumber(goal_before->x(), 2) + ", " +
               rllc::formatNumber(goal_before->y(), 2) + ", " +
               rllc::formatNumber(goal_before->z(), 2) + ")";
    }
    abandoned_ = why;
    // The operator hears it when it happens, not only from a WAIT that fails.
    events_.push_back({component, {s.t, control::EventLevel::Warning, why}});
}

bool VehicleStack::targetReached() const {
    std::lock_guard lock(mutex_);
    return goalReached();
}

bool VehicleStack::goalReached() const {
    return !abandoned_ && (reached_at_stop_ || holdingAtTarget());
}

void VehicleStack::newGoal() {
    abandoned_.reset();
    reached_at_stop_ = false;
}

std::optional<std::string> VehicleStack::targetAbandoned() const {
    std::lock_guard lock(mutex_);
    return abandoned_;
}

bool VehicleStack::ready() const {
    std::lock_guard lock(mutex_);
    return !checklist_.firstFailure();
}

std::vector<StackEvent> VehicleStack::takeEvents() {
    std::lock_guard lock(mutex_);
    std::vector<StackEvent> out;
    out.swap(events_);
    return out;
}

std::vector<std::string> VehicleStack::takeFailsafes() {
    std::lock_guard lock(mutex_);
    std::vector<std::string> out;
    out.swap(failsafes_);
    return out;
}

std::vector<safety::Sensor> VehicleStack::takeReinitRequests() {
    std::lock_guard lock(mutex_);
    std::vector<safety::Sensor> out;
    out.swap(reinit_requests_);
    return out;
}

std::size_t VehicleStack::slamResets() const {
    std::lock_guard lock(mutex_);
    return slam_resets_;
}

bool VehicleStack::linkLost() const {
    std::lock_guard lock(mutex_);
    return safety_.linkLost();
}

std::vector<std::array<float, 3>> VehicleStack::takeNewMapPoints() {
    std::lock_guard lock(mutex_);
    std::vector<std::array<float, 3>> out;
    out.swap(new_map_points_);
    return out;
}

std::optional<slam::SlamFix> VehicleStack::lastFix() const {
    std::lock_guard lock(mutex_);
    return last_fix_;
}

std::vector<slam::SlamFix> VehicleStack::takeFixes() {
    std::lock_guard lock(mutex_);
    std::vector<slam::SlamFix> out;
    out.swap(new_fixes_);
    return out;
}

SlamStats VehicleStack::slamStats() const {
    std::lock_guard lock(mutex_);
    return slam_stats_;
}

control::ControlTerms VehicleStack::controlTerms() const {
    std::lock_guard lock(mutex_);
    return flight_.status().terms;
}

}  // namespace kestrel::daemon
