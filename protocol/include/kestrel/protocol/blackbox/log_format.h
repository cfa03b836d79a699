// Black-box log files: identification, names and the default folder (BLACKBOX.md). Pure.
#pragma once

#include <cstdint>
#include <ctime>
#include <string>

namespace kestrel::protocol::blackbox {

// PRAGMA application_id of every log: "KBB1" in ASCII.
inline constexpr std::int32_t kApplicationId = 0x4B424231;
inline constexpr const char* kFileExtension = ".kbb";

// The write-ahead log that holds a log's data: PATH + "-wal".
inline std::string walPath(const std::string& log) {
    return log + "-wal";
}

// "kestrel-YYYYMMDD-HHMMSS.kbb" for the UTC time `unix_s` (s since 1970).
std::string logFileName(std::time_t unix_s);

// $HOME/.local/share/kestrel/blackbox (or ./kestrel-blackbox when home is empty).
std::string defaultLogDirectory(const std::string& home);

}  // namespace kestrel::protocol::blackbox
