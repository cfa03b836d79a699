// The RLLC `LOG` verb (protocol/RLLC.md §5.8) on top of a LogStore: `LOG list`, `LOG get`,
// `LOG sum` — how a station downloads black-box logs, resumably and verified by SHA-256.
// The replies only: the daemon registers the verb with its dispatcher (pilot and observers
// alike), so the recorder depends on nothing above the protocol. Each call does bounded work
// (≤ 128 KiB read, ≤ 4 MiB hashed per request); called on the server's I/O thread.
#pragma once

#include <string>
#include <vector>

#include "kestrel/blackbox/log_store.h"
#include "kestrel/protocol/message.h"

namespace kestrel::blackbox {

inline constexpr std::size_t kLogDataBytesPerLine = 2048;  // raw bytes per LOGDATA line

// The fields of one LOGFILE line (RLLC.md §5.8): name, size, state, then — when the recorder
// knows the log (f.facts) — index= start_unix= duration_s= flight=yes|no takeoffs= [takeoff_t=]
// airborne_s= and, for the log being recorded, in_flight=yes|no.
std::vector<std::string> logFileFields(const LogFileInfo& f);

// The replies to one LOG command, in the order they are sent (LOGFILE or LOGDATA lines, then OK;
// or one ERR). The session stays open.
std::vector<rllc::Message> handleLog(LogStore& store, const rllc::Message& m);

}  // namespace kestrel::blackbox
