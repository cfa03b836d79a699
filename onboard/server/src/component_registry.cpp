#include "kestrel/server/component_registry.h"

#include <algorithm>
#include <stdexcept>

namespace kestrel::server {
namespace {

bool isComponentName(std::string_view name) {
    if (name.empty()) return false;
    return std::all_of(name.begin(), name.end(), [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '.';
    });
}

}  // namespace

void ComponentRegistry::add(std::string name, Reporter reporter) {
    if (!isComponentName(name)) {
        throw std::invalid_argument("component name '" + name + "' must match [a-z0-9_.]+");
    }
    if (contains(name)) throw std::invalid_argument("component '" + name + "' registered twice");
    if (!reporter) throw std::invalid_argument("component '" + name + "' has no reporter");
    entries_.push_back({std::move(name), std::move(reporter)});
}

bool ComponentRegistry::contains(std::string_view name) const {
    return std::any_of(entries_.begin(), entries_.end(),
                       [&](const Entry& e) { return e.name == name; });
}

std::vector<std::string> ComponentRegistry::names() const {
    std::vector<std::string> out;
    out.reserve(entries_.size());
    for (const auto& e : entries_)
        out.push_back(e.name);
    return out;
}

rllc::KeyValues ComponentRegistry::report(std::string_view name) const {
    for (const auto& e : entries_) {
        if (e.name != name) continue;
        const rllc::KeyValues raw = e.reporter();
        rllc::KeyValues out;
        out.set("state", std::string(raw.get("state").value_or("ok")));
        out.set("rate_hz", std::string(raw.get("rate_hz").value_or("0")));
        for (const auto& [k, v] : raw.items) {
            if (k != "state" && k != "rate_hz") out.set(k, v);
        }
        return out;
    }
    throw std::out_of_range("no component named '" + std::string(name) + "'");
}

}  // namespace kestrel::server
