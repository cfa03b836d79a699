#include <algorithm>
#include <cmath>

#include "kestrel/sim/shapes.h"

namespace kestrel::sim {

Cylinder::Cylinder(const Eigen::Vector3d& base, double radius, double height, double inner_radius)
    : base_(base), radius_(radius), height_(height), inner_(inner_radius) {}

std::optional<ShapeHit> Cylinder::intersect(const Eigen::Vector3d& origin,
                                            const Eigen::Vector3d& dir, double t_min,
                                            double t_max) const {
    const Eigen::Vector3d o = origin - base_;
    std::optional<ShapeHit> best;
    auto consider = [&](double t, const Eigen::Vector3d& n) {
        if (t > t_min && t <= t_max && (!best || t < best->t)) best = ShapeHit{t, n};
    };
    // Lateral surfaces: |o_xy + t d_xy| = rho with the hit's height on the tube.
    const double a = dir.x() * dir.x() + dir.y() * dir.y();
    if (a > 1e-18) {
        for (const double rho : {radius_, inner_}) {
            if (rho <= 0) continue;
            const double b = o.x() * dir.x() + o.y() * dir.y();
            const double c = o.x() * o.x() + o.y() * o.y() - rho * rho;
            const double disc = b * b - a * c;
            if (disc < 0) continue;
            const double sq = std::sqrt(disc);
            for (const double t : {(-b - sq) / a, (-b + sq) / a}) {
                const Eigen::Vector3d p = o + t * dir;
                if (p.z() < 0 || p.z() > height_) continue;
                consider(t, Eigen::Vector3d(p.x() / rho, p.y() / rho, 0));
            }
        }
    }
    // End caps (annuli for a tube).
    if (std::abs(dir.z()) > 1e-15) {
        for (const double z : {0.0, height_}) {
            const double t = (z - o.z()) / dir.z();
            const Eigen::Vector3d p = o + t * dir;
            const double r2 = p.x() * p.x() + p.y() * p.y();
            if (r2 <= radius_ * radius_ && r2 >= inner_ * inner_)
                consider(t, Eigen::Vector3d(0, 0, z == 0.0 ? -1.0 : 1.0));
        }
    }
    return best;
}

bool Cylinder::overlapsSphere(const Eigen::Vector3d& center, double radius) const {
    // Rotational symmetry: distance in the (radial, height) half-plane to the rectangle
    // [inner, radius] x [0, height].
    const Eigen::Vector3d p = center - base_;
    const double rho = std::hypot(p.x(), p.y());
    const double dr = rho < inner_ ? inner_ - rho : (rho > radius_ ? rho - radius_ : 0.0);
    const double dz = p.z() < 0 ? -p.z() : (p.z() > height_ ? p.z() - height_ : 0.0);
    return dr * dr + dz * dz <= radius * radius;
}

double Cylinder::distanceToSurface(const Eigen::Vector3d& point) const {
    // Rotational symmetry: the closest surface point lies in the point's (radial, height)
    // half-plane, on the boundary of the rectangle [inner, radius] x [0, height]; for a solid
    // cylinder (inner 0) the edge at radius 0 is the axis, not a surface.
    const Eigen::Vector3d p = point - base_;
    const double rho = std::hypot(p.x(), p.y());
    const double dr = rho < inner_ ? inner_ - rho : (rho > radius_ ? rho - radius_ : 0.0);
    const double dz = p.z() < 0 ? -p.z() : (p.z() > height_ ? p.z() - height_ : 0.0);
    if (dr > 0 || dz > 0) return std::hypot(dr, dz);
    double d = std::min({radius_ - rho, p.z(), height_ - p.z()});
    if (inner_ > 0) d = std::min(d, rho - inner_);
    return d;
}

Eigen::AlignedBox3d Cylinder::aabb() const {
    return {base_ - Eigen::Vector3d(radius_, radius_, 0),
            base_ + Eigen::Vector3d(radius_, radius_, height_)};
}

}  // namespace kestrel::sim
