// Levelled, timestamped logging to stderr for the onboard daemon.
//
// Format: `2024-05-01T12:34:56.789 [warning] Server: text` (local time, milliseconds).
// Threads: every function is thread-safe; one line is written with one locked fputs, so lines
// from different threads never interleave. Logging never throws.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace kestrel::server {

enum class LogLevel { Debug, Info, Warning, Error };

std::string_view toString(LogLevel level);
// "debug" | "info" | "warning" | "error" (exact, lower case); nullopt otherwise.
std::optional<LogLevel> logLevelFromString(std::string_view text);

// Lines below the threshold are discarded. Default: Info.
void setLogThreshold(LogLevel level);
LogLevel logThreshold();

// Formats one log line (without '\n'); pure, for tests. `unix_ms` is milliseconds since the epoch.
std::string formatLogLine(long long unix_ms, LogLevel level, std::string_view source,
                          std::string_view text);

void log(LogLevel level, std::string_view source, std::string_view text);

inline void logDebug(std::string_view source, std::string_view text) {
    log(LogLevel::Debug, source, text);
}
inline void logInfo(std::string_view source, std::string_view text) {
    log(LogLevel::Info, source, text);
}
inline void logWarning(std::string_view source, std::string_view text) {
    log(LogLevel::Warning, source, text);
}
inline void logError(std::string_view source, std::string_view text) {
    log(LogLevel::Error, source, text);
}

}  // namespace kestrel::server
