// Height of the vehicle (thesis §6.1.1, Figures 6.1–6.3): downward sonar near the ground,
// barometer above the sonar's range or when it drops out, blended without jumps, and a flag for
// ramped floors (the seed's open problem).
//
// Outputs (HeightEstimate):
//   height        m, vehicle centre above the TAKE-OFF floor (= world z): what the height loop
//   holds above_ground  m, centre above whatever is below (raw tilt-corrected sonar; NaN without
//   lock)
// Algorithm, per sample:
//  1. Sonar (10 Hz): the first echo comes from the nearest point in the cone, which over a level
//     floor is straight below while the tilt is within the half-cone angle: range ×
//     cos(max(0, tilt − sonar_half_cone)) = centre above the surface below (a plain cos(tilt)
//     would read 1.5–6 cm low at 3 m in the 0.1–0.2 rad tilts of a gust). A jump
//     of more than step_threshold between consecutive valid samples (beyond what the vertical
//     speed explains) is an object edge, not a climb: the floor offset absorbs it (Figure 6.3),
//     so overflying a box does not move the vehicle. sonar_height = above_ground + floor_offset.
//     An edge the sonar's cone sweeps over gradually (a ledge crossed at speed: several samples
//     each below the step threshold) is caught against the barometer: when, over the last
//     edge_window, the sonar's range changed by more than edge_threshold beyond what the
//     (low-passed) baro shows, the surface below moved and the floor offset absorbs that
//     change; until the change slows below edge_rate, each further sample's change beyond the
//     baro is absorbed too, so no remainder is left. The estimator's vz cannot tell the two
//     apart there — it follows the sonar.
//     With the INS (ins_z: the estimator's predicted centre height at the sample's time, passed
//     while airborne) the step test is sharper: while the sonar is the source, a sample whose
//     sonar height disagrees with the INS prediction by more than ins_edge_gate is an edge and
//     the floor offset absorbs the whole disagreement — so an edge the cone sweeps over jumpily
//     (mixed returns: 3.0, 2.55, 2.23, 1.96, 2.28, 1.64 m… over a 2 m ledge) is followed sample by
//     sample against the vehicle's own motion, not against the previous sample or the noisy baro.
//     The INS is independent of the sonar only over a sample interval (the estimator fuses the
//     height), which is all this needs; sub-gate changes still go through the baro window below.
//     When the lock comes back after a gap, the old offset is kept if the baro-based height
//     agrees with it within a step (same floor), else re-seated from the baro (something else
//     is below now).
//  2. Baro (25 Hz): low-passed (baro_filter_time_constant), height above take-off plus a bias,
//  tracked (first-order, bias_time_constant)
//     against the sonar while the sonar is trusted and the vehicle is clear of the rotors'
//     ground effect (Figure 6.1: the baro reads low below ~20 cm), so the baro stays aligned for
//     when it is needed.
//  3. Source: sonar while it has lock, reads below sonar_max_height and is fresh; otherwise the
//     biased baro. On every switch the output keeps its value: the difference becomes a blend
//     offset that decays with blend_time_constant (no jump, no lasting error).
//  4. Ramp: linear trends of sonar_height and baro over ramp_window; when they disagree by more
//     than ramp_rate_threshold for ramp_min_duration, the floor is a ramp: `ramp` is flagged and
//     the baro takes over (the sonar follows the ramp); when the trends agree again the floor
//     offset is re-seated from the baro, without a jump.
// Time: the samples' t (s, injected clock). Pure, not thread-safe.
#pragma once

#include <cmath>
#include <deque>
#include <optional>
#include <string>
#include <utility>

#include "kestrel/sensors/samples.h"

namespace kestrel::control {

struct HeightConfig {
    double sonar_max_height = 5.0;  // m, above this the baro takes over (seed: 5–6 m)
    double sonar_timeout = 0.35;    // s without a valid sonar sample → baro
    double baro_timeout = 0.5;      // s without a baro sample → baro unhealthy
    double step_threshold = 0.30;   // m, a jump larger than this is an object edge
    double edge_window = 0.6;       // s, window of the gradual-edge check against the baro
    double edge_threshold = 0.3;    // m, sonar change the baro does not show over that window
    double edge_rate = 0.5;  // m/s, inside an edge: a faster change beyond the baro is the edge
    double ins_edge_gate = 0.06;  // m, sonar height vs the INS prediction beyond this → an edge
                                  // (≈4σ of the sonar's 1 cm noise + 1 cm resolution)
    double sonar_half_cone = 0.175;          // rad, half the sonar's beam angle (20° cone)
    double bias_time_constant = 3.0;         // s, baro bias tracking
    double baro_filter_time_constant = 0.3;  // s, low-pass of the baro samples
    double baro_zero_height = 0.30;        // m, world z where the baro reads 0 (centre at take-off)
    double ground_effect_clearance = 0.6;  // m above ground below which the bias is not tracked
    double blend_time_constant = 1.5;      // s, decay of the hand-over offset
    double ramp_window = 3.0;              // s, trend window
    double ramp_rate_threshold = 0.08;  // m/s, trend disagreement that means a ramp (≈5σ of the
                                        // baro slope over the window)
    double ramp_min_duration = 1.0;     // s the disagreement must last
    // Barometer plausibility: a reading beyond ±baro_max_abs, or one that disagrees with the
    // previous raw reading by more than baro_jump + baro_max_rate·dt, is dropped (a garbage
    // baro once flew the vehicle into an obstacle). Two consecutive agreeing readings are
    // needed, so random garbage never passes and a real step is taken on its second sample.
    double baro_max_abs = 2000.0;  // m
    double baro_jump = 1.0;        // m
    double baro_max_rate = 5.0;    // m/s
};

std::optional<std::string> validate(const HeightConfig& c);

enum class HeightSource { None, Sonar, Baro };
const char* heightSourceName(HeightSource s);

struct HeightEstimate {
    double t = 0;
    double height = 0;                   // m, above the take-off floor
    double above_ground = std::nan("");  // m, NaN without sonar lock
    double floor_offset = 0;             // m, floor below relative to the take-off floor
    double baro_bias = 0;                // m
    HeightSource source = HeightSource::None;
    bool healthy = false;   // a source is fresh
    bool ramp = false;      // sonar and baro trends disagree: a ramped floor
    int steps = 0;          // object edges absorbed so far
    int baro_rejected = 0;  // implausible barometer readings dropped so far
};

class HeightEstimator {
  public:
    explicit HeightEstimator(const HeightConfig& config = {});

    // roll/pitch (rad) for the tilt correction; vz (m/s) from the estimator, used to tell a climb
    // from an edge; ins_z (m, world): the estimator's predicted centre height at s.t, or nullopt
    // when the estimator has not converged on the height yet (on the ground before take-off).
    void addSonar(const sensors::SonarSample& s, double roll, double pitch, double vz = 0,
                  std::optional<double> ins_z = std::nullopt);
    void addBaro(const sensors::BaroSample& b);
    // Re-evaluates timeouts and the blend at t and returns the estimate.
    HeightEstimate update(double t);
    const HeightEstimate& last() const { return est_; }

  private:
    struct Trend {
        double t, sonar, baro;
    };
    struct EdgeSample {
        double t, above, baro;  // s, m above ground (sonar), m (filtered baro)
    };
    double sourceValue(HeightSource s) const;
    void updateRamp(double t);
    void endRamp();

    HeightConfig config_;
    HeightEstimate est_;
    std::optional<double> last_sonar_t_, last_baro_t_;
    std::optional<double> last_above_ground_;
    double sonar_height_ = 0;
    double baro_ = 0;                                         // m, last raw sample
    std::optional<std::pair<double, double>> baro_prev_raw_;  // (s, m): the plausibility check
    double baro_filtered_ = 0;                                // m, low-passed
    bool bias_initialised_ = false;
    double blend_offset_ = 0;
    bool has_output_ = false;
    HeightSource active_ = HeightSource::None;  // source of the last output
    double last_update_t_ = 0;
    std::deque<Trend> trend_;
    std::deque<EdgeSample> edge_window_;
    bool edge_active_ = false;       // a gradual edge is being absorbed
    double last_ins_edge_t_ = -1e9;  // s, last INS-gated absorption (one edge = one step count)
    std::optional<double> ramp_since_;
};

}  // namespace kestrel::control
