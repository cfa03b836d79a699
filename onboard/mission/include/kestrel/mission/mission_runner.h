// MissionRunner: steps through a MissionScript. Pure and deterministic: the caller polls it with
// the current (simulated) time and the vehicle's progress, sends what it returns through the
// command dispatcher as the pilot, and hands back the reply.
//
//   - a command is sent once; the next step waits for its reply. OK → next step; ERR → the
//     mission fails ("line 7: GOTO refused: ERR range outside geofence").
//   - `WAIT <s>` waits s seconds of the caller's clock; `WAIT reached` waits until the caller
//     reports the target reached, or fails after `reached_timeout` seconds, or at once when the
//     caller reports the goal abandoned (collision avoidance: the mission must not skip a
//     waypoint silently).
//   - The first command waits until the vehicle reports ready (pre-flight checks passed), or the
//     mission fails after `reached_timeout`.
//   - After the last step the mission is complete.
// Threads: not thread-safe; one thread polls it.
#pragma once

#include <optional>
#include <string>

#include "kestrel/mission/mission_script.h"

namespace kestrel::mission {

struct MissionProgress {
    bool ready = true;            // pre-flight: sensors and localisation healthy
    bool target_reached = false;  // the vehicle holds at its target (the flight stack says so)
    // Why the commanded goal will not be reached (collision avoidance stopped the vehicle short
    // of it); `WAIT reached` then fails with this reason instead of counting the hold as arrival.
    std::optional<std::string> target_abandoned;
};

class MissionRunner {
  public:
    explicit MissionRunner(MissionScript script, double reached_timeout_s = 120.0);

    // What to send now (at most one command), if anything.
    std::optional<rllc::Message> poll(double now, const MissionProgress& progress);
    // The dispatcher's reply to the command poll() returned last.
    void onReply(double now, const rllc::Message& reply);

    bool finished() const { return failed_ || index_ >= script_.steps.size(); }
    bool completed() const { return !failed_ && index_ >= script_.steps.size(); }
    bool failed() const { return failed_; }
    const std::string& failure() const { return failure_; }
    // The step being worked on (for reports); nullptr once finished.
    const MissionStep* current() const;
    std::size_t stepIndex() const { return index_; }
    const MissionScript& script() const { return script_; }

  private:
    void fail(std::string why);
    void advance(double now);

    MissionScript script_;
    double reached_timeout_;
    std::size_t index_ = 0;
    bool awaiting_reply_ = false;
    bool started_ = false;
    std::optional<double> step_started_;
    bool failed_ = false;
    std::string failure_;
};

}  // namespace kestrel::mission
