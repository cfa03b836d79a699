// The components that answer STATUS (RLLC.md: `STAT <component> state=... rate_hz=...`).
//
// Each component registers a name (one lower-case word, e.g. `server`, `telemetry`, `sim`) and a
// function returning its current key=values. By convention every report carries
//   state=ok|degraded|failed|off   and   rate_hz=<achieved loop rate, Hz; 0 = event-driven>
// (the registry adds `state=ok` / `rate_hz=0` when a report lacks them, so STAT lines are uniform).
//
// Threads: register before the server starts; reporters are called on the server's I/O thread
// and must therefore be thread-safe with respect to the component they describe (read atomics
// or take the component's own lock; never block).
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "kestrel/protocol/telemetry.h"

namespace kestrel::server {

class ComponentRegistry {
  public:
    using Reporter = std::function<rllc::KeyValues()>;

    // Throws std::invalid_argument for an empty or non-word name, a duplicate or an empty reporter.
    void add(std::string name, Reporter reporter);

    bool contains(std::string_view name) const;
    std::vector<std::string> names() const;  // in registration order

    // One report, with `state` and `rate_hz` guaranteed to come first.
    rllc::KeyValues report(std::string_view name) const;

  private:
    struct Entry {
        std::string name;
        Reporter reporter;
    };
    std::vector<Entry> entries_;
};

}  // namespace kestrel::server
