// PieEye reactive collision avoidance (thesis §5.3.2, Figure 5.9; Warwick Mobile Robotics 2008).
//
// The horizontal plane around the vehicle is cut into `slices` equal slices (31), slice i centred
// on bearing i·2π/slices (body frame, 0 = forward, anticlockwise). Each slice's distance is the
// mean (the seed) or the minimum (option) of the scan's ranges in it; its severity is the number
// of the `levels` distances (first 1.5 m from the centre, then closer) it is inside: 0..5.
// On a breach (max severity ≥ 1) it finds the largest open area — the widest run of consecutive
// clear slices, ties broken by their mean distance — and pushes towards its centre, with the
// component towards the worst breached slice removed, by a tilt of push_tilt[level − 1]: harder
// as levels escalate. The push is a body-frame tilt request for the ANGULAR stage, so it works
// without localisation. When every slice is clear again for clear_time, a Clear event tells the
// caller to set the position setpoint to the current position (the seed's rule: do not return to
// where the collision nearly happened).
// The vertical guard (VerticalGuard below) blocks climbs/descents into obstacles above/below.
// Units: m, rad, s. Pure, not thread-safe.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "kestrel/sensors/samples.h"

namespace kestrel::control {

struct PieEyeConfig {
    int slices = 31;
    std::vector<double> levels{1.5, 1.25, 1.0, 0.8, 0.65};        // m from the centre, descending
    std::vector<double> push_tilt{0.04, 0.07, 0.10, 0.14, 0.18};  // rad per level
    bool use_minimum = false;  // false: the seed's slice mean; true: the nearest return
    double min_range = 0.1;    // m, returns closer than this are the vehicle itself
    double clear_time = 0.3;   // s every slice must stay clear before Clear
};

std::optional<std::string> validate(const PieEyeConfig& c);

enum class PieEyeEvent { None, Breach, Escalated, Eased, Clear };
const char* pieEyeEventName(PieEyeEvent e);

struct PieEyeResult {
    double t = 0;
    int level = 0;               // 0 = clear, 1..levels
    int worst_slice = -1;        // slice with the highest severity (nearest on ties)
    double worst_distance = 0;   // m
    double push_bearing = 0;     // rad, body frame, where the push goes
    double roll = 0, pitch = 0;  // rad, the avoidance tilt as vehicle commands (body)
    bool active = false;         // the push is on
    PieEyeEvent event = PieEyeEvent::None;
    std::vector<double> distance;       // m per slice (+inf: no return)
    std::vector<int> severity;          // per slice
    std::vector<std::string> warnings;  // operator messages produced by this scan
};

class PieEye {
  public:
    explicit PieEye(const PieEyeConfig& config = {});

    // One LiDAR sweep (body-frame bearings and ranges). Returns the state after it.
    PieEyeResult update(const sensors::LidarScan& scan);
    // Same, from precomputed per-slice distances (tests, or other range sensors).
    PieEyeResult updateSlices(double t, const std::vector<double>& distance);
    const PieEyeResult& last() const { return last_; }
    int sliceOf(double bearing) const;
    double bearingOf(int slice) const;

  private:
    PieEyeConfig config_;
    PieEyeResult last_;
    std::optional<double> clear_since_;
};

// Vertical guard (seed's Figure 7.22: descending onto or climbing into structure). Points are
// world-frame obstacle points near the vehicle (from the map or the tilted scan), supplied by the
// caller. A point within `radius` horizontally of the vehicle and above (below) it blocks climbs
// (descents) when its clearance is under `margin`.
struct VerticalGuardConfig {
    double radius = 0.7;       // m, vehicle radius 0.5 + 0.2
    double margin = 0.5;       // m of clearance required above the rotors / below the feet
    double half_height = 0.3;  // m, vehicle centre to its top/feet
};

struct VerticalGuardResult {
    bool climb_blocked = false, descent_blocked = false;
    double clearance_above = 1e9, clearance_below = 1e9;  // m
};

VerticalGuardResult verticalGuard(const VerticalGuardConfig& c, const Eigen::Vector3d& position,
                                  const std::vector<Eigen::Vector3d>& points);

}  // namespace kestrel::control
