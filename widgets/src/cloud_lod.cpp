#include "kestrel/widgets/cloud_lod.h"

#include <algorithm>
#include <cmath>

namespace kestrel::widgets {

static_assert(kLodClasses == 256, "lodClassResidue reverses 8 bits");

std::uint32_t lodClassResidue(std::uint32_t pos) {
    pos &= 0xFFu;
    std::uint32_t r = 0;
    for (int b = 0; b < 8; ++b)
        r |= ((pos >> b) & 1u) << (7 - b);
    return r;
}

LodOrder lodOrder(std::uint32_t count) {
    LodOrder out;
    out.order.reserve(count);
    for (std::uint32_t pos = 0; pos < kLodClasses; ++pos) {
        for (std::uint32_t i = lodClassResidue(pos); i < count; i += kLodClasses)
            out.order.push_back(i);
        out.ends[pos + 1] = static_cast<std::uint32_t>(out.order.size());
    }
    return out;
}

std::size_t lodPrefixLength(std::size_t count, std::size_t classes) {
    classes = std::min(classes, kLodClasses);
    if (classes == kLodClasses) return count;
    std::size_t n = 0;
    for (std::size_t pos = 0; pos < classes; ++pos) {
        const std::size_t r = lodClassResidue(static_cast<std::uint32_t>(pos));
        if (count > r) n += (count - r - 1) / kLodClasses + 1;
    }
    return n;
}

std::size_t lodClassesWithin(const std::vector<std::size_t>& chunk_sizes, std::size_t budget) {
    auto drawn = [&](std::size_t classes) {
        std::size_t n = 0;
        for (std::size_t c : chunk_sizes)
            n += lodPrefixLength(c, classes);
        return n;
    };
    // drawn() grows with the classes: binary search for the last level within the budget.
    std::size_t lo = 1, hi = kLodClasses;
    if (drawn(hi) <= budget) return hi;
    while (lo < hi) {
        const std::size_t mid = (lo + hi + 1) / 2;
        if (drawn(mid) <= budget)
            lo = mid;
        else
            hi = mid - 1;
    }
    return lo;
}

FrameBudget::FrameBudget(const FrameBudgetConfig& config) : config_(config) {
    if (!(config_.target_frame_ms > 0))
        config_.target_frame_ms = FrameBudgetConfig{}.target_frame_ms;
    config_.min_points = std::max<std::size_t>(1, config_.min_points);
    config_.max_points = std::max(config_.max_points, config_.min_points);
    if (!(config_.gain > 0 && config_.gain <= 1)) config_.gain = FrameBudgetConfig{}.gain;
    if (!(config_.max_step_down > 1)) config_.max_step_down = FrameBudgetConfig{}.max_step_down;
    if (!(config_.max_step_up > 1)) config_.max_step_up = FrameBudgetConfig{}.max_step_up;
    reset();
}

void FrameBudget::reset() {
    budget_ = std::clamp(config_.initial_points, config_.min_points, config_.max_points);
}

void FrameBudget::frameDrawn(std::size_t drawn_points, double frame_ms) {
    if (!std::isfinite(frame_ms) || frame_ms <= 0) return;
    double factor = std::pow(config_.target_frame_ms / frame_ms, config_.gain);
    factor = std::clamp(factor, 1.0 / config_.max_step_down, config_.max_step_up);
    // Fast because the cloud is small, not because the budget is generous: raising the budget
    // beyond what was drawn would only store up a slow frame for when the cloud grows.
    if (factor > 1 && drawn_points < budget_) return;
    const double next = static_cast<double>(budget_) * factor;
    budget_ = static_cast<std::size_t>(std::clamp(next, static_cast<double>(config_.min_points),
                                                  static_cast<double>(config_.max_points)));
}

}  // namespace kestrel::widgets
