#include "vehicle_stack.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <unordered_set>

#include "kestrel/slam/projection.h"
#include "map_column.h"

namespace kestrel::daemon {
namespace {

// Keeps the points that fall into a cell of `voxel` metres not published before (first point
// wins), so the MAP stream carries each part of the map once, however often it is rescanned.
std::vector<std::array<float, 3>> newCells(const slam::PointCloud& points, double voxel,
                                           std::unordered_set<std::uint64_t>& published) {
    std::vector<std::array<float, 3>> out;
    for (const auto& p : points) {
        const auto cell = [&](float v) {
            return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(v / voxel)) &
                                              0x1fffff);
        };
        const std::uint64_t key = (cell(p.x()) << 42) | (cell(p.y()) << 21) | cell(p.z());
        if (published.insert(key).second) out.push_back({p.x(), p.y(), p.z()});
    }
    return out;
}

std::string seconds(double s) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.1f s", s);
    return buf;
}

}  // namespace

VehicleStack::VehicleStack(VehicleStackConfig config)
    : config_(std::move(config)),
      slam_(slam::makeSlam(config_.slam_mode, config_.slam)),
      flight_(config_.flight),
      safety_(config_.safety) {
    buildChecklist();
}

void VehicleStack::buildChecklist() {
    // Each check runs under mutex_ (from process() or refusal()), at the last frame's time.
    auto fresh = [this](Sensor s) -> std::optional<std::string> {
        const auto age = safety_.age(s, now_);
        if (!age) return std::string("no data");
        if (safety_.timedOut(s, now_)) return "no data for " + seconds(*age);
        return std::nullopt;
    };
    checklist_.add("IMU", [fresh] { return fresh(Sensor::Imu); });
    checklist_.add("LiDAR", [fresh] { return fresh(Sensor::Lidar); });
    checklist_.add("sonar", [this, fresh]() -> std::optional<std::string> {
        if (auto why = fresh(Sensor::Sonar)) return why;
        if (!std::isfinite(flight_.status().height.above_ground)) return std::string("no echo");
        return std::nullopt;
    });
    checklist_.add("barometer", [fresh] { return fresh(Sensor::Baro); });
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
        if (!battery_percent_) return std::nullopt;  // no monitor: nothing to check
        if (*battery_percent_ <= config_.safety.low_battery_percent) {
            char buf[96];
            std::snprintf(buf, sizeof buf, "%.1f %% (low-battery level %.0f %%)", *battery_percent_,
                          config_.safety.low_battery_percent);
            return std::string(buf);
        }
        return std::nullopt;
    });
}

slam::SlamFix VehicleStack::toWorld(const slam::SlamFix& f) const {
    const slam::Pose2D p = slam::compose(map_to_world_, {f.x, f.y, f.yaw});
    slam::SlamFix w = f;
    w.x = p.x;
    w.y = p.y;
    w.yaw = p.yaw;
    if (map_to_world_.yaw != 0 && std::isfinite(f.covariance(0, 0))) {
        Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
        const double c = std::cos(map_to_world_.yaw), s = std::sin(map_to_world_.yaw);
        r(0, 0) = c, r(0, 1) = -s, r(1, 0) = s, r(1, 1) = c;
        w.covariance = r * f.covariance * r.transpose();
    }
    return w;
}

sensors::VehicleCommand VehicleStack::process(const sensors::SensorFrame& frame) {
    {
        std::lock_guard lock(mutex_);
        if (reset_requested_) {
            reset_requested_ = false;
            slam_->reset();
            reset_pending_ = true;
        }
    }
    if (frame.imu && !imu_check_.check(*frame.imu)) last_imu_ = frame.imu;  // SLAM's attitude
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
    if (in_frame->lidar && last_imu_) processScan(*in_frame->lidar);

    // Fixes whose latency has passed reach the estimator, stamped with their scan's time.
    std::optional<control::PositionFix> fix;
    for (auto it = pending_.begin(); it != pending_.end();) {
        if (it->deliver_at <= frame.t) {
            fix = it->fix;  // the newest due one wins (there is rarely more than one)
            it = pending_.erase(it);
        } else {
            ++it;
        }
    }
    refreshGuard(frame.t);

    std::lock_guard lock(mutex_);
    now_ = frame.t;
    const sensors::VehicleCommand cmd = flight_.update(*in_frame, fix);
    for (auto& e : flight_.takeEvents())
        events_.push_back({"Control", std::move(e)});

    SafetyInput in;
    const control::FlightStatus& s = flight_.status();
    in.state = s.state;
    in.position = s.estimate.position;
    in.fix_arrived = fix.has_value();
    in.fix_good = fix && s.fix_used;  // the estimator used it (gated against the INS)
    in.pilot_present = pilot_present_;
    in.battery_percent = battery_percent_;
    if (s.state == control::FlightState::Hold && !s.setpoint.moving) {
        const Eigen::Vector3d goal = flight_.planner().target().value_or(s.setpoint.position);
        in.target_reached =
            (s.estimate.position - goal).norm() < 0.15 && s.estimate.velocity.norm() < 0.1;
    }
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

void VehicleStack::applySafety(const SafetyOutput& out) {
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
            case SafetyAction::Hold:
                note(flight_.hold(), "failsafe HOLD");
                break;
            case SafetyAction::Land:
                note(flight_.land(), "failsafe LAND");
                break;
            case SafetyAction::ReturnHome: {
                // A take-off or move in progress is stopped first: the return starts from here.
                if (flight_.state() != control::FlightState::Hold) flight_.hold();
                if (!note(flight_.goTo(c.target), "return to the take-off point")) {
                    events_.push_back({"Safety",
                                       {now_, control::EventLevel::Warning,
                                        "battery low: landing where the vehicle is"}});
                    flight_.land();
                }
                break;
            }
            case SafetyAction::ResetSlam:
                reset_requested_ = true;  // process() resets SLAM before the next scan
                ++slam_resets_;
                break;
            case SafetyAction::ReinitSensor:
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
        if (!guard_points_.empty()) {
            guard_points_.clear();
            std::lock_guard lock(mutex_);
            flight_.setObstaclePoints({});
        }
        guard_t_ = -1e9;
        return;
    }
    if (t - guard_t_ < config_.guard_refresh_s &&
        (at - guard_at_).head<2>().norm() < config_.guard_refresh_move)
        return;
    guard_t_ = t;
    guard_at_ = at;
    // The map's points in the vehicle's column (a radius wider than the guard's, so the set stays
    // valid until the next refresh), in the world frame.
    guard_points_ = columnPoints(slam_->mapPoints(), map_to_world_, at, config_.guard_query_radius);
    std::lock_guard lock(mutex_);
    flight_.setObstaclePoints(guard_points_);
}

void VehicleStack::processScan(const sensors::LidarScan& scan) {
    slam::ScanInput in;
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
    const slam::SlamFix f = toWorld(slam_->process(in));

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
    fix.matched = f.accepted;  // a skipped scan's pose is only SLAM's own prediction
    pending_.push_back({scan.t + config_.slam_latency_s, fix});

    std::vector<std::array<float, 3>> added;
    if (f.inserted) {
        const auto world = slam::projectScan(scan, config_.slam.projection, in.roll, in.pitch,
                                             f.yaw, Eigen::Vector3d(f.x, f.y, f.z));
        added = newCells(world, config_.map_publish_voxel, published_cells_);
    }
    std::lock_guard lock(mutex_);
    last_fix_ = f;
    ++slam_stats_.scans;
    slam_stats_.update_ms.push_back(f.time_ms);
    if (f.accepted) ++slam_stats_.accepted;
    if (f.degenerate) ++slam_stats_.degenerate;
    if (f.inserted) ++slam_stats_.inserted;
    slam_stats_.map_points = f.map_points;
    new_map_points_.insert(new_map_points_.end(), added.begin(), added.end());
}

control::CommandResult VehicleStack::command(
    const std::function<control::CommandResult(control::FlightStack&)>& action) {
    std::lock_guard lock(mutex_);
    const control::CommandResult r = action(flight_);
    if (r) {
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
    return std::nullopt;
}

std::vector<PreflightChecklist::Result> VehicleStack::checklist() const {
    std::lock_guard lock(mutex_);
    return checklist_.evaluate();
}

void VehicleStack::setBattery(double volts, std::optional<double> percent) {
    std::lock_guard lock(mutex_);
    flight_.setBatteryVoltage(volts);
    battery_percent_ = percent;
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
    v.setpoint_moving = s.setpoint.moving;
    v.target = flight_.planner().target().value_or(s.setpoint.position);
    v.coasting = s.estimate.coasting;
    v.failsafes = s.failsafes;
    v.pie_eye_level = s.pie_eye.level;
    v.pie_severity = s.pie_eye.severity;
    v.height = s.height.height;
    v.height_source = control::heightSourceName(s.height.source);
    v.controller = control::controllerModeName(s.terms.mode);
    if (last_fix_) {
        v.slam_degenerate = last_fix_->degenerate;
        v.slam_rms = last_fix_->rms;
    }
    return v;
}

bool VehicleStack::targetReached() const {
    std::lock_guard lock(mutex_);
    const control::FlightStatus& s = flight_.status();
    if (s.state != control::FlightState::Hold || s.setpoint.moving) return false;
    const Eigen::Vector3d goal = flight_.planner().target().value_or(s.setpoint.position);
    return (s.estimate.position - goal).norm() < 0.15 && s.estimate.velocity.norm() < 0.1;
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

std::vector<Sensor> VehicleStack::takeReinitRequests() {
    std::lock_guard lock(mutex_);
    std::vector<Sensor> out;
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

SlamStats VehicleStack::slamStats() const {
    std::lock_guard lock(mutex_);
    return slam_stats_;
}

control::ControlTerms VehicleStack::controlTerms() const {
    std::lock_guard lock(mutex_);
    return flight_.status().terms;
}

}  // namespace kestrel::daemon
