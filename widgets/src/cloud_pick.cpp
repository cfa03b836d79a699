#include "kestrel/widgets/cloud_pick.h"

#include <cmath>
#include <limits>

namespace kestrel::widgets {

PickTolerance pixelTolerance(const CameraPose& pose, int viewport_height, double radius_px) {
    PickTolerance t;
    if (pose.parallel) {
        t.absolute_m = pixelSizeAt(pose, 0, viewport_height) * radius_px;
    } else {
        t.per_depth = pixelSizeAt(pose, 1.0, viewport_height) * radius_px;
    }
    return t;
}

std::optional<PickResult> pickAlongRay(const Ray& ray, const float* xyz, std::size_t count,
                                       const PickTolerance& tol) {
    std::optional<PickResult> best;
    const Eigen::Vector3d& o = ray.origin;
    const Eigen::Vector3d& d = ray.direction;
    for (std::size_t i = 0; i < count; ++i) {
        const Eigen::Vector3d p(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
        const Eigen::Vector3d v = p - o;
        const double depth = v.dot(d);
        if (depth <= 0) continue;
        const double off2 = std::max(0.0, v.squaredNorm() - depth * depth);
        const double limit = tol.absolute_m + tol.per_depth * depth;
        if (off2 > limit * limit) continue;
        const double off = std::sqrt(off2);
        if (best) {
            // Front-most wins, but a point within one tolerance band behind the best is
            // preferred when it lies closer to the ray (same surface, nearer the cursor).
            const bool same_band = std::abs(depth - best->depth) <= limit;
            if (same_band ? off >= best->off_ray_m : depth >= best->depth) continue;
        }
        best = PickResult{i, p, depth, off};
    }
    return best;
}

Measurement measure(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    Measurement m;
    m.a = a;
    m.b = b;
    const Eigen::Vector3d d = b - a;
    m.distance_m = d.norm();
    m.horizontal_m = std::hypot(d.x(), d.y());
    m.vertical_m = d.z();
    return m;
}

}  // namespace kestrel::widgets
