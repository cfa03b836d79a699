// Internal: maps the record structs of records.h onto SQLite tables (one table per stream, one
// column per field, in field order) — CREATE/INSERT/SELECT text, binding and reading a row.
// Column types: double → REAL (NaN is stored as NULL, read back as NaN), int64/bool → INTEGER,
// text → TEXT, float vector → BLOB of float32 little-endian, byte vector → BLOB as is.
#pragma once

#include <sqlite3.h>

#include <bit>
#include <cstring>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include "kestrel/protocol/blackbox/records.h"

namespace kestrel::protocol::blackbox::detail {

static_assert(std::endian::native == std::endian::little,
              "the LiDAR blob is float32 little-endian; add byte swapping for this target");

template <class T>
constexpr const char* sqlType() {
    if constexpr (std::is_same_v<T, double>)
        return "REAL";
    else if constexpr (std::is_same_v<T, std::int64_t> || std::is_same_v<T, bool>)
        return "INTEGER";
    else if constexpr (std::is_same_v<T, std::string>)
        return "TEXT";
    else
        return "BLOB";
}

template <class R>
std::string createSql() {
    std::string s = std::string("CREATE TABLE ") + R::kStream + " (";
    bool first = true;
    forEachField<R>([&](const auto& f) {
        using T = std::decay_t<decltype(std::declval<R>().*(f.member))>;
        s += (first ? "" : ", ") + std::string(f.name) + " " + sqlType<T>();
        first = false;
    });
    return s + ")";
}

template <class R>
std::string columnList() {
    std::string s;
    forEachField<R>([&](const auto& f) { s += (s.empty() ? "" : ", ") + std::string(f.name); });
    return s;
}

template <class R>
std::string insertSql() {
    std::string q;
    for (std::size_t i = 0; i < fieldCount<R>(); ++i)
        q += i ? ", ?" : "?";
    return std::string("INSERT INTO ") + R::kStream + " (" + columnList<R>() + ") VALUES (" + q +
           ")";
}

// Rows in insertion order (rowid), which is the order record() was called in. A column the
// table lacks (`present(name)` false: a log of an older format) is selected as NULL, which
// readRecord() turns into NaN / 0 / "".
template <class R, class Present>
std::string selectSql(const Present& present) {
    std::string s;
    forEachField<R>([&](const auto& f) {
        s += s.empty() ? "" : ", ";
        s += present(f.name) ? std::string(f.name) : "NULL AS " + std::string(f.name);
    });
    return "SELECT " + s + " FROM " + R::kStream + " ORDER BY rowid";
}

inline int bindValue(sqlite3_stmt* st, int i, double v) {
    return sqlite3_bind_double(st, i, v);
}
inline int bindValue(sqlite3_stmt* st, int i, std::int64_t v) {
    return sqlite3_bind_int64(st, i, v);
}
inline int bindValue(sqlite3_stmt* st, int i, bool v) {
    return sqlite3_bind_int(st, i, v ? 1 : 0);
}
inline int bindValue(sqlite3_stmt* st, int i, const std::string& v) {
    return sqlite3_bind_text64(st, i, v.data(), v.size(), SQLITE_STATIC, SQLITE_UTF8);
}
inline int bindValue(sqlite3_stmt* st, int i, const std::vector<float>& v) {
    return sqlite3_bind_blob64(st, i, v.data(), v.size() * sizeof(float), SQLITE_STATIC);
}
inline int bindValue(sqlite3_stmt* st, int i, const std::vector<std::uint8_t>& v) {
    // An empty chunk binds a zero-length BLOB, not NULL (a null data pointer would be NULL).
    static constexpr std::uint8_t kNone = 0;
    return sqlite3_bind_blob64(st, i, v.empty() ? &kNone : v.data(), v.size(), SQLITE_STATIC);
}

// Binds every field of r to st's parameters 1..n. Returns the first error code or SQLITE_OK.
template <class R>
int bindRecord(sqlite3_stmt* st, const R& r) {
    int i = 0, rc = SQLITE_OK;
    forEachField<R>([&](const auto& f) {
        const int c = bindValue(st, ++i, r.*(f.member));
        if (rc == SQLITE_OK) rc = c;
    });
    return rc;
}

inline void readValue(sqlite3_stmt* st, int i, double& v) {
    v = sqlite3_column_type(st, i) == SQLITE_NULL ? std::numeric_limits<double>::quiet_NaN()
                                                  : sqlite3_column_double(st, i);
}
inline void readValue(sqlite3_stmt* st, int i, std::int64_t& v) {
    v = sqlite3_column_int64(st, i);
}
inline void readValue(sqlite3_stmt* st, int i, bool& v) {
    v = sqlite3_column_int64(st, i) != 0;
}
inline void readValue(sqlite3_stmt* st, int i, std::string& v) {
    const auto* p = sqlite3_column_text(st, i);
    v.assign(p ? reinterpret_cast<const char*>(p) : "",
             static_cast<std::size_t>(sqlite3_column_bytes(st, i)));
}
inline void readValue(sqlite3_stmt* st, int i, std::vector<float>& v) {
    const void* p = sqlite3_column_blob(st, i);
    const auto n = static_cast<std::size_t>(sqlite3_column_bytes(st, i)) / sizeof(float);
    v.resize(n);
    if (n) std::memcpy(v.data(), p, n * sizeof(float));
}

inline void readValue(sqlite3_stmt* st, int i, std::vector<std::uint8_t>& v) {
    const auto* p = static_cast<const std::uint8_t*>(sqlite3_column_blob(st, i));
    const auto n = static_cast<std::size_t>(sqlite3_column_bytes(st, i));
    v.assign(p, p + (p ? n : 0));
}

template <class R>
R readRecord(sqlite3_stmt* st) {
    R r;
    int i = 0;
    forEachField<R>([&](const auto& f) { readValue(st, i++, r.*(f.member)); });
    return r;
}

}  // namespace kestrel::protocol::blackbox::detail
