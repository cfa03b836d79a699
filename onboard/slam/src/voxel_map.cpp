#include "kestrel/slam/voxel_map.h"

#include <algorithm>
#include <cmath>

namespace kestrel::slam {

VoxelMap::VoxelMap(double voxel_size, int max_points, double min_spacing)
    : size_(voxel_size),
      inv_size_(1.0 / voxel_size),
      max_points_(max_points),
      min_spacing2_(static_cast<float>(min_spacing * min_spacing)) {}

VoxelMap::Key VoxelMap::keyOf(const Eigen::Vector3f& p) const {
    return {static_cast<std::int32_t>(std::floor(p.x() * inv_size_)),
            static_cast<std::int32_t>(std::floor(p.y() * inv_size_)),
            static_cast<std::int32_t>(std::floor(p.z() * inv_size_))};
}

void VoxelMap::insert(const PointCloud& points) {
    for (const auto& p : points) {
        auto& bucket = voxels_[keyOf(p)];
        if (static_cast<int>(bucket.size()) >= max_points_) continue;
        const bool crowded = std::any_of(bucket.begin(), bucket.end(), [&](const auto& q) {
            return (q - p).squaredNorm() < min_spacing2_;
        });
        if (crowded) continue;
        if (bucket.empty()) bucket.reserve(static_cast<std::size_t>(max_points_));
        bucket.push_back(p);
        ++points_;
    }
}

void VoxelMap::removeFarFrom(const Eigen::Vector3d& centre, double radius) {
    const double r2 = radius * radius;
    for (auto it = voxels_.begin(); it != voxels_.end();) {
        const Eigen::Vector3d c((it->first.x + 0.5) * size_, (it->first.y + 0.5) * size_,
                                (it->first.z + 0.5) * size_);
        if ((c - centre).squaredNorm() > r2) {
            points_ -= it->second.size();
            it = voxels_.erase(it);
        } else {
            ++it;
        }
    }
}

int VoxelMap::nearest(const Eigen::Vector3f& q, double radius, int k, Eigen::Vector3f* out) const {
    // Keep the k best in a small sorted array (k is a handful).
    constexpr int kMax = 16;
    k = std::clamp(k, 1, kMax);
    std::array<float, kMax> best_d;
    std::array<Eigen::Vector3f, kMax> best_p;
    int count = 0;
    const float r2 = static_cast<float>(radius * radius);
    const Key c = keyOf(q);
    for (int dx = -1; dx <= 1; ++dx) {
        for (int dy = -1; dy <= 1; ++dy) {
            for (int dz = -1; dz <= 1; ++dz) {
                const auto it = voxels_.find(Key{c.x + dx, c.y + dy, c.z + dz});
                if (it == voxels_.end()) continue;
                for (const auto& p : it->second) {
                    const float d = (p - q).squaredNorm();
                    if (d > r2 || (count == k && d >= best_d[static_cast<std::size_t>(k - 1)]))
                        continue;
                    int i = count < k ? count++ : k - 1;
                    while (i > 0 && best_d[static_cast<std::size_t>(i - 1)] > d) {
                        best_d[static_cast<std::size_t>(i)] =
                            best_d[static_cast<std::size_t>(i - 1)];
                        best_p[static_cast<std::size_t>(i)] =
                            best_p[static_cast<std::size_t>(i - 1)];
                        --i;
                    }
                    best_d[static_cast<std::size_t>(i)] = d;
                    best_p[static_cast<std::size_t>(i)] = p;
                }
            }
        }
    }
    for (int i = 0; i < count; ++i)
        out[i] = best_p[static_cast<std::size_t>(i)];
    return count;
}

PointCloud VoxelMap::points() const {
    PointCloud out;
    out.reserve(points_);
    for (const auto& [key, bucket] : voxels_)
        out.insert(out.end(), bucket.begin(), bucket.end());
    return out;
}

void VoxelMap::clear() {
    voxels_.clear();
    points_ = 0;
}

}  // namespace kestrel::slam
