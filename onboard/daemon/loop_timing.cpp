#include "loop_timing.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "kestrel/protocol/percentile.h"

namespace kestrel::daemon {
namespace {

using protocol::percentile;

constexpr double kUs = 1e6;

}  // namespace

LoopTiming::LoopTiming(double step_dt, std::optional<double> speed, std::size_t window)
    : step_dt_(step_dt), speed_(speed), window_(window) {
    if (!(step_dt > 0) || !std::isfinite(step_dt))
        throw std::invalid_argument("LoopTiming: step_dt must be > 0 s");
    if (speed && (!(*speed > 0) || !std::isfinite(*speed)))
        throw std::invalid_argument("LoopTiming: speed must be > 0");
    if (window < 2) throw std::invalid_argument("LoopTiming: window must be >= 2 iterations");
    ring_.reserve(window);
}

void LoopTiming::record(double wall_start, double wall_end, double sim_t) {
    Sample s;
    s.exec_s = std::max(0.0, wall_end - wall_start);
    if (last_start_) s.period_s = wall_start - *last_start_;
    last_start_ = wall_start;
    if (speed_) s.offset_s = wall_start - sim_t / *speed_;
    std::lock_guard lock(mutex_);
    ++total_;
    if (ring_.size() < window_) {
        ring_.push_back(s);
        return;
    }
    ring_[next_] = s;
    next_ = (next_ + 1) % window_;
}

LoopTimingStats LoopTiming::stats() const {
    std::vector<Sample> samples;
    LoopTimingStats out;
    {
        std::lock_guard lock(mutex_);
        samples = ring_;
        out.total = total_;
    }
    out.samples = samples.size();
    if (samples.empty()) return out;
    std::vector<double> exec, period, jitter, late;
    double min_offset = samples.front().offset_s;
    for (const auto& s : samples)
        min_offset = std::min(min_offset, s.offset_s);
    // 0 without a speed: the loop runs as fast as it can, so there is no nominal period.
    const double nominal = speed_ ? step_dt_ / *speed_ : 0.0;
    for (const auto& s : samples) {
        exec.push_back(s.exec_s * kUs);
        if (s.period_s >= 0) {
            period.push_back(s.period_s * kUs);
            if (speed_) jitter.push_back(std::abs(s.period_s - nominal) * kUs);
        }
        if (speed_) late.push_back((s.offset_s - min_offset) * kUs);
    }
    out.exec_us_p50 = percentile(exec, 50);
    out.exec_us_p99 = percentile(exec, 99);
    out.exec_us_max = *std::max_element(exec.begin(), exec.end());
    if (!period.empty()) out.period_us_p50 = percentile(period, 50);
    if (speed_) {
        out.nominal_period_us = nominal * kUs;
        if (!jitter.empty()) {
            out.jitter_us_p50 = percentile(jitter, 50);
            out.jitter_us_p99 = percentile(jitter, 99);
            out.jitter_us_max = *std::max_element(jitter.begin(), jitter.end());
        }
        out.late_us_p99 = percentile(late, 99);
        out.late_us_max = *std::max_element(late.begin(), late.end());
    }
    return out;
}

}  // namespace kestrel::daemon
