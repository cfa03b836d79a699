// Reads a black-box log (BLACKBOX.md), including one cut short by a crash or truncated at any
// byte: a finished log (one file, PATH) or a log being recorded or left by a crash (PATH, a
// 1-page header, and PATH-wal, every record). The log is never modified: open() copies PATH-wal
// and PATH into a private temporary folder (SQLite's WAL recovery writes an index next to the
// database) and reads the copy; when the main file is missing or cut, the 1-page header it held
// is rebuilt (all data is in the WAL). A 1-page header without its PATH-wal is refused with an
// error that names the missing file (it would read as an empty log).
//
// What comes back is every transaction completed before the cut — the writer commits one every
// ≤ 100 ms — and damage() says what was lost. Never throws; bad input gives a precise error.
// Threads: one reader per thread.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "kestrel/protocol/blackbox/records.h"
#include "kestrel/protocol/blackbox/wal_scan.h"

struct sqlite3;

namespace kestrel::protocol::blackbox {

struct StreamSummary {
    std::uint64_t count = 0;
    double t_first = 0, t_last = 0;  // s; 0 when count == 0
};

class LogReader {
  public:
    // nullptr + *error when `path` is not a readable black-box log (absent, not SQLite, another
    // application's database, a newer format). A log with damage opens and reports it.
    static std::unique_ptr<LogReader> open(const std::string& path, std::string* error);
    ~LogReader();
    LogReader(const LogReader&) = delete;
    LogReader& operator=(const LogReader&) = delete;

    const FlightHeader& header() const { return header_; }
    int formatVersion() const { return format_version_; }
    // The writer's end marker was committed: nothing was lost at the end.
    bool endedCleanly() const { return end_t_.has_value(); }
    std::optional<double> endTime() const { return end_t_; }
    const StreamSummary& summary(Stream s) const { return summary_[static_cast<std::size_t>(s)]; }
    std::uint64_t totalRecords() const;
    // Latest t of any recovered record (s), 0 when there is none.
    double lastTime() const;
    const WalScan& wal() const { return wal_; }
    // Problems found while opening or reading (a rebuilt header, an unreadable stream, ...).
    const std::vector<std::string>& problems() const { return problems_; }
    // One paragraph for people: "complete, ended cleanly at t=…" or what was lost and where.
    std::string damageReport() const;

    // Calls f for each record of R's stream in the order it was recorded (per source, time
    // order). Returns false if reading stopped early on damage (added to problems()).
    template <class R>
    bool forEach(const std::function<void(const R&)>& f);
    // All records of R's stream, sorted by t (stable: equal times keep recording order).
    template <class R>
    std::vector<R> read();

  private:
    LogReader() = default;
    bool load(const std::string& path, std::string* error);
    // The stream came with a later format than the log's and its table is absent: it reads as
    // empty (a version-2 log has no `raw` table), not as damage.
    bool absentByFormat(Stream s) const;
    static bool copyFiles(const std::string& path, const std::string& copy,
                          const std::string& wal_copy, std::string* error);

    std::string temp_dir_;
    sqlite3* db_ = nullptr;
    FlightHeader header_;
    int format_version_ = 0;
    std::optional<double> end_t_;
    StreamSummary summary_[kStreamCount];
    WalScan wal_;
    std::vector<std::string> problems_;
    bool empty_ = false;  // no complete transaction at all
};

}  // namespace kestrel::protocol::blackbox
