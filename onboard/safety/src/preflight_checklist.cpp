#include "kestrel/safety/preflight_checklist.h"

namespace kestrel::safety {

void PreflightChecklist::add(std::string name, Check check) {
    items_.push_back({std::move(name), std::move(check), {}});
}

void PreflightChecklist::setDetail(const std::string& name, std::string detail) {
    for (auto& item : items_) {
        if (item.name == name) item.detail = std::move(detail);
    }
}

std::string PreflightChecklist::detailOf(const std::string& name) const {
    for (const auto& item : items_) {
        if (item.name == name && !item.detail.empty()) return " (" + item.detail + ")";
    }
    return {};
}

std::vector<PreflightChecklist::Result> PreflightChecklist::evaluate() const {
    std::vector<Result> out;
    out.reserve(items_.size());
    for (const auto& item : items_)
        out.push_back({item.name, item.check()});
    return out;
}

std::optional<std::string> PreflightChecklist::firstFailure() const {
    for (const auto& item : items_) {
        if (auto why = item.check()) return item.name + ": " + *why;
    }
    return std::nullopt;
}

std::vector<control::FlightEvent> PreflightChecklist::update(double t) {
    using control::EventLevel;
    std::vector<control::FlightEvent> events;
    if (!started_) {
        started_ = t;
        events.push_back({t, EventLevel::Info,
                          "CheckList - Please wait. Testing all " + std::to_string(items_.size()) +
                              " registered items"});
    }
    const std::vector<Result> results = evaluate();
    std::string failures, names;  // names: the failing set (the reasons' figures change)
    for (const auto& r : results) {
        if (!r.failure) continue;
        if (!failures.empty()) failures += "; ";
        failures += r.name + ": " + *r.failure + detailOf(r.name);
        names += r.name + ";";
    }
    if (failures.empty()) {
        if (!good_) {
            for (const auto& r : results)
                events.push_back(
                    {t, EventLevel::Info, "CheckList - " + r.name + ": ok" + detailOf(r.name)});
            events.push_back({t, EventLevel::Info, "CheckList - Good-to-Go"});
        }
        good_ = true;
        reported_failures_.clear();
        return events;
    }
    const bool was_good = good_;
    good_ = false;
    if ((was_good || t - *started_ >= grace_s_) && names != reported_failures_) {
        reported_failures_ = names;
        events.push_back({t, EventLevel::Warning, "CheckList - Not Good-to-Go: " + failures});
    }
    return events;
}

}  // namespace kestrel::safety
