#include "kestrel/slam/voxel_map.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace kestrel::slam {

VoxelMap::VoxelMap(double voxel_size, int max_points, double min_spacing, PlaneOptions planes)
    : size_(voxel_size),
      inv_size_(static_cast<float>(1.0 / voxel_size)),
      max_points_(max_points),
      min_spacing2_(static_cast<float>(min_spacing * min_spacing)),
      plane_options_(planes) {
    rehash(1024);
}

std::int32_t VoxelMap::findOrCreate(const Key& k) {
    if (const std::int32_t s = find(k); s >= 0) return s;
    if (2 * (used_entries_ + 1) > table_.size())
        rehash(2 * (voxels_ + 1) > table_.size() / 2 ? 2 * table_.size() : table_.size());
    std::int32_t slot;
    if (!free_slots_.empty()) {
        slot = free_slots_.back();
        free_slots_.pop_back();
    } else {
        slot = static_cast<std::int32_t>(count_.size());
        count_.push_back(0);
        slot_key_.push_back(k);
        pool_.resize(pool_.size() + static_cast<std::size_t>(max_points_));
        plane_.emplace_back();
        plane_state_.push_back(0);
    }
    plane_state_[static_cast<std::size_t>(slot)] = 0;
    slot_key_[static_cast<std::size_t>(slot)] = k;
    const std::size_t mask = table_.size() - 1;
    std::size_t i = hash(k) & mask;
    while (table_[i].slot >= 0)
        i = (i + 1) & mask;
    if (table_[i].slot == kEmpty) ++used_entries_;  // reusing a removed entry adds no chain
    table_[i] = {k, slot};
    ++voxels_;
    return slot;
}

void VoxelMap::rehash(std::size_t capacity) {
    std::vector<Entry> old;
    old.swap(table_);
    table_.assign(capacity, Entry{{0, 0, 0}, kEmpty});
    used_entries_ = 0;
    const std::size_t mask = capacity - 1;
    for (const Entry& e : old) {
        if (e.slot < 0) continue;
        std::size_t i = hash(e.key) & mask;
        while (table_[i].slot != kEmpty)
            i = (i + 1) & mask;
        table_[i] = e;
        ++used_entries_;
    }
}

void VoxelMap::insert(const PointCloud& points) {
    for (const auto& p : points) {
        const std::int32_t slot = findOrCreate(keyOf(p));
        auto& n = count_[static_cast<std::size_t>(slot)];
        if (n >= max_points_) continue;
        Eigen::Vector3f* bucket =
            &pool_[static_cast<std::size_t>(slot) * static_cast<std::size_t>(max_points_)];
        const bool crowded = std::any_of(bucket, bucket + n, [&](const Eigen::Vector3f& q) {
            return (q - p).squaredNorm() < min_spacing2_;
        });
        if (crowded) continue;
        bucket[n++] = p;
        ++points_;
        if (plane_options_.enabled && plane_state_[static_cast<std::size_t>(slot)] != 2) {
            plane_state_[static_cast<std::size_t>(slot)] = 2;
            dirty_.push_back(slot);
        }
    }
    // Each voxel that gained points is refitted once, from all of its points.
    for (const std::int32_t slot : dirty_)
        refitPlane(slot);
    dirty_.clear();
}

void VoxelMap::refitPlane(std::int32_t slot) {
    const auto s = static_cast<std::size_t>(slot);
    const int n = count_[s];
    const Eigen::Vector3f* bucket = &pool_[s * static_cast<std::size_t>(max_points_)];
    plane_state_[s] =
        n >= plane_options_.min_points && fitSurface(bucket, n, plane_[s], plane_options_.max_rms)
            ? 1
            : 0;
}

void VoxelMap::removeFarFrom(const Eigen::Vector3d& centre, double radius) {
    const double r2 = radius * radius;
    for (Entry& e : table_) {
        if (e.slot < 0) continue;
        const Eigen::Vector3d c((e.key.x + 0.5) * size_, (e.key.y + 0.5) * size_,
                                (e.key.z + 0.5) * size_);
        if ((c - centre).squaredNorm() <= r2) continue;
        points_ -= count_[static_cast<std::size_t>(e.slot)];
        count_[static_cast<std::size_t>(e.slot)] = 0;
        plane_state_[static_cast<std::size_t>(e.slot)] = 0;
        free_slots_.push_back(e.slot);
        e.slot = kGone;
        --voxels_;
    }
}

int VoxelMap::nearest(const Eigen::Vector3f& q, double radius, int k, Eigen::Vector3f* out) const {
    // Keep the k best in a small sorted array (k is a handful).
    constexpr int kMax = 16;
    k = std::clamp(k, 1, kMax);
    std::array<float, kMax> best_d;
    std::array<const Eigen::Vector3f*, kMax> best_p;
    int count = 0;
    const float r = static_cast<float>(radius);
    const float r2 = r * r;
    const auto [lo, hi] = ballBox(q, r);
    for (std::int32_t x = lo.x; x <= hi.x; ++x) {
        for (std::int32_t y = lo.y; y <= hi.y; ++y) {
            for (std::int32_t z = lo.z; z <= hi.z; ++z) {
                const std::int32_t slot = find(Key{x, y, z});
                if (slot < 0) continue;
                const std::size_t base =
                    static_cast<std::size_t>(slot) * static_cast<std::size_t>(max_points_);
                const int n = count_[static_cast<std::size_t>(slot)];
                for (int j = 0; j < n; ++j) {
                    const Eigen::Vector3f& p = pool_[base + static_cast<std::size_t>(j)];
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
                    best_p[static_cast<std::size_t>(i)] = &p;
                }
            }
        }
    }
    for (int i = 0; i < count; ++i)
        out[i] = *best_p[static_cast<std::size_t>(i)];
    return count;
}

bool VoxelMap::nearestPlane(const Eigen::Vector3f& q, double radius, Surface& out) const {
    if (!plane_options_.enabled) return false;
    const float r = static_cast<float>(radius);
    const auto [lo, hi] = ballBox(q, r);  // the same voxels as nearest()
    const Eigen::Vector3d qd = q.cast<double>();
    double best = std::numeric_limits<double>::infinity();
    const Surface* found = nullptr;
    for (std::int32_t x = lo.x; x <= hi.x; ++x) {
        for (std::int32_t y = lo.y; y <= hi.y; ++y) {
            for (std::int32_t z = lo.z; z <= hi.z; ++z) {
                const std::int32_t slot = find(Key{x, y, z});
                if (slot < 0 || plane_state_[static_cast<std::size_t>(slot)] != 1) continue;
                const Surface& s = plane_[static_cast<std::size_t>(slot)];
                const double r = s.n.dot(qd - s.mean);
                if (std::abs(r) > radius) continue;
                // How far q lies outside the voxel along each axis (0 inside).
                const auto outside = [&](std::int32_t k, double v) {
                    const double low = k * size_, high = low + size_;
                    return v < low ? low - v : (v > high ? v - high : 0.0);
                };
                const double bx = outside(x, qd.x()), by = outside(y, qd.y()),
                             bz = outside(z, qd.z());
                const double d = r * r + bx * bx + by * by + bz * bz;
                if (d <= best) {
                    best = d;
                    found = &s;
                }
            }
        }
    }
    if (found == nullptr) return false;
    out = *found;
    return true;
}

bool VoxelMap::planeAt(const Eigen::Vector3f& p, Surface& out) const {
    if (!plane_options_.enabled) return false;
    const std::int32_t slot = find(keyOf(p));
    if (slot < 0 || plane_state_[static_cast<std::size_t>(slot)] != 1) return false;
    out = plane_[static_cast<std::size_t>(slot)];
    return true;
}

std::size_t VoxelMap::bytes() const {
    return table_.capacity() * sizeof(Entry) + pool_.capacity() * sizeof(Eigen::Vector3f) +
           count_.capacity() * sizeof(std::uint16_t) + slot_key_.capacity() * sizeof(Key) +
           free_slots_.capacity() * sizeof(std::int32_t) + plane_.capacity() * sizeof(Surface) +
           plane_state_.capacity() + dirty_.capacity() * sizeof(std::int32_t);
}

PointCloud VoxelMap::points() const {
    PointCloud out;
    out.reserve(points_);
    for (std::size_t s = 0; s < count_.size(); ++s) {
        const auto begin = pool_.begin() + static_cast<std::ptrdiff_t>(s) * max_points_;
        out.insert(out.end(), begin, begin + count_[s]);
    }
    return out;
}

void VoxelMap::clear() {
    table_.clear();
    pool_.clear();
    count_.clear();
    slot_key_.clear();
    free_slots_.clear();
    plane_.clear();
    plane_state_.clear();
    dirty_.clear();
    points_ = voxels_ = 0;
    rehash(1024);
}

}  // namespace kestrel::slam
