#include "kestrel/safety/battery_monitor.h"

#include <cmath>
#include <cstdio>
#include <utility>

namespace kestrel::safety {

bool plausible(const sensors::BatterySample& s) {
    const bool volts = std::isfinite(s.voltage) && s.voltage > 0 && s.voltage <= 100;
    const bool amps = std::isfinite(s.current) && std::abs(s.current) <= 1000;
    const bool charge = std::isnan(s.percent) || (s.percent >= 0 && s.percent <= 100);
    return volts && amps && charge;
}

void BatteryMonitor::update(double t, const std::optional<sensors::BatterySample>& sample) {
    if (sample) {
        if (plausible(*sample)) {
            last_ = sample;
        } else {
            ++rejected_;
            if (t - last_notice_t_ >= config_.notice_interval_s) {
                last_notice_t_ = t;
                char buf[160];
                std::snprintf(buf, sizeof buf,
                              "battery monitor: implausible sample ignored (%.3g V, %.3g A, "
                              "%.3g %%; %zu so far)",
                              sample->voltage, sample->current, sample->percent, rejected_);
                events_.push_back({t, control::EventLevel::Warning, buf});
            }
        }
    }
    if (!last_) return;
    const bool now_fresh = t - last_->t <= config_.timeout_s;
    if (fresh_ && !now_fresh) {
        char buf[160];
        std::snprintf(buf, sizeof buf,
                      "battery monitor silent for %.1f s: no voltage compensation, and the "
                      "low-battery failsafe cannot act",
                      t - last_->t);
        events_.push_back({t, control::EventLevel::Warning, buf});
        lost_ = true;
    } else if (!fresh_ && now_fresh && lost_) {
        events_.push_back({t, control::EventLevel::Info, "battery monitor back"});
        lost_ = false;
    }
    fresh_ = now_fresh;
}

std::optional<double> BatteryMonitor::voltage() const {
    if (!last_ || !fresh_) return std::nullopt;
    return last_->voltage;
}

std::optional<double> BatteryMonitor::percent() const {
    if (!last_ || !fresh_ || std::isnan(last_->percent)) return std::nullopt;
    return last_->percent;
}

std::optional<std::string> BatteryMonitor::problem(double t) const {
    if (!last_) return std::nullopt;
    if (!fresh_) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "no reading for %.1f s", t - last_->t);
        return std::string(buf);
    }
    if (std::isnan(last_->percent)) return std::string("state of charge unknown");
    return std::nullopt;
}

const char* BatteryMonitor::state() const {
    if (!last_) return "none";
    if (!fresh_) return "stale";
    return std::isnan(last_->percent) ? "unknown" : "ok";
}

std::vector<control::FlightEvent> BatteryMonitor::takeEvents() {
    return std::exchange(events_, {});
}

}  // namespace kestrel::safety
