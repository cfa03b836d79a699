#include "kestrel/slam/pose_graph.h"

#include <ceres/ceres.h>

#include <Eigen/Cholesky>
#include <array>
#include <chrono>
#include <stdexcept>

namespace kestrel::slam {

namespace {

template <typename T>
T wrapped(const T& a) {
    // (−π, π] without branches Ceres' Jets cannot take: a − 2π·floor((a + π) / 2π).
    const T two_pi = T(2.0 * M_PI);
    return a - two_pi * ceres::floor((a + T(M_PI)) / two_pi);
}

// r = L·(between(a, b) − measured), L the upper Cholesky factor of the information (LᵀL = Ω).
struct EdgeResidual {
    EdgeResidual(const Pose2D& m, const Eigen::Matrix3d& sqrt_info) : m_(m), l_(sqrt_info) {}

    template <typename T>
    bool operator()(const T* a, const T* b, T* r) const {
        const T c = ceres::cos(a[2]), s = ceres::sin(a[2]);
        const T dx = b[0] - a[0], dy = b[1] - a[1];
        const T e[3] = {c * dx + s * dy - T(m_.x), -s * dx + c * dy - T(m_.y),
                        wrapped(b[2] - a[2] - T(m_.yaw))};
        for (int i = 0; i < 3; ++i)
            r[i] = T(l_(i, 0)) * e[0] + T(l_(i, 1)) * e[1] + T(l_(i, 2)) * e[2];
        return true;
    }

    Pose2D m_;
    Eigen::Matrix3d l_;
};

Eigen::Matrix3d sqrtInformation(const Eigen::Matrix3d& info) {
    const Eigen::LLT<Eigen::Matrix3d> llt(0.5 * (info + info.transpose()));
    if (llt.info() != Eigen::Success)
        throw std::invalid_argument("pose graph: edge information is not positive definite");
    return llt.matrixU();
}

}  // namespace

PoseGraph2D::PoseGraph2D(PoseGraphConfig config) : config_(config) {}

std::size_t PoseGraph2D::addNode(const Pose2D& initial) {
    poses_.push_back(initial);
    return poses_.size() - 1;
}

void PoseGraph2D::addEdge(const GraphEdge& edge) {
    if (edge.from >= poses_.size() || edge.to >= poses_.size() || edge.from == edge.to)
        throw std::out_of_range("pose graph: an edge names a node that does not exist");
    sqrtInformation(edge.information);  // validates
    edges_.push_back(edge);
}

double PoseGraph2D::whitenedError(const GraphEdge& edge) const {
    const Pose2D& a = poses_.at(edge.from);
    const Pose2D& b = poses_.at(edge.to);
    const double pa[3] = {a.x, a.y, a.yaw}, pb[3] = {b.x, b.y, b.yaw};
    double r[3];
    EdgeResidual(edge.measured, sqrtInformation(edge.information))(pa, pb, r);
    return std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
}

GraphSolveSummary PoseGraph2D::optimise() {
    GraphSolveSummary out;
    if (poses_.size() < 2 || edges_.empty()) {
        out.usable = true;
        return out;
    }
    const auto start = std::chrono::steady_clock::now();
    std::vector<std::array<double, 3>> p(poses_.size());
    for (std::size_t i = 0; i < poses_.size(); ++i)
        p[i] = {poses_[i].x, poses_[i].y, poses_[i].yaw};
    ceres::Problem problem;
    for (const GraphEdge& e : edges_) {
        auto* cost = new ceres::AutoDiffCostFunction<EdgeResidual, 3, 3, 3>(
            new EdgeResidual(e.measured, sqrtInformation(e.information)));
        ceres::LossFunction* loss = e.robust ? new ceres::HuberLoss(config_.huber_scale) : nullptr;
        problem.AddResidualBlock(cost, loss, p[e.from].data(), p[e.to].data());
    }
    problem.SetParameterBlockConstant(p[0].data());
    ceres::Solver::Options options;
    options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
    options.max_num_iterations = config_.max_iterations;
    options.num_threads = 1;
    options.logging_type = ceres::SILENT;
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);
    out.iterations = static_cast<int>(summary.iterations.size());
    out.initial_cost = summary.initial_cost;
    out.final_cost = summary.final_cost;
    out.usable = summary.IsSolutionUsable();
    if (out.usable) {
        for (std::size_t i = 0; i < poses_.size(); ++i)
            poses_[i] = {p[i][0], p[i][1], wrapAngle(p[i][2])};
    }
    out.ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return out;
}

}  // namespace kestrel::slam
