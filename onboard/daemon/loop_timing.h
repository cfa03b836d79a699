// LoopTiming: the wall-clock timing of the control loop's iterations over a sliding window, for
// `STATUS loop` (issue 9 §3: the control loop's jitter must not change with clients connected).
//
// The simulator injects simulation time, so the stack's own clock says nothing about how the
// loop runs on the machine. This measures the loop as the machine runs it: for each iteration
// (one simulation step: sensor frame → VehicleStack::process → black box → evaluation; a scan
// match is not part of it in real-time pacing, SLAM runs on its own thread — but at --speed max
// and in headless missions an iteration may wait for a due fix) the caller passes its wall start
// and end and the simulation time it stepped from. Figures over the last `window` iterations:
//   exec        end − start: the iteration's duration (µs).
//   period      start-to-start interval of consecutive iterations (µs).
//   jitter      |period − nominal|, nominal = step_dt / speed (µs). Only with a finite speed:
//               at `--speed max` there is no nominal period, only exec counts.
//   late        pacing error: how much later than the window's most punctual iteration each one
//               started, against simulation time (start − sim_t/speed, minus its window minimum;
//               µs). A stall that makes the pacer drop lag shows as lateness up to the drop.
// Units: inputs in seconds (wall from any monotonic origin, sim time in s); outputs in µs.
// Pure: no clock is read here. Threads: record() on the loop thread, stats() from any thread
// (one mutex; record() is O(1), stats() sorts copies of the window).
#pragma once

#include <cstddef>
#include <cstdint>
#include <mutex>
#include <optional>
#include <vector>

namespace kestrel::daemon {

struct LoopTimingStats {
    std::size_t samples = 0;  // iterations in the window
    std::uint64_t total = 0;  // iterations recorded since start
    double exec_us_p50 = 0, exec_us_p99 = 0, exec_us_max = 0;
    double period_us_p50 = 0;  // 0 with fewer than 2 samples
    // Only with a finite speed (nominal period known):
    std::optional<double> nominal_period_us;
    double jitter_us_p50 = 0, jitter_us_p99 = 0, jitter_us_max = 0;
    double late_us_p99 = 0, late_us_max = 0;
};

class LoopTiming {
  public:
    // step_dt: s of simulation per iteration (> 0); speed: × real time, nullopt = max;
    // window: iterations kept (≥ 2). Throws std::invalid_argument otherwise.
    LoopTiming(double step_dt, std::optional<double> speed, std::size_t window = 4000);

    // One iteration that stepped the simulation from sim_t, run from wall_start to wall_end.
    void record(double wall_start, double wall_end, double sim_t);

    LoopTimingStats stats() const;

  private:
    struct Sample {
        double exec_s = 0;
        double period_s = -1;  // < 0: no previous iteration
        double offset_s = 0;   // wall_start − sim_t / speed (finite speed only)
    };
    double step_dt_;
    std::optional<double> speed_;
    std::size_t window_;
    mutable std::mutex mutex_;
    std::vector<Sample> ring_;  // guarded by mutex_
    std::size_t next_ = 0;      // guarded by mutex_: ring_ slot of the next sample once full
    std::uint64_t total_ = 0;   // guarded by mutex_
    std::optional<double> last_start_;  // loop thread only
};

}  // namespace kestrel::daemon
