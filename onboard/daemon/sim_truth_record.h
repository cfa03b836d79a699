// Simulation only: the simulator's ground truth as a black-box record (its own stream, "truth").
// Here in the daemon's simulator backend, which has both, so that neither the recorder nor the
// simulator depends on the other.
#pragma once

#include "kestrel/protocol/blackbox/records.h"
#include "kestrel/sim/truth.h"

namespace kestrel::daemon {

// flight_start: s, injected-clock time of the flight's start (Recorder::startTime()).
inline protocol::blackbox::TruthRecord truthRecord(const sim::Truth& t, double flight_start) {
    return {t.t - flight_start, t.position.x(),    t.position.y(), t.position.z(), t.velocity.x(),
            t.velocity.y(),     t.velocity.z(),    t.roll,         t.pitch,        t.yaw,
            t.battery_percent,  t.battery_voltage, t.collided};
}

}  // namespace kestrel::daemon
