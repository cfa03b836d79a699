// The JSON writers' shared rules (the flight report, kestrel-tool's --json outputs), so that every
// file they write is valid JSON that any reader accepts.
//
// figure(v[, decimals]): one measured figure as a JSON value.
//   - finite: a JSON number, rounded to `decimals` places when given (the figure's precision: a
//     report keeps its fixed decimals, not noise digits);
//   - NaN or ±inf: null. A figure that was not measured or is undefined (no samples, no accepted
//     SLAM fix, a ratio to something not run) is NaN in the writers' structs and null in the
//     file, never 0 (which would read as a measurement) and never `nan` (not JSON).
//   nlohmann::json would dump a non-finite double as null anyway; making it null here already
//   makes is_null() true in memory and says so where the figure is written.
// dump(j[, indent]): the text of `j`; invalid UTF-8 in a string (a scenario name, a log path) is
//   replaced by U+FFFD instead of throwing (nlohmann's default), so a report is always written.
#pragma once

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

namespace kestrel::onboard {

using Json = nlohmann::ordered_json;  // keys in the order written: the files' documented order

inline Json figure(double v) {
    if (!std::isfinite(v)) return nullptr;
    return v;
}

inline Json figure(double v, int decimals) {
    if (!std::isfinite(v)) return nullptr;
    const double scale = std::pow(10.0, decimals);
    const double rounded = std::round(v * scale) / scale + 0.0;  // + 0.0: never "-0.0"
    return std::isfinite(rounded) ? rounded : v;                 // too large to scale: as it is
}

inline std::string dump(const Json& j, int indent = -1) {
    return j.dump(indent, ' ', false, Json::error_handler_t::replace);
}

}  // namespace kestrel::onboard
