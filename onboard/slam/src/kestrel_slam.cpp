// KestrelSlam: process(), the per-scan pipeline in step order, and the steps around registration
// (the scan's projection and decimation, the map's start, update, frame alignment and pruning).
#include "kestrel/slam/kestrel_slam.h"

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <cstdint>

namespace kestrel::slam {

namespace {

// ms since `t0`, for the informational timings.
double msSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// The first point in every cell, into `out`; `table` is scratch (an open-addressing set of packed
// cell keys), kept by the caller so that a scan allocates nothing once it has grown.
void downsampleInto(const PointCloud& points, double voxel, PointCloud& out,
                    std::vector<std::uint64_t>& table) {
    out.clear();
    if (voxel <= 0) {
        out = points;
        return;
    }
    std::size_t capacity = 64;
    while (capacity < 2 * points.size())
        capacity *= 2;
    constexpr std::uint64_t kFree = ~std::uint64_t{0};
    table.assign(capacity, kFree);
    const std::size_t mask = capacity - 1;
    const double inv = 1.0 / voxel;
    for (const auto& p : points) {
        // 21 bits per axis: cells of ≥ 1 cm over ±10 km stay distinct. Double, as in the first
        // version: the same cells, so the same points, bit for bit.
        const auto cell = [&](double v) {
            return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(v * inv)) &
                                              0x1fffff);
        };
        const std::uint64_t key = (cell(p.x()) << 42) | (cell(p.y()) << 21) | cell(p.z());
        std::size_t i = static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> 20) & mask;
        while (table[i] != kFree && table[i] != key)
            i = (i + 1) & mask;
        if (table[i] == key) continue;
        table[i] = key;
        out.push_back(p);
    }
}

}  // namespace

PointCloud voxelDownsample(const PointCloud& points, double voxel) {
    PointCloud out;
    std::vector<std::uint64_t> table;
    downsampleInto(points, voxel, out, table);
    return out;
}

KestrelSlam::KestrelSlam(SlamConfig config)
    : config_(std::move(config)),
      map_(config_.kestrel.map_voxel, config_.kestrel.max_points_per_voxel,
           config_.kestrel.min_point_spacing,
           VoxelMap::PlaneOptions{config_.kestrel.voxel_planes, config_.kestrel.plane_min_points,
                                  config_.kestrel.plane_max_rms}) {}

void KestrelSlam::reset() {
    map_.clear();
    started_ = false;
    pose_ = previous_pose_ = {};
    velocity_.setZero();
    last_odometry_.reset();
    last_prune_.setZero();
    matched_height_ = 0;
    sse_ = 0;
    samples_ = 0;
    degenerate_run_ = 0;
    heading_offset_ = 0;
    imu_velocity_.setZero();
    imu_velocity_valid_ = false;
    imu_cov_.setZero();
    accel_bias_.setZero();
    accel_bias_started_ = false;
    frame_sum_ = 0;
    frame_count_ = 0;
    last_imu_.reset();
    last_t_ = 0;
}

PointCloud KestrelSlam::mapPoints() const {
    PointCloud points = map_.points();
    const float unsquash = static_cast<float>(1.0 / config_.kestrel.vertical_scale);
    for (auto& p : points)
        p.z() *= unsquash;
    return points;
}

// The engine, per scan (README "The kestrel engine, per scan" tells each step's why).
SlamFix KestrelSlam::process(const ScanInput& input) {
    const auto start = Clock::now();
    SlamFix fix;
    fix.t = input.t;
    fix.z = input.height;
    projectAndDecimate(input);
    const RegistrationPoints scan = selectRegistrationPoints();
    fix.scan_points = static_cast<int>(scan.points->size());
    if (!started_) {
        if (!src_.empty()) startMap(input, fix);
        return finish(input, start, fix);
    }
    const Prediction prediction = predict(input);
    const Registration registration = registerScan(input, scan, prediction);
    assessQuality(scan, registration, fix);
    previous_pose_ = pose_;
    updateMotion(input, prediction, registration, fix);
    if (!fix.accepted) {
        coast(input, prediction.prior, registration.scan.matched, fix);
        return finish(input, start, fix);
    }
    adopt(input, prediction.prior, registration.est);
    updateMap(input, prediction, fix);
    return finish(input, start, fix);
}

// Project and decimate: the sweep (or the given body points) levelled with roll and pitch into
// level_ (body frame without tilt, m), then one point per scan_voxel cell into src_ — the cloud
// the map gets.
void KestrelSlam::projectAndDecimate(const ScanInput& input) {
    const PointCloud* body = &input.body_points;
    if (input.body_points.empty()) {
        body_ = scanToBody(input.scan, config_.projection);
        body = &body_;
    }
    level_ = levelPoints(*body, input.roll, input.pitch);
    downsampleInto(level_, config_.kestrel.scan_voxel, src_, cells_);
}

// The points that register, from src_: all of them, or on the bounded-cost path a coarser
// subsample in reg_. The result points into src_ or reg_ (valid until the next scan).
KestrelSlam::RegistrationPoints KestrelSlam::selectRegistrationPoints() {
    const KestrelConfig& c = config_.kestrel;
    RegistrationPoints scan;
    // A scan with more than max_register_points decimated points (a 1080-beam sweep) registers
    // a coarser geometric subsample, grown until it fits, and refits its lines/planes only after
    // reassociate_motion of movement: the bounded-cost path. Smaller scans take every decimated
    // point and refit on every iteration.
    scan.bounded =
        c.max_register_points > 0 && src_.size() > static_cast<std::size_t>(c.max_register_points);
    if (scan.bounded) {
        double voxel = std::max(c.register_voxel, c.scan_voxel);
        downsampleInto(src_, voxel, reg_, cells_);
        for (int grow = 0;
             grow < 8 && reg_.size() > static_cast<std::size_t>(c.max_register_points); ++grow) {
            voxel *= 1.4;
            downsampleInto(src_, voxel, reg_, cells_);
        }
    }
    scan.points = scan.bounded ? &reg_ : &src_;
    scan.reassociate = scan.bounded ? c.reassociate_motion : 0.0;
    // The bounded path takes its correspondences from the map's per-voxel plane cache (one
    // probe per touched voxel) instead of a k-nearest search and a fit per point.
    scan.voxel_planes = scan.bounded && c.voxel_planes;
    return scan;
}

// The first scan with points: it defines the map frame (origin here, yaw = the heading input)
// and is the map's first content; the motion state starts at rest. Accepted.
void KestrelSlam::startMap(const ScanInput& input, SlamFix& fix) {
    pose_ = previous_pose_ = {0, 0, input.heading};
    velocity_.setZero();
    imu_velocity_.setZero();
    imu_velocity_valid_ = false;
    frame_sum_ = 0;
    frame_count_ = 0;
    insertScan(input.height, fix);
    matched_height_ = input.height;
    started_ = true;
    fix.accepted = true;
}

// An unaccepted fix: the pose is the prediction (world frame). The map is left alone, except
// that a scan finding no map far from the heights mapped so far extends the map there.
void KestrelSlam::coast(const ScanInput& input, const Pose2D& prior, int matched, SlamFix& fix) {
    const KestrelConfig& c = config_.kestrel;
    pose_ = prior;
    // A vehicle that climbs or descends beyond the heights it has mapped finds nothing
    // within the threshold: the map has no points there yet, not a wrong pose. Like the
    // seed's insertion after 0.2 m of height change, extend the map upwards (or down) with
    // this scan at the predicted pose; the fix stays unaccepted (the estimator coasts for a
    // scan or two) and the next scans match against it.
    if (matched < c.min_correspondences &&
        std::abs(input.height - matched_height_) > c.vertical_extension) {
        insertScan(input.height, fix);
        matched_height_ = input.height;
    }
}

// An accepted fix: the pose becomes the estimate `est` (world frame), and the prediction's error
// against it (`prior`, metres with yaw as metres at reference_range) feeds the adaptive
// threshold's statistics.
void KestrelSlam::adopt(const ScanInput& input, const Pose2D& prior, const Pose2D& est) {
    const KestrelConfig& c = config_.kestrel;
    matched_height_ = input.height;
    const Pose2D deviation = between(prior, est);
    const double model_error = std::hypot(deviation.x, deviation.y) +
                               2.0 * c.reference_range * std::sin(std::abs(deviation.yaw) / 2.0);
    if (model_error > c.min_motion) {
        sse_ += model_error * model_error;
        ++samples_;
    }
    pose_ = est;
}

// The map after an accepted fix at pose_: the decimated scan inserted (degenerate fixes too
// with insert_degenerate), the frame aligned once with the heading input, far voxels removed.
// Adds the insertion and removal times to fix.insert_ms.
void KestrelSlam::updateMap(const ScanInput& input, const Prediction& prediction, SlamFix& fix) {
    const KestrelConfig& c = config_.kestrel;
    if (!fix.degenerate || c.insert_degenerate) insertScan(input.height, fix);
    // The frame's yaw, once: with the gyro predicting yaw nothing ties the map to the heading
    // input after the first scan, whose one sample set the frame; align it with their mean.
    if (prediction.filter && c.imu_gyro_noise > 0 && c.frame_heading_scans > 0 &&
        frame_count_ >= 0 && !fix.degenerate) {
        frame_sum_ += wrapAngle(input.heading - pose_.yaw);
        if (++frame_count_ >= c.frame_heading_scans) {
            alignFrame(frame_sum_ / frame_count_);
            frame_count_ = -1;
        }
    }
    pruneMap(input.height, fix);
}

// Rotates the world frame by `d` (rad, about z through the origin): the poses, the inertial
// state and its covariance, the heading offset, the pruning anchor and the map's points.
void KestrelSlam::alignFrame(double d) {
    const Eigen::Rotation2Dd r(d);
    const auto turn = [&](Pose2D& p) {
        const Eigen::Vector2d xy = r * Eigen::Vector2d(p.x, p.y);
        p = {xy.x(), xy.y(), wrapAngle(p.yaw + d)};
    };
    turn(pose_);
    turn(previous_pose_);
    imu_velocity_ = r * imu_velocity_;
    // Position and velocity turn with the frame; the bias is the body's.
    Eigen::Matrix<double, 6, 6> r6 = Eigen::Matrix<double, 6, 6>::Identity();
    r6.block<2, 2>(0, 0) = r.toRotationMatrix();
    r6.block<2, 2>(2, 2) = r.toRotationMatrix();
    imu_cov_ = r6 * imu_cov_ * r6.transpose();
    heading_offset_ = wrapAngle(heading_offset_ + d);
    last_prune_ = r * last_prune_;
    PointCloud points = map_.points();
    const Eigen::Matrix3f rz =
        Eigen::AngleAxisf(static_cast<float>(d), Eigen::Vector3f::UnitZ()).toRotationMatrix();
    for (auto& p : points)
        p = rz * p;
    map_.clear();
    map_.insert(points);
}

// Bounded memory: the voxels farther than map_radius from pose_ (at `height`, m, in the map's
// squashed z) go, whenever the vehicle has moved a map voxel since the last removal. The time
// is added to fix.insert_ms.
void KestrelSlam::pruneMap(double height, SlamFix& fix) {
    const KestrelConfig& c = config_.kestrel;
    const Eigen::Vector2d xy(pose_.x, pose_.y);
    if ((xy - last_prune_).norm() > c.map_voxel) {
        const auto t0 = Clock::now();
        map_.removeFarFrom(Eigen::Vector3d(pose_.x, pose_.y, height * c.vertical_scale),
                           c.map_radius);
        last_prune_ = xy;
        fix.insert_ms += msSince(t0);
    }
}

// Inserts src_ at pose_ and `height` (m) into the map; sets fix.inserted and fix.insert_ms.
void KestrelSlam::insertScan(double height, SlamFix& fix) {
    const auto t0 = Clock::now();
    toWorld(pose_, height, src_, world_);
    map_.insert(world_);
    fix.inserted = true;
    fix.insert_ms = msSince(t0);
}

// Body points `from` (levelled, m) at pose `p` and `height` into `out`: the map's world frame,
// whose z is compressed by vertical_scale (see the config).
void KestrelSlam::toWorld(const Pose2D& p, double height, const PointCloud& from,
                          PointCloud& out) const {
    const Eigen::Vector3f squash(1.0f, 1.0f, static_cast<float>(config_.kestrel.vertical_scale));
    const Eigen::Matrix3f r =
        Eigen::AngleAxisf(static_cast<float>(p.yaw), Eigen::Vector3f::UnitZ()).toRotationMatrix();
    const Eigen::Vector3f t(static_cast<float>(p.x), static_cast<float>(p.y),
                            static_cast<float>(height));
    out.resize(from.size());
    for (std::size_t i = 0; i < from.size(); ++i)
        out[i] = (r * from[i] + t).cwiseProduct(squash);
}

// Completes `fix` with the pose, the map size and process()'s time since `start`, and keeps
// this scan's inputs that the next scan's prediction differences against.
SlamFix KestrelSlam::finish(const ScanInput& input, Clock::time_point start, SlamFix& fix) {
    fix.x = pose_.x;
    fix.y = pose_.y;
    fix.yaw = pose_.yaw;
    fix.map_points = map_.pointCount();
    fix.time_ms = msSince(start);
    last_heading_ = input.heading;
    last_t_ = input.t;
    last_imu_ = input.imu_velocity;
    if (input.odometry) last_odometry_ = input.odometry;
    return fix;
}

}  // namespace kestrel::slam
