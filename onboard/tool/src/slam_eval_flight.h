// A simulated flight for SLAM evaluation (kestrel-tool slam-eval --sim, bench-slam): the
// simulator (kestrel_sim) flies a scripted path with the flight stack (kestrel_control), and
// every LiDAR sweep is recorded with what the SLAM engines would be given (the scan, the
// orientation sensor's roll/pitch/heading, the height estimate) and the ground truth at its time.
// The engines then run over the recording afterwards, so every engine sees exactly the same
// input.
//
// POSITION FIXES DURING THE RECORDING ARE A SLAM STAND-IN, NOT SLAM: the flight stack is localised
// by ground truth + Gaussian noise (2 cm, 20 Hz, 50 ms delay), so the path flown does not depend
// on the engine under test. The engines never see the truth; it is used for scoring only.
//
// The path (relative to the scenario's take-off pose, clipped to its bounds): take off to 1.5 m,
// then repeat until `seconds` of flight: out along x and climb, sideways, yaw turns, back,
// down — a loop that sees the walls from several heights and headings.
//
// Units: SI, rad; world frame of the simulator (kestrel/sensors/samples.h).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "kestrel/slam/slam.h"

namespace kestrel::tool {

struct SimFlightPlan {
    std::string scenario = "arena";  // built-in name or .scn path
    std::uint64_t seed = 1;
    double seconds = 60;                     // s of flight after take-off (the recording's length)
    double heading_drift_deg_per_min = 3.0;  // orientation sensor's heading drift
    bool gusts = true;
    double lidar_rate_hz = 40;
};

struct SimFlightScan {
    slam::ScanInput input;  // what an engine gets
    Eigen::Vector3d truth_position{0, 0, 0};
    double truth_yaw = 0;
};

struct SimFlight {
    std::vector<SimFlightScan> scans;
    bool collided = false;
    double flight_seconds = 0;
};

// Flies the plan. Throws std::runtime_error with the reason (unknown scenario, simulator config).
SimFlight recordSimFlight(const SimFlightPlan& plan);

// One engine's run over a recorded flight.
struct SimRunScore {
    std::size_t scans = 0, accepted = 0, degenerate = 0, inserted = 0;
    double ate_rmse_m = 0;             // RMS of |estimated x-y − true x-y| over every scan
    double final_heading_err_deg = 0;  // |estimated − true heading| at the last scan
    double max_heading_err_deg = 0;
    std::size_t map_points = 0;
    std::vector<double> scan_ms;    // per scan: process() wall time
    std::vector<double> insert_ms;  // per inserting scan: the insertion's wall time
};

// Runs `engine` over `flight` from a fresh map. The engine's world frame has its origin at the
// first scan's body position and its yaw at the first heading input (slam.h): estimates are
// moved into the simulator's frame by the first scan's true position before scoring.
// `trace`, when given, gets one CSV line per scan (header first): t, estimate and truth (x, y in
// the simulator's frame, yaw), accepted, degenerate, correspondences, rms, iterations, retries.
SimRunScore runSimFlight(const SimFlight& flight, slam::SlamEngine& engine,
                         std::ostream* trace = nullptr);

double percentile(std::vector<double> values, double p);  // p in [0, 100]; 0 for none

}  // namespace kestrel::tool
