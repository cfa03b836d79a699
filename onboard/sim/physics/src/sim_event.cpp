#include "kestrel/sim/sim_event.h"

namespace kestrel::sim {

const char* levelName(EventLevel level) {
    switch (level) {
        case EventLevel::Info:
            return "info";
        case EventLevel::Warning:
            return "warning";
        case EventLevel::Error:
            return "error";
        case EventLevel::Fatal:
            return "fatal";
    }
    return "?";
}

}  // namespace kestrel::sim
