// A simulated flight for SLAM evaluation (kestrel-tool slam-eval --sim, bench-slam): the
// simulator (kestrel_sim) flies a scripted path with the flight stack (kestrel_control), and
// every LiDAR sweep is recorded with what the SLAM engines would be given (the scan, the
// orientation sensor's roll/pitch/heading, the accelerometer's velocity change since the previous
// sweep, the height estimate) and the ground truth at its time.
// The engines then run over the recording afterwards, so every engine sees exactly the same
// input.
//
// POSITION FIXES DURING THE RECORDING ARE A SLAM STAND-IN, NOT SLAM: the flight stack is localised
// by ground truth + Gaussian noise (2 cm, 20 Hz, 50 ms delay), so the path flown does not depend
// on the engine under test. The engines never see the truth; it is used for scoring only.
//
// The path (relative to the scenario's take-off pose): take off to 1.5 m, then repeat until
// `seconds` of flight: out along x and climb, sideways, yaw turns, back, down — a loop that sees
// the walls from several heights and headings (kLoop in the .cpp). Each waypoint is clipped to the
// scenario's bounds (1.5 m margin), then its leg is PLANNED AGAINST THE WORLD'S GEOMETRY
// (planLeg below): from the previous waypoint towards the new one, keeping a sphere of
// `clearance_m` (the vehicle's 0.5 m radius + a margin for tracking error under gusts) free of
// every shape — sliding along a wall where the leg runs into one, round an obstacle in straight
// pieces, stopping where it cannot (the loop then just turns in place and goes on). This
// uses the simulator's ground truth to PLAN THE EVALUATION PATH only — the engines never see it.
// So the same loop flies collision-free in every scenario: unchanged in the open arena (nothing
// clips there, so its published figures stand), shortened to the 2.4 m take-off corridor of
// `hall` and around the cables and machines of `workshop`. PieEye (the flight stack's reactive
// avoidance) stays on, its levels scaled so the outermost equals the planning clearance: with the
// seed's 1.5 m it fires on both walls of the corridor and its push along the corridor drove the
// vehicle into the end wall; scaled, it still catches any tracking error beyond the margin.
//
// Units: SI, rad; world frame of the simulator (kestrel/sensors/samples.h).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "kestrel/slam/slam.h"

namespace kestrel::sim {
class World;
}

namespace kestrel::tool {

struct SimFlightPlan {
    std::string scenario = "arena";  // built-in name or .scn path
    std::uint64_t seed = 1;
    double seconds = 60;                     // s of flight after take-off (the recording's length)
    double heading_drift_deg_per_min = 3.0;  // orientation sensor's heading drift
    bool gusts = true;
    double lidar_rate_hz = 40;
    double clearance_m = 0.9;  // planning clearance around the vehicle's centre (radius 0.5 + 0.4)
};

struct SimFlightScan {
    slam::ScanInput input;  // what an engine gets
    Eigen::Vector3d truth_position{0, 0, 0};
    Eigen::Vector3d truth_velocity{0, 0, 0};  // m/s, world (scoring and the trace only)
    double truth_yaw = 0;
};

struct SimFlight {
    std::vector<SimFlightScan> scans;
    std::vector<Eigen::Vector3d>
        route;                         // the waypoints commanded, in order (world, after clipping)
    std::size_t clipped_legs = 0;      // legs the geometry changed (not the bounds)
    std::size_t refused_commands = 0;  // GOTOs the flight stack refused
    bool collided = false;
    double flight_seconds = 0;
    double min_clearance_m = 0;  // true closest approach of the vehicle's centre to any geometry
                                 // at the scans once airborne (to 1 cm; capped at 5 m); NaN
                                 // when no scan was airborne (recordSimFlight)
};

// Route planning against the world (ground truth, for the evaluation path only). A point is free
// when a sphere of `clearance` around it touches no geometry; legs are sampled every 5 cm.
// clipLeg: the furthest free point on the straight segment from -> to before the first blocked
// sample (`from` when the first step is blocked).
Eigen::Vector3d clipLeg(const sim::World& world, const Eigen::Vector3d& from,
                        const Eigen::Vector3d& to, double clearance);
// slideLeg: walks from -> to, and where a step is blocked keeps its free components (slides
// along the wall, ceiling or floor) instead of stopping; stops where no component is free.
Eigen::Vector3d slideLeg(const sim::World& world, const Eigen::Vector3d& from,
                         const Eigen::Vector3d& to, double clearance);
// planLeg: the waypoints flown for one leg — slideLeg's path cut into straight, free pieces (the
// flight stack flies straight lines; round a cable or a machine the slid end is not in sight of
// `from`): a corner wherever the straight line from the previous corner stops being free; the
// last is slideLeg's end. Empty when the very first step is blocked.
std::vector<Eigen::Vector3d> planLeg(const sim::World& world, const Eigen::Vector3d& from,
                                     const Eigen::Vector3d& to, double clearance);

// Flies the plan. Throws std::runtime_error with the reason (unknown scenario, simulator config).
SimFlight recordSimFlight(const SimFlightPlan& plan);

// One engine's run over a recorded flight.
struct SimRunScore {
    std::size_t scans = 0, accepted = 0, degenerate = 0, inserted = 0;
    double ate_rmse_m = 0;  // RMS of |estimated x-y − true x-y| over every scan
    // |estimated − true heading|, absolute: includes the engine frame's initial yaw offset.
    double final_heading_err_deg = 0;  // at the last scan
    double max_heading_err_deg = 0;
    // The first scan's heading input − true yaw (deg): the offset the engine's frame starts with.
    double frame_yaw_deg = 0;
    // The same errors less frame_yaw_deg: |estimated − frame_yaw − true heading|.
    double final_heading_err_aligned_deg = 0;
    double max_heading_err_aligned_deg = 0;
    std::size_t map_points = 0;
    std::vector<double> scan_ms;    // per scan: process() wall time
    std::vector<double> insert_ms;  // per inserting scan: the insertion's wall time
    // Per scan: the estimated pose (s; m in the simulator's frame, as scored; rad): x, y and yaw
    // the engine's, z, roll and pitch the inputs it was given.
    struct Pose {
        double t, x, y, z, roll, pitch, yaw;
    };
    std::vector<Pose> poses;
};

// Runs `engine` over `flight` from a fresh map. The engine's world frame has its origin at the
// first scan's body position and its yaw at the first heading input (slam.h): estimates are
// moved into the simulator's frame by the first scan's true position before scoring (not
// rotated: the .cpp says why); the heading errors are absolute, and also given less the first
// heading input's error (frame_yaw_deg, *_aligned).
// `trace`, when given, gets one CSV line per scan (header first): t, estimate and truth (x, y in
// the simulator's frame, yaw), accepted, degenerate, correspondences, rms, iterations, retries,
// the covariance's σ (x, y, yaw), the weakest constraint (lambda0) and its direction (u space,
// slam.h), degenerate_directions, inserted, the accelerometer's velocity change since the previous
// scan (x, y; NaN when absent) and the true velocity (x, y; NaN in a log without it).
SimRunScore runSimFlight(const SimFlight& flight, slam::SlamEngine& engine,
                         std::ostream* trace = nullptr);

// Loop closure (kestrel/slam/loop_closure.h) behind a run's poses, scored against the truth: the
// closer takes each scan's front-end pose (`run.poses`) and its returns within ±`slice` m of the
// scan plane once levelled (roll, pitch inputs), as x-y points; every accepted loop is compared
// with the true relative pose of its two keyframes, and a loop more than `false_distance` m or
// `false_angle` rad off is false.
struct SimLoopScore {
    double ate_rmse_m = 0;  // of the corrected poses, scored like SimRunScore's
    std::size_t false_loops = 0;
    double max_loop_error_m = 0;  // of the accepted loops against the truth
    slam::LoopClosureStats stats;
};
SimLoopScore scoreLoopClosure(const SimFlight& flight, const SimRunScore& run,
                              const slam::SlamConfig& config, double slice = 0.3,
                              double false_distance = 0.3, double false_angle = 0.05);

}  // namespace kestrel::tool
