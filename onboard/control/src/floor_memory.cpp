#include "kestrel/control/floor_memory.h"

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace kestrel::control {

std::optional<std::string> validate(const FloorMemoryConfig& c) {
    if (!(c.tolerance >= 0) || !(c.merge >= 0) || !(c.gate_sigmas >= 0))
        return "floor memory tolerance, merge and gate_sigmas must be >= 0";
    if (!(c.max_tolerance >= c.tolerance))
        return "floor memory max_tolerance must be >= its tolerance";
    if (c.merge > c.tolerance) return "floor memory merge must not exceed its tolerance";
    if (!(c.step_sigma > 0) || !(c.drift_rate >= 0))
        return "floor memory step_sigma must be > 0, drift_rate >= 0";
    if (c.max_levels < 2) return "floor memory max_levels must be >= 2";
    if (!(c.place_radius >= 0) || !(c.place_max_tolerance >= c.max_tolerance) || c.max_places < 1)
        return "floor memory place_radius must be >= 0, place_max_tolerance >= max_tolerance, "
               "max_places >= 1";
    return std::nullopt;
}

FloorMemory::FloorMemory(const FloorMemoryConfig& config) : config_(config) {
    clear();
}

void FloorMemory::clear() {
    levels_.assign(1, Level{});
    steps_.clear();
    current_ = 0;
    segment_offset_ = 0;
}

bool FloorMemory::seenAt(const Level& level, const Eigen::Vector2d& place) const {
    return std::any_of(level.places.begin(), level.places.end(), [&](const Eigen::Vector2d& p) {
        return (p - place).norm() <= config_.place_radius;
    });
}

void FloorMemory::addPlace(Level& level, const Eigen::Vector2d& place) const {
    if (!place.allFinite() || seenAt(level, place)) return;
    if (level.places.size() < config_.max_places) {
        level.places.push_back(place);
    } else {
        level.places[level.next_place] = place;
        level.next_place = (level.next_place + 1) % level.places.size();
    }
}

void FloorMemory::seen(const Eigen::Vector2d& place) {
    if (config_.enabled) addPlace(levels_[current_], place);
}

FloorSettle FloorMemory::settle(double offset, double crossing,
                                const std::optional<Eigen::Vector2d>& place) {
    if (!config_.enabled || !std::isfinite(offset)) return {offset, false};
    ++visits_;
    const double step = offset - segment_offset_;
    if (std::abs(step) <= config_.merge) {
        levels_[current_].last_visit = visits_;
        if (place) addPlace(levels_[current_], *place);
        return {levels_[current_].value, false};
    }
    const double variance =
        config_.step_sigma * config_.step_sigma + config_.drift_rate * std::max(crossing, 0.0);
    const double sigmas = config_.gate_sigmas * std::sqrt(variance);
    const double gate = std::clamp(sigmas, config_.tolerance, config_.max_tolerance);
    const double place_gate = std::clamp(sigmas, config_.tolerance, config_.place_max_tolerance);
    // Where the step puts the vehicle, on the levels as they are known now.
    const double predicted = levels_[current_].value + step;
    std::optional<std::size_t> match;
    for (std::size_t i = 0; i < levels_.size(); ++i) {
        const double d = std::abs(levels_[i].value - predicted);
        const bool here = place && seenAt(levels_[i], *place);
        if (d <= (here ? place_gate : gate) &&
            (!match || d < std::abs(levels_[*match].value - predicted)))
            match = i;
    }
    if (match == current_) {
        // Back within the tolerance of the level left: no step, the floor it was (the offset
        // moved by the reference's error, e.g. a stray edge and back, or the baro's drift while
        // the sonar was out).
        levels_[current_].last_visit = visits_;
        if (place) addPlace(levels_[current_], *place);
        segment_offset_ = levels_[current_].value;
        return {segment_offset_, true};
    }
    const bool known = match.has_value();
    if (!match) {
        if (levels_.size() >= config_.max_levels) evict();
        levels_.push_back({predicted, visits_, {}, 0});
        match = levels_.size() - 1;
    }
    if (place) addPlace(levels_[*match], *place);
    // One aggregated step per pair of levels (bounded memory): their weighted mean is what the
    // least squares sees of them anyway.
    std::size_t from = current_, to = *match;
    double s = step;
    if (from > to) {
        std::swap(from, to);
        s = -s;
    }
    const double w = 1.0 / variance;
    auto it = std::find_if(steps_.begin(), steps_.end(),
                           [&](const Step& e) { return e.from == from && e.to == to; });
    if (it == steps_.end()) {
        steps_.push_back({from, to, s, w});
    } else {
        it->step = (it->step * it->weight + s * w) / (it->weight + w);
        it->weight += w;
    }
    current_ = *match;
    levels_[current_].last_visit = visits_;
    if (known) solve();
    segment_offset_ = levels_[current_].value;
    return {segment_offset_, known};
}

// Weighted least squares over the levels but the take-off floor (fixed at 0). A faint prior on
// each level's present value keeps a part cut off by an eviction determined.
void FloorMemory::solve() {
    const std::size_t n = levels_.size() - 1;
    if (n == 0) return;
    constexpr double kPrior = 1e-6;  // 1/m²
    Eigen::MatrixXd h = Eigen::MatrixXd::Identity(n, n) * kPrior;
    Eigen::VectorXd b(n);
    for (std::size_t i = 0; i < n; ++i)
        b[i] = kPrior * levels_[i + 1].value;
    for (const Step& e : steps_) {
        // residual x_to − x_from − step; index 0 is the fixed take-off floor.
        if (e.to > 0) {
            h(e.to - 1, e.to - 1) += e.weight;
            b[e.to - 1] += e.weight * e.step;
        }
        if (e.from > 0) {
            h(e.from - 1, e.from - 1) += e.weight;
            b[e.from - 1] -= e.weight * e.step;
        }
        if (e.from > 0 && e.to > 0) {
            h(e.from - 1, e.to - 1) -= e.weight;
            h(e.to - 1, e.from - 1) -= e.weight;
        }
    }
    const Eigen::VectorXd x = h.ldlt().solve(b);
    if (!x.allFinite()) return;
    for (std::size_t i = 0; i < n; ++i)
        levels_[i + 1].value = x[i];
}

// The least recently visited level (never the take-off floor or the one under the vehicle)
// makes room, with its steps.
void FloorMemory::evict() {
    std::optional<std::size_t> victim;
    for (std::size_t i = 1; i < levels_.size(); ++i) {
        if (i == current_) continue;
        if (!victim || levels_[i].last_visit < levels_[*victim].last_visit) victim = i;
    }
    if (!victim) return;
    const std::size_t v = *victim;
    steps_.erase(std::remove_if(steps_.begin(), steps_.end(),
                                [&](const Step& e) { return e.from == v || e.to == v; }),
                 steps_.end());
    for (Step& e : steps_) {
        if (e.from > v) --e.from;
        if (e.to > v) --e.to;
    }
    levels_.erase(levels_.begin() + static_cast<std::ptrdiff_t>(v));
    if (current_ > v) --current_;
}

}  // namespace kestrel::control
