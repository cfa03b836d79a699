// Typed RLLC messages that carry state: TEL (telemetry), MSG (messenger), and key=value fields
// in general (STATUS replies use them too). Units: m, m/s, s, degrees, percent.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "kestrel/protocol/message.h"

namespace kestrel::rllc {

// True when `key` matches [a-z0-9_.]+ (the key syntax of every key=value field).
bool isValidKey(std::string_view key);

// Ordered key=value pairs. Keys are [a-z0-9_.]+; values contain no spaces or '='.
struct KeyValues {
    std::vector<std::pair<std::string, std::string>> items;

    void set(std::string key, std::string value);  // replaces an existing key
    std::optional<std::string_view> get(std::string_view key) const;
    std::optional<double> number(std::string_view key) const;
};

// Parses tokens[first..] as key=value (keys distinct, values non-empty); on error returns nullopt and sets `error` (e.g. "field 3 'x' has no '='").
std::optional<KeyValues> parseKeyValues(const std::vector<std::string>& tokens, std::size_t first,
                                        std::string* error);
std::vector<std::string> formatKeyValues(const KeyValues& kv);

// TEL: the vehicle's state, pushed at >= 20 Hz to every authenticated client.
struct Telemetry {
    double t = 0;                            // s since the daemon started
    double x = 0, y = 0, z = 0;              // m, world frame (z up, take-off point origin)
    double roll = 0, pitch = 0, yaw = 0;     // deg; yaw anticlockwise from +x seen from above
    double tx = 0, ty = 0, tz = 0;           // m, current target
    std::string mode = "landed";             // landed | takeoff | hold | goto | vel | land | estop ...
    double battery = 100;                    // %
    KeyValues extra;                         // further keys, passed through unchanged

    bool operator==(const Telemetry&) const = default;
};

// Numbers are written with fixed decimals: t and positions 3, angles 2, battery 1 (RLLC.md §5).
// Throws std::invalid_argument when a value is not finite or an `extra` key is a mandatory one.
Message toMessage(const Telemetry& tel);
// Requires every mandatory key with a valid number; unknown keys go to `extra`.
std::optional<Telemetry> telemetryFromMessage(const Message& msg, std::string* error);

enum class Level { Info, Warning, Error, Fatal };
std::string_view toString(Level level);
std::optional<Level> levelFromString(std::string_view text);

// MSG <level> <source> <text>: the messenger. `source` is one word (e.g. Server, Safety).
struct LogMessage {
    Level level = Level::Info;
    std::string source;
    std::string text;

    bool operator==(const LogMessage&) const = default;
};

Message toMessage(const LogMessage& msg);
std::optional<LogMessage> logMessageFromMessage(const Message& msg, std::string* error);

// bool operator== for KeyValues, used by Telemetry's defaulted comparison.
inline bool operator==(const KeyValues& a, const KeyValues& b) { return a.items == b.items; }

}  // namespace kestrel::rllc
