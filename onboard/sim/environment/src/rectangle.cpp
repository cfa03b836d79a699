#include <algorithm>
#include <cmath>

#include "kestrel/sim/shapes.h"

namespace kestrel::sim {

Rectangle::Rectangle(const Eigen::Vector3d& center, const Eigen::Vector2d& size, double yaw,
                     double tilt)
    : center_(center),
      u_(std::cos(yaw) * std::cos(tilt), std::sin(yaw) * std::cos(tilt), std::sin(tilt)),
      v_(-std::sin(yaw), std::cos(yaw), 0),
      n_(u_.cross(v_)),
      half_u_(size.x() / 2),
      half_v_(size.y() / 2) {}

std::optional<ShapeHit> Rectangle::intersect(const Eigen::Vector3d& origin,
                                             const Eigen::Vector3d& dir, double t_min,
                                             double t_max) const {
    const double denom = n_.dot(dir);
    if (std::abs(denom) < 1e-15) return std::nullopt;
    const double t = n_.dot(center_ - origin) / denom;
    if (t <= t_min || t > t_max) return std::nullopt;
    const Eigen::Vector3d p = origin + t * dir - center_;
    if (std::abs(u_.dot(p)) > half_u_ || std::abs(v_.dot(p)) > half_v_) return std::nullopt;
    return ShapeHit{t, n_};
}

bool Rectangle::overlapsSphere(const Eigen::Vector3d& center, double radius) const {
    const Eigen::Vector3d p = center - center_;
    const double a = u_.dot(p), b = v_.dot(p), h = n_.dot(p);
    const double da = a - std::clamp(a, -half_u_, half_u_);
    const double db = b - std::clamp(b, -half_v_, half_v_);
    return da * da + db * db + h * h <= radius * radius;
}

double Rectangle::distanceToSurface(const Eigen::Vector3d& point) const {
    const Eigen::Vector3d p = point - center_;
    const double a = u_.dot(p), b = v_.dot(p), h = n_.dot(p);
    const double da = a - std::clamp(a, -half_u_, half_u_);
    const double db = b - std::clamp(b, -half_v_, half_v_);
    return std::sqrt(da * da + db * db + h * h);
}

Eigen::AlignedBox3d Rectangle::aabb() const {
    const Eigen::Vector3d e = (half_u_ * u_).cwiseAbs() + (half_v_ * v_).cwiseAbs();
    return {center_ - e, center_ + e};
}

}  // namespace kestrel::sim
