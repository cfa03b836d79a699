// Height of the vehicle (thesis §6.1.1, Figures 6.1–6.3): downward sonar near the ground,
// barometer above the sonar's range or when it drops out, blended without jumps, and a flag for
// ramped floors (the seed's open problem).
//
// Outputs (HeightEstimate):
//   height        m, vehicle centre above the TAKE-OFF floor (= world z): what the height loop
//                 holds
//   above_ground  m, centre above whatever is below (tilt-corrected sonar; NaN without lock)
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
//     With the vertical acceleration (addAccel) the step test is sharper, against a
//     BARO-INERTIAL REFERENCE that never sees the sonar: z_ref, v_ref, b_ref of a third-order
//     complementary filter driven by the world-frame vertical acceleration and pulled towards
//     the raw barometer with bandwidth ref_omega (poles at −ref_omega, triple), the baro pull
//     suspended while the rotors' ground effect may bend the baro (thrust on and less than
//     ground_effect_clearance above the ground) and re-anchored on the baro when it resumes (the
//     sonar pulled it meanwhile, so its offset from the baro is stale). The residual
//     r = sonar height − z_ref is constant while only the vehicle moves (both see the motion)
//     and steps when the surface below does; its baseline r0 follows r slowly
//     (edge_baseline_time_constant: the baro's drift). A sample with |r − r0| > ins_edge_gate is an
//     edge: the floor offset absorbs r − r0 whole, so an edge the cone sweeps over jumpily (mixed
//     returns: 3.0, 2.55, 2.23, 1.96, 2.28, 1.64 m… over a 2 m ledge) is followed sample by sample
//     against the vehicle's own motion. WHY NOT THE ESTIMATOR'S INS: it is fused with this very
//     height, so an edge test against it has no restoring force — once the INS was off (a baro bent
//     by the ground effect during a blind landing), every sonar sample of the vehicle's own climb
//     read as an edge and was absorbed, the INS stayed on the height it was fed, and the vehicle
//     climbed 1.1 m while the estimate stayed on the target. The reference is independent of the
//     sonar by construction, so real motion is never absorbed. A departure beyond the gate (either
//     test, outside an edge) is held back one sample: the next sample beyond the gate too confirms
//     an edge (absorbed then, 0.1 s late); one back within it shows a stray echo (multipath off a
//     wall), dropped and counted (sonar_outliers), so it neither moves the floor offset nor opens
//     an edge window. Resting (rotors off, accelerations arriving): nothing below can move, so no
//     change is an edge; a departure confirmed by the next sample only re-seats the comparison.
//     When the lock comes back after a gap: with the reference, r − r0 within
//     ins_edge_gate + relock_drift_rate·gap (at most step_threshold) is the reference's drift
//     during the gap (same floor: the offset is kept, the height re-anchors on the sonar);
//     beyond it the floor below changed by r − r0 (the offset absorbs it, so the height is
//     the reference's, i.e. baro + inertial). Without the reference: the old offset is kept if
//     the baro-based height agrees with it within a step, else re-seated from the baro.
//     Inside an edge (edge_hold after an absorption) the gate is edge_inner_gate, so the
//     cone's last mixed returns leave no remainder. After a RISE of the surface, with the
//     horizontal speed known, the edge's tail stays open until the vehicle has moved across
//     the cone's footprint since the edge began (its diameter, 2 × clearance ×
//     tan(sonar_half_cone), the larger clearance of before and now, so that a path crossing
//     the edge obliquely still brings the corner from the cone's rim to below the vehicle; at
//     most edge_open_max): a range shorter than the reference's by more than edge_inner_gate
//     is absorbed and the baseline is held. A ledge's corner is heard at a slant range that
//     shrinks slowly to the clearance as the vehicle moves over it (13 cm over 0.5 m at 1 m
//     with the SRF02's cone), too slowly for edge_hold alone, and the baseline took that tail
//     for baro drift (a ledge 13–20 cm low on the honest arena flights); it can only shrink
//     until the vehicle is over the rise, so only shorter ranges count. Near the floor with the
//     rotors on (sonar below ground_effect_clearance) the baro is bent, so the SONAR pulls the
//     reference (ref_sonar_omega) and only the step filter runs there (the reference is no
//     independent witness); a relock there keeps the old offset unless the baro-based height
//     disagrees by more than a step, widened by ground_effect_max on the low side (the ground
//     effect only reads low). Landing blind (no sonar, near the floor), the reference is not
//     trusted at all: the touch-down stop need not show in the accelerometer (it does not in the
//     simulator); the next pull re-seats it (baro/sonar height, the estimator's vz).
//     The reference counts only while accelerations arrive (accel_timeout), within ref_coast
//     of its last pull and ref_settle after a (re)start; otherwise only the step filters run.
//  2. Baro (25 Hz): low-passed (baro_filter_time_constant), height above take-off plus a bias,
//     tracked (first-order, bias_time_constant) against the sonar while the sonar is trusted and
//     the vehicle is clear of the rotors' ground effect (Figure 6.1: the baro reads low below ~20
//     cm), so the baro stays aligned for when it is needed.
//  3. Source: sonar while it has lock, reads below sonar_max_height and is fresh; otherwise the
//     biased baro. On every switch the output keeps its value: the difference becomes a blend
//     offset that decays with blend_time_constant (no jump, no lasting error).
//  4. Ramp: linear trends of sonar_height and baro over ramp_window; when they disagree by more
//     than ramp_rate_threshold for ramp_min_duration, the floor is a ramp: `ramp` is flagged and
//     the baro takes over (the sonar follows the ramp); when the trends agree again the floor
//     offset is re-seated from the baro, without a jump.
//  5. Floor memory (floor_memory.h): once the floor offset has not changed for floor_settle,
//     the segment is settled and the memory told the offset reached and how long the crossing
//     from the level before took; it answers with the level to use: a known level within its
//     tolerance (a closure, which also re-estimates every level from all the steps measured),
//     or the offset itself for a new level. The take-off floor is level 0 by definition, so
//     coming back over it puts the floor offset back at 0. The baseline r0 moves with a
//     correction (the reference test does not take it for an edge); the output blends over.
//     A floor changed at a regained lock was crossed over the whole gap (the reference drifted
//     for all of it), so the crossing counts from the lock's loss; with the place (addSonar),
//     a floor settled where a known level was seen is matched with a wider gate (the baro's
//     drift over a long gap, floor_memory.h), and the level under the vehicle is seen at each
//     place while it stays settled.
// Time: the samples' t (s, injected clock). Pure, not thread-safe.
#pragma once

#include <cmath>
#include <deque>
#include <optional>
#include <string>
#include <utility>

#include "kestrel/control/floor_memory.h"
#include "kestrel/sensors/samples.h"

namespace kestrel::control {

struct HeightConfig {
    double sonar_max_height = 5.0;  // m, above this the baro takes over (seed: 5–6 m)
    int sonar_freeze_samples = 10;  // bit-identical ranges in a row + the reference moving: frozen
    double sonar_max_range = 7.0;   // m, a longer range is garbage (SRF02: ~6 m), dropped
    double sonar_timeout = 0.35;    // s without a valid sonar sample → baro
    double baro_timeout = 0.5;      // s without a baro sample → baro unhealthy
    double step_threshold = 0.30;   // m, a jump larger than this is an object edge
    double edge_window = 0.6;       // s, window of the gradual-edge check against the baro
    double edge_threshold = 0.3;    // m, sonar change the baro does not show over that window
    double edge_rate = 0.5;  // m/s, inside an edge: a faster change beyond the baro is the edge
    double ins_edge_gate = 0.10;  // m, sonar height vs the baro-inertial reference beyond this →
                                  // edge (≈4σ of the sonar's 1 cm noise + 1 cm resolution)
    // Baro-inertial reference (step 1): its bandwidth, how long it needs after a (re)start,
    // the longest acceleration gap it coasts, the residual baseline's time constant, and how
    // fast the reference may drift from the sonar while the sonar is out (the relock test).
    // rad/s. The bandwidth a Kalman filter gives a double integrator driven by white
    // acceleration noise q and measured with white noise r is (q / r)^(1/4): with the baro's
    // 0.085 m at 25 Hz, 0.54 for the MTi's own noise (0.05 m/s² at 100 Hz), 1.4 with motor
    // vibration. 0.2 trusted a vibrating accelerometer for seconds (0.10 m RMS of drift over
    // any 5 s on the honest arena flights; 0.066 m at 0.5).
    double ref_omega = 0.5;
    double ref_sonar_omega = 1.0;  // rad/s, near the floor the sonar pulls it instead
    double ref_settle = 2.0;       // s
    double ref_coast = 1.0;  // s without a baro/sonar pull (inertial only) → not used, re-seated
    double accel_timeout = 0.25;               // s
    double edge_baseline_time_constant = 1.0;  // s
    double relock_drift_rate = 0.03;           // m/s (baro drift + inertial error in a gap)
    double edge_hold = 0.5;                    // s after an absorption: still inside the edge
    double edge_inner_gate = 0.03;             // m, the gate inside an edge (≈1.5σ of r − r0)
    // s: an edge stays open (inner gate) while the vehicle crosses the cone's footprint, but
    // never longer than this after its start (a vehicle stopped on an edge must not carry the
    // height on the reference for ever).
    double edge_open_max = 6.0;
    // rad, half the sonar's beam angle: Devantech's SRF02 beam pattern is about 55° wide (the
    // seed's "approximately 20°" is its main lobe only). The first echo comes from anywhere
    // in it: a ledge's corner is heard at a slant range up to 1/cos of this before the
    // vehicle is over it.
    double sonar_half_cone = 0.48;
    double bias_time_constant = 3.0;         // s, baro bias tracking
    double baro_filter_time_constant = 0.3;  // s, low-pass of the baro samples
    double baro_zero_height = 0.30;        // m, world z where the baro reads 0 (centre at take-off)
    double ground_effect_clearance = 0.6;  // m above ground below which the bias is not tracked
    double ground_effect_max = 0.5;        // m, the most the baro reads low in the ground effect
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
    // Step 5: how long the floor offset must stay unchanged before it counts as settled (the
    // cone's last mixed returns of an edge are over), and the memory itself.
    double floor_settle = 1.0;  // s
    FloorMemoryConfig floor_memory;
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
    bool healthy = false;    // a source is fresh
    bool ramp = false;       // sonar and baro trends disagree: a ramped floor
    int steps = 0;           // object edges absorbed so far
    int baro_rejected = 0;   // implausible barometer readings dropped so far
    int sonar_frozen = 0;    // sonar samples dropped as frozen so far
    int sonar_outliers = 0;  // single stray echoes dropped so far (step 1: one-sample departure)
    int floor_matches = 0;   // settled floors found to be a known level (floor memory closures)
    // m above the take-off floor: the baro-inertial reference where the sonar's floor would put
    // it (z_ref + r0); NaN while the reference is not usable or has no sonar baseline yet.
    double reference = std::nan("");
};

class HeightEstimator {
  public:
    explicit HeightEstimator(const HeightConfig& config = {});

    // roll/pitch (rad) for the tilt correction; vz (m/s) from the estimator, used by the plain
    // step filter (no reference) to tell a climb from an edge; horizontal_speed (m/s, the
    // estimator's; NaN: unknown) tells how far the cone has moved across an edge (step 1);
    // place (m, world x-y, the estimator's while it is localised; none: unknown) is where the
    // floor below is seen (step 5).
    void addSonar(const sensors::SonarSample& s, double roll, double pitch, double vz = 0,
                  double horizontal_speed = std::nan(""),
                  const std::optional<Eigen::Vector2d>& place = std::nullopt);
    void addBaro(const sensors::BaroSample& b);
    // Vertical acceleration at t (s): az in m/s², world frame, up positive, gravity removed
    // (specific force rotated to the world minus g; the estimator's bias is NOT subtracted:
    // the reference learns its own, against the baro). thrust: the rotors are producing thrust
    // (armed), so the ground effect may bend the baro near the floor. vz (m/s): the
    // estimator's vertical velocity, used only to re-seat the reference after a gap or a coast
    // (never as a reference). Only plausible samples.
    void addAccel(double t, double az, bool thrust, double vz = 0);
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
    bool refUsable(double t) const;
    void correctRef(double t, double measured, double dt, double omega);
    double refAt(double t) const { return ref_z_ + ref_v_ * (t - ref_t_); }
    bool groundEffectPossible() const;
    void updateRamp(double t);
    void endRamp();
    // Step 5 at t, the vehicle at `place` (none: unknown).
    void rememberFloor(double t, const std::optional<Eigen::Vector2d>& place);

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
    double last_ins_edge_t_ = -1e9;  // s, last reference-gated absorption (one edge = one step)
    // The edge being crossed: when it started, the clearance before it (m) and the horizontal
    // distance travelled since (m).
    double edge_start_t_ = -1e9;
    double edge_start_above_ = 0;
    double edge_travel_ = 0;
    bool edge_rising_ = false;  // the surface below rose at its start (the range shortened)
    std::optional<double> pending_departure_;  // s, a departure held back for one sample
    std::optional<double> ramp_since_;
    // Baro-inertial reference (baro frame: m above the take-off centre, as the baro reads).
    bool ref_valid_ = false;
    double ref_z_ = 0, ref_v_ = 0, ref_b_ = 0;  // m, m/s, m/s² (accelerometer bias)
    double ref_t_ = 0, ref_since_ = 0;          // s, last acceleration, (re)start
    double ref_corrected_t_ = 0;                // s, last baro/sonar pull
    bool thrust_ = false;
    bool baro_pull_suspended_ = false;    // the ground effect stopped the baro's pull
    std::optional<double> last_accel_t_;  // s, the last acceleration (with its thrust flag)
    double vz_hint_ = 0;                  // m/s, the estimator's, for re-seating
    bool was_near_ground_ = false;
    struct FreezeRun {
        double range;
        int count;
        double ref;  // m, the reference at the run's first sample (NaN: none)
    };
    std::optional<FreezeRun> freeze_run_;
    std::optional<double> ref_baseline_;  // m, r0: sonar height − z_ref while only we move
    // Step 5.
    FloorMemory floor_memory_;
    double floor_seen_ = 0;                 // m, the floor offset at the last sonar sample
    double floor_changed_t_ = -1e9;         // s, when it last changed
    std::optional<double> crossing_since_;  // s, its first change since the last settle
};

}  // namespace kestrel::control
