#include "kestrel/sim/shape_world.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace kestrel::sim {

namespace {
constexpr std::uint32_t kLeafSize = 4;
// Hits closer than this to the ray's origin are ignored, so a ray leaving a surface does not find
// that surface again.
constexpr double kMinDistance = 1e-9;

// Slab test of a ray (with precomputed inverse direction) against a box; returns the entry
// distance, or +inf when the ray misses it within [0, t_max].
double enterBox(const Eigen::AlignedBox3d& box, const Eigen::Vector3d& o,
                const Eigen::Vector3d& inv, double t_max) {
    double t0 = 0, t1 = t_max;
    for (int i = 0; i < 3; ++i) {
        double a = (box.min()[i] - o[i]) * inv[i];
        double b = (box.max()[i] - o[i]) * inv[i];
        if (a > b) std::swap(a, b);
        // NaN (0 * inf when the origin lies on a slab of a parallel ray) compares false: keep.
        if (a > t0) t0 = a;
        if (b < t1) t1 = b;
        if (t0 > t1) return std::numeric_limits<double>::infinity();
    }
    return t0;
}
}  // namespace

ShapeWorld::ShapeWorld(std::vector<std::unique_ptr<Shape>> shapes, std::vector<double> reflectivity)
    : shapes_(std::move(shapes)), reflectivity_(std::move(reflectivity)) {
    reflectivity_.resize(shapes_.size(), -1.0);
    boxes_.reserve(shapes_.size());
    std::vector<Eigen::Vector3d> centres;
    centres.reserve(shapes_.size());
    for (const auto& s : shapes_) {
        boxes_.push_back(s->aabb());
        centres.push_back(boxes_.back().center());
    }
    order_.resize(shapes_.size());
    for (std::uint32_t i = 0; i < order_.size(); ++i)
        order_[i] = i;
    if (!shapes_.empty()) {
        nodes_.reserve(2 * shapes_.size() / kLeafSize + 2);
        build(0, static_cast<std::uint32_t>(order_.size()), centres);
    }
}

std::uint32_t ShapeWorld::build(std::uint32_t begin, std::uint32_t end,
                                std::vector<Eigen::Vector3d>& centres) {
    const auto index = static_cast<std::uint32_t>(nodes_.size());
    nodes_.push_back({});
    Eigen::AlignedBox3d box, centre_box;
    box.setEmpty();
    centre_box.setEmpty();
    for (std::uint32_t i = begin; i < end; ++i) {
        box.extend(boxes_[order_[i]]);
        centre_box.extend(centres[order_[i]]);
    }
    nodes_[index].box = box;
    if (end - begin <= kLeafSize) {
        nodes_[index].first = begin;
        nodes_[index].count = end - begin;
        return index;
    }
    // Median split along the longest axis of the centres' extent.
    int axis = 0;
    centre_box.sizes().maxCoeff(&axis);
    const std::uint32_t mid = begin + (end - begin) / 2;
    std::nth_element(
        order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
        [&](std::uint32_t a, std::uint32_t b) { return centres[a][axis] < centres[b][axis]; });
    const std::uint32_t left = build(begin, mid, centres);
    const std::uint32_t right = build(mid, end, centres);
    nodes_[index].first = left;
    nodes_[index].count = 0;
    nodes_[index].right = right;
    return index;
}

std::optional<RayHit> ShapeWorld::cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                                       double max_range) const {
    if (nodes_.empty() || !(max_range > 0)) return std::nullopt;
    const Eigen::Vector3d inv = dir.cwiseInverse();
    double best_t = max_range;
    std::optional<ShapeHit> best;
    std::uint32_t best_shape = 0;
    // Depth-first, nearer child first; a subtree whose box starts beyond the best hit so far is
    // skipped. Depth is O(log n) for the median split, so a small fixed stack suffices.
    std::array<std::uint32_t, 128> stack;
    std::size_t top = 0;
    if (enterBox(nodes_[0].box, origin, inv, best_t) <= best_t) stack[top++] = 0;
    while (top > 0) {
        const Node& node = nodes_[stack[--top]];
        if (node.count > 0) {
            for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
                const std::uint32_t s = order_[i];
                if (enterBox(boxes_[s], origin, inv, best_t) > best_t) continue;
                if (auto hit = shapes_[s]->intersect(origin, dir, kMinDistance, best_t)) {
                    best_t = hit->t;
                    best = hit;
                    best_shape = s;
                }
            }
            continue;
        }
        const double tl = enterBox(nodes_[node.first].box, origin, inv, best_t);
        const double tr = enterBox(nodes_[node.right].box, origin, inv, best_t);
        // Push the farther child first so the nearer one is visited next.
        const bool left_first = tl <= tr;
        const std::uint32_t near_child = left_first ? node.first : node.right;
        const std::uint32_t far_child = left_first ? node.right : node.first;
        const double t_near = left_first ? tl : tr, t_far = left_first ? tr : tl;
        if (t_far <= best_t && top < stack.size()) stack[top++] = far_child;
        if (t_near <= best_t && top < stack.size()) stack[top++] = near_child;
    }
    if (!best) return std::nullopt;
    RayHit hit;
    hit.distance = best->t;
    hit.point = origin + best->t * dir;
    hit.normal = best->normal.dot(dir) > 0 ? Eigen::Vector3d(-best->normal) : best->normal;
    hit.reflectivity = reflectivity_[best_shape];
    return hit;
}

bool ShapeWorld::intersectsSphere(const Eigen::Vector3d& center, double radius) const {
    if (nodes_.empty()) return false;
    const double r2 = radius * radius;
    std::array<std::uint32_t, 128> stack;
    std::size_t top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const Node& node = nodes_[stack[--top]];
        if (node.box.squaredExteriorDistance(center) > r2) continue;
        if (node.count > 0) {
            for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
                const std::uint32_t s = order_[i];
                if (boxes_[s].squaredExteriorDistance(center) > r2) continue;
                if (shapes_[s]->overlapsSphere(center, radius)) return true;
            }
            continue;
        }
        if (top + 2 <= stack.size()) {
            stack[top++] = node.right;
            stack[top++] = node.first;
        }
    }
    return false;
}

double ShapeWorld::distanceToSurface(const Eigen::Vector3d& p) const {
    double best = std::numeric_limits<double>::infinity();
    if (nodes_.empty()) return best;
    // A shape's surface lies inside its box, so the box's distance bounds it from below: a node
    // whose box is already farther than the best surface so far holds nothing nearer.
    double best2 = best;
    std::array<std::uint32_t, 128> stack;
    std::size_t top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const Node& node = nodes_[stack[--top]];
        if (node.box.squaredExteriorDistance(p) >= best2) continue;
        if (node.count > 0) {
            for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
                const std::uint32_t s = order_[i];
                if (boxes_[s].squaredExteriorDistance(p) >= best2) continue;
                const double d = shapes_[s]->distanceToSurface(p);
                if (d < best) {
                    best = d;
                    best2 = d * d;
                }
            }
            continue;
        }
        // Visit the nearer child first (pushed last), so the bound tightens early.
        const double dl = nodes_[node.first].box.squaredExteriorDistance(p);
        const double dr = nodes_[node.right].box.squaredExteriorDistance(p);
        const bool left_first = dl <= dr;
        if (top + 2 <= stack.size()) {
            stack[top++] = left_first ? node.right : node.first;
            stack[top++] = left_first ? node.first : node.right;
        }
    }
    return best;
}

Eigen::AlignedBox3d ShapeWorld::bounds() const {
    if (nodes_.empty())
        return Eigen::AlignedBox3d(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    return nodes_[0].box;
}

}  // namespace kestrel::sim
