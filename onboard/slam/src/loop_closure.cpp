// LoopCloser (loop_closure.h): steps 1–5 of the header.
#include "kestrel/slam/loop_closure.h"

#include <Eigen/LU>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <unordered_set>

#include "kestrel/slam/submap_grid.h"

namespace kestrel::slam {

namespace {

double msSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

Eigen::Vector2d apply(const Pose2D& p, const Eigen::Vector2d& q) {
    const double c = std::cos(p.yaw), s = std::sin(p.yaw);
    return {p.x + c * q.x() - s * q.y(), p.y + s * q.x() + c * q.y()};
}

Eigen::Matrix3d diagonalInformation(double sxy, double syaw) {
    return Eigen::Vector3d(1 / (sxy * sxy), 1 / (sxy * sxy), 1 / (syaw * syaw)).asDiagonal();
}

// The cell of `spacing` holding p, as one key.
std::uint64_t cellKey(const Eigen::Vector2d& p, double spacing) {
    const auto ix = static_cast<std::int64_t>(std::floor(p.x() / spacing));
    const auto iy = static_cast<std::int64_t>(std::floor(p.y() / spacing));
    return (static_cast<std::uint64_t>(ix) << 32) ^ static_cast<std::uint32_t>(iy);
}

}  // namespace

std::vector<Eigen::Vector2d> decimate2d(const std::vector<Eigen::Vector2d>& points,
                                        double spacing) {
    std::unordered_set<std::uint64_t> seen;
    std::vector<Eigen::Vector2d> out;
    for (const auto& p : points)
        if (seen.insert(cellKey(p, spacing)).second) out.push_back(p);
    return out;
}

struct LoopCloser::Submap {
    std::size_t anchor = 0;               // graph node of its first keyframe (its frame)
    std::vector<std::size_t> keyframes;   // graph nodes
    std::vector<Eigen::Vector2d> points;  // submap frame, decimated
    std::unordered_set<std::uint64_t> cells;
    std::unique_ptr<SubmapGrid> grid;
    std::vector<GridLevel> levels;  // grid->maxGrids(search.depth)
    std::unique_ptr<SubmapPoints> tree;
    bool finished() const { return grid != nullptr; }
};

LoopCloser::LoopCloser(LoopClosureConfig config) : config_(config), graph_(config.graph) {}
LoopCloser::~LoopCloser() = default;

GraphEdge LoopCloser::odometryEdge(std::size_t from, std::size_t to) const {
    const Pose2D d = between(keyframe_frontend_[from], keyframe_frontend_[to]);
    const double dist = std::hypot(d.x, d.y);
    GraphEdge e;
    e.from = from;
    e.to = to;
    e.measured = d;
    e.information = diagonalInformation(config_.odom_sigma_xy + config_.odom_sigma_xy_per_m * dist,
                                        config_.odom_sigma_yaw +
                                            config_.odom_sigma_yaw_per_rad * std::abs(d.yaw) +
                                            config_.odom_sigma_yaw_per_m * dist);
    return e;
}

void LoopCloser::addScan(const Pose2D& frontend, const std::vector<Eigen::Vector2d>& body_points) {
    bool keyframe = keyframe_frontend_.empty();
    if (!keyframe) {
        const Pose2D d = between(keyframe_frontend_.back(), frontend);
        keyframe = std::hypot(d.x, d.y) >= config_.keyframe_distance ||
                   std::abs(d.yaw) >= config_.keyframe_angle;
    }
    if (keyframe && config_.enabled) addKeyframe(frontend, body_points);
    if (keyframe_frontend_.empty()) addKeyframe(frontend, {});  // disabled: one node, no graph
    scan_keyframe_.push_back(keyframe_frontend_.size() - 1);
    scan_offset_.push_back(between(keyframe_frontend_.back(), frontend));
}

void LoopCloser::addKeyframe(const Pose2D& frontend, const std::vector<Eigen::Vector2d>& body) {
    // Step 1: the node, placed by the odometry from the previous node's optimised pose.
    const std::size_t node = keyframe_frontend_.size();
    keyframe_path_.push_back(node == 0 ? 0.0
                                       : keyframe_path_.back() +
                                             std::hypot(frontend.x - keyframe_frontend_.back().x,
                                                        frontend.y - keyframe_frontend_.back().y));
    keyframe_frontend_.push_back(frontend);
    keyframe_scan_.push_back(scan_keyframe_.size());  // addScan records the scan after this
    if (node == 0) {
        graph_.addNode(frontend);
    } else {
        const GraphEdge e = odometryEdge(node - 1, node);
        graph_.addNode(compose(graph_.pose(node - 1), e.measured));
        graph_.addEdge(e);
    }
    ++stats_.keyframes;
    if (body.empty()) return;
    // Far returns add little but cost much: the search's angular step shrinks with the farthest
    // point (correlative_matcher.h).
    std::vector<Eigen::Vector2d> near;
    for (const auto& p : body)
        if (p.norm() <= config_.submap_radius) near.push_back(p);
    const std::vector<Eigen::Vector2d> points = decimate2d(near, config_.point_spacing);
    // Step 3 before step 2, so that the keyframe never searches the submap it is entering.
    if (node % static_cast<std::size_t>(std::max(config_.search_every, 1)) == 0)
        search(node, points);
    // Step 2.
    if (submaps_.empty() || submaps_.back()->finished()) {
        submaps_.push_back(std::make_unique<Submap>());
        submaps_.back()->anchor = node;
        ++stats_.submaps;
    }
    Submap& s = *submaps_.back();
    s.keyframes.push_back(node);
    const Pose2D in_submap = between(keyframe_frontend_[s.anchor], frontend);
    for (const auto& p : points) {
        const Eigen::Vector2d q = apply(in_submap, p);
        if (s.cells.insert(cellKey(q, config_.point_spacing)).second) s.points.push_back(q);
    }
    if (static_cast<int>(s.keyframes.size()) >= config_.submap_keyframes) {
        s.grid = std::make_unique<SubmapGrid>(s.points, config_.grid_resolution, config_.grid_blur);
        s.levels = s.grid->maxGrids(config_.search.depth);
        s.tree = std::make_unique<SubmapPoints>(s.points);
        s.cells.clear();
    }
}

void LoopCloser::search(std::size_t node, const std::vector<Eigen::Vector2d>& points) {
    const auto t0 = std::chrono::steady_clock::now();
    const Pose2D here = graph_.pose(node);
    // The coarse search scores a sparser scan (its cost is linear in the points); ICP refines
    // with all of them.
    const std::vector<Eigen::Vector2d> sparse = decimate2d(points, config_.search_point_spacing);
    const std::size_t n = submaps_.size();
    const std::size_t gap = static_cast<std::size_t>(std::max(config_.min_submap_gap, 0));
    // The current (unfinished or just finished) submap is index n − 1.
    for (std::size_t i = 0; i + gap < n; ++i) {
        Submap& s = *submaps_[i];
        if (!s.finished()) continue;
        const double path = keyframe_path_[node] - keyframe_path_[s.keyframes.back()];
        CorrelativeConfig window = config_.search;
        window.linear_window =
            std::min(window.linear_window, config_.window_min + config_.window_per_m * path);
        window.angular_window = std::min(
            window.angular_window, config_.angle_window_min + config_.angle_window_per_m * path);
        Eigen::Vector2d mean = Eigen::Vector2d::Zero();
        for (std::size_t k : s.keyframes)
            mean += Eigen::Vector2d(graph_.pose(k).x, graph_.pose(k).y);
        mean /= static_cast<double>(s.keyframes.size());
        if ((mean - Eigen::Vector2d(here.x, here.y)).norm() >
            config_.max_search_distance + window.linear_window)
            continue;
        ++stats_.searches;
        const Pose2D centre = between(graph_.pose(s.anchor), here);
        const auto match = matchCorrelative(sparse, *s.grid, s.levels, centre, window);
        if (!match) continue;
        ++stats_.found;
        if (match->runner_up > 0) {
            ++stats_.ambiguous;
            continue;
        }
        // Step 4.
        const LoopRefinement r = refineLoop(points, *s.tree, match->pose, config_.refine);
        const Pose2D shift = between(match->pose, r.pose);
        const bool ok = r.usable && r.inlier_ratio >= config_.min_inlier_ratio &&
                        r.rms <= config_.max_rms &&
                        std::hypot(shift.x, shift.y) <= config_.max_refine_shift &&
                        std::abs(shift.yaw) <= config_.max_refine_turn &&
                        r.constraint >= config_.min_constraint;
        if (!ok) {
            ++stats_.rejected;
            continue;
        }
        GraphEdge e;
        e.from = s.anchor;
        e.to = node;
        e.measured = r.pose;
        Eigen::Matrix3d cov = r.covariance;
        cov(0, 0) += config_.loop_sigma_xy * config_.loop_sigma_xy;
        cov(1, 1) += config_.loop_sigma_xy * config_.loop_sigma_xy;
        cov(2, 2) += config_.loop_sigma_yaw * config_.loop_sigma_yaw;
        e.information = cov.inverse();
        e.robust = true;
        confirm({e, {node, s.anchor, match->score, r.inlier_ratio, r.rms, r.pose}, false});
    }
    stats_.search_ms += msSince(t0);
    if (loops_since_optimise_ >= static_cast<std::size_t>(std::max(config_.optimise_every, 1)))
        optimise();
}

// Where a candidate puts its keyframe in the map frame, carried to `node` by the front end.
Pose2D LoopCloser::impliedPose(const Candidate& c, std::size_t node) const {
    const Pose2D at = compose(graph_.pose(c.edge.from), c.edge.measured);
    return compose(at, between(keyframe_frontend_[c.edge.to], keyframe_frontend_[node]));
}

void LoopCloser::confirm(Candidate c) {
    const std::size_t node = c.edge.to;
    const std::size_t reach = static_cast<std::size_t>(std::max(config_.confirm_keyframes, 0));
    // Candidates too old to be confirmed any more leave; the unaccepted ones were never confirmed.
    std::size_t kept = 0;
    for (auto& p : pending_) {
        if (p.edge.to + reach < node) {
            if (!p.accepted) ++stats_.unconfirmed;
            continue;
        }
        pending_[kept++] = std::move(p);
    }
    pending_.resize(kept);
    const Pose2D mine = impliedPose(c, node);
    for (auto& p : pending_) {
        const Pose2D other = impliedPose(p, node);
        const bool agree =
            std::hypot(other.x - mine.x, other.y - mine.y) <= config_.confirm_distance &&
            std::abs(wrapAngle(other.yaw - mine.yaw)) <= config_.confirm_angle;
        if (!agree) continue;
        if (!p.accepted) accept(p);
        if (!c.accepted) accept(c);
    }
    pending_.push_back(std::move(c));
}

void LoopCloser::accept(Candidate& c) {
    c.accepted = true;
    graph_.addEdge(c.edge);
    loops_.push_back(c.record);
    ++stats_.accepted;
    ++loops_since_optimise_;
}

void LoopCloser::optimise() {
    loops_since_optimise_ = 0;
    const GraphSolveSummary s = graph_.optimise();
    ++stats_.optimisations;
    stats_.optimise_ms += s.ms;
    stats_.last_optimise_ms = s.ms;
    stats_.max_optimise_ms = std::max(stats_.max_optimise_ms, s.ms);
}

void LoopCloser::finish() {
    for (const auto& p : pending_)
        if (!p.accepted) ++stats_.unconfirmed;
    pending_.clear();
    if (!loops_.empty()) optimise();
    stats_.outlying = 0;
    for (const GraphEdge& e : graph_.edges())
        if (e.robust && graph_.whitenedError(e) > 3) ++stats_.outlying;
}

Pose2D LoopCloser::correctedPose(std::size_t scan) const {
    return compose(graph_.pose(scan_keyframe_.at(scan)), scan_offset_.at(scan));
}

}  // namespace kestrel::slam
