// Things that happened inside the simulator and that an operator must hear about (collision,
// empty battery, a fault becoming active). The daemon turns each into an RLLC `MSG <level>
// simulator <text>` line; the levels match MSG's.
#pragma once

#include <string>

namespace kestrel::sim {

enum class EventLevel { Info, Warning, Error, Fatal };

enum class EventKind {
    Collision,     // the vehicle touched the environment in flight (or landed too hard)
    BatteryEmpty,  // the battery reached 0 %: motors stopped
    FaultActive,   // an injected sensor fault became active
    FaultCleared,  // an injected sensor fault ended or was cleared
};

struct SimEvent {
    double t = 0;  // s, simulation time
    EventKind kind = EventKind::Collision;
    EventLevel level = EventLevel::Info;
    std::string text;  // one line, human readable
};

// "info", "warning", "error", "fatal" — the words RLLC's MSG uses.
const char* levelName(EventLevel level);

}  // namespace kestrel::sim
