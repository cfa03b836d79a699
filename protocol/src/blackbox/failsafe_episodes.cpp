#include "kestrel/protocol/blackbox/failsafe_episodes.h"

#include <algorithm>

namespace kestrel::protocol::blackbox {

void FailsafeEpisodes::begin(double t, const std::string& name) {
    if (open_.count(name)) return;
    open_[name] = episodes_.size();
    episodes_.push_back(FailsafeEpisode{name, t, t, false, true});
}

void FailsafeEpisodes::end(double t, const std::string& name) {
    const auto it = open_.find(name);
    if (it == open_.end()) return;
    FailsafeEpisode& e = episodes_[it->second];
    e.end_s = std::max(t, e.start_s);
    e.open = false;
    open_.erase(it);
}

void FailsafeEpisodes::inFlight(double t, bool in_flight) {
    if (in_flight == in_flight_) return;
    in_flight_ = in_flight;
    for (const auto& [name, on] : flags_) {
        if (!on) continue;
        if (in_flight)
            begin(t, name);
        else
            end(t, name);
    }
}

void FailsafeEpisodes::flag(double t, const std::string& name, bool on) {
    bool& last = flags_[name];
    if (last == on) return;
    last = on;
    if (on && in_flight_)
        begin(t, name);
    else if (!on)
        end(t, name);
}

void FailsafeEpisodes::triggered(double t, const std::string& name) {
    episodes_.push_back(FailsafeEpisode{name, t, t, true, false});
}

void FailsafeEpisodes::finish(double t) {
    std::vector<std::string> running;
    for (const auto& [name, index] : open_)
        running.push_back(name);
    for (const auto& name : running) {
        const std::size_t i = open_[name];
        end(t, name);
        episodes_[i].open = true;
    }
}

std::vector<std::string> FailsafeEpisodes::names() const {
    std::vector<std::string> out;
    for (const FailsafeEpisode& e : episodes_)
        if (std::find(out.begin(), out.end(), e.name) == out.end()) out.push_back(e.name);
    return out;
}

}  // namespace kestrel::protocol::blackbox
