// PieEye as TEL carries it (protocol/RLLC.md §5.3: pie_slices, pie_src, pie_mode, pie_push), in
// the map widget's terms. A malformed key is dropped whole — no slices, Clear, no push — never
// half-taken: a wrong picture of what avoidance sees is worse than none. Pure, any thread.
#pragma once

#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

#include "kestrel/protocol/telemetry.h"
#include "kestrel/widgets/map_view.h"

namespace kestrel::station {

struct PieEyeTelemetry {
    std::vector<int> levels;  // per slice, 0–5; empty while PieEye is clear
    std::vector<widgets::MapView::PieSource> sources;
    widgets::MapView::PieAction action = widgets::MapView::PieAction::Clear;
    std::optional<double> push_rad;  // from the heading, anticlockwise
};

inline PieEyeTelemetry pieEyeTelemetry(const rllc::Telemetry& tel) {
    using Source = widgets::MapView::PieSource;
    using Action = widgets::MapView::PieAction;
    PieEyeTelemetry out;
    if (const auto slices = tel.extra.get("pie_slices")) {
        for (const char c : *slices) {
            if (c < '0' || c > '9') {
                out.levels.clear();
                break;
            }
            out.levels.push_back(c - '0');
        }
    }
    if (const auto src = tel.extra.get("pie_src")) {
        for (const char c : *src) {
            if (c != 's' && c != 'm' && c != 'u') {
                out.sources.clear();
                break;
            }
            out.sources.push_back(c == 's'   ? Source::Scan
                                  : c == 'm' ? Source::Map
                                             : Source::Unknown);
        }
    }
    if (const auto mode = tel.extra.get("pie_mode")) {
        if (*mode == "centre") out.action = Action::Centre;
        if (*mode == "stop") out.action = Action::Stop;
        if (*mode == "push") out.action = Action::Push;
    }
    const auto push = tel.extra.number("pie_push");
    if (out.action == Action::Push && push && std::isfinite(*push))
        out.push_rad = *push * std::numbers::pi / 180.0;
    return out;
}

}  // namespace kestrel::station
