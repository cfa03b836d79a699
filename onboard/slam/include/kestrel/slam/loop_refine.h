// A loop candidate's verification: point-to-line ICP of the scan against the submap's points,
// started from the correlative match, with the fit's covariance. Gauss-Newton over (x, y, yaw);
// each scan point's line is fitted (PCA) to its `neighbours` nearest submap points within
// `max_distance`; residuals past `huber` metres are down-weighted.
//
// Covariance = σ²·H⁻¹, H the Gauss-Newton information Σ wᵢ JᵢᵀJᵢ of the last iteration and
// σ² the weighted residual variance (floored at `min_sigma`²): the match's uncertainty in x, y and
// yaw of the scan's pose in the submap frame. `constraint` is H's smallest eigenvalue per inlier
// over its translation part: a corridor-like match (a direction unconstrained) has a small one.
// Pure.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "kestrel/slam/pose2d.h"

namespace kestrel::slam {

struct LoopRefineConfig {
    double max_distance = 0.3;  // m, correspondence gate
    int neighbours = 5;
    double huber = 0.05;           // m
    double inlier_distance = 0.1;  // m; residuals within this count as inliers
    int iterations = 15;
    double min_sigma = 0.01;  // m
};

struct LoopRefinement {
    Pose2D pose;  // the scan's body frame in the submap frame
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
    double inlier_ratio = 0;  // inliers / scan points
    double rms = 0;           // m, of the inliers
    double constraint = 0;    // smallest eigenvalue of H's x-y block / inliers (unitless, ≤ 1)
    bool usable = false;      // enough correspondences for a solve
};

// The submap's points in a kd-tree, built once per submap.
class SubmapPoints {
  public:
    explicit SubmapPoints(std::vector<Eigen::Vector2d> points);
    ~SubmapPoints();
    SubmapPoints(const SubmapPoints&) = delete;
    SubmapPoints& operator=(const SubmapPoints&) = delete;
    // Up to k nearest points within radius of q, nearest first.
    int nearest(const Eigen::Vector2d& q, double radius, int k, Eigen::Vector2d* out) const;
    std::size_t size() const;

  private:
    struct Index;
    std::unique_ptr<Index> index_;
};

LoopRefinement refineLoop(const std::vector<Eigen::Vector2d>& scan, const SubmapPoints& submap,
                          const Pose2D& start, const LoopRefineConfig& config);

}  // namespace kestrel::slam
