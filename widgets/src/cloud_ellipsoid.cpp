#include "kestrel/widgets/cloud_ellipsoid.h"

#include <cmath>
#include <numbers>

namespace kestrel::widgets {

std::vector<Segment3> ellipsoidOutline(const CloudEllipsoid& e, int segments) {
    std::vector<Segment3> out;
    if (segments < 3 || !e.centre.allFinite() || !e.axes.allFinite() || !e.semi_axes.allFinite() ||
        (e.semi_axes.array() < 0).any())
        return out;
    out.reserve(static_cast<std::size_t>(3 * segments));
    // Section (i, j): centre + cos θ · s_i · a_i + sin θ · s_j · a_j.
    for (const auto [i, j] : {std::array{0, 1}, std::array{1, 2}, std::array{0, 2}}) {
        const Eigen::Vector3d u = e.semi_axes[i] * e.axes.col(i);
        const Eigen::Vector3d v = e.semi_axes[j] * e.axes.col(j);
        const auto at = [&](int k) {
            const double th = 2 * std::numbers::pi * k / segments;
            return Eigen::Vector3d(e.centre + std::cos(th) * u + std::sin(th) * v);
        };
        for (int k = 0; k < segments; ++k)
            out.push_back({at(k), at(k + 1)});
    }
    return out;
}

}  // namespace kestrel::widgets
