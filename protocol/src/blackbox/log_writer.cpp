#include "kestrel/protocol/blackbox/log_writer.h"

#include <fcntl.h>
#include <sqlite3.h>
#include <unistd.h>

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <utility>

#include "kestrel/protocol/blackbox/log_format.h"
#include "sql_mapping.h"

namespace kestrel::protocol::blackbox {

namespace {

// The shortest text that reads back exactly (std::to_chars).
std::string num(double v) {
    char buf[40];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

// Makes the directory entry of a new file durable (a power loss right after creation must not
// lose the file's name).
void syncDirectory(const std::string& file) {
    auto dir = std::filesystem::path(file).parent_path();
    if (dir.empty()) dir = ".";
    const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return;
    (void)::fsync(fd);
    ::close(fd);
}

template <std::size_t... I>
bool prepareAll(sqlite3* db, sqlite3_stmt** out, std::index_sequence<I...>) {
    return (
        (sqlite3_prepare_v3(db, detail::insertSql<std::variant_alternative_t<I, Record>>().c_str(),
                            -1, SQLITE_PREPARE_PERSISTENT, &out[I], nullptr) == SQLITE_OK) &&
        ...);
}

template <std::size_t... I>
std::string schemaSql(std::index_sequence<I...>) {
    return ((detail::createSql<std::variant_alternative_t<I, Record>>() + ";\n") + ...);
}

}  // namespace

std::unique_ptr<LogWriter> LogWriter::create(const std::string& path, const FlightHeader& header,
                                             const WriterOptions& options, std::string* error) {
    auto set = [&](const std::string& e) {
        if (error) *error = e;
        return nullptr;
    };
    const int ps = options.page_size;
    if (ps < 512 || ps > 65536 || (ps & (ps - 1)) != 0)
        return set("black box: page size " + std::to_string(ps) +
                   " is not a power of two in [512, 65536]");
    std::error_code ec;
    if (std::filesystem::exists(path, ec) || std::filesystem::exists(path + "-wal", ec))
        return set("black box: " + path + " already exists");

    std::unique_ptr<LogWriter> w(new LogWriter);
    w->path_ = path;
    const int rc = sqlite3_open_v2(
        path.c_str(), &w->db_,
        SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_NOMUTEX | SQLITE_OPEN_EXRESCODE,
        nullptr);
    if (rc != SQLITE_OK) {
        const std::string e = w->db_ ? sqlite3_errmsg(w->db_) : sqlite3_errstr(rc);
        return set("black box: cannot create " + path + ": " + e);
    }
    // The log must stay a WAL: never checkpoint it into the main file (see BLACKBOX.md).
    sqlite3_db_config(w->db_, SQLITE_DBCONFIG_NO_CKPT_ON_CLOSE, 1, nullptr);
    const std::string pragmas =
        "PRAGMA page_size=" + std::to_string(ps) +
        ";"
        // Exclusive: no -shm file, no other process may open the log while it is written.
        "PRAGMA locking_mode=EXCLUSIVE;"
        "PRAGMA journal_mode=WAL;"
        "PRAGMA wal_autocheckpoint=0;"
        "PRAGMA synchronous=" +
        std::string(options.sync == SyncMode::Full ? "FULL" : "NORMAL") + ";";
    if (!w->exec(pragmas.c_str())) return set(w->error_);
    sqlite3_stmt* jm = nullptr;
    sqlite3_prepare_v2(w->db_, "PRAGMA journal_mode", -1, &jm, nullptr);
    const bool wal =
        jm && sqlite3_step(jm) == SQLITE_ROW &&
        std::string(reinterpret_cast<const char*>(sqlite3_column_text(jm, 0))) == "wal";
    sqlite3_finalize(jm);
    if (!wal) return set("black box: " + path + ": the file system does not support WAL mode");

    // Identification, schema and header form the first transaction: a log cut inside it holds
    // nothing, a log cut after it is recognisably a Kestrel log.
    const std::string sql = "BEGIN;PRAGMA application_id=" + std::to_string(kApplicationId) +
                            ";PRAGMA user_version=" + std::to_string(kFormatVersion) +
                            ";CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT);" +
                            schemaSql(std::make_index_sequence<kStreamCount>{});
    const std::pair<const char*, std::string> meta[] = {
        {"format_version", std::to_string(kFormatVersion)},
        {"start_wall_time", header.start_wall_time},
        {"start_unix", num(header.start_unix)},
        {"daemon_version", header.daemon_version},
        {"scenario", header.scenario},
        {"seed", std::to_string(header.seed)},
        {"config", header.config},
        {"log_index", std::to_string(header.log_index)},
        {"raw_devices", header.raw_devices},
        {"lidar_mount", num(header.lidar_mount[0]) + " " + num(header.lidar_mount[1]) + " " +
                            num(header.lidar_mount[2]) + " " + num(header.lidar_mount[3])},
    };
    if (!w->exec(sql.c_str())) return set(w->error_);
    sqlite3_stmt* st = nullptr;
    if (sqlite3_prepare_v2(w->db_, "INSERT INTO meta (key, value) VALUES (?, ?)", -1, &st,
                           nullptr) != SQLITE_OK)
        return set("black box: " + std::string(sqlite3_errmsg(w->db_)));
    bool ok = true;
    for (const auto& [k, v] : meta) {
        sqlite3_bind_text(st, 1, k, -1, SQLITE_STATIC);
        sqlite3_bind_text64(st, 2, v.data(), v.size(), SQLITE_STATIC, SQLITE_UTF8);
        ok = ok && sqlite3_step(st) == SQLITE_DONE;
        sqlite3_reset(st);
    }
    sqlite3_finalize(st);
    if (!ok) {
        w->fail("writing the header");
        return set(w->error_);
    }
    if (!w->exec("COMMIT")) return set(w->error_);
    syncDirectory(path);
    if (!prepareAll(w->db_, w->insert_, std::make_index_sequence<kStreamCount>{})) {
        w->fail("preparing statements");
        return set(w->error_);
    }
    return w;
}

LogWriter::~LogWriter() {
    for (auto* st : insert_)
        sqlite3_finalize(st);
    if (db_) sqlite3_close_v2(db_);  // an open transaction is rolled back: it was never complete
}

bool LogWriter::exec(const char* sql) {
    char* msg = nullptr;
    if (sqlite3_exec(db_, sql, nullptr, nullptr, &msg) == SQLITE_OK) return true;
    const std::string m = msg ? msg : sqlite3_errmsg(db_);
    sqlite3_free(msg);
    failed_ = true;
    error_ = "black box: " + path_ + ": " + m;
    return false;
}

bool LogWriter::fail(const std::string& what) {
    failed_ = true;
    error_ = "black box: " + path_ + ": " + what + ": " + sqlite3_errmsg(db_);
    return false;
}

bool LogWriter::begin() {
    if (in_transaction_) return true;
    if (!exec("BEGIN")) return false;
    in_transaction_ = true;
    return true;
}

bool LogWriter::append(const Record& r) {
    if (failed_ || !db_) return false;
    if (!begin()) return false;
    sqlite3_stmt* st = insert_[r.index()];
    const int brc = std::visit([&](const auto& x) { return detail::bindRecord(st, x); }, r);
    const int rc = brc == SQLITE_OK ? sqlite3_step(st) : brc;
    sqlite3_reset(st);
    sqlite3_clear_bindings(st);
    if (rc != SQLITE_DONE)
        return fail(std::string("writing a ") + streamName(streamOf(r)) + " record");
    ++pending_;
    return true;
}

bool LogWriter::commit() {
    if (failed_ || !db_) return false;
    if (!in_transaction_) return true;
    in_transaction_ = false;
    if (!exec("COMMIT")) {
        // SQLite may leave the transaction open after a failed COMMIT (e.g. SQLITE_FULL).
        if (!sqlite3_get_autocommit(db_)) sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
        return false;
    }
    records_ += pending_;
    pending_ = 0;
    ++transactions_;
    return true;
}

std::string LogWriter::mainFileBytes() const {
    if (!db_) return {};
    sqlite3_file* file = nullptr;
    sqlite3_int64 size = 0;
    if (sqlite3_file_control(db_, "main", SQLITE_FCNTL_FILE_POINTER, &file) != SQLITE_OK || !file ||
        !file->pMethods || file->pMethods->xFileSize(file, &size) != SQLITE_OK || size <= 0)
        return {};
    std::string bytes(static_cast<std::size_t>(size), '\0');
    if (file->pMethods->xRead(file, bytes.data(), static_cast<int>(size), 0) != SQLITE_OK)
        return {};
    return bytes;
}

bool LogWriter::close(double end_t) {
    if (failed_ || !db_) return false;
    bool ok = begin();
    sqlite3_stmt* st = nullptr;
    if (ok && sqlite3_prepare_v2(db_, "INSERT OR REPLACE INTO meta (key, value) VALUES (?, ?)", -1,
                                 &st, nullptr) == SQLITE_OK) {
        const std::string values[2] = {num(end_t), std::to_string(records_ + pending_)};
        const char* keys[2] = {"end_t", "records"};
        for (int i = 0; i < 2 && ok; ++i) {
            sqlite3_bind_text(st, 1, keys[i], -1, SQLITE_STATIC);
            sqlite3_bind_text(st, 2, values[i].c_str(), -1, SQLITE_TRANSIENT);
            ok = sqlite3_step(st) == SQLITE_DONE;
            sqlite3_reset(st);
        }
    } else {
        ok = false;
    }
    sqlite3_finalize(st);
    if (!ok) return failed_ ? false : fail("writing the end marker");
    if (!commit()) return false;
    for (auto*& s : insert_) {
        sqlite3_finalize(s);
        s = nullptr;
    }
    const int rc = sqlite3_close(db_);
    db_ = nullptr;
    if (rc != SQLITE_OK) {
        failed_ = true;
        error_ = "black box: " + path_ + ": closing: " + sqlite3_errstr(rc);
        return false;
    }
    return true;
}

}  // namespace kestrel::protocol::blackbox
