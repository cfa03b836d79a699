// BatteryMonitor: what the stack believes about the flight battery, from the battery samples of
// the sensor frames (a power module's voltage, current and state-of-charge estimate; samples.h).
//
//   - A sample is plausible when its voltage is finite and in (0, 100] V, its current finite and
//     within ±1000 A, and its charge estimate NaN (unknown) or in [0, 100] %. An implausible one
//     is ignored and counted; events() says so at most once per `notice_interval_s`.
//   - The reading is fresh while the newest plausible sample is at most `timeout_s` old. A stale
//     monitor gives no voltage (the controller's sag compensation falls back to nominal) and no
//     charge (the low-battery failsafe cannot act on an old number): a Warning says so once per
//     loss, and an Info when the monitor is back.
//   - A vehicle whose frames never carried a battery sample has no monitor: nothing to check.
// Time: the frames' t (s). Pure; not thread-safe (the owner locks).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "kestrel/control/flight_stack.h"
#include "kestrel/sensors/samples.h"

namespace kestrel::safety {

struct BatteryMonitorConfig {
    double timeout_s = 2.0;          // s without a plausible sample (10 Hz monitor: 20 samples)
    double notice_interval_s = 5.0;  // s between two notices of implausible samples
};

class BatteryMonitor {
  public:
    explicit BatteryMonitor(BatteryMonitorConfig config = {}) : config_(config) {}

    // Every frame: its battery sample, if any, at frame time t.
    void update(double t, const std::optional<sensors::BatterySample>& sample);

    bool present() const { return static_cast<bool>(last_); }  // a sample was ever accepted
    bool fresh() const { return fresh_; }
    std::optional<double> voltage() const;  // V, fresh readings only
    std::optional<double> percent() const;  // %, fresh and known only
    // Why the checklist should refuse, nullopt when the reading is usable (or there is no
    // monitor): "no reading for 2.1 s", "state of charge unknown".
    std::optional<std::string> problem(double t) const;
    std::size_t rejected() const { return rejected_; }
    // "ok", "unknown" (fresh, no charge estimate yet), "stale" or "none" (never seen).
    const char* state() const;
    std::vector<control::FlightEvent> takeEvents();

  private:
    BatteryMonitorConfig config_;
    std::optional<sensors::BatterySample> last_;
    bool fresh_ = false;
    bool lost_ = false;  // went stale, not back yet
    std::size_t rejected_ = 0;
    double last_notice_t_ = -1e18;
    std::vector<control::FlightEvent> events_;
};

// Whether a battery sample is plausible (see above).
bool plausible(const sensors::BatterySample& s);

}  // namespace kestrel::safety
