#include <algorithm>
#include <cmath>
#include <limits>

#include "kestrel/sim/shapes.h"

namespace kestrel::sim {

namespace {
// The wedge's five faces as index lists into its six vertices, split into triangles for the
// sphere test.
constexpr int kTriangles[8][3] = {{0, 1, 2}, {0, 2, 3}, {1, 2, 5}, {1, 5, 4},
                                  {0, 3, 5}, {0, 5, 4}, {0, 1, 4}, {3, 2, 5}};
}  // namespace

Wedge::Wedge(const Eigen::Vector3d& base, const Eigen::Vector3d& size, double yaw) {
    const double hl = size.x() / 2, hw = size.y() / 2, h = size.z();
    const Eigen::Matrix3d r = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Vector3d local[6] = {{-hl, -hw, 0}, {hl, -hw, 0}, {hl, hw, 0},
                                      {-hl, hw, 0},  {hl, -hw, h}, {hl, hw, h}};
    box_.setEmpty();
    for (int i = 0; i < 6; ++i) {
        vertices_[i] = base + r * local[i];
        box_.extend(vertices_[i]);
    }
    const Eigen::Vector3d slope = Eigen::Vector3d(-h, 0, size.x()).normalized();
    const Plane local_planes[5] = {{{0, 0, -1}, 0},
                                   {{0, 1, 0}, hw},
                                   {{0, -1, 0}, hw},
                                   {{1, 0, 0}, hl},
                                   {slope, slope.dot(Eigen::Vector3d(-hl, 0, 0))}};
    for (int i = 0; i < 5; ++i) {
        const Eigen::Vector3d n = r * local_planes[i].n;
        planes_[i] = Plane{n, local_planes[i].d + n.dot(base)};
    }
}

std::optional<ShapeHit> Wedge::intersect(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                                         double t_min, double t_max) const {
    // Clip the ray against the five half-spaces of the convex solid.
    double t_enter = -std::numeric_limits<double>::infinity();
    double t_exit = std::numeric_limits<double>::infinity();
    int enter_plane = -1, exit_plane = -1;
    for (int i = 0; i < 5; ++i) {
        const double denom = planes_[i].n.dot(dir);
        const double num = planes_[i].d - planes_[i].n.dot(origin);
        if (std::abs(denom) < 1e-15) {
            if (num < 0) return std::nullopt;
            continue;
        }
        const double t = num / denom;
        if (denom < 0) {
            if (t > t_enter) {
                t_enter = t;
                enter_plane = i;
            }
        } else if (t < t_exit) {
            t_exit = t;
            exit_plane = i;
        }
        if (t_enter > t_exit) return std::nullopt;
    }
    const bool entering = t_enter > t_min;
    const double t = entering ? t_enter : t_exit;
    const int plane = entering ? enter_plane : exit_plane;
    if (plane < 0 || t <= t_min || t > t_max) return std::nullopt;
    return ShapeHit{t, planes_[plane].n};
}

bool Wedge::overlapsSphere(const Eigen::Vector3d& center, double radius) const {
    bool inside = true;
    for (const Plane& p : planes_)
        inside = inside && p.n.dot(center) <= p.d;
    if (inside) return true;
    for (const auto& tri : kTriangles) {
        const Eigen::Vector3d q =
            closestPointOnTriangle(center, vertices_[tri[0]], vertices_[tri[1]], vertices_[tri[2]]);
        if ((q - center).squaredNorm() <= radius * radius) return true;
    }
    return false;
}

double Wedge::distanceToSurface(const Eigen::Vector3d& point) const {
    // The surface is the union of the faces, so the nearest face point is the answer inside and
    // outside alike.
    double best2 = std::numeric_limits<double>::infinity();
    for (const auto& tri : kTriangles) {
        const Eigen::Vector3d q =
            closestPointOnTriangle(point, vertices_[tri[0]], vertices_[tri[1]], vertices_[tri[2]]);
        best2 = std::min(best2, (q - point).squaredNorm());
    }
    return std::sqrt(best2);
}

Eigen::AlignedBox3d Wedge::aabb() const {
    return box_;
}

}  // namespace kestrel::sim
