#include "kestrel/control/height_estimator.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace kestrel::control {

std::optional<std::string> validate(const HeightConfig& c) {
    if (!(c.sonar_max_height > 0) || !(c.sonar_max_range >= c.sonar_max_height))
        return "height sonar_max_height must be > 0 and sonar_max_range >= sonar_max_height";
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
    if (c.sonar_freeze_samples < 2) return "height sonar_freeze_samples must be >= 2";
    if (!(c.ref_omega > 0) || !(c.ref_sonar_omega > 0) || !(c.ref_settle >= 0) ||
        !(c.accel_timeout > 0) || !(c.edge_baseline_time_constant > 0) ||
        !(c.relock_drift_rate >= 0) || !(c.ref_coast > 0) || !(c.ground_effect_max >= 0) ||
        !(c.edge_hold >= 0) || !(c.edge_inner_gate > 0 && c.edge_inner_gate <= c.ins_edge_gate))
        return "height ref_omega, ref_sonar_omega, ref_coast, accel_timeout, "
               "edge_baseline_time_constant must be "
               "> 0, ref_settle, relock_drift_rate, ground_effect_max, edge_hold >= 0, "
               "0 < edge_inner_gate <= ins_edge_gate";
    if (!(c.floor_settle >= 0)) return "height floor_settle must be >= 0";
    if (!(c.edge_open_max >= 0)) return "height edge_open_max must be >= 0";
    if (auto e = validate(c.floor_memory)) return "height " + *e;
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

HeightEstimator::HeightEstimator(const HeightConfig& config)
    : config_(config), floor_memory_(config.floor_memory) {}

bool HeightEstimator::refUsable(double t) const {
    return ref_valid_ && t - ref_t_ <= config_.accel_timeout &&
           ref_t_ - ref_since_ >= config_.ref_settle && t - ref_corrected_t_ <= config_.ref_coast;
}

// Pulls the reference towards a measurement of it (e = measured − z_ref over dt s): poles at
// −ref_omega (triple). After more than ref_coast without one (inertial only: the accelerometer
// does not see a touch-down stop it), it is re-seated instead and settles again.
void HeightEstimator::correctRef(double t, double measured, double dt, double w) {
    if (!ref_valid_) return;
    if (t - ref_corrected_t_ > config_.ref_coast) {
        ref_z_ = measured;
        ref_v_ = vz_hint_;
        ref_since_ = t;
    } else {
        const double e = measured - refAt(t);
        ref_z_ += 3.0 * w * e * dt;
        ref_v_ += 3.0 * w * w * e * dt;
        ref_b_ -= w * w * w * e * dt;
    }
    ref_corrected_t_ = t;
}

// The rotors' ground effect bends the baro (Figure 6.1) while they produce thrust near the
// floor: by the sonar when it has lock, else by the reference's own height above the floor
// known last (a blind landing's last metre).
bool HeightEstimator::groundEffectPossible() const {
    if (!thrust_) return false;
    double clearance = std::nan("");
    if (std::isfinite(est_.above_ground))
        clearance = est_.above_ground;
    else if (ref_baseline_)
        clearance = ref_z_ + *ref_baseline_ - est_.floor_offset;
    else
        clearance = est_.height - est_.floor_offset;
    return !(clearance > config_.ground_effect_clearance);
}

void HeightEstimator::addAccel(double t, double az, bool thrust, double vz) {
    if (!std::isfinite(az) || !std::isfinite(t)) return;
    thrust_ = thrust;
    last_accel_t_ = t;
    vz_hint_ = std::isfinite(vz) ? vz : 0.0;
    const double dt = t - ref_t_;
    if (!ref_valid_ || dt > config_.accel_timeout || dt < 0) {
        // (Re)start: one sample's acceleration over a gap means nothing. Position from the
        // low-passed baro (its lag made up with vz), velocity vz; the edge test waits
        // ref_settle for the loop to converge.
        if (!last_baro_t_) return;
        ref_valid_ = true;
        ref_z_ = baro_filtered_ + vz_hint_ * config_.baro_filter_time_constant;
        ref_v_ = vz_hint_;
        ref_t_ = t;
        ref_since_ = t;
        ref_corrected_t_ = t;
        return;
    }
    const double a = az - ref_b_;
    ref_z_ += ref_v_ * dt + 0.5 * a * dt * dt;
    ref_v_ += a * dt;
    ref_t_ = t;
}

void HeightEstimator::addSonar(const sensors::SonarSample& s, double roll, double pitch, double vz,
                               double horizontal_speed,
                               const std::optional<Eigen::Vector2d>& place) {
    if (!std::isfinite(s.range) || s.range <= 0 || s.range > config_.sonar_max_range) {
        // No echo, or a range the sonar cannot measure (garbage: the fault campaign sends
        // 1e9 and ±50 m): no lock.
        est_.above_ground = std::nan("");
        return;
    }
    // Frozen sonar: the same range bit for bit for sonar_freeze_samples samples while the
    // reference moved by more than ins_edge_gate. Without this the edge test would take the
    // stuck range for a floor that moves with the vehicle (the height stays right, carried by
    // the reference, but nothing would say the sonar is dead). Dropped like no echo until the
    // range changes, so the documented hand-over to the baro follows.
    if (freeze_run_ && s.range == freeze_run_->range) {
        ++freeze_run_->count;
    } else {
        freeze_run_ = FreezeRun{s.range, 1, refUsable(s.t) ? refAt(s.t) : std::nan("")};
    }
    if (freeze_run_->count >= config_.sonar_freeze_samples && refUsable(s.t) &&
        std::abs(refAt(s.t) - freeze_run_->ref) > config_.ins_edge_gate) {
        ++est_.sonar_frozen;
        est_.above_ground = std::nan("");
        return;
    }
    const double tilt = std::acos(std::clamp(std::cos(roll) * std::cos(pitch), -1.0, 1.0));
    const double above = s.range * std::cos(std::max(0.0, tilt - config_.sonar_half_cone));
    const double gap = last_sonar_t_ ? s.t - *last_sonar_t_ : 1e9;
    // Near the floor with the rotors on, the baro is bent (ground effect) and the reference is
    // pulled towards the sonar instead (below), so it is no independent witness there: only
    // the plain step filter runs. Elsewhere, the residual against the reference.
    const bool near_ground = thrust_ && !(above > config_.ground_effect_clearance);
    const bool ref_ok = refUsable(s.t) && !est_.ramp && !near_ground;
    const double ref_now = ref_ok ? refAt(s.t) : 0.0;
    // A departure is held back for one sample: `departure` is a sample beyond the gate outside
    // an edge. The next sample confirms it (a floor edge stays) or shows it was one stray echo
    // (multipath off a wall near by: the honest SRF02 gave +0.6 m echoes in a 2 m bay every few
    // seconds, each absorbed as an edge and back, and the edge window they opened absorbed the
    // vehicle's own descent: 0.47 m low after 10 s). The held sample is dropped: nothing of it
    // reaches the height, and the previous sample stays the one compared with.
    if (pending_departure_ && !(s.t - *pending_departure_ <= config_.sonar_timeout))
        pending_departure_.reset();
    const auto departure = [&](bool beyond, bool in_edge) {
        if (!beyond || in_edge) {
            if (!beyond && pending_departure_) ++est_.sonar_outliers;
            pending_departure_.reset();
            return false;
        }
        if (pending_departure_) {  // confirmed: the floor below moved
            pending_departure_.reset();
            return false;
        }
        pending_departure_ = s.t;
        return true;
    };
    // Resting on the floor (rotors off, the accelerometer arriving): nothing below the vehicle
    // can move, so no change is an edge; a departure confirmed by the next sample re-seats the
    // comparison on it, the floor offset untouched (the sample before was the stray one: the
    // honest SRF02's first echo at start-up, 1.17 m off the auditorium's stage for a vehicle
    // standing on the floor, once set the floor 0.87 m high for the whole flight).
    const bool resting = !thrust_ && last_accel_t_ && s.t - *last_accel_t_ <= config_.accel_timeout;
    if (resting && last_above_ground_ && gap <= config_.sonar_timeout) {
        if (departure(std::abs(above - *last_above_ground_) > config_.step_threshold, false))
            return;
        edge_window_.clear();
        edge_active_ = false;
    } else if (last_above_ground_ && gap <= config_.sonar_timeout) {
        const double change = above - *last_above_ground_;
        if (ref_ok && ref_baseline_) {
            const double d = above + est_.floor_offset - ref_now - *ref_baseline_;
            // Inside an edge (edge_hold after an absorption) the inner gate applies, so the
            // cone's last mixed returns leave no remainder for the height. After a rise of the
            // surface, while the cone still crosses its corner, a range shorter than the
            // reference's by more than the inner gate is the corner's slant range shrinking
            // towards the clearance (it can only shrink until the vehicle is over the rise),
            // and the baseline stays as it is (the tail is no baro drift).
            if (std::isfinite(horizontal_speed)) edge_travel_ += std::abs(horizontal_speed) * gap;
            const double footprint =
                2.0 * std::max(edge_start_above_, above) * std::tan(config_.sonar_half_cone);
            const bool crossing = edge_rising_ && std::isfinite(horizontal_speed) &&
                                  edge_travel_ < footprint &&
                                  s.t - edge_start_t_ <= config_.edge_open_max;
            const bool hold = s.t - last_ins_edge_t_ <= config_.edge_hold;
            const bool tail = !hold && crossing && d < -config_.edge_inner_gate;
            const bool in_edge = hold || tail;
            const bool beyond =
                tail || std::abs(d) > (hold ? config_.edge_inner_gate : config_.ins_edge_gate);
            if (departure(beyond, in_edge)) return;
            if (beyond) {
                if (!in_edge) {  // a new edge: the cone starts crossing it here
                    edge_start_t_ = s.t;
                    edge_start_above_ = *last_above_ground_;
                    edge_travel_ = 0;
                    edge_rising_ = d < 0;
                }
                est_.floor_offset -= d;  // the surface below moved by −d; r is back on r0
                if (s.t - last_ins_edge_t_ > 1.0) ++est_.steps;  // one jumpy edge, one step
                last_ins_edge_t_ = s.t;
                edge_window_.clear();
                edge_active_ = false;
            } else if (!hold && !crossing) {
                // Sub-gate: the reference's own slow drift (baro) moves the baseline.
                *ref_baseline_ += (1.0 - std::exp(-gap / config_.edge_baseline_time_constant)) * d;
            }
        } else if (departure(std::abs(change) > config_.step_threshold + std::abs(vz) * gap,
                             false)) {
            return;
        } else if (std::abs(change) > config_.step_threshold + std::abs(vz) * gap) {
            // No reference: a change the vertical speed cannot explain is an edge below.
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
    } else if (!resting && last_sonar_t_ && has_output_ && est_.healthy) {
        // Lock regained after a gap. A floor changed here was crossed over the whole gap.
        const double offset_before = est_.floor_offset;
        if (ref_ok && ref_baseline_) {
            // Against the reference: within what it may have drifted during the gap, the same
            // floor (keep the offset: the height re-anchors on the sonar); beyond, the floor
            // below changed by d and the offset absorbs it (the height stays the reference's).
            const double d = above + est_.floor_offset - ref_now - *ref_baseline_;
            const double tol = std::min(config_.step_threshold,
                                        config_.ins_edge_gate + config_.relock_drift_rate * gap);
            if (std::abs(d) > tol) {
                est_.floor_offset -= d;
                ++est_.steps;
            }
        } else {
            // Against the output height (the baro's). If the surface below agrees with the old
            // floor offset within a step, it is the same floor (the difference is baro error):
            // keep the offset; otherwise seat the offset on the current height. Near the floor
            // with the rotors on the baro reads LOW by up to ground_effect_max (Figure 6.1): a
            // blind landing's baro height re-seated the offset that much too low once, so the
            // tolerance is widened on that side there.
            const double implied = est_.height - above;
            const double low_tol =
                config_.step_threshold + (near_ground ? config_.ground_effect_max : 0.0);
            const double diff = implied - est_.floor_offset;
            if (diff > config_.step_threshold || diff < -low_tol) {
                est_.floor_offset = implied;
                ++est_.steps;
            }
        }
        if (est_.floor_offset != offset_before)
            crossing_since_ = std::min(crossing_since_.value_or(s.t), *last_sonar_t_);
        edge_window_.clear();
        edge_active_ = false;
    }
    // (Re)seat the baseline: at the first sample with the reference, and after a gap (the
    // decision above is made; from here on r − r0 is measured against this lock). Near the
    // floor the sonar carries the reference (r0 kept), so it leaves the ground effect in
    // step with the sonar.
    if (ref_ok && (!ref_baseline_ || !last_above_ground_ || gap > config_.sonar_timeout))
        ref_baseline_ = above + est_.floor_offset - ref_now;
    if (near_ground && ref_valid_) {
        if (!ref_baseline_) ref_baseline_ = above + est_.floor_offset - refAt(s.t);
        if (gap <= config_.sonar_timeout)
            correctRef(s.t, above + est_.floor_offset - *ref_baseline_, std::min(gap, 0.5),
                       config_.ref_sonar_omega);
    } else if (ref_ok && was_near_ground_) {
        // Out of the ground effect: the reference was the sonar's there, so it has no
        // independent say yet about this sample; measure from here.
        ref_baseline_ = above + est_.floor_offset - ref_now;
    }
    was_near_ground_ = near_ground;
    const double dt = std::min(gap, 1.0);
    last_above_ground_ = above;
    last_sonar_t_ = s.t;
    est_.above_ground = above;
    rememberFloor(s.t, place);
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

void HeightEstimator::rememberFloor(double t, const std::optional<Eigen::Vector2d>& place) {
    if (est_.floor_offset != floor_seen_) {
        if (!crossing_since_) crossing_since_ = t;
        floor_seen_ = est_.floor_offset;
        floor_changed_t_ = t;
    }
    if (est_.ramp || t - floor_changed_t_ < config_.floor_settle) return;
    if (!crossing_since_) {
        if (place) floor_memory_.seen(*place);
        return;
    }
    const FloorSettle settled =
        floor_memory_.settle(est_.floor_offset, floor_changed_t_ - *crossing_since_, place);
    crossing_since_.reset();
    if (settled.known) ++est_.floor_matches;
    if (settled.level != est_.floor_offset) {
        const double delta = settled.level - est_.floor_offset;
        est_.floor_offset = floor_seen_ = settled.level;
        if (ref_baseline_) *ref_baseline_ += delta;  // r − r0 unchanged: no edge
        for (Trend& p : trend_)                      // the sonar's trend moves with it: no ramp
            p.sonar += delta;
        if (active_ == HeightSource::Sonar) blend_offset_ -= delta;  // no jump in the output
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
    if (last_baro_t_ && groundEffectPossible()) baro_pull_suspended_ = true;
    if (last_baro_t_ && !groundEffectPossible()) {
        if (baro_pull_suspended_ && ref_valid_) {
            // Back from the ground effect: the sonar carried the reference there, so its offset
            // from the baro is stale by the baro's drift meanwhile. Re-anchored on the baro at
            // once, r − r0 unchanged (a pull would move it during the crossing that follows).
            const double delta =
                baro_filtered_ + vz_hint_ * config_.baro_filter_time_constant - refAt(b.t);
            ref_z_ += delta;
            if (ref_baseline_) *ref_baseline_ -= delta;
        }
        baro_pull_suspended_ = false;
        correctRef(b.t, b.height, std::clamp(b.t - *last_baro_t_, 0.0, 0.5), config_.ref_omega);
    } else if (!std::isfinite(est_.above_ground)) {
        // Near the floor with the rotors on and no sonar (a blind landing's last part): the
        // touch-down may come any moment, and its stop need not show in the accelerometer (it
        // does not in the simulator), so the inertial coast is over at once: the next pull
        // re-seats the reference and it settles again.
        ref_corrected_t_ = -1e9;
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
    est_.reference = refUsable(t) && ref_baseline_ ? refAt(t) + *ref_baseline_ : std::nan("");
    return est_;
}

}  // namespace kestrel::control
