// SimPacer: how many simulation steps to run now so that simulated time keeps pace with wall time
// at a chosen speed (`--speed X`), or as fast as possible (`--speed max`). Pure: the caller passes
// both clocks, so it is tested without sleeping.
//
// Units: seconds. speed > 0, or nullopt for max. After a stall (the machine was busy) the sim
// does not try to catch up more than `max_lag_s` at once: it drops the lag instead of running
// flat out, so a 1x flight stays real-time-like for the operator.
#pragma once

#include <algorithm>
#include <cstdint>
#include <optional>

namespace kestrel::daemon {

class SimPacer {
  public:
    SimPacer(std::optional<double> speed, double step_dt, double max_lag_s = 0.25)
        : speed_(speed), dt_(step_dt), max_lag_(max_lag_s) {}

    // Steps to run now, given the wall time since start and the simulation time reached.
    // With max speed: a fixed batch (the caller loops).
    std::uint64_t stepsDue(double wall_s, double sim_s) {
        if (!speed_) return kMaxBatch;
        const double target = (wall_s - wall_origin_) * *speed_ + sim_origin_;
        double behind = target - sim_s;
        if (behind > max_lag_ * *speed_) {
            // Re-anchor: forget the lag beyond the limit.
            sim_origin_ -= behind - max_lag_ * *speed_;
            behind = max_lag_ * *speed_;
        }
        if (behind <= 0) return 0;
        return static_cast<std::uint64_t>(behind / dt_);
    }

    // Wall seconds until the next step is due (for sleeping); 0 with max speed.
    double waitHint(double wall_s, double sim_s) const {
        if (!speed_) return 0;
        const double target = (wall_s - wall_origin_) * *speed_ + sim_origin_;
        return std::max(0.0, (sim_s + dt_ - target) / *speed_);
    }

    std::optional<double> speed() const { return speed_; }

    static constexpr std::uint64_t kMaxBatch = 400;  // 1 s of simulation at 400 Hz

  private:
    std::optional<double> speed_;
    double dt_;
    double max_lag_;
    double wall_origin_ = 0;
    double sim_origin_ = 0;
};

}  // namespace kestrel::daemon
