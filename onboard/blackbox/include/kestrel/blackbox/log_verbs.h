// The RLLC `LOG` verb (protocol/RLLC.md §5.8) on top of a LogStore: `LOG list`, `LOG get`,
// `LOG sum` — how a station downloads black-box logs, resumably and verified by SHA-256.
// Pilot and observers alike; the handlers run on the server's I/O thread and each does bounded
// work (≤ 128 KiB read, ≤ 4 MiB hashed per request).
// `store` must outlive the dispatcher's use of the handler.
#pragma once

#include "kestrel/blackbox/log_store.h"
#include "kestrel/server/command_dispatcher.h"

#include <string>
#include <vector>

namespace kestrel::blackbox {

inline constexpr std::size_t kLogDataBytesPerLine = 2048;  // raw bytes per LOGDATA line

void registerLogVerbs(server::CommandDispatcher& dispatcher, LogStore& store);

// The fields of one LOGFILE line (RLLC.md §5.8): name, size, state, then — when the recorder
// knows the log (f.facts) — index= start_unix= duration_s= flight=yes|no takeoffs= [takeoff_t=]
// airborne_s= and, for the log being recorded, in_flight=yes|no.
std::vector<std::string> logFileFields(const LogFileInfo& f);

// The reply of one LOG command (what the handler sends), for tests and tools.
server::DispatchResult handleLog(LogStore& store, const rllc::Message& m);

}  // namespace kestrel::blackbox
