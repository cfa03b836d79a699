#include "kestrel/server/log.h"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <mutex>

namespace kestrel::server {
namespace {

std::atomic<LogLevel> g_threshold{LogLevel::Info};
std::mutex g_mutex;

}  // namespace

std::string_view toString(LogLevel level) {
    switch (level) {
        case LogLevel::Debug:
            return "debug";
        case LogLevel::Info:
            return "info";
        case LogLevel::Warning:
            return "warning";
        case LogLevel::Error:
            return "error";
    }
    return "?";
}

std::optional<LogLevel> logLevelFromString(std::string_view text) {
    for (LogLevel l : {LogLevel::Debug, LogLevel::Info, LogLevel::Warning, LogLevel::Error}) {
        if (text == toString(l)) return l;
    }
    return std::nullopt;
}

void setLogThreshold(LogLevel level) {
    g_threshold.store(level, std::memory_order_relaxed);
}
LogLevel logThreshold() {
    return g_threshold.load(std::memory_order_relaxed);
}

std::string formatLogLine(long long unix_ms, LogLevel level, std::string_view source,
                          std::string_view text) {
    const std::time_t secs = static_cast<std::time_t>(unix_ms / 1000);
    std::tm tm{};
    localtime_r(&secs, &tm);
    char stamp[32];
    const std::size_t n = std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%S", &tm);
    char millis[8];
    std::snprintf(millis, sizeof millis, ".%03lld", unix_ms % 1000);
    std::string line;
    line.reserve(n + 16 + source.size() + text.size());
    line.append(stamp, n).append(millis).append(" [").append(toString(level)).append("] ");
    line.append(source).append(": ").append(text);
    return line;
}

void log(LogLevel level, std::string_view source, std::string_view text) {
    if (static_cast<int>(level) < static_cast<int>(logThreshold())) return;
    try {
        const auto now = std::chrono::system_clock::now();
        const long long ms =
            std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count();
        std::string line = formatLogLine(ms, level, source, text);
        line.push_back('\n');
        std::lock_guard lock(g_mutex);
        std::fputs(line.c_str(), stderr);
        std::fflush(stderr);
    } catch (...) {
        // Logging must never take the daemon down (e.g. bad_alloc while formatting).
    }
}

}  // namespace kestrel::server
