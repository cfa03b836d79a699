#include "kestrel/sim/world.h"

namespace kestrel::sim {

int World::surfaceCrossings(const Eigen::Vector3d& from, const Eigen::Vector3d& to) const {
    const Eigen::Vector3d delta = to - from;
    const double length = delta.norm();
    if (length <= 0) return 0;
    const Eigen::Vector3d dir = delta / length;
    // Step past each hit by 1 mm so the same surface is not found again; the bound on the loop
    // count guards against pathological geometry (every step advances at least 1 mm).
    constexpr double kStep = 1e-3;
    int crossings = 0;
    double travelled = 0;
    const int max_iterations = static_cast<int>(length / kStep) + 2;
    for (int i = 0; i < max_iterations && travelled < length; ++i) {
        const auto hit = cast(from + travelled * dir, dir, length - travelled);
        if (!hit) break;
        ++crossings;
        travelled += hit->distance + kStep;
    }
    return crossings;
}

}  // namespace kestrel::sim
