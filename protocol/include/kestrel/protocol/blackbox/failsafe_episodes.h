// FailsafeEpisodes: the failsafes that happened in a flight, each with when it began and how long
// it lasted — one definition for the daemon's --report (fed live) and the station's report of a
// black-box log (fed from its `event` rows), so the two agree (BLACKBOX.md §4.2 "failsafe
// episodes").
//
// Definitions:
//   in flight   the vehicle is armed or airborne (the black box's in_flight: its `flight
//               takeoff` / `flight landing` events)
//   episode     a failsafe flag (imu_lost, height_lost, …) turning on while in flight, or on when
//               the flight begins; it ends when the flag turns off, or when the flight ends with
//               the flag still on. A flag on or changing on the ground (a sensor not reported yet
//               before take-off: the checklist's business) is no episode.
//   one-shot    the safety monitor's failsafes (link_loss, battery_low, <sensor>_timeout, …) are
//               events, not states: an episode of duration 0 at its time, counted in flight or
//               not (a link lost on the ground is still a link lost).
// Times are whatever clock the caller feeds (s); an episode still running when finish() is called
// ends there and is marked `open`. Pure: no I/O, no clock. Not thread-safe.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace kestrel::protocol::blackbox {

struct FailsafeEpisode {
    std::string name;
    double start_s = 0;
    double end_s = 0;       // == start_s for a one-shot
    bool one_shot = false;  // a triggered event, not a flag
    bool open = false;      // still active at finish()
    double duration() const { return end_s - start_s; }
};

class FailsafeEpisodes {
  public:
    // The in-flight state at time t (only changes matter).
    void inFlight(double t, bool in_flight);
    // A failsafe flag's value at time t (only changes matter).
    void flag(double t, const std::string& name, bool on);
    // A one-shot failsafe at time t.
    void triggered(double t, const std::string& name);
    // Closes what is still running at time t (the end of the flight or log). Idempotent.
    void finish(double t);

    // In order of their start.
    const std::vector<FailsafeEpisode>& episodes() const { return episodes_; }
    // Each failsafe's name once, in the order it first began.
    std::vector<std::string> names() const;

  private:
    void begin(double t, const std::string& name);
    void end(double t, const std::string& name);

    bool in_flight_ = false;
    std::map<std::string, bool> flags_;        // last value of each flag
    std::map<std::string, std::size_t> open_;  // flag → index of its running episode
    std::vector<FailsafeEpisode> episodes_;
};

}  // namespace kestrel::protocol::blackbox
