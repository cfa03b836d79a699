#include "kestrel/control/height_estimator.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace kestrel::control {

std::optional<std::string> validate(const HeightConfig& c) {
    if (!(c.sonar_max_height > 0)) return "height sonar_max_height must be > 0";
    if (!(c.sonar_timeout > 0) || !(c.baro_timeout > 0)) return "height timeouts must be > 0";
    if (!(c.step_threshold > 0)) return "height step_threshold must be > 0";
    if (!(c.edge_window > 0) || !(c.edge_threshold > 0) || !(c.edge_rate > 0) ||
        !(c.ins_edge_gate > 0) || !(c.sonar_half_cone >= 0 && c.sonar_half_cone < 1.0))
        return "height edge_window, edge_threshold, edge_rate, ins_edge_gate must be > 0, "
               "sonar_half_cone in [0, 1) rad";
    if (!(c.bias_time_constant > 0) || !(c.blend_time_constant > 0) ||
        !(c.baro_filter_time_constant > 0))
        return "height bias_time_constant, blend_time_constant, baro_filter_time_constant must be "
               "> 0";
    if (!(c.ramp_window > 0) || !(c.ramp_rate_threshold > 0) || !(c.ramp_min_duration >= 0))
        return "height ramp_window, ramp_rate_threshold must be > 0, ramp_min_duration >= 0";
    if (!(c.baro_max_abs > 0) || !(c.baro_jump > 0) || !(c.baro_max_rate > 0))
        return "height baro_max_abs, baro_jump, baro_max_rate must be > 0";
    return std::nullopt;
}

const char* heightSourceName(HeightSource s) {
    switch (s) {
        case HeightSource::Sonar:
            return "sonar";
        case HeightSource::Baro:
            return "baro";
        case HeightSource::None:
            break;
    }
    return "none";
}

HeightEstimator::HeightEstimator(const HeightConfig& config) : config_(config) {}

void HeightEstimator::addSonar(const sensors::SonarSample& s, double roll, double pitch, double vz,
                               std::optional<double> ins_z) {
    if (!std::isfinite(s.range) || s.range <= 0) {
        est_.above_ground = std::nan("");
        return;
    }
    const double tilt = std::acos(std::clamp(std::cos(roll) * std::cos(pitch), -1.0, 1.0));
    const double above = s.range * std::cos(std::max(0.0, tilt - config_.sonar_half_cone));
    const double gap = last_sonar_t_ ? s.t - *last_sonar_t_ : 1e9;
    if (last_above_ground_ && gap <= config_.sonar_timeout) {
        // Step filter: a change the vertical speed cannot explain is an edge below the vehicle.
        const double change = above - *last_above_ground_;
        // Against the INS: what the sonar height should read now is the predicted height less
        // the hand-over blend still in the output (output = sonar height + blend offset).
        const bool ins_ref = ins_z && std::isfinite(*ins_z) && has_output_ &&
                             active_ == HeightSource::Sonar && !est_.ramp;
        const double ins_innov =
            ins_ref ? above + est_.floor_offset - (*ins_z - blend_offset_) : 0.0;
        if (ins_ref && std::abs(ins_innov) > config_.ins_edge_gate) {
            est_.floor_offset -= ins_innov;
            if (s.t - last_ins_edge_t_ > 1.0) ++est_.steps;  // one jumpy edge, one step
            last_ins_edge_t_ = s.t;
            edge_window_.clear();
            edge_active_ = false;
        } else if (!ins_ref && std::abs(change) > config_.step_threshold + std::abs(vz) * gap) {
            est_.floor_offset -= change;  // the surface below rose by -change
            ++est_.steps;
            edge_window_.clear();
            edge_active_ = false;
        } else if (last_baro_t_ && s.t - *last_baro_t_ <= config_.baro_timeout &&
                   above > config_.ground_effect_clearance && !est_.ramp) {
            // Gradual edge: the vehicle's own motion moves sonar and baro alike; what the
            // sonar shows beyond the baro over the window is the surface below. Clear of the
            // ground effect only (it moves the baro by up to 0.5 m near the floor).
            const EdgeSample now{s.t, above, baro_filtered_};
            if (edge_active_ && !edge_window_.empty()) {
                // Inside an edge: absorb each sample's change beyond the baro while it is
                // faster than the vehicle could climb, so no remainder is left at the end.
                const EdgeSample& prev = edge_window_.back();
                const double per = (above - prev.above) - (baro_filtered_ - prev.baro);
                if (std::abs(per) > config_.edge_rate * gap) {
                    est_.floor_offset -= per;
                } else {
                    edge_active_ = false;
                }
                edge_window_.clear();
                edge_window_.push_back(now);
            } else {
                edge_window_.push_back(now);
                while (s.t - edge_window_.front().t > config_.edge_window)
                    edge_window_.pop_front();
                const EdgeSample& first = edge_window_.front();
                const double unexplained = (above - first.above) - (baro_filtered_ - first.baro);
                if (std::abs(unexplained) > config_.edge_threshold) {
                    est_.floor_offset -= unexplained;
                    ++est_.steps;
                    edge_active_ = true;
                    edge_window_.clear();
                    edge_window_.push_back(now);
                }
            }
        } else {
            edge_window_.clear();
            edge_active_ = false;
        }
    } else if (last_sonar_t_ && has_output_ && est_.healthy) {
        // Lock regained after a gap. If the surface below agrees with the old floor offset
        // within a step, it is the same floor (the difference is baro error): keep the offset.
        // Otherwise something else is below now: seat the offset on the current (baro) height.
        const double implied = est_.height - above;
        if (std::abs(implied - est_.floor_offset) > config_.step_threshold) {
            est_.floor_offset = implied;
            ++est_.steps;
        }
    }
    const double dt = std::min(gap, 1.0);
    last_above_ground_ = above;
    last_sonar_t_ = s.t;
    est_.above_ground = above;
    sonar_height_ = above + est_.floor_offset;
    // Track the baro bias while the sonar is trusted and clear of the ground effect.
    if (last_baro_t_ && !est_.ramp && above > config_.ground_effect_clearance &&
        above < config_.sonar_max_height) {
        const double target = sonar_height_ - baro_filtered_;
        if (!bias_initialised_) {
            est_.baro_bias = target;
            bias_initialised_ = true;
        } else {
            est_.baro_bias +=
                (1.0 - std::exp(-dt / config_.bias_time_constant)) * (target - est_.baro_bias);
        }
    }
}

void HeightEstimator::addBaro(const sensors::BaroSample& b) {
    if (!std::isfinite(b.height) || std::abs(b.height) > config_.baro_max_abs) {
        ++est_.baro_rejected;
        return;
    }
    const auto prev = baro_prev_raw_;
    baro_prev_raw_ = std::pair{b.t, b.height};
    if (!prev || std::abs(b.height - prev->second) >
                     config_.baro_jump + config_.baro_max_rate * std::max(b.t - prev->first, 0.0)) {
        ++est_.baro_rejected;
        return;
    }
    baro_ = b.height;
    // Low-pass the baro for the output (white noise ~0.1 m and a 0.1 m ADC step); the trend
    // fit for the ramp detector uses the raw samples.
    if (!last_baro_t_) {
        baro_filtered_ = b.height;
    } else {
        const double dt = std::clamp(b.t - *last_baro_t_, 0.0, 1.0);
        baro_filtered_ +=
            (1.0 - std::exp(-dt / config_.baro_filter_time_constant)) * (b.height - baro_filtered_);
    }
    if (!last_baro_t_ && !bias_initialised_) {
        // The baro's zero is the centre's height at take-off; tracking against the sonar
        // refines it once clear of the ground effect.
        est_.baro_bias = config_.baro_zero_height;
    }
    last_baro_t_ = b.t;
}

double HeightEstimator::sourceValue(HeightSource s) const {
    switch (s) {
        case HeightSource::Sonar:
            return sonar_height_;
        case HeightSource::Baro:
            return baro_filtered_ + est_.baro_bias;
        case HeightSource::None:
            break;
    }
    return est_.height;
}

// Ramp over: re-seat the floor offset so the sonar agrees with the baro again.
void HeightEstimator::endRamp() {
    est_.ramp = false;
    est_.floor_offset = (baro_filtered_ + est_.baro_bias) - last_above_ground_.value_or(0);
    sonar_height_ = last_above_ground_.value_or(0) + est_.floor_offset;
    trend_.clear();
}

void HeightEstimator::updateRamp(double t) {
    if (!last_sonar_t_ || !last_baro_t_ || t - *last_sonar_t_ > config_.sonar_timeout) {
        trend_.clear();
        ramp_since_.reset();
        est_.ramp = false;  // without both sensors there is nothing to contrast
        return;
    }
    // Only clear of the rotors' ground effect: climbing out of it moves the baro by up to
    // half a metre more than the sonar (Figure 6.1), which is not a ramp.
    if (!std::isfinite(est_.above_ground) || est_.above_ground < config_.ground_effect_clearance) {
        trend_.clear();
        ramp_since_.reset();
        if (est_.ramp) endRamp();  // near the ground the sonar is what counts
        return;
    }
    if (trend_.empty() || t - trend_.back().t >= 0.1)
        trend_.push_back({t, last_above_ground_.value_or(0) + est_.floor_offset, baro_});
    while (!trend_.empty() && t - trend_.front().t > config_.ramp_window)
        trend_.pop_front();
    if (trend_.size() < 10 || trend_.back().t - trend_.front().t < 0.6 * config_.ramp_window)
        return;
    // Least-squares slopes of sonar height and baro over the window.
    double st = 0, ss = 0, sb = 0, stt = 0, sts = 0, stb = 0;
    const double n = static_cast<double>(trend_.size());
    const double t0 = trend_.front().t;
    for (const auto& p : trend_) {
        const double x = p.t - t0;
        st += x;
        ss += p.sonar;
        sb += p.baro;
        stt += x * x;
        sts += x * p.sonar;
        stb += x * p.baro;
    }
    const double den = n * stt - st * st;
    if (den <= 0) return;
    const double slope_s = (n * sts - st * ss) / den;
    const double slope_b = (n * stb - st * sb) / den;
    const bool disagree = std::abs(slope_s - slope_b) > config_.ramp_rate_threshold;
    if (disagree) {
        if (!ramp_since_) ramp_since_ = t;
        if (t - *ramp_since_ >= config_.ramp_min_duration) est_.ramp = true;
    } else {
        ramp_since_.reset();
        if (est_.ramp) endRamp();
    }
}

HeightEstimate HeightEstimator::update(double t) {
    const double dt = std::max(0.0, t - last_update_t_);
    last_update_t_ = t;
    updateRamp(t);
    if (!last_sonar_t_ || t - *last_sonar_t_ > config_.sonar_timeout)
        est_.above_ground = std::nan("");  // a stale range is no range
    const bool sonar_ok = last_sonar_t_ && t - *last_sonar_t_ <= config_.sonar_timeout &&
                          std::isfinite(est_.above_ground) &&
                          est_.above_ground < config_.sonar_max_height && !est_.ramp;
    const bool baro_ok = last_baro_t_ && t - *last_baro_t_ <= config_.baro_timeout;
    HeightSource src =
        sonar_ok ? HeightSource::Sonar : (baro_ok ? HeightSource::Baro : HeightSource::None);
    if (src == HeightSource::None) {
        est_.source = src;
        est_.healthy = false;
        active_ = HeightSource::None;
        est_.t = t;
        return est_;  // height stays at its last value
    }
    const double raw = sourceValue(src);
    if (has_output_ && src != active_) {
        // Hand-over (or recovery from no source): keep the output continuous, let the
        // difference decay.
        blend_offset_ = est_.height - raw;
    }
    active_ = src;
    has_output_ = true;
    blend_offset_ *= std::exp(-dt / config_.blend_time_constant);
    est_.source = src;
    est_.height = raw + blend_offset_;
    est_.healthy = true;
    est_.t = t;
    return est_;
}

}  // namespace kestrel::control
