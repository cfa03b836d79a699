// Simulation only: the simulator's ground truth as a black-box record (its own stream, "truth").
// Header-only so that kestrel_blackbox does not depend on the simulator; include it where the
// simulator's Truth is at hand (the daemon's sim backend).
#pragma once

#include "kestrel/protocol/blackbox/records.h"
#include "kestrel/sim/truth.h"

namespace kestrel::blackbox {

// flight_start: s, injected-clock time of the flight's start (Recorder::startTime()).
inline protocol::blackbox::TruthRecord truthRecord(const sim::Truth& t, double flight_start) {
    return {t.t - flight_start, t.position.x(),    t.position.y(), t.position.z(), t.velocity.x(),
            t.velocity.y(),     t.velocity.z(),    t.roll,         t.pitch,        t.yaw,
            t.battery_percent,  t.battery_voltage, t.collided};
}

}  // namespace kestrel::blackbox
