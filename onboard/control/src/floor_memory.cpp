#include "kestrel/control/floor_memory.h"

#include <algorithm>
#include <cmath>

namespace kestrel::control {

std::optional<std::string> validate(const FloorMemoryConfig& c) {
    if (!(c.spacing > 0) || !(c.radius > 0) || !(c.tolerance >= 0) || !(c.merge >= 0))
        return "floor memory spacing and radius must be > 0, tolerance and merge >= 0";
    if (c.merge > c.tolerance) return "floor memory merge must not exceed its tolerance";
    if (c.max_levels < 1 || c.max_points_per_level < 1)
        return "floor memory max_levels and max_points_per_level must be >= 1";
    return std::nullopt;
}

void FloorMemory::observe(double level, const Eigen::Vector2d& xy) {
    if (!config_.enabled || !std::isfinite(level) || !xy.allFinite()) return;
    ++observations_;
    auto it = std::find_if(levels_.begin(), levels_.end(), [&](const Level& l) {
        return std::abs(l.level - level) <= config_.merge;
    });
    if (it == levels_.end()) {
        if (levels_.size() >= config_.max_levels) {
            levels_.erase(std::min_element(
                levels_.begin(), levels_.end(),
                [](const Level& a, const Level& b) { return a.last_observed < b.last_observed; }));
        }
        levels_.push_back({level, {}, 0, created_++});
        it = std::prev(levels_.end());
    }
    it->last_observed = observations_;
    if (it->points.size() >= config_.max_points_per_level) return;
    const double s2 = config_.spacing * config_.spacing;
    const bool near = std::any_of(it->points.begin(), it->points.end(),
                                  [&](const auto& p) { return (p - xy).squaredNorm() < s2; });
    if (!near) it->points.push_back(xy);
}

std::optional<double> FloorMemory::match(double level, const Eigen::Vector2d& xy) const {
    if (!config_.enabled || !std::isfinite(level) || !xy.allFinite()) return std::nullopt;
    const double r2 = config_.radius * config_.radius;
    const Level* best = nullptr;
    for (const Level& l : levels_) {
        if (std::abs(l.level - level) > config_.tolerance || (best && l.created > best->created))
            continue;
        const bool seen_here = std::any_of(l.points.begin(), l.points.end(), [&](const auto& p) {
            return (p - xy).squaredNorm() <= r2;
        });
        if (seen_here) best = &l;
    }
    if (!best) return std::nullopt;
    return best->level;
}

}  // namespace kestrel::control
