// KestrelSlam's registration and its judgement: Gauss-Newton over (x, y, yaw) against the voxel
// map's lines and planes, the degeneracy analysis and solution remapping, the quality figures,
// the covariance and the acceptance.
#include "kestrel/slam/kestrel_slam.h"

#include "kestrel/slam/surface_fit.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>

namespace kestrel::slam {

namespace {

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

// Registers the scan (body frame, levelled) from the prediction: Gauss-Newton at the adaptive
// threshold τ = 3σ; when that finds too few matches or inliers, once more from the prediction at
// retry_threshold. The result's statistics are the last iteration's.
KestrelSlam::Registration KestrelSlam::registerScan(const ScanInput& input,
                                                    const RegistrationPoints& scan,
                                                    const Prediction& prediction) {
    const KestrelConfig& c = config_.kestrel;
    const PointCloud& reg = *scan.points;
    // The soft x-y prior: the accelerometer-propagated prediction's, else the general one.
    const double sigma_xy = prediction.use_imu && !prediction.filter && c.imu_prior_sigma_xy > 0
                                ? c.imu_prior_sigma_xy
                                : c.prior_sigma_xy;
    Registration r;
    r.sigma = samples_ > 0 ? std::sqrt(sse_ / samples_) : c.initial_threshold / 3.0;
    double tau = std::clamp(3.0 * r.sigma, c.min_threshold, c.map_voxel);
    double kappa = tau / 9.0;  // σ/3
    r.kappa2 = kappa * kappa;
    r.est = prediction.prior;
    matches_.resize(reg.size());
    gaussNewton(input, scan, prediction, sigma_xy, tau, kappa, r);
    // Too few matches or inliers: the prediction was further off than the adaptive threshold.
    // Start again from the prediction with retry_threshold.
    const bool failed =
        r.scan.matched < c.min_correspondences ||
        static_cast<double>(r.scan.inliers) < c.min_inlier_ratio * static_cast<double>(reg.size());
    if (failed && c.retry_threshold > tau) {
        tau = std::min(c.retry_threshold, c.map_voxel);
        kappa = tau / 9.0;
        r.kappa2 = kappa * kappa;
        r.est = prediction.prior;
        ++r.retries;
        gaussNewton(input, scan, prediction, sigma_xy, tau, kappa, r);
    }
    return r;
}

// Gauss-Newton iterations from r.est (world frame) with correspondences within `tau` (m) and
// the Geman-McClure scale `kappa` (m; r.kappa2 = kappa²), until converged, out of matches or at
// the iteration cap. Updates r.est, r.scan and r.iterations; world_ and matches_ are scratch.
void KestrelSlam::gaussNewton(const ScanInput& input, const RegistrationPoints& scan,
                              const Prediction& prediction, double sigma_xy, double tau,
                              double kappa, Registration& r) {
    const KestrelConfig& c = config_.kestrel;
    const PointCloud& reg = *scan.points;
    Pose2D& est = r.est;
    Pose2D fitted_at = est;  // where the cached lines/planes were fitted
    bool refit = true;
    const auto moved = [&](const Pose2D& a, const Pose2D& b) {
        return std::hypot(a.x - b.x, a.y - b.y) +
               c.reference_range * std::abs(wrapAngle(a.yaw - b.yaw));
    };
    const int max_iterations = scan.bounded ? c.bounded_max_iterations : c.max_iterations;
    for (int it = 0; it < max_iterations; ++it) {
        toWorld(est, input.height, reg, world_);
        if (refit) {
            fitSurfaces(scan, tau);
            fitted_at = est;
            refit = false;
        }
        r.scan = linearise(reg, est, tau, kappa, r.kappa2);
        r.iterations = it + 1;
        if (r.scan.matched < 3) break;
        const Eigen::Vector3d dx = solveStep(r.scan, est, prediction, sigma_xy, r.kappa2);
        if (!dx.allFinite()) break;
        est.x += dx.x();
        est.y += dx.y();
        est.yaw = wrapAngle(est.yaw + dx.z());
        const double since_fit = moved(est, fitted_at);
        if (dx.head<2>().norm() < c.converged_translation && std::abs(dx.z()) < c.converged_yaw) {
            // Converged on the cached fits: done if they were made close enough to here.
            if (scan.reassociate <= 0 || since_fit <= 0.1 * scan.reassociate) break;
            refit = true;
            continue;
        }
        refit = scan.reassociate <= 0 || since_fit > scan.reassociate;
    }
}

// Each registering point's surface (matches_), from its world position in world_: the nearest
// cached voxel plane within `tau` (m), or a line/plane fitted to its nearest map points.
void KestrelSlam::fitSurfaces(const RegistrationPoints& scan, double tau) {
    const KestrelConfig& c = config_.kestrel;
    std::array<Eigen::Vector3f, 16> nb;
    for (std::size_t i = 0; i < scan.points->size(); ++i) {
        Match& m = matches_[i];
        if (scan.voxel_planes) {
            m.valid = map_.nearestPlane(world_[i], tau, m.surface);
        } else {
            const int count = map_.nearest(world_[i], tau, c.neighbours, nb.data());
            m.valid = fitSurface(nb.data(), count, m.surface);
        }
    }
}

// The scan's normal equations at `est` (world frame): residual r = n·(q − mean) of each point q
// (world_) within `tau` (m) of its surface, Geman-McClure weight w = κ⁴/(κ² + r²)² (`kappa`, m;
// `kappa2` = κ²), Jacobian j of r over (x, y, yaw) with the lever arm about est.
KestrelSlam::ScanSystem KestrelSlam::linearise(const PointCloud& reg, const Pose2D& est, double tau,
                                               double kappa, double kappa2) const {
    ScanSystem s;
    for (std::size_t i = 0; i < reg.size(); ++i) {
        const Match& m = matches_[i];
        if (!m.valid) continue;
        const Eigen::Vector3d qd = world_[i].cast<double>();
        const Eigen::Vector3d& n = m.surface.n;
        const double r = n.dot(qd - m.surface.mean);
        if (std::abs(r) > tau) continue;
        ++s.matched;
        const double ax = qd.x() - est.x, ay = qd.y() - est.y;
        const Eigen::Vector3d j(n.x(), n.y(), -n.x() * ay + n.y() * ax);
        const double denom = kappa2 + r * r;
        const double w = kappa2 * kappa2 / (denom * denom);
        s.h += w * j * j.transpose();
        s.g += w * j * r;
        s.weight_sum += w;
        s.wr2_sum += w * r * r;
        s.lever2_sum += w * (ax * ax + ay * ay);
        if (std::abs(r) < 3.0 * kappa) {
            ++s.inliers;
            s.inlier_r2 += r * r;
        }
    }
    return s;
}

// One Gauss-Newton increment dx of (x, y, yaw) (m, m, rad) at `est`: the scan's system plus the
// soft priors towards the prediction (sigma_xy, prior_sigma_yaw; the inertial filter's
// covariance), in the robust problem's weight units (× kappa2), solved along the scan's
// well-constrained directions only (remap_degenerate).
Eigen::Vector3d KestrelSlam::solveStep(const ScanSystem& s, const Pose2D& est,
                                       const Prediction& prediction, double sigma_xy,
                                       double kappa2) const {
    const KestrelConfig& c = config_.kestrel;
    const Pose2D& prior = prediction.prior;
    Eigen::Matrix3d h_total = s.h;
    Eigen::Vector3d g_total = s.g;
    if (sigma_xy > 0 || c.prior_sigma_yaw > 0) {  // soft prior: (est − prior)ᵀ Λ (…)
        const Eigen::Vector3d info(
            sigma_xy > 0 ? 1 / (sigma_xy * sigma_xy) : 0,
            sigma_xy > 0 ? 1 / (sigma_xy * sigma_xy) : 0,
            c.prior_sigma_yaw > 0 ? 1 / (c.prior_sigma_yaw * c.prior_sigma_yaw) : 0);
        const Eigen::Vector3d e(est.x - prior.x, est.y - prior.y, wrapAngle(est.yaw - prior.yaw));
        // Scale the prior into the robust problem's weight units.
        h_total.diagonal() += info * kappa2;
        g_total += (info * kappa2).cwiseProduct(e);
    }
    if (prediction.filter) {
        const Eigen::Matrix2d info = kappa2 * c.imu_scan_noise_scale * prediction.filter_info;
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
    const Spectrum spectrum = analyse(s.h, s.weight_sum, s.lever2_sum, c.degeneracy_threshold);
    return c.remap_degenerate ? constrainedStep(spectrum, h_total, g_total)
                              : Eigen::Vector3d(h_total.ldlt().solve(-g_total));
}

// The fix's quality from the registration: the figures of `fix` (iterations, retries,
// correspondences, inlier ratio, RMS, degeneracy and spectrum, lever arm, covariance of
// (x, y, yaw) in m², rad²) and whether it is accepted. Counts degenerate_run_.
void KestrelSlam::assessQuality(const RegistrationPoints& scan, const Registration& r,
                                SlamFix& fix) {
    const KestrelConfig& c = config_.kestrel;
    const PointCloud& reg = *scan.points;
    const ScanSystem& s = r.scan;
    const Eigen::Matrix3d& h_scan = s.h;
    fix.iterations = r.iterations;
    fix.retries = r.retries;
    fix.correspondences = s.matched;
    fix.inlier_ratio =
        reg.empty() ? 0.0 : static_cast<double>(s.inliers) / static_cast<double>(reg.size());
    fix.rms = s.inliers > 0 ? std::sqrt(s.inlier_r2 / s.inliers) : 0.0;
    const Spectrum spectrum = analyse(h_scan, s.weight_sum, s.lever2_sum, c.degeneracy_threshold);
    fix.degenerate = spectrum.degenerate > 0;
    fix.constraint = spectrum.lambda;
    fix.constraint_directions = spectrum.v;
    fix.degenerate_directions = spectrum.degenerate;
    fix.lever_arm = s.weight_sum > 0 ? 1.0 / spectrum.d(2, 2) : 0.0;
    // The prediction's own uncertainty, for the degenerate directions: the RMS of its past errors
    // (the adaptive threshold's σ, metres; yaw as metres at the lever arm), growing like a random
    // walk over consecutive degenerate fixes, since each keeps the prediction there.
    degenerate_run_ = fix.degenerate ? degenerate_run_ + 1 : 0;
    const double prior_var = std::max(r.sigma, c.min_motion) * std::max(r.sigma, c.min_motion) *
                             std::max(degenerate_run_, 1);
    if (s.weight_sum > 0 && spectrum.degenerate < 3) {
        // s² = weighted residual variance; cov = s²·H⁻¹ (Gauss-Newton) in the constrained
        // directions, prior_var in the degenerate ones (in u space, then back: cov = D·cov_u·D).
        const double s2 = s.wr2_sum / std::max(s.weight_sum - 3.0, 1.0);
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
    // Accept when there are min_correspondences and min_inlier_ratio; otherwise the prediction
    // stands (coast()).
    fix.accepted = s.matched >= c.min_correspondences && fix.inlier_ratio >= c.min_inlier_ratio;
}

}  // namespace kestrel::slam
