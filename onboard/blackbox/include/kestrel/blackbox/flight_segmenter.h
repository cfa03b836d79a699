// FlightSegmenter: where one flight's log ends and the next one begins (protocol/BLACKBOX.md §1.1).
// Pure logic: fed the vehicle's in-flight state with its time, it says when to close the current
// log and open the next. No clock, no I/O.
//
// The rule, for a sensible reading of "one log per flight":
//   - A log opens when the daemon starts and again when the previous log closes; its t = 0 is
//     that moment, so a flight's log holds the pre-flight time on the ground (sensors coming up,
//     the checklist, the operator's commands) before its take-off.
//   - Take-off: `in_flight` turns true (the motors are armed or the flight state left `landed`).
//     The log becomes a flight log; a take-off never opens a log.
//   - Landing: `in_flight` turns false (landed and disarmed, or ESTOP). The log goes on for
//     post_landing_s (the touch-down, the motors stopping, the landing messages, a crash's
//     aftermath), then closes and the next flight's log opens. A take-off again within that tail
//     (a touch-and-go) continues the same flight and the same log.
//   - Ground idle: a log that has been open max_ground_s without a take-off closes as a ground
//     log and a new one opens, so an idle vehicle never grows one log without bound (the daemon
//     keeps the newest ground logs only: FlightLogsConfig::keep_ground_logs).
// Threads: not thread-safe; one owner (the control thread).
#pragma once

namespace kestrel::blackbox {

struct FlightSegmenterConfig {
    double post_landing_s = 10;  // s a flight's log goes on after the landing
    double max_ground_s = 600;   // s a log may stay open on the ground without a take-off
};

class FlightSegmenter {
  public:
    enum class Phase { Ground, InFlight, Landed };
    enum class Cut { None, AfterFlight, GroundLimit };

    // `t0`: time (s, the caller's clock) the first log opened.
    FlightSegmenter(FlightSegmenterConfig config, double t0) : config_(config), opened_(t0) {}

    // The in-flight state at time t (s, non-decreasing). Returns the cut to make now: None, or
    // close the current log (a flight's, or a ground log) and open the next one at t.
    Cut observe(double t, bool in_flight) {
        switch (phase_) {
            case Phase::Ground:
                if (in_flight) {
                    phase_ = Phase::InFlight;
                    took_off_ = t;
                    return Cut::None;
                }
                if (t - opened_ >= config_.max_ground_s) return cut(t, Cut::GroundLimit);
                return Cut::None;
            case Phase::InFlight:
                if (!in_flight) {
                    phase_ = Phase::Landed;
                    landed_ = t;
                }
                return Cut::None;
            case Phase::Landed:
                if (in_flight) {
                    phase_ = Phase::InFlight;  // a touch-and-go: the same flight
                    return Cut::None;
                }
                if (t - landed_ >= config_.post_landing_s) return cut(t, Cut::AfterFlight);
                return Cut::None;
        }
        return Cut::None;
    }

    Phase phase() const { return phase_; }
    double opened() const { return opened_; }               // s, when the current log opened
    double tookOff() const { return took_off_; }            // s, the current log's first take-off
    double landed() const { return landed_; }               // s, its last landing
    bool flown() const { return phase_ != Phase::Ground; }  // the current log holds a flight

  private:
    Cut cut(double t, Cut why) {
        phase_ = Phase::Ground;
        opened_ = t;
        return why;
    }

    FlightSegmenterConfig config_;
    Phase phase_ = Phase::Ground;
    double opened_ = 0, took_off_ = 0, landed_ = 0;
};

}  // namespace kestrel::blackbox
