// Loop closure: keyframes and submaps built from the front end's poses, loops found by
// branch-and-bound search and verified by ICP, all joined in a pose graph (Hess et al., ICRA
// 2016, with the submap anchored to its first keyframe instead of a node of its own).
//
// The pipeline, one step per scan (addScan):
//   1. Keyframe: a scan that moved ≥ keyframe_distance or turned ≥ keyframe_angle since the last
//      keyframe (front-end poses) becomes a graph node, joined to the previous one by an odometry
//      edge (the front end's relative motion; σ grows with distance and turn).
//   2. Submap: the keyframe's points (body frame) enter the current submap in the frame of the
//      submap's first keyframe (front-end relative poses: locally consistent); after
//      submap_keyframes keyframes it is finished: its match grid (submap_grid.h) and kd-tree are
//      built and a new submap starts.
//   3. Search: every search_every-th keyframe is matched against each finished submap at least
//      min_submap_gap submaps older whose keyframes' mean lies within max_search_distance + the
//      window of the keyframe (graph estimates), over the whole window of correlative_matcher.h
//      centred there. The window grows with the path since the submap (the drift can), to 20 m.
//   4. Verify: ICP (loop_refine.h) from the match; accepted when the inliers, the RMS, the shift
//      from the coarse match and the translational constraint (no corridor-like ambiguity) pass.
//      An accepted loop is a robust (Huber) edge from the submap's anchor to the keyframe, with the
//      ICP's covariance plus a floor (the submap's own error is not in the ICP's), once a second
//      candidate confirms it (below, confirm_*).
//   5. Optimise: every optimise_every accepted loops, and at finish().
// Corrected poses: a scan's pose relative to its keyframe (front end) composed onto the keyframe's
// optimised pose. The front end's own map is left alone (offline use: slam-eval, postprocess).
//
// Units: metres, radians. Pure; not thread-safe.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "kestrel/slam/correlative_matcher.h"
#include "kestrel/slam/loop_refine.h"
#include "kestrel/slam/pose2d.h"
#include "kestrel/slam/pose_graph.h"

namespace kestrel::slam {

struct LoopClosureConfig {
    bool enabled = true;
    double keyframe_distance = 0.2;  // m
    double keyframe_angle = 0.175;   // rad (10°)
    int submap_keyframes = 30;
    double submap_radius = 15;    // m; farther points of a keyframe enter neither submap nor search
    double point_spacing = 0.05;  // m; submap and keyframe points decimated to one per cell
    double search_point_spacing = 0.1;  // m; the keyframe's points the coarse search scores
    double grid_resolution = 0.05;      // m
    double grid_blur = 1.0;             // cells (σ of the match grid)
    CorrelativeConfig search;           // its windows are the largest; see window_* below
    // The search window grows with the path travelled between the submap and the keyframe (the
    // front end's drift grows with it): min(search window, min + per_m × path). A window the
    // drift cannot need only adds places for a repeating structure to alias.
    double window_min = 1.0;           // m
    double window_per_m = 0.05;        // m per metre of path
    double angle_window_min = 0.175;   // rad (10°)
    double angle_window_per_m = 0.01;  // rad per metre of path
    LoopRefineConfig refine;
    int search_every = 3;  // keyframes
    int min_submap_gap = 2;
    // m; a submap is searched when its keyframes' mean is within this plus the window (the
    // keyframe may be anywhere in the window, and sees this far into the submap).
    double max_search_distance = 10;
    double min_inlier_ratio = 0.5;
    double max_rms = 0.05;          // m
    double max_refine_shift = 0.2;  // m, between the coarse match and ICP
    double max_refine_turn = 0.05;  // rad
    double min_constraint = 0.05;   // loop_refine.h `constraint`
    // Step 4b: a verified candidate becomes a loop only when another one, from a keyframe at most
    // confirm_keyframes earlier, puts the keyframe at the same place (both carried to the newer
    // keyframe by the front end): within confirm_distance and confirm_angle. One match can alias
    // (a row of equal doors); two from different places along the path rarely alias alike.
    int confirm_keyframes = 15;
    double confirm_distance = 0.3;  // m
    double confirm_angle = 0.035;   // rad (2°)
    // Added to the ICP's covariance: the submap is taken as rigid, but it is made of the front
    // end's poses, which drift across it by centimetres.
    double loop_sigma_xy = 0.05;           // m
    double loop_sigma_yaw = 0.01;          // rad
    double odom_sigma_xy = 0.01;           // m per edge
    double odom_sigma_xy_per_m = 0.01;     // m per metre moved
    double odom_sigma_yaw = 0.002;         // rad per edge
    double odom_sigma_yaw_per_rad = 0.01;  // rad per radian turned
    double odom_sigma_yaw_per_m = 0.002;   // rad per metre moved
    int optimise_every = 10;               // accepted loops
    PoseGraphConfig graph;
};

struct LoopRecord {
    std::size_t keyframe = 0, anchor = 0;  // graph nodes
    double score = 0, inlier_ratio = 0, rms = 0;
    Pose2D measured;  // keyframe in the anchor's frame
};

struct LoopClosureStats {
    std::size_t keyframes = 0, submaps = 0;
    std::size_t searches = 0;     // keyframe × submap matches tried
    std::size_t found = 0;        // the correlative match passed min_score
    std::size_t ambiguous = 0;    // found, but a distinct pose scored nearly as well
    std::size_t accepted = 0;     // passed verification
    std::size_t rejected = 0;     // found, failed verification
    std::size_t unconfirmed = 0;  // verified, but no other candidate agreed (step 4b)
    std::size_t outlying = 0;     // accepted, but > 3σ off after the final optimisation
    std::size_t optimisations = 0;
    double search_ms = 0;  // wall time, informational
    double optimise_ms = 0, last_optimise_ms = 0, max_optimise_ms = 0;
};

class LoopCloser {
  public:
    explicit LoopCloser(LoopClosureConfig config = {});
    ~LoopCloser();
    LoopCloser(const LoopCloser&) = delete;
    LoopCloser& operator=(const LoopCloser&) = delete;
    // `frontend`: the scan's body pose from the front end; `body_points`: its points, body frame.
    void addScan(const Pose2D& frontend, const std::vector<Eigen::Vector2d>& body_points);
    void finish();
    std::size_t scans() const { return scan_keyframe_.size(); }
    // Corrected body pose of the i-th scan given to addScan. Throws std::out_of_range.
    Pose2D correctedPose(std::size_t scan) const;
    const LoopClosureStats& stats() const { return stats_; }
    const std::vector<LoopRecord>& loops() const { return loops_; }
    const PoseGraph2D& graph() const { return graph_; }
    // The index (in addScan order) of the scan that made graph node `node`. Throws out_of_range.
    std::size_t keyframeScan(std::size_t node) const { return keyframe_scan_.at(node); }

  private:
    struct Submap;
    struct Candidate {
        GraphEdge edge;
        LoopRecord record;
        bool accepted = false;
    };
    Pose2D impliedPose(const Candidate& c, std::size_t node) const;
    void confirm(Candidate c);
    void accept(Candidate& c);
    void addKeyframe(const Pose2D& frontend, const std::vector<Eigen::Vector2d>& points);
    void search(std::size_t node, const std::vector<Eigen::Vector2d>& points);
    void optimise();
    GraphEdge odometryEdge(std::size_t from, std::size_t to) const;

    LoopClosureConfig config_;
    PoseGraph2D graph_;
    std::vector<Pose2D> keyframe_frontend_;   // per node
    std::vector<double> keyframe_path_;       // per node: front-end path length from node 0, m
    std::vector<std::size_t> keyframe_scan_;  // per node: its scan
    std::vector<std::size_t> scan_keyframe_;  // per scan: its node
    std::vector<Pose2D> scan_offset_;         // per scan: in its node's front-end frame
    std::vector<std::unique_ptr<Submap>> submaps_;
    std::vector<LoopRecord> loops_;
    std::vector<Candidate> pending_;  // verified, from the last confirm_keyframes keyframes
    std::size_t loops_since_optimise_ = 0;
    LoopClosureStats stats_;
};

// One point per cell of `spacing` (the first seen), in input order.
std::vector<Eigen::Vector2d> decimate2d(const std::vector<Eigen::Vector2d>& points, double spacing);

}  // namespace kestrel::slam
