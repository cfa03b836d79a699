// ChangeTracker: turns states sampled every control cycle into black-box `event` records, one per
// change — flight state, height source, failsafe flags — so a log says when the vehicle went from
// HOLD to LAND, or when the IMU failsafe fired and cleared, without scanning other streams.
//
// observe(kind, name, value) compares `value` with the last one seen for (kind, name): the first
// observation of a name is a change from "" (the log starts with every state's initial value),
// later ones only when the value differs. The detail reads "<old> -> <new>" (just "<new>" for the
// first). Pure: no clock, no I/O; the caller stamps and records the events.
// Threads: not thread-safe; one owner (the sim/control thread).
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "kestrel/protocol/blackbox/records.h"

namespace kestrel::blackbox {

class ChangeTracker {
  public:
    // Returns true (and appends an EventRecord with t = `t` to `out`) when the value changed.
    bool observe(double t, const std::string& kind, const std::string& name,
                 const std::string& value, std::vector<protocol::blackbox::EventRecord>& out) {
        auto [it, first] = last_.try_emplace({kind, name}, value);
        if (!first && it->second == value) return false;
        std::string detail = first ? value : it->second + " -> " + value;
        it->second = value;
        out.push_back(protocol::blackbox::EventRecord{t, kind, name, std::move(detail)});
        return true;
    }
    // A flag: "on" / "off". (Its own name: a const char* value would bind to a bool overload.)
    bool observeFlag(double t, const std::string& kind, const std::string& name, bool value,
                     std::vector<protocol::blackbox::EventRecord>& out) {
        return observe(t, kind, name, std::string(value ? "on" : "off"), out);
    }

  private:
    std::map<std::pair<std::string, std::string>, std::string> last_;
};

}  // namespace kestrel::blackbox
