// The number after `"key":` in a JSON text (a daemon's --report, a tool's --json line), for the
// integration tests that read one figure without a JSON library; NaN when the key is absent or
// its value is not a number (null).
#pragma once

#include <cmath>
#include <cstdlib>
#include <string>

namespace kestrel::testing {

inline double number(const std::string& json, const std::string& key) {
    const auto at = json.find("\"" + key + "\":");
    if (at == std::string::npos) return std::nan("");
    const char* start = json.c_str() + at + key.size() + 3;  // strtod skips the space
    char* end = nullptr;
    const double v = std::strtod(start, &end);
    return end == start ? std::nan("") : v;
}

}  // namespace kestrel::testing
