// Closed-loop harness for the control tests: the FlightStack flies kestrel::sim's vehicle.
//
// POSITION FIXES HERE ARE A SLAM STAND-IN, NOT SLAM: ground truth + Gaussian noise, valid at the
// sample time and delivered `fix_delay` later (like a scan matcher's processing delay). The stack
// itself sees only SensorFrames and these fixes; ground truth is used for scoring only.
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <random>
#include <string>

#include "kestrel/control/flight_stack.h"
#include "kestrel/sim/scenario.h"
#include "kestrel/sim/scenario_config.h"
#include "kestrel/sim/simulator.h"

namespace kestrel::control::testing {

struct FlightScore {
    double rmse_target_m = 0;  // RMS of |true position − setpoint| while airborne
    double max_drift_m = 0;    // max of the same
    double flight_time_s = 0;
    bool collided = false;
    Eigen::Vector3d final_position{0, 0, 0};
};

struct SlamStandIn {
    double rate_hz = 20;
    double delay_s = 0.05;
    double sigma_xy = 0.02;    // m
    double sigma_yaw = 0.005;  // rad
};

class ClosedLoop {
  public:
    ClosedLoop(const std::string& scenario, std::uint64_t seed, FlightStackConfig stack_config,
               bool gusts = true, bool lidar = false,
               std::function<void(sim::SimulatorConfig&)> tweak = {});

    // Steps until `done` returns true or `max_time` passes; scores while the vehicle is airborne
    // and `score` is on.
    void runUntil(double max_time, const std::function<bool()>& done = {});
    void runFor(double seconds) { runUntil(sim_->time() + seconds); }

    FlightStack& stack() { return *stack_; }
    sim::Simulator& sim() { return *sim_; }
    FlightScore score() const;
    bool scoring = true;
    SlamStandIn slam;
    bool fixes_degenerate = false;  // the stand-in reports a localisation error
    bool trace = false;             // KESTREL_TRACE=1: prints the state every 0.5 s

  private:
    std::unique_ptr<sim::Simulator> sim_;
    std::unique_ptr<FlightStack> stack_;
    std::mt19937_64 rng_;
    std::deque<PositionFix> in_flight_;  // produced, waiting for their delivery time
    double next_fix_t_ = 0;
    sensors::VehicleCommand cmd_;
    double sq_sum_ = 0, max_drift_ = 0, airborne_time_ = 0;
    long samples_ = 0;
};

// Lets the loop settle 1 s, takes off to h m and waits (≤ 20 s) for Hold; a GoogleTest failure
// when the take-off is refused or never reaches Hold.
void takeOff(ClosedLoop& loop, double h = 1.5);

}  // namespace kestrel::control::testing
