#include <algorithm>
#include <cmath>

#include "kestrel/sim/shapes.h"

namespace kestrel::sim {

Capsule::Capsule(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius)
    : a_(a), b_(b), radius_(radius) {}

std::optional<ShapeHit> Capsule::intersect(const Eigen::Vector3d& origin,
                                           const Eigen::Vector3d& dir, double t_min,
                                           double t_max) const {
    std::optional<ShapeHit> best;
    auto consider = [&](double t, const Eigen::Vector3d& n) {
        if (t > t_min && t <= t_max && (!best || t < best->t)) best = ShapeHit{t, n};
    };
    const Eigen::Vector3d ba = b_ - a_;
    const Eigen::Vector3d oa = origin - a_;
    const double baba = ba.dot(ba), bard = ba.dot(dir), baoa = ba.dot(oa);
    // Body: the infinite cylinder around the axis, limited to the segment's span. Both roots are
    // considered so a ray starting inside still finds the wall.
    const double A = baba - bard * bard;
    if (A > 1e-18 * baba) {
        const double B = baba * dir.dot(oa) - baoa * bard;
        const double C = baba * oa.dot(oa) - baoa * baoa - radius_ * radius_ * baba;
        const double h = B * B - A * C;
        if (h >= 0) {
            const double sq = std::sqrt(h);
            for (const double t : {(-B - sq) / A, (-B + sq) / A}) {
                const double y = baoa + t * bard;  // axial position times |ba|
                if (y < 0 || y > baba) continue;
                const Eigen::Vector3d p = origin + t * dir;
                consider(t, (p - (a_ + ba * (y / baba))) / radius_);
            }
        }
    }
    // End caps: hemispheres beyond each end of the segment.
    for (int end = 0; end < 2; ++end) {
        const Eigen::Vector3d& q = end == 0 ? a_ : b_;
        const Eigen::Vector3d oc = origin - q;
        const double B = dir.dot(oc);
        const double C = oc.dot(oc) - radius_ * radius_;
        const double h = B * B - C;
        if (h < 0) continue;
        const double sq = std::sqrt(h);
        for (const double t : {-B - sq, -B + sq}) {
            const Eigen::Vector3d p = origin + t * dir;
            const double side = (p - q).dot(ba);
            if ((end == 0 && side > 0) || (end == 1 && side < 0)) continue;
            consider(t, (p - q) / radius_);
        }
    }
    return best;
}

bool Capsule::overlapsSphere(const Eigen::Vector3d& center, double radius) const {
    const Eigen::Vector3d ba = b_ - a_;
    const double len2 = ba.squaredNorm();
    const double s = len2 > 0 ? std::clamp((center - a_).dot(ba) / len2, 0.0, 1.0) : 0.0;
    const double reach = radius + radius_;
    return (center - (a_ + s * ba)).squaredNorm() <= reach * reach;
}

double Capsule::distanceToSurface(const Eigen::Vector3d& point) const {
    const Eigen::Vector3d ba = b_ - a_;
    const double len2 = ba.squaredNorm();
    const double s = len2 > 0 ? std::clamp((point - a_).dot(ba) / len2, 0.0, 1.0) : 0.0;
    return std::abs((point - (a_ + s * ba)).norm() - radius_);
}

Eigen::AlignedBox3d Capsule::aabb() const {
    const Eigen::Vector3d r = Eigen::Vector3d::Constant(radius_);
    return {a_.cwiseMin(b_) - r, a_.cwiseMax(b_) + r};
}

}  // namespace kestrel::sim
