// The station's reading of the daemon's `LOG list` (protocol/RLLC.md §5.8): LOGFILE lines grouped
// into logs (a finished log is NAME.kbb alone; the log being recorded, or one a crash left, is
// NAME.kbb + NAME.kbb-wal: BLACKBOX.md §1), with what the daemon's recorder says each log
// holds, and the rule of which log an operator most likely wants: the most recent one that holds
// a flight.
//
// Pure logic on protocol types, no Qt and no I/O: LogDownload (the station) and the integration
// test against the real daemon (tests/integration/test_blackbox_flight.cpp) use the same rule.
//
// LOGFILE <name> <size:B> <state> [key=value...]: the key=value facts come from the recorder that
// wrote the log in this daemon run (index, start_unix, duration_s, flight, takeoffs, takeoff_t,
// airborne_s, in_flight). A line without them — an older daemon, or a log of an earlier run —
// is a log whose contents are not known (`flight` unset); unknown keys are ignored (RLLC §2.2).
// Times: s; start_unix = s since 1970 UTC of the log's t = 0; takeoff_t = s since that t = 0.
// Threads: none (values only).
#pragma once

#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "kestrel/protocol/message.h"

namespace kestrel::station {

struct RemoteLog {
    static constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();

    std::string name;  // base name, e.g. kestrel-20261214-170512 (files: name.kbb[, name.kbb-wal])
    bool has_main = false, has_wal = false;
    std::uint64_t main_size = 0, wal_size = 0;  // B, downloadable now
    bool recording = false;                     // the log being recorded (its size grows)

    // The recorder's facts; unset / NaN when the daemon did not give them.
    std::optional<bool> flight;     // holds a take-off
    std::optional<bool> in_flight;  // the log being recorded: airborne now
    std::int64_t index = 0;         // log number in its daemon run (0 = not known)
    int takeoffs = 0;
    double start_unix = kUnknown, duration_s = kUnknown, takeoff_t = kUnknown,
           airborne_s = kUnknown;

    // Downloadable as a whole log: the log being recorded needs both files; a done log is one
    // file, or two when a crash left it so (a done NAME.kbb-wal alone is not a log).
    bool complete() const { return has_main && (has_wal || !recording); }
    std::uint64_t size() const { return main_size + wal_size; }
    bool factsKnown() const { return flight.has_value(); }
};

namespace log_catalog_detail {

inline bool parseDouble(std::string_view s, double* out) {
    const auto r = std::from_chars(s.data(), s.data() + s.size(), *out);
    return r.ec == std::errc() && r.ptr == s.data() + s.size() && std::isfinite(*out);
}

inline bool parseInt(std::string_view s, std::int64_t* out) {
    const auto r = std::from_chars(s.data(), s.data() + s.size(), *out);
    return r.ec == std::errc() && r.ptr == s.data() + s.size() && *out >= 0;
}

inline bool parseYesNo(std::string_view s, std::optional<bool>* out) {
    if (s == "yes")
        *out = true;
    else if (s == "no")
        *out = false;
    else
        return false;
    return true;
}

}  // namespace log_catalog_detail

// Adds one LOGFILE message (as parsed by rllc::parseLine) to `logs`, keeping the daemon's order
// (oldest first). False + *error (nothing added) for a line that is not a LOGFILE of a log file
// or has a malformed size, state or known fact.
inline bool addLogFile(std::vector<RemoteLog>& logs, const rllc::Message& m, std::string* error) {
    namespace d = log_catalog_detail;
    auto bad = [&](const std::string& why) {
        if (error) {
            std::string line = m.verb;
            for (const auto& a : m.args)
                line += " " + a;
            *error = "malformed LOGFILE line (" + why + "): " + line;
        }
        return false;
    };
    if (m.verb != "LOGFILE" || m.args.size() < 3) return bad("expected <name> <size> <state>");
    const std::string& file = m.args[0];
    bool wal = false;
    std::string base;
    if (file.size() > 8 && file.ends_with(".kbb-wal")) {
        wal = true;
        base = file.substr(0, file.size() - 8);
    } else if (file.size() > 4 && file.ends_with(".kbb")) {
        base = file.substr(0, file.size() - 4);
    } else {
        return bad("not a .kbb or .kbb-wal file name");
    }
    std::int64_t size = 0;
    if (!d::parseInt(m.args[1], &size)) return bad("size is not a byte count");
    const std::string& state = m.args[2];
    if (state != "done" && state != "recording") return bad("state is not done|recording");

    RemoteLog facts;  // this line's facts, merged below
    bool any = false;
    for (std::size_t i = 3; i < m.args.size(); ++i) {
        const std::string& kv = m.args[i];
        const std::size_t eq = kv.find('=');
        if (eq == std::string::npos) return bad("'" + kv + "' is not key=value");
        const std::string_view key(kv.data(), eq), value(kv.data() + eq + 1, kv.size() - eq - 1);
        bool ok = true;
        std::int64_t n = 0;
        if (key == "index")
            ok = d::parseInt(value, &facts.index);
        else if (key == "start_unix")
            ok = d::parseDouble(value, &facts.start_unix);
        else if (key == "duration_s")
            ok = d::parseDouble(value, &facts.duration_s);
        else if (key == "flight")
            ok = d::parseYesNo(value, &facts.flight);
        else if (key == "takeoffs")
            ok = d::parseInt(value, &n) && n < (1 << 30);
        else if (key == "takeoff_t")
            ok = d::parseDouble(value, &facts.takeoff_t);
        else if (key == "airborne_s")
            ok = d::parseDouble(value, &facts.airborne_s);
        else if (key == "in_flight")
            ok = d::parseYesNo(value, &facts.in_flight);
        else
            continue;  // a key this station does not know: ignored
        if (!ok) return bad("bad value for " + std::string(key));
        if (key == "takeoffs") facts.takeoffs = static_cast<int>(n);
        any = true;
    }
    if (any && !facts.flight) return bad("facts without flight=yes|no");

    RemoteLog* log = nullptr;
    for (auto& l : logs)
        if (l.name == base) log = &l;
    if (!log) {
        logs.push_back(RemoteLog{});
        log = &logs.back();
        log->name = base;
    }
    (wal ? log->has_wal : log->has_main) = true;
    (wal ? log->wal_size : log->main_size) = static_cast<std::uint64_t>(size);
    log->recording = log->recording || state == "recording";
    if (any) {  // both files carry the same facts; the later line's win
        facts.name = log->name;
        facts.has_main = log->has_main;
        facts.has_wal = log->has_wal;
        facts.main_size = log->main_size;
        facts.wal_size = log->wal_size;
        facts.recording = log->recording;
        *log = facts;
    }
    return true;
}

// The log to offer first: the most recent complete log the daemon says holds a flight — after a
// landing (and the 10 s tail) that is the flight's log, not the next flight's pre-flight log
// opened at the cut; while airborne it is the log being recorded. nullopt when no log is known to
// hold one (a ground-only list, or a daemon that gives no facts). `logs` in the daemon's order.
inline std::optional<std::size_t> preselectLog(const std::vector<RemoteLog>& logs) {
    std::optional<std::size_t> best;
    for (std::size_t i = 0; i < logs.size(); ++i) {
        const RemoteLog& l = logs[i];
        if (!l.complete() || l.flight != true) continue;
        // Most recent by start time when both say it; the daemon's order (oldest first) else.
        if (!best || !(std::isfinite(l.start_unix) && std::isfinite(logs[*best].start_unix) &&
                       l.start_unix < logs[*best].start_unix))
            best = i;
    }
    return best;
}

}  // namespace kestrel::station
