// A planar pose graph (x, y, yaw per node) optimised by Ceres: the back end of loop closure
// (loop_closure.h). Nodes are keyframe poses in the map frame; an edge says "node `to` seen from
// node `from` is `measured`", weighted by its information matrix (the inverse covariance, in the
// order x, y, yaw; m and rad). Loop edges take a Huber loss so that one wrong loop cannot bend the
// whole graph; odometry edges are trusted (squared loss). Node 0 is held fixed (the map's origin).
// Pure; not thread-safe (one owner).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "kestrel/slam/pose2d.h"

namespace kestrel::slam {

struct GraphEdge {
    std::size_t from = 0, to = 0;
    Pose2D measured;                                            // `to` in the frame of `from`
    Eigen::Matrix3d information = Eigen::Matrix3d::Identity();  // (x, y, yaw)⁻² units
    bool robust = false;                                        // a loop: Huber loss
};

struct PoseGraphConfig {
    double huber_scale = 1.0;  // whitened residual (σ units) where a loop's loss turns linear
    int max_iterations = 50;
};

struct GraphSolveSummary {
    int iterations = 0;
    double initial_cost = 0, final_cost = 0;
    double ms = 0;  // wall time of the solve, informational
    bool usable = false;
};

class PoseGraph2D {
  public:
    explicit PoseGraph2D(PoseGraphConfig config = {});
    std::size_t addNode(const Pose2D& initial);
    // Throws std::out_of_range when a node does not exist.
    void addEdge(const GraphEdge& edge);
    GraphSolveSummary optimise();
    std::size_t nodes() const { return poses_.size(); }
    const std::vector<GraphEdge>& edges() const { return edges_; }
    const Pose2D& pose(std::size_t i) const { return poses_.at(i); }
    void setPose(std::size_t i, const Pose2D& p) { poses_.at(i) = p; }
    // The edge's whitened residual norm at the current poses (σ units).
    double whitenedError(const GraphEdge& edge) const;

  private:
    PoseGraphConfig config_;
    std::vector<Pose2D> poses_;
    std::vector<GraphEdge> edges_;
};

}  // namespace kestrel::slam
