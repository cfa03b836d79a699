#include "vehicle_stack.h"

#include <cmath>
#include <stdexcept>
#include <unordered_set>

#include "kestrel/slam/projection.h"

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

}  // namespace

VehicleStack::VehicleStack(VehicleStackConfig config)
    : config_(std::move(config)),
      slam_(slam::makeSlam(config_.slam_mode, config_.slam)),
      flight_(config_.flight) {}

sensors::VehicleCommand VehicleStack::process(const sensors::SensorFrame& frame) {
    if (frame.imu) last_imu_ = frame.imu;
    if (frame.lidar && last_imu_) processScan(*frame.lidar);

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
    std::lock_guard lock(mutex_);
    return flight_.update(frame, fix);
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
    }
    const slam::SlamFix f = slam_->process(in);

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
    fix.degenerate = f.degenerate || !f.accepted;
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
    return action(flight_);
}

void VehicleStack::setBatteryVoltage(double volts) {
    std::lock_guard lock(mutex_);
    flight_.setBatteryVoltage(volts);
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
    return last_imu_.has_value() && flight_.status().height.healthy && last_fix_ &&
           last_fix_->accepted;
}

std::vector<control::FlightEvent> VehicleStack::takeEvents() {
    std::lock_guard lock(mutex_);
    return flight_.takeEvents();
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
