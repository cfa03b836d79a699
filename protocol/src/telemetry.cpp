// TEL, MSG and key=value fields (telemetry.h, RLLC.md §5).
#include "kestrel/protocol/telemetry.h"

#include <array>
#include <stdexcept>

namespace kestrel::rllc {
namespace {

bool validKey(std::string_view key) {
    if (key.empty()) return false;
    for (char c : key) {
        const bool ok = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '.';
        if (!ok) return false;
    }
    return true;
}

bool validValue(std::string_view value) {
    return !value.empty() && value.find_first_of(" =") == std::string_view::npos;
}

// Mandatory TEL keys in wire order, with the decimals they are sent with.
struct TelKey {
    std::string_view key;
    int decimals;
};
constexpr std::array<TelKey, 10> kTelNumbers{{
    {"t", 3},
    {"x", 3},
    {"y", 3},
    {"z", 3},
    {"roll", 2},
    {"pitch", 2},
    {"yaw", 2},
    {"tx", 3},
    {"ty", 3},
    {"tz", 3},
}};
constexpr int kBatteryDecimals = 1;

std::array<double*, 10> telFields(Telemetry& t) {
    return {&t.t, &t.x, &t.y, &t.z, &t.roll, &t.pitch, &t.yaw, &t.tx, &t.ty, &t.tz};
}

bool isMandatoryTelKey(std::string_view key) {
    if (key == "mode" || key == "battery") return true;
    for (const auto& k : kTelNumbers) {
        if (k.key == key) return true;
    }
    return false;
}

void setError(std::string* error, std::string text) {
    if (error != nullptr) *error = std::move(text);
}

}  // namespace

bool isValidKey(std::string_view key) {
    return validKey(key);
}

void KeyValues::set(std::string key, std::string value) {
    for (auto& [k, v] : items) {
        if (k == key) {
            v = std::move(value);
            return;
        }
    }
    items.emplace_back(std::move(key), std::move(value));
}

std::optional<std::string_view> KeyValues::get(std::string_view key) const {
    for (const auto& [k, v] : items) {
        if (k == key) return std::string_view(v);
    }
    return std::nullopt;
}

std::optional<double> KeyValues::number(std::string_view key) const {
    const auto v = get(key);
    if (!v) return std::nullopt;
    return parseNumber(*v);
}

std::optional<KeyValues> parseKeyValues(const std::vector<std::string>& tokens, std::size_t first,
                                        std::string* error) {
    KeyValues kv;
    for (std::size_t i = first; i < tokens.size(); ++i) {
        const std::string& tok = tokens[i];
        const std::string where = "field " + std::to_string(i + 1) + " '" + tok + "'";
        const auto eq = tok.find('=');
        if (eq == std::string::npos) {
            setError(error, where + " has no '='");
            return std::nullopt;
        }
        const std::string key = tok.substr(0, eq);
        const std::string value = tok.substr(eq + 1);
        if (!validKey(key)) {
            setError(error, where + ": key must be [a-z0-9_.]+");
            return std::nullopt;
        }
        if (!validValue(value)) {
            setError(error, where + ": value must be non-empty, without spaces or '='");
            return std::nullopt;
        }
        if (kv.get(key)) {
            setError(error, where + ": duplicate key '" + key + "'");
            return std::nullopt;
        }
        kv.items.emplace_back(key, value);
    }
    return kv;
}

std::vector<std::string> formatKeyValues(const KeyValues& kv) {
    std::vector<std::string> out;
    out.reserve(kv.items.size());
    for (const auto& [k, v] : kv.items) {
        if (!validKey(k) || !validValue(v)) {
            throw std::invalid_argument("formatKeyValues: invalid pair '" + k + "=" + v + "'");
        }
        out.push_back(k + "=" + v);
    }
    return out;
}

Message toMessage(const Telemetry& tel) {
    KeyValues kv;
    Telemetry copy = tel;
    const auto fields = telFields(copy);
    for (std::size_t i = 0; i < kTelNumbers.size(); ++i) {
        kv.items.emplace_back(std::string(kTelNumbers[i].key),
                              formatNumber(*fields[i], kTelNumbers[i].decimals));
    }
    kv.items.emplace_back("mode", tel.mode);
    kv.items.emplace_back("battery", formatNumber(tel.battery, kBatteryDecimals));
    for (const auto& [k, v] : tel.extra.items) {
        if (isMandatoryTelKey(k)) {
            throw std::invalid_argument("TEL extra key '" + k + "' clashes with a mandatory key");
        }
        kv.items.emplace_back(k, v);
    }
    return Message{"TEL", formatKeyValues(kv)};
}

std::optional<Telemetry> telemetryFromMessage(const Message& msg, std::string* error) {
    if (msg.verb != "TEL") {
        setError(error, "not a TEL message: " + msg.verb);
        return std::nullopt;
    }
    std::string kv_error;
    const auto kv = parseKeyValues(msg.args, 0, &kv_error);
    if (!kv) {
        setError(error, "TEL " + kv_error);
        return std::nullopt;
    }
    Telemetry tel;
    const auto fields = telFields(tel);
    for (std::size_t i = 0; i < kTelNumbers.size(); ++i) {
        const std::string_view key = kTelNumbers[i].key;
        const auto raw = kv->get(key);
        if (!raw) {
            setError(error, "TEL lacks mandatory key '" + std::string(key) + "'");
            return std::nullopt;
        }
        const auto value = parseNumber(*raw);
        if (!value) {
            setError(error, "TEL key '" + std::string(key) + "' is not a number: '" +
                                std::string(*raw) + "'");
            return std::nullopt;
        }
        *fields[i] = *value;
    }
    const auto mode = kv->get("mode");
    if (!mode) {
        setError(error, "TEL lacks mandatory key 'mode'");
        return std::nullopt;
    }
    tel.mode = std::string(*mode);
    const auto battery_raw = kv->get("battery");
    if (!battery_raw) {
        setError(error, "TEL lacks mandatory key 'battery'");
        return std::nullopt;
    }
    const auto battery = parseNumber(*battery_raw);
    if (!battery) {
        setError(error, "TEL key 'battery' is not a number: '" + std::string(*battery_raw) + "'");
        return std::nullopt;
    }
    tel.battery = *battery;
    for (const auto& [k, v] : kv->items) {
        if (!isMandatoryTelKey(k)) tel.extra.items.emplace_back(k, v);
    }
    return tel;
}

std::string_view toString(Level level) {
    switch (level) {
        case Level::Info:
            return "info";
        case Level::Warning:
            return "warning";
        case Level::Error:
            return "error";
        case Level::Fatal:
            return "fatal";
    }
    return "info";
}

std::optional<Level> levelFromString(std::string_view text) {
    for (Level l : {Level::Info, Level::Warning, Level::Error, Level::Fatal}) {
        if (toString(l) == text) return l;
    }
    return std::nullopt;
}

Message toMessage(const LogMessage& msg) {
    return Message{"MSG", {std::string(toString(msg.level)), msg.source, msg.text}};
}

std::optional<LogMessage> logMessageFromMessage(const Message& msg, std::string* error) {
    if (msg.verb != "MSG") {
        setError(error, "not a MSG message: " + msg.verb);
        return std::nullopt;
    }
    if (msg.args.size() != 3) {
        setError(error, "MSG expects 3 fields (level source text), got " +
                            std::to_string(msg.args.size()));
        return std::nullopt;
    }
    const auto level = levelFromString(msg.args[0]);
    if (!level) {
        setError(error, "MSG level '" + msg.args[0] + "' is not one of info|warning|error|fatal");
        return std::nullopt;
    }
    if (msg.args[1].empty() || msg.args[1].find(' ') != std::string::npos) {
        setError(error, "MSG source must be one word");
        return std::nullopt;
    }
    return LogMessage{*level, msg.args[1], msg.args[2]};
}

}  // namespace kestrel::rllc
