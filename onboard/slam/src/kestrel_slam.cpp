#include "kestrel/slam/kestrel_slam.h"

#include "kestrel/slam/surface_fit.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>

namespace kestrel::slam {

namespace {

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

// Degeneracy analysis of one Gauss-Newton system (Zhang, Kaess & Singh 2016, "On degeneracy of
// optimization-based state estimation problems"). The scan's Hessian H of (x, y, yaw) is judged
// in scaled coordinates u = (x, y, L·yaw), L = the points' RMS lever arm (so a yaw error is
// metres at the points), normalised by the weight sum: Hn = D·H·D / Σw, D = diag(1, 1, 1/L).
// Its eigenvalues are then the mean squared normal component along each eigen-direction, in
// [0, 1], independent of the number of points and of the robust kernel's scale. A direction
// whose eigenvalue is below `threshold` is degenerate.
struct Spectrum {
    Eigen::Matrix3d d = Eigen::Matrix3d::Identity();   // D
    Eigen::Matrix3d v = Eigen::Matrix3d::Identity();   // eigenvectors of Hn (columns, u space)
    Eigen::Vector3d lambda = Eigen::Vector3d::Zero();  // eigenvalues of Hn, ascending
    int degenerate = 3;                                // how many (the first ones)
};

Spectrum analyse(const Eigen::Matrix3d& h, double weight_sum, double lever2_sum, double threshold) {
    Spectrum s;
    if (!(weight_sum > 0)) return s;
    const double lever = std::sqrt(std::max(lever2_sum / weight_sum, 1e-6));
    s.d.diagonal() << 1.0, 1.0, 1.0 / lever;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
    es.computeDirect(s.d * h * s.d / weight_sum);
    s.v = es.eigenvectors();
    s.lambda = es.eigenvalues();
    s.degenerate = 0;
    while (s.degenerate < 3 && !(s.lambda(s.degenerate) >= threshold))
        ++s.degenerate;
    return s;
}

// Solution remapping: the Gauss-Newton step of H·dx = −g restricted to the well-constrained
// eigen-directions of `s` (in u space: du = Vc (Vcᵀ Hu Vc)⁻¹ Vcᵀ (−gu), dx = D·du). Along the
// degenerate directions the estimate does not move: it stays at the motion prior it started
// from, instead of sliding wherever noise and geometry that changes with height pull it.
Eigen::Vector3d constrainedStep(const Spectrum& s, const Eigen::Matrix3d& h,
                                const Eigen::Vector3d& g) {
    const int k = 3 - s.degenerate;
    // Nothing degenerate: the plain step, in the plain arithmetic (fixed size, no allocation).
    if (k == 3) return h.ldlt().solve(-g);
    if (k <= 0) return Eigen::Vector3d::Zero();
    // Fixed-capacity matrices: no heap allocation inside the Gauss-Newton loop.
    using Basis = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, 2>;
    using Small = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 2, 2>;
    using SmallVec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 2, 1>;
    const Basis vc = s.v.rightCols(k);
    const Small hr = vc.transpose() * (s.d * h * s.d) * vc;
    const SmallVec gr = vc.transpose() * (s.d * g);
    const SmallVec dr = hr.ldlt().solve(-gr);
    return s.d * (vc * dr);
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

SlamFix KestrelSlam::process(const ScanInput& input) {
    const auto start = std::chrono::steady_clock::now();
    const auto ms_since = [](std::chrono::steady_clock::time_point t0) {
        return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
            .count();
    };
    const KestrelConfig& c = config_.kestrel;
    SlamFix fix;
    fix.t = input.t;
    fix.z = input.height;

    // Steps 1-2: project, level, decimate (src_: for the map; reg_: for registration).
    const PointCloud* body = &input.body_points;
    if (input.body_points.empty()) {
        body_ = scanToBody(input.scan, config_.projection);
        body = &body_;
    }
    level_ = levelPoints(*body, input.roll, input.pitch);
    downsampleInto(level_, c.scan_voxel, src_, cells_);
    // A scan with more than max_register_points decimated points (a 1080-beam sweep) registers
    // a coarser geometric subsample, grown until it fits, and refits its lines/planes only after
    // reassociate_motion of movement: the bounded-cost path. Smaller scans take every decimated
    // point and refit on every iteration.
    const bool bounded =
        c.max_register_points > 0 && src_.size() > static_cast<std::size_t>(c.max_register_points);
    if (bounded) {
        double voxel = std::max(c.register_voxel, c.scan_voxel);
        downsampleInto(src_, voxel, reg_, cells_);
        for (int grow = 0;
             grow < 8 && reg_.size() > static_cast<std::size_t>(c.max_register_points); ++grow) {
            voxel *= 1.4;
            downsampleInto(src_, voxel, reg_, cells_);
        }
    }
    const PointCloud& reg = bounded ? reg_ : src_;
    const double reassociate = bounded ? c.reassociate_motion : 0.0;
    // The bounded path takes its correspondences from the map's per-voxel plane cache (one
    // probe per touched voxel) instead of a k-nearest search and a fit per point.
    const bool voxel_planes = bounded && c.voxel_planes;
    fix.scan_points = static_cast<int>(reg.size());
    // The map lives in a space whose z is compressed by vertical_scale (see the config).
    const Eigen::Vector3f squash(1.0f, 1.0f, static_cast<float>(c.vertical_scale));
    const auto toWorld = [&](const Pose2D& p, const PointCloud& from, PointCloud& out) {
        const Eigen::Matrix3f r =
            Eigen::AngleAxisf(static_cast<float>(p.yaw), Eigen::Vector3f::UnitZ())
                .toRotationMatrix();
        const Eigen::Vector3f t(static_cast<float>(p.x), static_cast<float>(p.y),
                                static_cast<float>(input.height));
        out.resize(from.size());
        for (std::size_t i = 0; i < from.size(); ++i)
            out[i] = (r * from[i] + t).cwiseProduct(squash);
    };
    const auto insert = [&](SlamFix& f) {
        const auto t0 = std::chrono::steady_clock::now();
        toWorld(pose_, src_, world_);
        map_.insert(world_);
        f.inserted = true;
        f.insert_ms = ms_since(t0);
    };
    const auto finish = [&](SlamFix& f) {
        f.x = pose_.x;
        f.y = pose_.y;
        f.yaw = pose_.yaw;
        f.map_points = map_.pointCount();
        f.time_ms = ms_since(start);
        last_heading_ = input.heading;
        last_t_ = input.t;
        last_imu_ = input.imu_velocity;
        if (input.odometry) last_odometry_ = input.odometry;
        return f;
    };

    if (!started_) {
        if (src_.empty()) return finish(fix);
        pose_ = previous_pose_ = {0, 0, input.heading};
        velocity_.setZero();
        imu_velocity_.setZero();
        imu_velocity_valid_ = false;
        frame_sum_ = 0;
        frame_count_ = 0;
        insert(fix);
        matched_height_ = input.height;
        started_ = true;
        fix.accepted = true;
        return finish(fix);
    }

    // Step 3: predict.
    Pose2D prior;
    const bool odometry = input.odometry && last_odometry_;
    const double dt = input.t - last_t_;
    // A scan after a pause (the LiDAR out, scans dropped) is not one scan interval on: the motion
    // models say nothing across it. The accelerometer prior needs a velocity change over a sane
    // interval, and the constant-velocity state (m per scan) must not learn the whole pause's
    // displacement as one scan's step (it did: 0.1 m of drift over a 4 s outage became 4 m/s).
    constexpr double kMaxPredictionGap = 0.5;  // s
    const bool gap = !(dt > 0 && dt <= kMaxPredictionGap);
    const bool use_imu = !odometry && c.imu_prior && input.imu_velocity && last_imu_ &&
                         input.imu_velocity->epoch == last_imu_->epoch &&
                         input.imu_velocity->integral.allFinite() &&
                         last_imu_->integral.allFinite() && !gap;
    Eigen::Vector2d imu_velocity_predicted = Eigen::Vector2d::Zero();
    const bool bias = c.imu_filter && c.imu_accel_bias_sigma > 0;
    if (odometry) {
        prior = compose(pose_, between(*last_odometry_, *input.odometry));
    } else {
        prior = compose(pose_, {velocity_.x(), velocity_.y(), 0.0});
        prior.yaw = c.heading_offset_smoothing > 0
                        ? wrapAngle(input.heading + heading_offset_)
                        : wrapAngle(pose_.yaw + (input.heading - last_heading_));
    }
    if (use_imu) {
        // Restart from the constant-velocity state (m per scan, body frame) when the last scan
        // had no velocity change.
        if (!imu_velocity_valid_) {
            imu_velocity_ = Eigen::Rotation2Dd(pose_.yaw) * velocity_ / dt;
            // The bias is the sensor's: what was learnt of it survives the restart (its
            // correlations with the old velocity do not).
            const Eigen::Matrix2d bias_cov =
                accel_bias_started_
                    ? imu_cov_.bottomRightCorner<2, 2>().eval()
                    : Eigen::Matrix2d(c.imu_accel_bias_sigma * c.imu_accel_bias_sigma *
                                      Eigen::Matrix2d::Identity());
            imu_cov_.setZero();
            imu_cov_.diagonal().head<4>() << 1e-4, 1e-4, 1e-2, 1e-2;
            if (bias) {
                imu_cov_.bottomRightCorner<2, 2>() = bias_cov;
                accel_bias_started_ = true;
            }
            imu_yaw_var_ = 1e-4;
        }
        if (c.imu_filter && c.imu_gyro_noise > 0) {
            prior.yaw =
                wrapAngle(pose_.yaw + input.imu_velocity->yaw_integral - last_imu_->yaw_integral);
            imu_yaw_var_ += c.imu_gyro_noise * c.imu_gyro_noise * dt;
        }
        // The increment is in the heading input's frame; the map's differs by its yaw offset.
        // The bias estimate comes off it: dv = R·(Δintegral − H·b), H = [[c, −s], [s, c]] from
        // Δheading_integral (imu_velocity.h), so ∂dv/∂b = −R·H.
        const Eigen::Matrix2d to_map =
            Eigen::Rotation2Dd(wrapAngle(prior.yaw - input.heading)).toRotationMatrix();
        Eigen::Matrix2d dv_db = Eigen::Matrix2d::Zero();
        if (bias) {
            const Eigen::Vector2d hi =
                input.imu_velocity->heading_integral - last_imu_->heading_integral;
            Eigen::Matrix2d h;
            h << hi.x(), -hi.y(), hi.y(), hi.x();
            dv_db = -to_map * h;
        }
        const Eigen::Vector2d dv =
            to_map * (input.imu_velocity->integral - last_imu_->integral) + dv_db * accel_bias_;
        if (c.imu_filter) {
            // Constant velocity + the integrated acceleration's random walk; the bias a random
            // walk of its own, entering the velocity through dv_db (and the position by half).
            Eigen::Matrix<double, 6, 6> f = Eigen::Matrix<double, 6, 6>::Identity();
            f.block<2, 2>(0, 2) = dt * Eigen::Matrix2d::Identity();
            f.block<2, 2>(0, 4) = 0.5 * dt * dv_db;
            f.block<2, 2>(2, 4) = dv_db;
            const double q = c.imu_accel_noise * c.imu_accel_noise;
            const Eigen::Matrix2d i2 = Eigen::Matrix2d::Identity();
            Eigen::Matrix<double, 6, 6> qm = Eigen::Matrix<double, 6, 6>::Zero();
            qm.block<2, 2>(0, 0) = q * dt * dt * dt / 3 * i2;
            qm.block<2, 2>(0, 2) = q * dt * dt / 2 * i2;
            qm.block<2, 2>(2, 0) = q * dt * dt / 2 * i2;
            qm.block<2, 2>(2, 2) = q * dt * i2;
            if (bias)
                qm.block<2, 2>(4, 4) = c.imu_accel_bias_walk * c.imu_accel_bias_walk * dt * i2;
            imu_cov_ = f * imu_cov_ * f.transpose() + qm;
        }
        imu_velocity_predicted = imu_velocity_ + dv;
        const Eigen::Vector2d step = (imu_velocity_ + 0.5 * dv) * dt;
        prior.x = pose_.x + step.x();
        prior.y = pose_.y + step.y();
    }

    // Step 4: register. The soft x-y prior: the accelerometer-propagated prediction's, else the
    // general one.
    const bool filter = use_imu && c.imu_filter;
    const double sigma_xy =
        use_imu && !filter && c.imu_prior_sigma_xy > 0 ? c.imu_prior_sigma_xy : c.prior_sigma_xy;
    Eigen::Matrix2d filter_info = Eigen::Matrix2d::Zero();  // P_pp⁻¹
    if (filter) filter_info = imu_cov_.topLeftCorner<2, 2>().inverse();
    const double sigma = samples_ > 0 ? std::sqrt(sse_ / samples_) : c.initial_threshold / 3.0;
    double tau = std::clamp(3.0 * sigma, c.min_threshold, c.map_voxel);
    double kappa = tau / 9.0;  // σ/3
    double kappa2 = kappa * kappa;
    Pose2D est = prior;
    Pose2D fitted_at = prior;  // where the cached lines/planes were fitted
    bool refit = true;
    const auto moved = [&](const Pose2D& a, const Pose2D& b) {
        return std::hypot(a.x - b.x, a.y - b.y) +
               c.reference_range * std::abs(wrapAngle(a.yaw - b.yaw));
    };
    Eigen::Matrix3d h_scan = Eigen::Matrix3d::Zero();
    Spectrum spectrum;
    double weight_sum = 0, lever2_sum = 0, inlier_r2 = 0, wr2_sum = 0;
    int inliers = 0, matched = 0;
    std::array<Eigen::Vector3f, 16> nb;
    matches_.resize(reg.size());
    for (int attempt = 0; attempt < 2; ++attempt) {
        if (attempt == 1) {
            // The first attempt failed (too few matches or inliers): the prediction was further off
            // than the adaptive threshold. Start again from the prediction with retry_threshold.
            const bool failed =
                matched < c.min_correspondences ||
                static_cast<double>(inliers) < c.min_inlier_ratio * static_cast<double>(reg.size());
            if (!failed || !(c.retry_threshold > tau)) break;
            tau = std::min(c.retry_threshold, c.map_voxel);
            kappa = tau / 9.0;
            kappa2 = kappa * kappa;
            est = fitted_at = prior;
            refit = true;
            ++fix.retries;
        }
        const int max_iterations = bounded ? c.bounded_max_iterations : c.max_iterations;
        for (int it = 0; it < max_iterations; ++it) {
            toWorld(est, reg, world_);
            if (refit) {
                for (std::size_t i = 0; i < reg.size(); ++i) {
                    Match& m = matches_[i];
                    if (voxel_planes) {
                        m.valid = map_.nearestPlane(world_[i], tau, m.surface);
                    } else {
                        const int count = map_.nearest(world_[i], tau, c.neighbours, nb.data());
                        m.valid = fitSurface(nb.data(), count, m.surface);
                    }
                }
                fitted_at = est;
                refit = false;
            }
            Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
            Eigen::Vector3d g = Eigen::Vector3d::Zero();
            weight_sum = lever2_sum = inlier_r2 = wr2_sum = 0;
            inliers = matched = 0;
            for (std::size_t i = 0; i < reg.size(); ++i) {
                const Match& m = matches_[i];
                if (!m.valid) continue;
                const Eigen::Vector3d qd = world_[i].cast<double>();
                const Eigen::Vector3d& n = m.surface.n;
                const double r = n.dot(qd - m.surface.mean);
                if (std::abs(r) > tau) continue;
                ++matched;
                const double ax = qd.x() - est.x, ay = qd.y() - est.y;
                const Eigen::Vector3d j(n.x(), n.y(), -n.x() * ay + n.y() * ax);
                const double denom = kappa2 + r * r;
                const double w = kappa2 * kappa2 / (denom * denom);
                h += w * j * j.transpose();
                g += w * j * r;
                weight_sum += w;
                wr2_sum += w * r * r;
                lever2_sum += w * (ax * ax + ay * ay);
                if (std::abs(r) < 3.0 * kappa) {
                    ++inliers;
                    inlier_r2 += r * r;
                }
            }
            h_scan = h;
            fix.iterations = it + 1;
            if (matched < 3) break;
            Eigen::Matrix3d h_total = h;
            Eigen::Vector3d g_total = g;
            if (sigma_xy > 0 || c.prior_sigma_yaw > 0) {  // soft prior: (est − prior)ᵀ Λ (…)
                const Eigen::Vector3d info(
                    sigma_xy > 0 ? 1 / (sigma_xy * sigma_xy) : 0,
                    sigma_xy > 0 ? 1 / (sigma_xy * sigma_xy) : 0,
                    c.prior_sigma_yaw > 0 ? 1 / (c.prior_sigma_yaw * c.prior_sigma_yaw) : 0);
                const Eigen::Vector3d e(est.x - prior.x, est.y - prior.y,
                                        wrapAngle(est.yaw - prior.yaw));
                // Scale the prior into the robust problem's weight units.
                h_total.diagonal() += info * kappa2;
                g_total += (info * kappa2).cwiseProduct(e);
            }
            if (filter) {
                const Eigen::Matrix2d info = kappa2 * c.imu_scan_noise_scale * filter_info;
                h_total.topLeftCorner<2, 2>() += info;
                g_total.head<2>() += info * Eigen::Vector2d(est.x - prior.x, est.y - prior.y);
                if (c.imu_gyro_noise > 0) {
                    const double yaw_info = kappa2 * c.imu_scan_noise_scale / imu_yaw_var_;
                    h_total(2, 2) += yaw_info;
                    g_total(2) += yaw_info * wrapAngle(est.yaw - prior.yaw);
                }
            }
            // Re-analysed every iteration: Zhang et al. fix the basis at the first iteration,
            // but here the first iteration's correspondences (at the prior, wide threshold)
            // often still constrain a direction that the converged ones do not — measured on the
            // ramp test: slide 0.19 m with the first-iteration basis, 0.05 m re-analysed.
            spectrum = analyse(h, weight_sum, lever2_sum, c.degeneracy_threshold);
            const Eigen::Vector3d dx = c.remap_degenerate
                                           ? constrainedStep(spectrum, h_total, g_total)
                                           : Eigen::Vector3d(h_total.ldlt().solve(-g_total));
            if (!dx.allFinite()) break;
            est.x += dx.x();
            est.y += dx.y();
            est.yaw = wrapAngle(est.yaw + dx.z());
            const double since_fit = moved(est, fitted_at);
            if (dx.head<2>().norm() < c.converged_translation &&
                std::abs(dx.z()) < c.converged_yaw) {
                // Converged on the cached fits: done if they were made close enough to here.
                if (reassociate <= 0 || since_fit <= 0.1 * reassociate) break;
                refit = true;
                continue;
            }
            refit = reassociate <= 0 || since_fit > reassociate;
        }
    }

    // Step 5: quality.
    fix.correspondences = matched;
    fix.inlier_ratio =
        reg.empty() ? 0.0 : static_cast<double>(inliers) / static_cast<double>(reg.size());
    fix.rms = inliers > 0 ? std::sqrt(inlier_r2 / inliers) : 0.0;
    spectrum = analyse(h_scan, weight_sum, lever2_sum, c.degeneracy_threshold);
    fix.degenerate = spectrum.degenerate > 0;
    fix.constraint = spectrum.lambda;
    fix.constraint_directions = spectrum.v;
    fix.degenerate_directions = spectrum.degenerate;
    fix.lever_arm = weight_sum > 0 ? 1.0 / spectrum.d(2, 2) : 0.0;
    // The prediction's own uncertainty, for the degenerate directions: the RMS of its past errors
    // (the adaptive threshold's σ, metres; yaw as metres at the lever arm), growing like a random
    // walk over consecutive degenerate fixes, since each keeps the prediction there.
    degenerate_run_ = fix.degenerate ? degenerate_run_ + 1 : 0;
    const double prior_var = std::max(sigma, c.min_motion) * std::max(sigma, c.min_motion) *
                             std::max(degenerate_run_, 1);
    if (weight_sum > 0 && spectrum.degenerate < 3) {
        // s² = weighted residual variance; cov = s²·H⁻¹ (Gauss-Newton) in the constrained
        // directions, prior_var in the degenerate ones (in u space, then back: cov = D·cov_u·D).
        const double s2 = wr2_sum / std::max(weight_sum - 3.0, 1.0);
        const int k = 3 - spectrum.degenerate;
        const Eigen::MatrixXd vc = spectrum.v.rightCols(k);
        const Eigen::MatrixXd hr = vc.transpose() * (spectrum.d * h_scan * spectrum.d) * vc;
        Eigen::Matrix3d cov_u = s2 * vc * hr.inverse() * vc.transpose();
        for (int i = 0; i < spectrum.degenerate; ++i)
            cov_u += prior_var * spectrum.v.col(i) * spectrum.v.col(i).transpose();
        fix.covariance = spectrum.d * cov_u * spectrum.d;
    } else {
        fix.covariance = prior_var * spectrum.d * spectrum.d;  // nothing constrains the pose
    }

    // Step 6: accept or keep the prediction.
    fix.accepted = matched >= c.min_correspondences && fix.inlier_ratio >= c.min_inlier_ratio;
    previous_pose_ = pose_;
    // The constant-velocity model's velocity: smoothed over scans, since one scan's error (a
    // few cm at 40 Hz is 1 m/s) would otherwise be repeated by every following prediction — and
    // along a weakly constrained direction nothing corrects it (the seed-1 mission's 0.25 m per
    // scan slide). A degenerate fix says nothing about motion along its free direction, so it
    // does not update the velocity; the velocity decays instead, towards hover.
    const auto updateVelocity = [&](const Pose2D& next) {
        if (use_imu) {
            // The inertial propagation, corrected by the fix: imu_filter — the Kalman update with
            // the scan's information (the fix's x-y posterior conditions the velocity through
            // their covariance); otherwise a fixed gain on the fix's deviation from the
            // prediction. Along degenerate directions the deviation is zero (step 4). The
            // constant-velocity state follows, for scans without an inertial input.
            imu_velocity_ = imu_velocity_predicted;
            if (filter && fix.accepted && h_scan(2, 2) > 0) {
                const Eigen::Matrix2d hs =
                    h_scan.topLeftCorner<2, 2>() -
                    h_scan.topRightCorner<2, 1>() * h_scan.bottomLeftCorner<1, 2>() / h_scan(2, 2);
                const Eigen::Matrix2d scan_info = hs / (kappa2 * c.imu_scan_noise_scale);
                const Eigen::Matrix2d ppp = imu_cov_.topLeftCorner<2, 2>();
                const Eigen::Matrix2d post = (filter_info + scan_info).inverse();
                const Eigen::Matrix<double, 6, 2> a = imu_cov_.leftCols<2>();
                const Eigen::Vector2d innovation(next.x - prior.x, next.y - prior.y);
                imu_velocity_ += imu_cov_.block<2, 2>(2, 0) * filter_info * innovation;
                if (bias) accel_bias_ += imu_cov_.block<2, 2>(4, 0) * filter_info * innovation;
                imu_cov_ -= a * filter_info * (ppp - post) * filter_info * a.transpose();
                imu_cov_ = 0.5 * (imu_cov_ + imu_cov_.transpose()).eval();
                if (c.imu_gyro_noise > 0) {  // yaw: the scan's information, x-y marginalised
                    const Eigen::Matrix2d hxy = h_scan.topLeftCorner<2, 2>();
                    double hyaw = h_scan(2, 2);
                    if (std::abs(hxy.determinant()) > 1e-12)
                        hyaw -= (h_scan.bottomLeftCorner<1, 2>() * hxy.inverse() *
                                 h_scan.topRightCorner<2, 1>())(0, 0);
                    imu_yaw_var_ = 1 / (1 / imu_yaw_var_ +
                                        std::max(hyaw, 0.0) / (kappa2 * c.imu_scan_noise_scale));
                }
            } else if (!filter && fix.accepted) {
                imu_velocity_ +=
                    c.imu_velocity_gain * Eigen::Vector2d(next.x - prior.x, next.y - prior.y);
            }
            imu_velocity_valid_ = true;
            velocity_ =
                Eigen::Rotation2Dd(-(fix.accepted ? next.yaw : prior.yaw)) * imu_velocity_ * dt;
            return;
        }
        imu_velocity_valid_ = false;
        if (gap && !odometry) {  // the step spans the pause: no velocity from it (hover)
            velocity_.setZero();
            return;
        }
        if (!fix.accepted) return;
        if (fix.degenerate) {
            velocity_ *= c.degenerate_velocity_decay;
            return;
        }
        const Pose2D inc = between(pose_, next);
        velocity_ = c.velocity_smoothing * Eigen::Vector2d(inc.x, inc.y) +
                    (1 - c.velocity_smoothing) * velocity_;
    };
    updateVelocity(est);
    // The heading input's offset from the scans' heading, averaged over well-constrained fixes:
    // it changes only with the sensor's drift, while the input's own noise is white per sample,
    // so heading + offset predicts yaw with one sample's noise instead of the increment's two
    // plus the last fix's error — what a degenerate fix keeps along a yaw-like direction.
    if (fix.accepted && !fix.degenerate && c.heading_offset_smoothing > 0)
        heading_offset_ =
            wrapAngle(heading_offset_ + c.heading_offset_smoothing *
                                            wrapAngle(est.yaw - input.heading - heading_offset_));
    if (!fix.accepted) {
        pose_ = prior;
        // A vehicle that climbs or descends beyond the heights it has mapped finds nothing
        // within the threshold: the map has no points there yet, not a wrong pose. Like the
        // seed's insertion after 0.2 m of height change, extend the map upwards (or down) with
        // this scan at the predicted pose; the fix stays unaccepted (the estimator coasts for a
        // scan or two) and the next scans match against it.
        if (matched < c.min_correspondences &&
            std::abs(input.height - matched_height_) > c.vertical_extension) {
            insert(fix);
            matched_height_ = input.height;
        }
        return finish(fix);
    }
    matched_height_ = input.height;
    const Pose2D deviation = between(prior, est);
    const double model_error = std::hypot(deviation.x, deviation.y) +
                               2.0 * c.reference_range * std::sin(std::abs(deviation.yaw) / 2.0);
    if (model_error > c.min_motion) {
        sse_ += model_error * model_error;
        ++samples_;
    }
    pose_ = est;

    // Step 7: map update and bounded removal.
    if (!fix.degenerate || c.insert_degenerate) insert(fix);
    // The frame's yaw, once: with the gyro predicting yaw nothing ties the map to the heading
    // input after the first scan, whose one sample set the frame; align it with their mean.
    if (filter && c.imu_gyro_noise > 0 && c.frame_heading_scans > 0 && frame_count_ >= 0 &&
        !fix.degenerate) {
        frame_sum_ += wrapAngle(input.heading - pose_.yaw);
        if (++frame_count_ >= c.frame_heading_scans) {
            const double d = frame_sum_ / frame_count_;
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
                Eigen::AngleAxisf(static_cast<float>(d), Eigen::Vector3f::UnitZ())
                    .toRotationMatrix();
            for (auto& p : points)
                p = rz * p;
            map_.clear();
            map_.insert(points);
            frame_count_ = -1;
        }
    }
    const Eigen::Vector2d xy(pose_.x, pose_.y);
    if ((xy - last_prune_).norm() > c.map_voxel) {
        const auto t0 = std::chrono::steady_clock::now();
        map_.removeFarFrom(Eigen::Vector3d(pose_.x, pose_.y, input.height * c.vertical_scale),
                           c.map_radius);
        last_prune_ = xy;
        fix.insert_ms += ms_since(t0);
    }
    return finish(fix);
}

}  // namespace kestrel::slam
