#include <cmath>
#include <limits>

#include "kestrel/sim/shapes.h"

namespace kestrel::sim {

Box::Box(const Eigen::Vector3d& center, const Eigen::Vector3d& size, double yaw)
    : center_(center), half_(size / 2), cos_yaw_(std::cos(yaw)), sin_yaw_(std::sin(yaw)) {}

namespace {
// World -> box frame rotation (inverse yaw) applied to a vector.
Eigen::Vector3d toLocal(const Eigen::Vector3d& v, double c, double s) {
    return {c * v.x() + s * v.y(), -s * v.x() + c * v.y(), v.z()};
}
Eigen::Vector3d toWorld(const Eigen::Vector3d& v, double c, double s) {
    return {c * v.x() - s * v.y(), s * v.x() + c * v.y(), v.z()};
}
}  // namespace

std::optional<ShapeHit> Box::intersect(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                                       double t_min, double t_max) const {
    const Eigen::Vector3d o = toLocal(origin - center_, cos_yaw_, sin_yaw_);
    const Eigen::Vector3d d = toLocal(dir, cos_yaw_, sin_yaw_);
    // Slab test; remember which slab gave the entry and the exit for the normal.
    double t_near = -std::numeric_limits<double>::infinity();
    double t_far = std::numeric_limits<double>::infinity();
    int near_axis = -1, far_axis = -1;
    for (int i = 0; i < 3; ++i) {
        if (std::abs(d[i]) < 1e-15) {
            if (std::abs(o[i]) > half_[i]) return std::nullopt;
            continue;
        }
        double t1 = (-half_[i] - o[i]) / d[i];
        double t2 = (half_[i] - o[i]) / d[i];
        if (t1 > t2) std::swap(t1, t2);
        if (t1 > t_near) {
            t_near = t1;
            near_axis = i;
        }
        if (t2 < t_far) {
            t_far = t2;
            far_axis = i;
        }
        if (t_near > t_far) return std::nullopt;
    }
    double t;
    int axis;
    if (t_near > t_min) {
        t = t_near;
        axis = near_axis;
    } else {
        t = t_far;
        axis = far_axis;
    }
    if (axis < 0 || t <= t_min || t > t_max) return std::nullopt;
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    n[axis] = d[axis] > 0 ? 1.0 : -1.0;
    return ShapeHit{t, toWorld(n, cos_yaw_, sin_yaw_)};
}

bool Box::overlapsSphere(const Eigen::Vector3d& center, double radius) const {
    const Eigen::Vector3d p = toLocal(center - center_, cos_yaw_, sin_yaw_);
    const Eigen::Vector3d clamped = p.cwiseMax(-half_).cwiseMin(half_);
    return (p - clamped).squaredNorm() <= radius * radius;
}

double Box::distanceToSurface(const Eigen::Vector3d& point) const {
    // q: how far beyond each pair of faces the point lies (negative: between them).
    const Eigen::Vector3d q = toLocal(point - center_, cos_yaw_, sin_yaw_).cwiseAbs() - half_;
    if ((q.array() > 0).any()) return q.cwiseMax(0.0).norm();
    return -q.maxCoeff();  // inside: the nearest face
}

Eigen::AlignedBox3d Box::aabb() const {
    const double ex = std::abs(cos_yaw_) * half_.x() + std::abs(sin_yaw_) * half_.y();
    const double ey = std::abs(sin_yaw_) * half_.x() + std::abs(cos_yaw_) * half_.y();
    const Eigen::Vector3d e(ex, ey, half_.z());
    return {center_ - e, center_ + e};
}

}  // namespace kestrel::sim
