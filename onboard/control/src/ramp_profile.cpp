#include "kestrel/control/ramp_profile.h"

#include <cmath>

namespace kestrel::control {

RampProfile::RampProfile(double distance, double initial_speed, const RampLimits& limits)
    : distance_(distance), initial_speed_(initial_speed) {
    plan(distance, initial_speed, limits, 1.0);
    for (const auto& s : segments_)
        duration_ += s.duration;
}

// Plans distance d from speed u in the positive direction; `sign` mirrors the accelerations
// back into the caller's axis.
void RampProfile::plan(double d, double u, const RampLimits& l, double sign) {
    if (d < 0) {
        plan(-d, -u, l, -sign);
        return;
    }
    const double a_ru = l.vmax / l.ramp_up_time;
    const double a_rd = l.vmax / l.ramp_down_time;
    const double stop = u > 0 ? u * u / (2 * a_rd) : 0.0;  // braking distance from u
    if (u > 0 && stop > d) {
        // Too fast to stop within d: brake to rest past the goal, then come back.
        segments_.push_back({u / a_rd, -a_rd * sign});
        const double back = d - stop;  // < 0
        if (std::abs(back) > 1e-12) plan(back, 0.0, l, sign);
        return;
    }
    if (u > l.vmax) {
        // Faster than Vmax: brake to Vmax first (the seed never commanded faster).
        const double t = (u - l.vmax) / a_rd;
        segments_.push_back({t, -a_rd * sign});
        d -= (u * u - l.vmax * l.vmax) / (2 * a_rd);
        u = l.vmax;
    }
    const double d_ru = (l.vmax * l.vmax - u * u) / (2 * a_ru);  // eq 5.4 with 5.2
    const double d_rd =
        l.vmax * l.ramp_down_time - 0.5 * a_rd * l.ramp_down_time * l.ramp_down_time;  // eq 5.5
    if (d >= d_ru + d_rd) {
        const double t_ru = (l.vmax - u) / a_ru;             // eq 5.2
        const double t_cruise = (d - d_ru - d_rd) / l.vmax;  // eq 5.7
        if (t_ru > 0) segments_.push_back({t_ru, a_ru * sign});
        if (t_cruise > 0) segments_.push_back({t_cruise, 0.0});
        segments_.push_back({l.ramp_down_time, -a_rd * sign});  // eq 5.3
        return;
    }
    // Short move, no cruise (eqs 5.9, 5.10).
    const double v_peak =
        std::sqrt((d + u * u / (2 * a_ru)) / (1.0 / (2 * a_ru) + 1.0 / (2 * a_rd)));
    const double t_ru = (v_peak - u) / a_ru;
    const double t_rd = v_peak / a_rd;
    if (t_ru > 0) segments_.push_back({t_ru, a_ru * sign});
    if (t_rd > 0) segments_.push_back({t_rd, -a_rd * sign});
}

RampSample RampProfile::at(double t) const {
    if (t >= duration_) return {distance_, 0.0, 0.0};
    double s = 0, v = initial_speed_;
    if (t <= 0) return {0.0, v, segments_.empty() ? 0.0 : segments_.front().accel};
    for (const auto& seg : segments_) {
        if (t <= seg.duration)
            return {s + v * t + 0.5 * seg.accel * t * t, v + seg.accel * t, seg.accel};
        s += v * seg.duration + 0.5 * seg.accel * seg.duration * seg.duration;
        v += seg.accel * seg.duration;
        t -= seg.duration;
    }
    return {distance_, 0.0, 0.0};
}

}  // namespace kestrel::control
