// FlightLoop's STATUS components: slam, control, loop, safety, actuator (RLLC.md §5.4).
#include <cmath>

#include "flight_loop.h"

#include "kestrel/control/loop_terms.h"
#include "kestrel/protocol/percentile.h"

namespace kestrel::daemon {
namespace {

// A STAT value holds no spaces and no '=' (RLLC.md §2): "no data for 1.2 s" → "no_data_for_1.2_s".
std::string token(std::string text) {
    for (char& c : text) {
        if (c == ' ' || c == '\t') c = '_';
        if (c == '=') c = ':';
    }
    return text.empty() ? "-" : text;
}

}  // namespace

void FlightLoop::addComponents(server::ComponentRegistry& components) {
    components.add("slam", [this] {
        const SlamStats s = stack_.slamStats();
        rllc::KeyValues kv;
        const VehicleSnapshot v = stack_.snapshot();
        kv.set("state", s.scans == 0 ? "off" : (v.coasting ? "degraded" : "ok"));
        kv.set("rate_hz", "40");
        kv.set("mode", stack_.config().slam_mode);
        kv.set("scans", std::to_string(s.scans));
        kv.set("accepted", std::to_string(s.accepted));
        kv.set("degenerate", std::to_string(s.degenerate));
        kv.set("map_points", std::to_string(s.map_points));
        // Absent before the first scan: not measured is not 0 ms.
        if (const double m = protocol::median(s.update_ms); std::isfinite(m))
            kv.set("update_ms_median", rllc::formatNumber(m, 3));
        // The SLAM thread: scans it never matched (a newer one came while it was busy), fixes
        // that reached the estimator later than the nominal latency (vehicle_stack.h).
        kv.set("dropped", std::to_string(s.dropped));
        kv.set("late", std::to_string(s.late));
        return kv;
    });
    components.add("control", [this] {
        const VehicleSnapshot v = stack_.snapshot();
        const control::ControlTerms terms = stack_.controlTerms();
        rllc::KeyValues kv;
        kv.set("state", "ok");
        kv.set("rate_hz", "100");
        kv.set("controller", v.controller);
        kv.set("mode", control::flightStateName(v.state));
        kv.set("height_src", v.height_source);
        // Every active loop: <loop>_p _i _d _out (loop_terms.h names them).
        for (const auto& l : control::activeLoops(terms)) {
            const std::string name = l.loop;
            kv.set(name + "_p", rllc::formatNumber(l.p, 4));
            kv.set(name + "_i", rllc::formatNumber(l.i, 4));
            kv.set(name + "_d", rllc::formatNumber(l.d, 4));
            kv.set(name + "_out", rllc::formatNumber(l.out, 4));
        }
        kv.set("hover", rllc::formatNumber(terms.hover, 4));
        return kv;
    });

    // The control loop's wall-clock timing over its last iterations (loop_timing.h).
    components.add("loop", [this] {
        const LoopTimingStats s = loop_timing_.stats();
        rllc::KeyValues kv;
        kv.set("state", s.samples == 0 ? "off" : "ok");
        kv.set("rate_hz", rllc::formatNumber(1.0 / source_->period(), 1));
        kv.set("window", std::to_string(s.samples));
        kv.set("iterations", std::to_string(s.total));
        kv.set("exec_us_p50", rllc::formatNumber(s.exec_us_p50, 1));
        kv.set("exec_us_p99", rllc::formatNumber(s.exec_us_p99, 1));
        kv.set("exec_us_max", rllc::formatNumber(s.exec_us_max, 1));
        kv.set("period_us_p50", rllc::formatNumber(s.period_us_p50, 1));
        if (s.nominal_period_us) {
            kv.set("nominal_period_us", rllc::formatNumber(*s.nominal_period_us, 1));
            kv.set("jitter_us_p50", rllc::formatNumber(s.jitter_us_p50, 1));
            kv.set("jitter_us_p99", rllc::formatNumber(s.jitter_us_p99, 1));
            kv.set("jitter_us_max", rllc::formatNumber(s.jitter_us_max, 1));
            kv.set("late_us_p99", rllc::formatNumber(s.late_us_p99, 1));
            kv.set("late_us_max", rllc::formatNumber(s.late_us_max, 1));
        }
        return kv;
    });

    components.add("safety", [this] {
        rllc::KeyValues kv;
        std::string failing;
        for (const auto& r : stack_.checklist()) {
            if (r.failure) failing += (failing.empty() ? "" : ",") + r.name;
        }
        kv.set("state", failing.empty() ? "ok" : "degraded");
        kv.set("rate_hz", "400");
        kv.set("checklist", failing.empty() ? "good-to-go" : "not-good-to-go");
        kv.set("items", std::to_string(stack_.checklistSize()));
        if (!failing.empty()) kv.set("failing", failing);
        kv.set("link",
               !link_monitor_ || mission_ ? "unmonitored" : (stack_.linkLost() ? "lost" : "ok"));
        kv.set("link_loss_land_s", rllc::formatNumber(config_.link_loss_land_s, 1));
        kv.set("low_battery_percent", rllc::formatNumber(config_.low_battery_percent, 1));
        kv.set("slam_resets", std::to_string(stack_.slamResets()));
        std::lock_guard lock(mutex_);
        for (int i = 0; i < 4; ++i)
            kv.set(std::string("reinit_") + safety::sensorKey(static_cast<safety::Sensor>(i)),
                   std::to_string(reinit_counts_[static_cast<std::size_t>(i)]));
        return kv;
    });

    components.add("actuator", [this] {
        const sensors::ActuatorHealth h = actuator_->health();
        rllc::KeyValues kv;
        kv.set("state", h.ok ? "ok" : "degraded");
        kv.set("name", h.name);
        if (!h.ok) kv.set("detail", token(h.detail));
        return kv;
    });

    // One component per device behind the source (real drivers; none for the simulator in
    // process): what the station's Devices panel shows.
    for (const sensors::DeviceStatus& d : source_->devices()) {
        const std::string sensor = d.sensor;
        components.add(sensor, [this, sensor] {
            rllc::KeyValues kv;
            for (const sensors::DeviceStatus& s : source_->devices()) {
                if (s.sensor != sensor) continue;
                kv.set("state", s.state == "ok"           ? "ok"
                                : s.state == "connecting" ? "off"
                                                          : "degraded");
                kv.set("rate_hz", rllc::formatNumber(s.rate_hz, 1));
                kv.set("link", s.state);
                kv.set("driver", s.driver);
                kv.set("endpoint", token(s.endpoint));
                if (!s.model.empty()) kv.set("model", token(s.model));
                if (!s.firmware.empty()) kv.set("firmware", token(s.firmware));
                if (!s.serial.empty()) kv.set("serial", token(s.serial));
                kv.set("samples", std::to_string(s.samples));
                kv.set("errors", std::to_string(s.errors));
                if (!s.last_sample.empty()) kv.set("last", token(s.last_sample));
                if (!s.last_error.empty()) kv.set("last_error", token(s.last_error));
            }
            return kv;
        });
    }
}

}  // namespace kestrel::daemon
