#include <cmath>

#include "kestrel/sim/shapes.h"

namespace kestrel::sim {

Triangle::Triangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c)
    : a_(a), b_(b), c_(c), normal_((b - a).cross(c - a).normalized()) {}

std::optional<ShapeHit> Triangle::intersect(const Eigen::Vector3d& origin,
                                            const Eigen::Vector3d& dir, double t_min,
                                            double t_max) const {
    // Möller–Trumbore, double-sided.
    const Eigen::Vector3d e1 = b_ - a_, e2 = c_ - a_;
    const Eigen::Vector3d p = dir.cross(e2);
    const double det = e1.dot(p);
    if (std::abs(det) < 1e-18) return std::nullopt;
    const double inv = 1.0 / det;
    const Eigen::Vector3d s = origin - a_;
    const double u = s.dot(p) * inv;
    if (u < 0 || u > 1) return std::nullopt;
    const Eigen::Vector3d q = s.cross(e1);
    const double v = dir.dot(q) * inv;
    if (v < 0 || u + v > 1) return std::nullopt;
    const double t = e2.dot(q) * inv;
    if (t <= t_min || t > t_max) return std::nullopt;
    return ShapeHit{t, normal_};
}

Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                       const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
    const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0 && d2 <= 0) return a;
    const Eigen::Vector3d bp = p - b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0 && d4 <= d3) return b;
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + (d1 / (d1 - d3)) * ab;
    const Eigen::Vector3d cp = p - c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0 && d5 <= d6) return c;
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + (d2 / (d2 - d6)) * ac;
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
        return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
    const double denom = 1.0 / (va + vb + vc);
    return a + ab * (vb * denom) + ac * (vc * denom);
}

bool Triangle::overlapsSphere(const Eigen::Vector3d& center, double radius) const {
    return (closestPointOnTriangle(center, a_, b_, c_) - center).squaredNorm() <= radius * radius;
}

double Triangle::distanceToSurface(const Eigen::Vector3d& point) const {
    return (closestPointOnTriangle(point, a_, b_, c_) - point).norm();
}

Eigen::AlignedBox3d Triangle::aabb() const {
    return {a_.cwiseMin(b_).cwiseMin(c_), a_.cwiseMax(b_).cwiseMax(c_)};
}

}  // namespace kestrel::sim
