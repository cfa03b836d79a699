#include "kestrel/dose/shield_map.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kestrel::dose {

ShieldMap::ShieldMap(ShieldMapConfig config) : config_(config) {}

std::uint64_t ShieldMap::key(std::int64_t ix, std::int64_t iy) {
    // 32 bits per axis: ±2·10⁸ cells of 0.1 m, far beyond any building.
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(ix)) << 32) |
           static_cast<std::uint32_t>(iy);
}

void ShieldMap::insert(const Eigen::Vector3d& p) {
    if (!p.allFinite() || p.z() < config_.floor_z + config_.floor_clearance) return;
    const auto ix = static_cast<std::int64_t>(std::floor(p.x() / config_.cell_m));
    const auto iy = static_cast<std::int64_t>(std::floor(p.y() / config_.cell_m));
    Cell& c = cells_[key(ix, iy)];
    c.top = c.hits == 0 ? static_cast<float>(p.z()) : std::max(c.top, static_cast<float>(p.z()));
    ++c.hits;
}

const ShieldMap::Cell* ShieldMap::solidCell(std::int64_t ix, std::int64_t iy) const {
    const auto it = cells_.find(key(ix, iy));
    if (it == cells_.end() || it->second.hits < static_cast<std::uint32_t>(config_.min_hits))
        return nullptr;
    return &it->second;
}

bool ShieldMap::solidAt(double x, double y, double z) const {
    const Cell* c = solidCell(static_cast<std::int64_t>(std::floor(x / config_.cell_m)),
                              static_cast<std::int64_t>(std::floor(y / config_.cell_m)));
    return c && z >= config_.floor_z && z <= c->top + 0.5 * config_.cell_m;
}

int ShieldMap::crossings(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
    const double cell = config_.cell_m;
    const double dx = b.x() - a.x(), dy = b.y() - a.y(), dz = b.z() - a.z();
    auto ix = static_cast<std::int64_t>(std::floor(a.x() / cell));
    auto iy = static_cast<std::int64_t>(std::floor(a.y() / cell));
    const auto jx = static_cast<std::int64_t>(std::floor(b.x() / cell));
    const auto jy = static_cast<std::int64_t>(std::floor(b.y() / cell));
    const std::int64_t step_x = dx > 0 ? 1 : (dx < 0 ? -1 : 0);
    const std::int64_t step_y = dy > 0 ? 1 : (dy < 0 ? -1 : 0);
    constexpr double kInf = std::numeric_limits<double>::infinity();
    // Segment parameter t in [0, 1] at which the traversal crosses the next x / y cell border.
    double t_max_x =
        step_x == 0 ? kInf : ((static_cast<double>(ix) + (step_x > 0 ? 1 : 0)) * cell - a.x()) / dx;
    double t_max_y =
        step_y == 0 ? kInf : ((static_cast<double>(iy) + (step_y > 0 ? 1 : 0)) * cell - a.y()) / dy;
    const double t_delta_x = step_x == 0 ? kInf : cell / std::abs(dx);
    const double t_delta_y = step_y == 0 ? kInf : cell / std::abs(dy);

    // A run of solid cells is one surface — a face seen from one side — or, when it is longer
    // than solid_run_m in plan and the segment neither starts nor ends in it, a solid object
    // whose top the LiDAR saw (a drum's lid fills its disk): entered and left, two surfaces.
    const double plan_length = std::hypot(dx, dy);
    int surfaces = 0;
    bool inside = false;
    double t_enter = 0, run_from = 0;
    bool run_at_start = false;
    auto close = [&](double t_to, bool at_end) {
        const bool thick =
            config_.solid_run_m > 0 && (t_to - run_from) * plan_length >= config_.solid_run_m;
        surfaces += (!run_at_start && !at_end && thick) ? 2 : 1;
    };
    const std::int64_t cells = std::abs(jx - ix) + std::abs(jy - iy) + 1;
    for (std::int64_t n = 0; n < cells; ++n) {
        const double t_exit = std::min({t_max_x, t_max_y, 1.0});
        const double z = a.z() + 0.5 * (t_enter + t_exit) * dz;  // the segment's height here
        const Cell* c = solidCell(ix, iy);
        const bool solid = c && z >= config_.floor_z && z <= c->top + 0.5 * cell;
        if (solid && !inside) {
            run_from = t_enter;
            run_at_start = n == 0;
        }
        if (!solid && inside) close(t_enter, false);
        inside = solid;
        if (n + 1 == cells) break;
        t_enter = t_exit;
        if (t_max_x < t_max_y) {
            ix += step_x;
            t_max_x += t_delta_x;
        } else {
            iy += step_y;
            t_max_y += t_delta_y;
        }
    }
    if (inside) close(1.0, true);
    return surfaces;
}

std::size_t ShieldMap::solidCells() const {
    return static_cast<std::size_t>(
        std::count_if(cells_.begin(), cells_.end(), [&](const auto& kv) {
            return kv.second.hits >= static_cast<std::uint32_t>(config_.min_hits);
        }));
}

std::vector<Eigen::Vector3d> ShieldMap::solidColumns() const {
    std::vector<Eigen::Vector3d> out;
    for (const auto& [k, c] : cells_) {
        if (c.hits < static_cast<std::uint32_t>(config_.min_hits)) continue;
        const auto ix = static_cast<std::int32_t>(k >> 32);
        const auto iy = static_cast<std::int32_t>(k & 0xffffffffu);
        out.emplace_back((ix + 0.5) * config_.cell_m, (iy + 0.5) * config_.cell_m, c.top);
    }
    return out;
}

bool ShieldMap::bounds(Eigen::Vector3d& min, Eigen::Vector3d& max) const {
    bool any = false;
    for (const auto& [k, c] : cells_) {
        if (c.hits < static_cast<std::uint32_t>(config_.min_hits)) continue;
        const double x = static_cast<double>(static_cast<std::int32_t>(k >> 32)) * config_.cell_m;
        const double y =
            static_cast<double>(static_cast<std::int32_t>(k & 0xffffffffu)) * config_.cell_m;
        const Eigen::Vector3d lo(x, y, config_.floor_z),
            hi(x + config_.cell_m, y + config_.cell_m, c.top);
        if (!any) {
            min = lo;
            max = hi;
            any = true;
        } else {
            min = min.cwiseMin(lo);
            max = max.cwiseMax(hi);
        }
    }
    return any;
}

}  // namespace kestrel::dose
