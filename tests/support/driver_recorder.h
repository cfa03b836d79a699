// DriverRecorder: what a driver's I/O part delivered in a test — its samples and its events, in
// arrival order, with counts and a readable dump for failure messages. `Callbacks` is the
// driver's callback struct, its sample callback first and its event callback second (the rest,
// such as the raw-bytes tap, left unset). `eventKindName(kind)` is found by argument lookup.
// Header-only; the callbacks run on the test's io_context thread, which also reads the record.
#pragma once

#include <string>
#include <vector>

namespace kestrel::testing {

template <class Sample, class Event, class Callbacks>
struct DriverRecorder {
    std::vector<Sample> samples;
    std::vector<Event> events;

    Callbacks callbacks() {
        Callbacks c{};
        c = {[this](const Sample& s) { samples.push_back(s); },
             [this](const Event& e) { events.push_back(e); }};
        return c;
    }
    template <class Kind>
    int count(Kind kind) const {
        int n = 0;
        for (const auto& e : events)
            n += e.kind == kind;
        return n;
    }
    template <class Kind>
    const Event* first(Kind kind) const {
        for (const auto& e : events)
            if (e.kind == kind) return &e;
        return nullptr;
    }
    std::string all() const {
        std::string text;
        for (const auto& e : events)
            text += std::string(eventKindName(e.kind)) + ": " + e.text + "\n";
        return text;
    }
};

}  // namespace kestrel::testing
