// The seed's ramped interpolation along one axis (thesis §5.3.5, eqs 5.2–5.10), as a list of
// constant-acceleration segments: ramp-up at A_ru = Vmax/T_ru, cruise at Vmax, ramp-down at
// A_rd = Vmax/T_rd; the short move without cruise reaches only the peak speed of eqs 5.9–5.10.
//
// The printed eqs 5.2, 5.5 and the third case of 5.8 carry sign/symbol slips (5.2 gives a
// negative time for U < Vmax; 5.5 and 5.8 use U where the ramp-down starts at Vmax). This file
// implements their evident intent, which the tests check against the seed's own numbers:
//   t_ru = (Vmax − U)/A_ru (5.2)   t_rd = T_rd (5.3)   D_ru = U t_ru + ½A_ru t_ru² (5.4)
//   D_rd = Vmax T_rd − ½A_rd T_rd² (5.5)   t_cruise = (D − D_ru − D_rd)/Vmax (5.7)
//   short move (5.9/5.10, generalised to A_ru ≠ A_rd): V_peak² = (D + U²/2A_ru)/(1/2A_ru + 1/2A_rd)
// Cases the seed did not cover, handled so the setpoint never jumps: U > Vmax (brake to Vmax
// first), U too fast to stop within D (brake to rest past the goal, then a move back), D < 0
// (mirrored). Units: m (or rad), m/s, m/s², s. Pure value type.
#pragma once

#include <vector>

namespace kestrel::control {

struct RampLimits {
    double vmax = 0.5;          // m/s (or rad/s)
    double ramp_up_time = 5;    // s, 0 → Vmax (T_ru)
    double ramp_down_time = 5;  // s, Vmax → 0 (T_rd)
};

struct RampSample {
    double s = 0;  // distance from the start
    double v = 0;  // speed
    double a = 0;  // acceleration (the planner's feed-forward)
};

class RampProfile {
  public:
    struct Segment {
        double duration = 0;
        double accel = 0;
    };

    RampProfile() = default;
    // Distance D from the start, initial speed U along the same axis.
    RampProfile(double distance, double initial_speed, const RampLimits& limits);

    RampSample at(double t) const;  // t since the start; after the end: (D, 0, 0)
    double duration() const { return duration_; }
    double distance() const { return distance_; }
    const std::vector<Segment>& segments() const { return segments_; }

  private:
    void plan(double d, double u, const RampLimits& l, double sign);

    double distance_ = 0;
    double initial_speed_ = 0;
    double duration_ = 0;
    std::vector<Segment> segments_;
};

}  // namespace kestrel::control
