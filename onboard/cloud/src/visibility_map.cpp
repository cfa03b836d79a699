#include "kestrel/cloud/visibility_map.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kestrel::cloud {

namespace {

// Block coordinates in 21 bits each (±2²⁰ blocks of 8 voxels: ±84 km at 1 cm voxels).
constexpr std::int64_t kBias = std::int64_t{1} << 20;

std::uint64_t blockKey(const Eigen::Vector3i& b) {
    auto part = [](int c) { return static_cast<std::uint64_t>((c + kBias) & ((kBias << 1) - 1)); };
    return (part(b.x()) << 42) | (part(b.y()) << 21) | part(b.z());
}

void bump(std::uint16_t& c) {
    if (c < std::numeric_limits<std::uint16_t>::max()) ++c;
}

}  // namespace

const char* toString(Visibility v) {
    switch (v) {
        case Visibility::Free:
            return "free";
        case Visibility::Occupied:
            return "occupied";
        case Visibility::Unknown:
            return "unknown";
    }
    return "?";
}

VisibilityMap::VisibilityMap(const VisibilityConfig& config) : config_(config) {
    config_.beam_stride = std::max(1, config_.beam_stride);
    config_.min_free_passes = std::max(1, config_.min_free_passes);
}

Eigen::Vector3i VisibilityMap::voxelOf(const Eigen::Vector3f& p) const {
    const double v = config_.voxel_m;
    return {static_cast<int>(std::floor(p.x() / v)), static_cast<int>(std::floor(p.y() / v)),
            static_cast<int>(std::floor(p.z() / v))};
}

VisibilityMap::Cell* VisibilityMap::cell(const Eigen::Vector3i& v) {
    // Arithmetic shifts floor negative coordinates too (C++20).
    const Eigen::Vector3i b(v.x() >> kBlockBits, v.y() >> kBlockBits, v.z() >> kBlockBits);
    const std::uint64_t key = blockKey(b);
    if (key != last_key_) {
        auto& slot = blocks_[key];
        if (!slot) slot = std::make_unique<Block>();
        last_key_ = key;
        last_block_ = slot.get();
    }
    const int m = kBlock - 1;
    return &(*last_block_)[static_cast<std::size_t>(((v.x() & m) << (2 * kBlockBits)) |
                                                    ((v.y() & m) << kBlockBits) | (v.z() & m))];
}

const VisibilityMap::Cell* VisibilityMap::cell(const Eigen::Vector3i& v) const {
    const Eigen::Vector3i b(v.x() >> kBlockBits, v.y() >> kBlockBits, v.z() >> kBlockBits);
    const auto it = blocks_.find(blockKey(b));
    if (it == blocks_.end()) return nullptr;
    const int m = kBlock - 1;
    return &(*it->second)[static_cast<std::size_t>(((v.x() & m) << (2 * kBlockBits)) |
                                                   ((v.y() & m) << kBlockBits) | (v.z() & m))];
}

// Amanatides & Woo's voxel traversal: from the origin's voxel, step into whichever neighbour the
// beam reaches first; a voxel is counted free when the beam leaves it no later than end_margin_m
// before the return.
void VisibilityMap::castBeam(const Eigen::Vector3f& origin, const Eigen::Vector3f& end) {
    const Eigen::Vector3d o = origin.cast<double>();
    const Eigen::Vector3d d = end.cast<double>() - o;
    const double len = d.norm();
    if (!(len > 1e-6) || len > config_.max_range_m || !o.allFinite()) return;
    ++beams_;
    bump(cell(voxelOf(end))->hits);
    const double free_len = len - config_.end_margin_m;
    if (free_len <= 0) return;
    const Eigen::Vector3d dir = d / len;
    const double vs = config_.voxel_m;
    Eigen::Vector3i v = voxelOf(origin);
    Eigen::Vector3i step;
    Eigen::Vector3d t_max, t_delta;
    for (int k = 0; k < 3; ++k) {
        if (dir(k) > 0) {
            step(k) = 1;
            t_max(k) = ((v(k) + 1) * vs - o(k)) / dir(k);
            t_delta(k) = vs / dir(k);
        } else if (dir(k) < 0) {
            step(k) = -1;
            t_max(k) = (v(k) * vs - o(k)) / dir(k);
            t_delta(k) = -vs / dir(k);
        } else {
            step(k) = 0;
            t_max(k) = t_delta(k) = std::numeric_limits<double>::infinity();
        }
    }
    // A beam crosses at most one voxel per axis per voxel length, plus the start: a bound against
    // rounding ever looping.
    const int max_steps = 3 * static_cast<int>(std::ceil(len / vs)) + 3;
    for (int i = 0; i < max_steps; ++i) {
        int axis = 0;
        if (t_max(1) < t_max(axis)) axis = 1;
        if (t_max(2) < t_max(axis)) axis = 2;
        if (t_max(axis) > free_len) break;  // this voxel is not left before the margin
        bump(cell(v)->free);
        v(axis) += step(axis);
        t_max(axis) += t_delta(axis);
    }
}

void VisibilityMap::insert(const Sweep& sweep, const Eigen::Matrix4d& to_map) {
    const Eigen::Matrix3f R = to_map.topLeftCorner<3, 3>().cast<float>();
    const Eigen::Vector3f t = to_map.topRightCorner<3, 1>().cast<float>();
    const Eigen::Vector3f origin = R * sweep.origin + t;
    const auto stride = static_cast<std::size_t>(config_.beam_stride);
    for (std::size_t i = 0; i < sweep.returns.size(); i += stride) {
        const Point& p = sweep.returns[i];
        const Eigen::Vector3f end = R * Eigen::Vector3f(p[0], p[1], p[2]) + t;
        if (end.allFinite()) castBeam(origin, end);
    }
}

int VisibilityMap::freePasses(const Eigen::Vector3f& p) const {
    const Cell* c = cell(voxelOf(p));
    return c ? c->free : 0;
}

int VisibilityMap::returns(const Eigen::Vector3f& p) const {
    const Cell* c = cell(voxelOf(p));
    return c ? c->hits : 0;
}

int VisibilityMap::returnsNear(const Eigen::Vector3f& p) const {
    const Eigen::Vector3i v = voxelOf(p);
    const int m = std::max(0, config_.surface_margin_voxels);
    int n = 0;
    for (int dx = -m; dx <= m; ++dx)
        for (int dy = -m; dy <= m; ++dy)
            for (int dz = -m; dz <= m; ++dz)
                if (const Cell* c = cell(v + Eigen::Vector3i(dx, dy, dz))) n += c->hits;
    return n;
}

Visibility VisibilityMap::classify(const Eigen::Vector3f& p) const {
    if (returnsNear(p) > 0) return Visibility::Occupied;
    const Cell* c = cell(voxelOf(p));
    return c && c->free >= config_.min_free_passes ? Visibility::Free : Visibility::Unknown;
}

std::size_t VisibilityMap::voxelsTouched() const {
    std::size_t n = 0;
    for (const auto& [key, block] : blocks_)
        n += static_cast<std::size_t>(std::count_if(
            block->begin(), block->end(), [](const Cell& c) { return c.free > 0 || c.hits > 0; }));
    return n;
}

}  // namespace kestrel::cloud
