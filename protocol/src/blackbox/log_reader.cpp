#include "kestrel/protocol/blackbox/log_reader.h"

#include <sqlite3.h>
#include <stdlib.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>

#include "kestrel/protocol/blackbox/log_format.h"
#include "sql_mapping.h"

namespace kestrel::protocol::blackbox {

namespace fs = std::filesystem;

namespace {

constexpr char kSqliteMagic[16] = "SQLite format 3";  // 15 chars + NUL = the 16-byte magic

// Reads the start of a file: size, whether it has SQLite's magic, its page size.
struct MainFile {
    bool present = false;
    std::uint64_t size = 0;
    bool magic = false;
    std::uint32_t page_size = 0;
    std::uint32_t pages = 0;  // database size in pages from the header (bytes 28..31)
    bool wal_mode = false;    // bytes 18/19 = 2: its data is in (or was last in) a -wal file
};

MainFile inspectMain(const std::string& path) {
    MainFile m;
    std::ifstream in(path, std::ios::binary);
    if (!in) return m;
    m.present = true;
    in.seekg(0, std::ios::end);
    m.size = static_cast<std::uint64_t>(in.tellg());
    in.seekg(0);
    unsigned char h[100] = {};
    in.read(reinterpret_cast<char*>(h), sizeof h);
    const auto got = static_cast<std::size_t>(in.gcount());
    m.magic = got >= 16 && std::memcmp(h, kSqliteMagic, 16) == 0;
    if (got >= 18) {
        const std::uint32_t ps = (std::uint32_t{h[16]} << 8) | h[17];
        m.page_size = ps == 1 ? 65536 : ps;
    }
    m.wal_mode = got >= 20 && h[18] == 2 && h[19] == 2;
    if (got >= 32)
        m.pages = (std::uint32_t{h[28]} << 24) | (std::uint32_t{h[29]} << 16) |
                  (std::uint32_t{h[30]} << 8) | std::uint32_t{h[31]};
    return m;
}

// A fresh 1-page database header in WAL mode: what the writer's main file holds (all data is in
// the WAL). Returns false + error.
bool rebuildMain(const std::string& path, std::uint32_t page_size, std::string* error) {
    sqlite3* db = nullptr;
    int rc =
        sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr);
    if (rc == SQLITE_OK) {
        const std::string sql =
            "PRAGMA synchronous=OFF;PRAGMA page_size=" + std::to_string(page_size) +
            ";PRAGMA journal_mode=WAL;";
        rc = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr);
    }
    if (rc != SQLITE_OK && error)
        *error = std::string("rebuilding the header: ") + sqlite3_errstr(rc);
    sqlite3_close(db);
    return rc == SQLITE_OK;
}

std::string fmt3(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.3f", v);
    return buf;
}

// meta lidar_mount: four finite numbers separated by single spaces, nothing else.
std::optional<std::array<double, 4>> parseLidarMount(const std::string& v) {
    std::array<double, 4> m{};
    const char* p = v.c_str();
    for (std::size_t i = 0; i < m.size(); ++i) {
        if (i > 0 && *p++ != ' ') return std::nullopt;
        if (std::isspace(static_cast<unsigned char>(*p)))
            return std::nullopt;  // strtod would skip it
        char* end = nullptr;
        m[i] = std::strtod(p, &end);
        if (end == p || !std::isfinite(m[i])) return std::nullopt;
        p = end;
    }
    if (*p != '\0') return std::nullopt;
    return m;
}

}  // namespace

std::unique_ptr<LogReader> LogReader::open(const std::string& path, std::string* error) {
    std::unique_ptr<LogReader> r(new LogReader);
    std::string e;
    if (!r->load(path, &e)) {
        if (error) *error = path + ": " + e;
        return nullptr;
    }
    return r;
}

LogReader::~LogReader() {
    if (db_) sqlite3_close_v2(db_);
    if (!temp_dir_.empty()) {
        std::error_code ec;
        fs::remove_all(temp_dir_, ec);
    }
}

// Copies PATH-wal to `wal_copy`, then PATH to `copy`. In that order because finishLog()
// (log_finish.h) replaces PATH with the whole log before it removes PATH-wal: a copy taken while a
// log is being finished is then the old pair, the new file with the stale -wal (the same log), or
// the new file alone — never the old 1-page header without its -wal. The WAL's copy is not put
// beside `copy` yet: SQLite deletes the -wal of an empty database it opens (the header rebuild).
// False + error.
bool LogReader::copyFiles(const std::string& path, const std::string& copy,
                          const std::string& wal_copy, std::string* error) {
    std::error_code ec;
    if (fs::exists(walPath(path), ec) && !fs::copy_file(walPath(path), wal_copy, ec) &&
        fs::exists(walPath(path), ec)) {
        *error = "cannot copy the WAL: " + ec.message();
        return false;
    }
    if (fs::exists(path, ec) && !fs::copy_file(path, copy, ec)) {
        *error = "cannot copy the log: " + ec.message();
        return false;
    }
    return true;
}

bool LogReader::load(const std::string& path, std::string* error) {
    std::error_code ec;
    if (!fs::exists(path, ec) && !fs::exists(walPath(path), ec)) {
        *error = "no such log";
        return false;
    }
    if (fs::is_directory(path, ec)) {  // kestrel-onboard --blackbox takes the folder, not a log
        *error =
            "is a folder, not a log (the daemon's --blackbox folder holds one .kbb per flight)";
        return false;
    }
    std::string tmpl = (fs::temp_directory_path(ec) / "kestrel-blackbox-XXXXXX").string();
    if (!::mkdtemp(tmpl.data())) {
        *error = std::string("cannot create a temporary folder: ") + std::strerror(errno);
        return false;
    }
    temp_dir_ = tmpl;
    const std::string copy = temp_dir_ + "/log.kbb";
    const std::string wal_copy = temp_dir_ + "/held-wal";
    if (!copyFiles(path, copy, wal_copy, error)) return false;

    const MainFile main = inspectMain(copy);
    wal_ = scanWal(wal_copy);
    if (!main.present && !wal_.present) {
        *error = "cannot read the file";
        return false;
    }
    if (main.present && main.size >= 16 && !main.magic) {
        *error = "not a black-box log (not a SQLite database)";
        return false;
    }

    const bool main_whole =
        main.present && main.magic && main.page_size >= 512 && main.size >= main.page_size;
    if (main_whole) {
        // A page cut in the middle would read as zero-filled, i.e. as plausible garbage: drop it,
        // so that SQLite sees the page as missing and reports it.
        if (main.size % main.page_size != 0) {
            fs::resize_file(copy, main.size - main.size % main.page_size, ec);
            if (ec) {
                *error = "cannot trim the copy: " + ec.message();
                return false;
            }
        }
        const std::uint64_t expected = std::uint64_t{main.pages} * main.page_size;
        if (main.pages > 1 && main.size < expected)
            problems_.push_back(
                "the main file is cut at " + std::to_string(main.size) + " of " +
                std::to_string(expected) +
                " bytes (a checkpointed log): records in the missing pages are lost");
    } else {
        fs::remove(copy, ec);
        const std::uint32_t ps = wal_.header_valid ? wal_.page_size : 4096;
        if (!rebuildMain(copy, ps, error)) return false;
        problems_.push_back(main.present
                                ? "the main file is cut (" + std::to_string(main.size) +
                                      " bytes): its 1-page header was rebuilt"
                                : "the main file is missing: its 1-page header was rebuilt");
    }
    if (wal_.present) {
        fs::rename(wal_copy, walPath(copy), ec);
        if (ec) {
            *error = "cannot place the WAL's copy: " + ec.message();
            return false;
        }
    }
    if (wal_.present && !wal_.header_valid)
        problems_.push_back("the WAL's header is cut or damaged: none of its " +
                            std::to_string(wal_.file_bytes) + " bytes can be used");

    if (sqlite3_open_v2(copy.c_str(), &db_, SQLITE_OPEN_READWRITE, nullptr) != SQLITE_OK) {
        *error = std::string("cannot open: ") + sqlite3_errmsg(db_);
        return false;
    }
    // The copy is scratch: no fsync, no checkpoint when it is closed.
    sqlite3_db_config(db_, SQLITE_DBCONFIG_NO_CKPT_ON_CLOSE, 1, nullptr);
    // writable_schema lets SQLite open a database shorter than its header says (a cut
    // checkpointed log) instead of refusing it; nothing is written through this connection.
    sqlite3_exec(db_, "PRAGMA writable_schema=ON;PRAGMA synchronous=OFF", nullptr, nullptr,
                 nullptr);
    auto pragmaInt = [&](const char* sql, std::int64_t* out) {
        sqlite3_stmt* st = nullptr;
        bool ok = sqlite3_prepare_v2(db_, sql, -1, &st, nullptr) == SQLITE_OK &&
                  sqlite3_step(st) == SQLITE_ROW;
        if (ok) *out = sqlite3_column_int64(st, 0);
        sqlite3_finalize(st);
        return ok;
    };
    std::int64_t app = 0, version = 0, has_meta = 0;
    if (!pragmaInt("PRAGMA application_id", &app) || !pragmaInt("PRAGMA user_version", &version) ||
        !pragmaInt("SELECT count(*) FROM sqlite_schema WHERE name = 'meta'", &has_meta)) {
        *error = std::string("cannot read: ") + sqlite3_errmsg(db_);
        return false;
    }
    if (app == 0 && has_meta == 0 && !wal_.present) {
        // The header page of a log being recorded (or left by a crash) copied without its -wal:
        // every record, the flight header included, is in that file.
        const std::string name = fs::path(path).filename().string();
        *error = main.wal_mode ? "its records are in " + name +
                                     "-wal, which is missing: copy that file next to " + name +
                                     " (a log being recorded, or left by a crash, is two files; "
                                     "BLACKBOX.md §1)"
                               : "not a black-box log (an empty SQLite database without a "
                                 "Kestrel header)";
        return false;
    }
    if (app == 0 && has_meta == 0) {
        // A log cut inside its first transaction (header + schema) looks like an empty database.
        empty_ = true;
        problems_.push_back(
            "no complete transaction: the log was cut before its header was committed");
        return true;
    }
    if (app != kApplicationId) {
        *error = "not a black-box log (SQLite application_id " + std::to_string(app) + ")";
        return false;
    }
    if (version > kFormatVersion) {
        *error = "format version " + std::to_string(version) + " is newer than this reader's (" +
                 std::to_string(kFormatVersion) + ")";
        return false;
    }
    format_version_ = static_cast<int>(version);

    sqlite3_stmt* st = nullptr;
    if (sqlite3_prepare_v2(db_, "SELECT key, value FROM meta", -1, &st, nullptr) == SQLITE_OK) {
        while (sqlite3_step(st) == SQLITE_ROW) {
            const std::string k = reinterpret_cast<const char*>(sqlite3_column_text(st, 0));
            const auto* vp = sqlite3_column_text(st, 1);
            const std::string v = vp ? reinterpret_cast<const char*>(vp) : "";
            if (k == "start_wall_time")
                header_.start_wall_time = v;
            else if (k == "start_unix")
                header_.start_unix = std::strtod(v.c_str(), nullptr);
            else if (k == "daemon_version")
                header_.daemon_version = v;
            else if (k == "scenario")
                header_.scenario = v;
            else if (k == "seed")
                header_.seed = std::strtoll(v.c_str(), nullptr, 10);
            else if (k == "config")
                header_.config = v;
            else if (k == "log_index")
                header_.log_index = std::strtoll(v.c_str(), nullptr, 10);
            else if (k == "raw_devices")
                header_.raw_devices = v;
            else if (k == "lidar_mount") {
                if (const auto m = parseLidarMount(v))
                    header_.lidar_mount = *m;
                else
                    problems_.push_back("meta lidar_mount: '" + v +
                                        "' is not four numbers (x y z yaw); taken as zero");
            } else if (k == "end_t")
                end_t_ = std::strtod(v.c_str(), nullptr);
        }
    }
    sqlite3_finalize(st);

    for (std::size_t i = 0; i < kStreamCount; ++i) {
        const std::string name = streamName(static_cast<Stream>(i));
        if (absentByFormat(static_cast<Stream>(i))) continue;  // an older log: empty, not damage
        const std::string sql = "SELECT count(*), min(t), max(t) FROM " + name;
        st = nullptr;
        if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &st, nullptr) == SQLITE_OK &&
            sqlite3_step(st) == SQLITE_ROW) {
            summary_[i].count = static_cast<std::uint64_t>(sqlite3_column_int64(st, 0));
            summary_[i].t_first = sqlite3_column_double(st, 1);
            summary_[i].t_last = sqlite3_column_double(st, 2);
        } else {
            problems_.push_back("stream " + name + ": " + sqlite3_errmsg(db_));
        }
        sqlite3_finalize(st);
    }
    return true;
}

std::uint64_t LogReader::totalRecords() const {
    std::uint64_t n = 0;
    for (const auto& s : summary_)
        n += s.count;
    return n;
}

double LogReader::lastTime() const {
    double t = 0;
    for (const auto& s : summary_)
        if (s.count) t = std::max(t, s.t_last);
    return t;
}

std::string LogReader::damageReport() const {
    std::string s;
    if (empty_) {
        s = "empty: no record could be recovered";
    } else if (endedCleanly()) {
        s = "complete: the recording ended cleanly at t=" + fmt3(*end_t_) + " s; " +
            std::to_string(totalRecords()) + " records";
    } else {
        s = "incomplete: the recording did not end cleanly (crash, power loss or a cut file). "
            "Recovered " +
            std::to_string(totalRecords()) + " records up to t=" + fmt3(lastTime()) + " s";
        if (wal_.header_valid) {
            s += " in " + std::to_string(wal_.transactions) + " complete transactions";
            if (wal_.lostBytes() > 0)
                s += "; " + std::to_string(wal_.lostBytes()) +
                     " bytes after the last complete transaction were lost (an unfinished "
                     "transaction or a cut frame): records after t=" +
                     fmt3(lastTime()) + " s are missing";
        }
    }
    for (const auto& p : problems_)
        s += ".\n  " + p;
    return s;
}

bool LogReader::absentByFormat(Stream s) const {
    if (format_version_ >= streamSince(s)) return false;
    // A log older than the stream: it has no such table (a table of that name would be read).
    sqlite3_stmt* st = nullptr;
    bool present = true;
    if (sqlite3_prepare_v2(db_, "SELECT count(*) FROM sqlite_master WHERE type='table' AND name=?",
                           -1, &st, nullptr) == SQLITE_OK) {
        sqlite3_bind_text(st, 1, streamName(s), -1, SQLITE_STATIC);
        if (sqlite3_step(st) == SQLITE_ROW) present = sqlite3_column_int64(st, 0) > 0;
    }
    sqlite3_finalize(st);
    return !present;
}

template <class R>
bool LogReader::forEach(const std::function<void(const R&)>& f) {
    if (empty_) return true;
    if (absentByFormat(static_cast<Stream>(Record(R{}).index()))) return true;
    // The table's columns: a log of an older format lacks the fields added since (records.h).
    std::set<std::string> columns;
    sqlite3_stmt* st = nullptr;
    const std::string info = std::string("PRAGMA table_info(") + R::kStream + ")";
    if (sqlite3_prepare_v2(db_, info.c_str(), -1, &st, nullptr) == SQLITE_OK) {
        while (sqlite3_step(st) == SQLITE_ROW)
            columns.insert(reinterpret_cast<const char*>(sqlite3_column_text(st, 1)));
    }
    sqlite3_finalize(st);
    st = nullptr;
    const std::string sql = detail::selectSql<R>([&](const char* name) {
        // No column list (unreadable schema): select every field, so that the SELECT
        // reports the damage instead of returning NULL rows.
        return columns.empty() || columns.count(name) > 0;
    });
    if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &st, nullptr) != SQLITE_OK) {
        problems_.push_back(std::string("stream ") + R::kStream + ": " + sqlite3_errmsg(db_));
        sqlite3_finalize(st);
        return false;
    }
    std::uint64_t n = 0;
    int rc;
    while ((rc = sqlite3_step(st)) == SQLITE_ROW) {
        f(detail::readRecord<R>(st));
        ++n;
    }
    if (rc != SQLITE_DONE)
        problems_.push_back(std::string("stream ") + R::kStream + ": reading stopped after " +
                            std::to_string(n) + " records: " + sqlite3_errmsg(db_));
    sqlite3_finalize(st);
    return rc == SQLITE_DONE;
}

template <class R>
std::vector<R> LogReader::read() {
    std::vector<R> out;
    forEach<R>([&](const R& r) { out.push_back(r); });
    std::stable_sort(out.begin(), out.end(), [](const R& a, const R& b) { return a.t < b.t; });
    return out;
}

#define KESTREL_BLACKBOX_INSTANTIATE(R)                                        \
    template bool LogReader::forEach<R>(const std::function<void(const R&)>&); \
    template std::vector<R> LogReader::read<R>();
KESTREL_BLACKBOX_INSTANTIATE(LidarRecord)
KESTREL_BLACKBOX_INSTANTIATE(ImuRecord)
KESTREL_BLACKBOX_INSTANTIATE(SonarRecord)
KESTREL_BLACKBOX_INSTANTIATE(BaroRecord)
KESTREL_BLACKBOX_INSTANTIATE(DoseRecord)
KESTREL_BLACKBOX_INSTANTIATE(SlamFixRecord)
KESTREL_BLACKBOX_INSTANTIATE(EstimatorRecord)
KESTREL_BLACKBOX_INSTANTIATE(SetpointRecord)
KESTREL_BLACKBOX_INSTANTIATE(ControlRecord)
KESTREL_BLACKBOX_INSTANTIATE(CommandRecord)
KESTREL_BLACKBOX_INSTANTIATE(RllcRecord)
KESTREL_BLACKBOX_INSTANTIATE(MessageRecord)
KESTREL_BLACKBOX_INSTANTIATE(EventRecord)
KESTREL_BLACKBOX_INSTANTIATE(TruthRecord)
KESTREL_BLACKBOX_INSTANTIATE(RawRecord)
#undef KESTREL_BLACKBOX_INSTANTIATE

}  // namespace kestrel::protocol::blackbox
