#include "kestrel/slam/loop_refine.h"

#include <nanoflann.hpp>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace kestrel::slam {

struct SubmapPoints::Index {
    struct Adaptor {
        const std::vector<Eigen::Vector2d>* pts;
        std::size_t kdtree_get_point_count() const { return pts->size(); }
        double kdtree_get_pt(std::size_t i, std::size_t d) const {
            return (*pts)[i][static_cast<int>(d)];
        }
        template <class B>
        bool kdtree_get_bbox(B&) const {
            return false;
        }
    };
    using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Adaptor>,
                                                     Adaptor, 2, std::size_t>;
    explicit Index(std::vector<Eigen::Vector2d> p)
        : points(std::move(p)),
          adaptor{&points},
          tree(2, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(10)) {
        tree.buildIndex();
    }
    std::vector<Eigen::Vector2d> points;
    Adaptor adaptor;
    Tree tree;
};

SubmapPoints::SubmapPoints(std::vector<Eigen::Vector2d> points)
    : index_(std::make_unique<Index>(std::move(points))) {}
SubmapPoints::~SubmapPoints() = default;
std::size_t SubmapPoints::size() const {
    return index_->points.size();
}

int SubmapPoints::nearest(const Eigen::Vector2d& q, double radius, int k,
                          Eigen::Vector2d* out) const {
    if (index_->points.empty() || k <= 0) return 0;
    std::vector<std::size_t> idx(static_cast<std::size_t>(k));
    std::vector<double> d2(static_cast<std::size_t>(k));
    const double query[2] = {q.x(), q.y()};
    const auto found =
        index_->tree.knnSearch(query, static_cast<std::size_t>(k), idx.data(), d2.data());
    int n = 0;
    for (std::size_t i = 0; i < found; ++i)
        if (d2[i] <= radius * radius) out[n++] = index_->points[idx[i]];
    return n;
}

LoopRefinement refineLoop(const std::vector<Eigen::Vector2d>& scan, const SubmapPoints& submap,
                          const Pose2D& start, const LoopRefineConfig& config) {
    LoopRefinement out;
    out.pose = start;
    std::vector<Eigen::Vector2d> nb(static_cast<std::size_t>(std::max(config.neighbours, 2)));
    Eigen::Matrix3d h_last = Eigen::Matrix3d::Zero();
    double sigma2 = 0;
    int inliers = 0;
    for (int it = 0; it < config.iterations; ++it) {
        const double c = std::cos(out.pose.yaw), s = std::sin(out.pose.yaw);
        Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
        Eigen::Vector3d g = Eigen::Vector3d::Zero();
        double wsum = 0, wr2 = 0, in_r2 = 0;
        int matched = 0;
        inliers = 0;
        for (const auto& p : scan) {
            const Eigen::Vector2d q(out.pose.x + c * p.x() - s * p.y(),
                                    out.pose.y + s * p.x() + c * p.y());
            const int n = submap.nearest(q, config.max_distance, config.neighbours, nb.data());
            if (n < 2) continue;
            Eigen::Vector2d mean = Eigen::Vector2d::Zero();
            for (int i = 0; i < n; ++i)
                mean += nb[i];
            mean /= n;
            Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
            for (int i = 0; i < n; ++i)
                cov += (nb[i] - mean) * (nb[i] - mean).transpose();
            const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(cov);
            const Eigen::Vector2d normal = es.eigenvectors().col(0);
            const double r = normal.dot(q - mean);
            // d q / d yaw = (−(q_y − t_y), q_x − t_x)
            const Eigen::Vector3d j(
                normal.x(), normal.y(),
                normal.dot(Eigen::Vector2d(-(q.y() - out.pose.y), q.x() - out.pose.x)));
            const double a = std::abs(r);
            const double w = a <= config.huber ? 1.0 : config.huber / a;
            h += w * j * j.transpose();
            g += w * j * r;
            wsum += w;
            wr2 += w * r * r;
            ++matched;
            if (a <= config.inlier_distance) {
                ++inliers;
                in_r2 += r * r;
            }
        }
        if (matched < 10) return out;
        h_last = h;
        sigma2 = std::max(wr2 / wsum, config.min_sigma * config.min_sigma);
        out.rms = inliers > 0 ? std::sqrt(in_r2 / inliers) : 0;
        const Eigen::Vector3d dx = h.ldlt().solve(-g);
        if (!dx.allFinite()) return out;
        out.pose = {out.pose.x + dx.x(), out.pose.y + dx.y(), wrapAngle(out.pose.yaw + dx.z())};
        if (dx.head<2>().norm() < 1e-5 && std::abs(dx.z()) < 1e-6) break;
    }
    out.inlier_ratio = scan.empty() ? 0 : static_cast<double>(inliers) / scan.size();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> et(h_last.topLeftCorner<2, 2>());
    out.constraint = inliers > 0 ? et.eigenvalues()(0) / inliers : 0;
    const Eigen::FullPivLU<Eigen::Matrix3d> lu(h_last);
    if (!lu.isInvertible()) return out;
    out.covariance = sigma2 * lu.inverse();
    out.usable = out.covariance.allFinite();
    return out;
}

}  // namespace kestrel::slam
