#include "kestrel/cloud/cluster_moves.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "kestrel/cloud/cloud_diff.h"

namespace kestrel::cloud {

namespace {

// How unlike two clusters' bounds are: the largest extent difference over its tolerance (≤ 1:
// alike), the horizontal extents compared in the order that fits best.
double unlikeness(const ChangeCluster& a, const ChangeCluster& b, double threshold_m,
                  double size_tolerance) {
    const Eigen::Vector3d sa = a.size(), sb = b.size();
    auto over = [&](double x, double y) {
        const double tol = std::max(2 * threshold_m, size_tolerance * std::max(x, y));
        return std::abs(x - y) / tol;
    };
    const double height = over(sa.z(), sb.z());
    const double same = std::max(over(sa.x(), sb.x()), over(sa.y(), sb.y()));
    const double turned = std::max(over(sa.x(), sb.y()), over(sa.y(), sb.x()));
    return std::max(height, std::min(same, turned));
}

}  // namespace

std::vector<ClusterMove> findMoves(const std::vector<ChangeCluster>& clusters, double threshold_m,
                                   double size_tolerance) {
    // (unlikeness, distance, from, to) of every acceptable pair.
    std::vector<std::tuple<double, double, std::size_t, std::size_t>> candidates;
    for (std::size_t i = 0; i < clusters.size(); ++i) {
        if (clusters[i].kind != ChangeKind::Disappeared) continue;
        for (std::size_t j = 0; j < clusters.size(); ++j) {
            if (clusters[j].kind != ChangeKind::Appeared) continue;
            const double n_from = static_cast<double>(clusters[i].points);
            const double n_to = static_cast<double>(clusters[j].points);
            if (n_to > 2 * n_from || n_from > 2 * n_to) continue;
            const double u = unlikeness(clusters[i], clusters[j], threshold_m, size_tolerance);
            if (u > 1) continue;
            candidates.emplace_back(u, (clusters[j].centroid - clusters[i].centroid).norm(), i, j);
        }
    }
    std::sort(candidates.begin(), candidates.end());
    std::vector<bool> used(clusters.size(), false);
    std::vector<ClusterMove> moves;
    for (const auto& [u, d, i, j] : candidates) {
        if (used[i] || used[j]) continue;
        used[i] = used[j] = true;
        moves.push_back({i, j, clusters[j].centroid - clusters[i].centroid});
    }
    std::sort(moves.begin(), moves.end(),
              [](const ClusterMove& x, const ClusterMove& y) { return x.from < y.from; });
    return moves;
}

}  // namespace kestrel::cloud
