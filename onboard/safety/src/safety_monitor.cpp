#include "kestrel/safety/safety_monitor.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace kestrel::safety {
namespace {

using control::EventLevel;
using control::FlightState;

std::string fmt(const char* f, double a, double b = 0) {
    char buf[200];
    std::snprintf(buf, sizeof buf, f, a, b);
    return buf;
}

bool airborne(FlightState s) {
    return s != FlightState::Landed && s != FlightState::EStop;
}

bool moving(FlightState s) {
    return s == FlightState::TakeOff || s == FlightState::Goto || s == FlightState::Vel;
}

}  // namespace

std::optional<std::string> validate(const SafetyConfig& c) {
    if (!(c.imu_timeout_s > 0) || !(c.lidar_timeout_s > 0) || !(c.sonar_timeout_s > 0) ||
        !(c.baro_timeout_s > 0))
        return "safety sensor timeouts must be > 0 s";
    if (!(c.reinit_interval_s > 0)) return "safety reinit_interval_s must be > 0 s";
    if (!(c.relocalise_after_s > 0) || !(c.restored_after_s > 0))
        return "safety relocalise_after_s and restored_after_s must be > 0 s";
    if (!(c.link_loss_land_s >= 0) || !std::isfinite(c.link_loss_land_s))
        return "safety link_loss_land_s must be >= 0 s";
    if (!(c.critical_battery_percent >= 0 && c.critical_battery_percent < c.low_battery_percent &&
          c.low_battery_percent < 100))
        return "safety needs 0 <= critical_battery_percent < low_battery_percent < 100";
    return std::nullopt;
}

const char* sensorLabel(Sensor s) {
    switch (s) {
        case Sensor::Imu:
            return "orientation sensor";
        case Sensor::Lidar:
            return "LiDAR";
        case Sensor::Sonar:
            return "sonar";
        case Sensor::Baro:
            return "barometer";
    }
    return "?";
}

const char* sensorKey(Sensor s) {
    switch (s) {
        case Sensor::Imu:
            return "imu";
        case Sensor::Lidar:
            return "lidar";
        case Sensor::Sonar:
            return "sonar";
        case Sensor::Baro:
            return "baro";
    }
    return "?";
}

SafetyMonitor::SafetyMonitor(const SafetyConfig& config) : config_(config) {
    if (auto e = validate(config)) throw std::invalid_argument(*e);
}

double SafetyMonitor::timeoutOf(Sensor s) const {
    switch (s) {
        case Sensor::Imu:
            return config_.imu_timeout_s;
        case Sensor::Lidar:
            return config_.lidar_timeout_s;
        case Sensor::Sonar:
            return config_.sonar_timeout_s;
        case Sensor::Baro:
            return config_.baro_timeout_s;
    }
    return 1;
}

std::optional<double> SafetyMonitor::age(Sensor s, double t) const {
    const auto& w = watch_[static_cast<int>(s)];
    if (!w.last_t) return std::nullopt;
    return t - *w.last_t;
}

bool SafetyMonitor::timedOut(Sensor s, double t) const {
    const auto a = age(s, t);
    return !a || *a > timeoutOf(s);
}

SafetyOutput SafetyMonitor::update(const sensors::SensorFrame& frame, const SafetyInput& in) {
    SafetyOutput out;
    const double t = frame.t;
    // Only plausible samples count as "the sensor talks": garbage (non-finite, or finite but
    // physically impossible: ImuValidator, the same test the flight stack drops them by) is a
    // timeout to both — Table 5.2's orientation-sensor response (level trim, re-initialise).
    if (frame.imu) {
        if (auto why = imu_check_.check(*frame.imu)) {
            if (!imu_garbage_) {
                imu_garbage_ = true;
                if (airborne(in.state)) out.failsafes.push_back("imu_garbage");
                out.events.push_back({t,
                                      airborne(in.state) ? EventLevel::Error : EventLevel::Warning,
                                      "orientation sensor implausible (" + *why +
                                          "): its samples are treated as missing"});
            }
        } else {
            if (imu_garbage_)
                out.events.push_back({t, EventLevel::Info, "orientation sensor plausible again"});
            imu_garbage_ = false;
            watch_[0].last_t = t;
        }
    }
    if (frame.lidar && !frame.lidar->range.empty()) watch_[1].last_t = t;
    if (frame.sonar) watch_[2].last_t = t;
    if (frame.baro && std::isfinite(frame.baro->height)) watch_[3].last_t = t;
    if (!start_t_) start_t_ = t;

    const bool up = airborne(in.state);
    if (up && !was_airborne_) home_ = in.position;  // the take-off point
    was_airborne_ = up;

    watchSensors(t, in, out);
    watchLocalisation(t, in, out);
    watchLink(t, in, out);
    watchBattery(t, in, out);
    return out;
}

void SafetyMonitor::watchSensors(double t, const SafetyInput& in, SafetyOutput& out) {
    const bool up = airborne(in.state);
    for (int i = 0; i < 4; ++i) {
        const Sensor s = static_cast<Sensor>(i);
        Watch& w = watch_[i];
        // A sensor never heard from counts from the first frame.
        const double silent = w.last_t ? t - *w.last_t : t - *start_t_;
        if (silent <= timeoutOf(s)) {
            if (w.timed_out) {
                out.events.push_back({t, EventLevel::Info,
                                      std::string(sensorLabel(s)) +
                                          " re-initialised: data again after " +
                                          fmt("%.1f s", w.silent_for)});
            }
            w.timed_out = false;
            w.attempts = 0;
            continue;
        }
        w.silent_for = silent;
        if (!w.timed_out) {
            w.timed_out = true;
            out.failsafes.push_back(std::string(sensorKey(s)) + "_timeout");
            const std::string what =
                std::string(sensorLabel(s)) + " timeout (no data for " + fmt("%.2f s)", silent);
            switch (s) {
                case Sensor::Imu:
                    // The flight stack levels the trim itself (Table 5.2); this is the notice.
                    out.events.push_back(
                        {t, up ? EventLevel::Error : EventLevel::Warning,
                         what + (up ? ": level trim, throttle just below hover" : "")});
                    break;
                case Sensor::Sonar:
                    if (up && in.state != control::FlightState::Land) {
                        out.commands.push_back({SafetyAction::Land});
                        out.events.push_back(
                            {t, EventLevel::Error,
                             what + ": controlled descent on the barometer, just below hover "
                                    "throttle for the last metre"});
                    } else {
                        out.events.push_back(
                            {t, up ? EventLevel::Error : EventLevel::Warning, what});
                    }
                    break;
                case Sensor::Lidar:
                    if (up && moving(in.state)) {
                        // Blind and unlocalised, the motion must not go on (nor a WAIT pass):
                        // flown on the IMU alone down a corridor it ended in a wall.
                        SafetyCommand hold{SafetyAction::Hold};
                        hold.cause = "LiDAR timeout";
                        out.commands.push_back(hold);
                    }
                    out.events.push_back(
                        {t, up ? EventLevel::Error : EventLevel::Warning,
                         what +
                             (up ? ": holding on the IMU (no localisation, PieEye blind)" : "")});
                    break;
                case Sensor::Baro:
                    out.events.push_back({t, EventLevel::Warning, what});
                    break;
            }
        }
        if (t - w.last_reinit_t >= config_.reinit_interval_s) {
            w.last_reinit_t = t;
            ++w.attempts;
            SafetyCommand c{SafetyAction::ReinitSensor};
            c.sensor = s;
            out.commands.push_back(c);
            out.events.push_back({t, EventLevel::Warning,
                                  std::string("re-initialising the ") + sensorLabel(s) +
                                      fmt(" (attempt %.0f)", w.attempts)});
        }
    }
}

void SafetyMonitor::watchLocalisation(double t, const SafetyInput& in, SafetyOutput& out) {
    if (!airborne(in.state)) {
        loc_bad_since_.reset();
        good_since_.reset();
        return;
    }
    if (!in.fix_arrived) return;  // no scans: the LiDAR watchdog's business, not a map problem
    if (in.fix_good) {
        // Restored only when good fixes last (a few matched scans among garbage are not).
        if (!good_since_) good_since_ = t;
        if (t - *good_since_ >= config_.restored_after_s) loc_bad_since_.reset();
        return;
    }
    good_since_.reset();
    if (!loc_bad_since_) loc_bad_since_ = t;
    if (t - *loc_bad_since_ >= config_.relocalise_after_s) {
        out.commands.push_back({SafetyAction::ResetSlam});
        out.failsafes.push_back("slam_reset");
        out.events.push_back(
            {t, EventLevel::Warning,
             fmt("localisation not restored after %.1f s: old map discarded, new map started at "
                 "the INS estimate",
                 t - *loc_bad_since_)});
        loc_bad_since_ = t;  // the new map gets the same grace
    }
}

void SafetyMonitor::watchLink(double t, const SafetyInput& in, SafetyOutput& out) {
    const bool up = airborne(in.state);
    if (!in.pilot_present || !up) {
        link_lost_since_.reset();
        countdown_ = false;
        return;
    }
    const bool present = *in.pilot_present;
    if (!present && !link_lost_since_) {
        link_lost_since_ = t;
        countdown_ = true;
        pilot_seen_back_ = false;
        reminded_ = false;
        out.failsafes.push_back("link_loss");
        if (in.state != control::FlightState::Land) out.commands.push_back({SafetyAction::Hold});
        out.events.push_back(
            {t, EventLevel::Warning,
             fmt("link lost: no pilot connected; holding, landing in %.0f s unless a pilot sends "
                 "a command",
                 config_.link_loss_land_s)});
    }
    if (!link_lost_since_) return;
    const double left = config_.link_loss_land_s - (t - *link_lost_since_);
    if (present && !pilot_seen_back_ && countdown_) {
        pilot_seen_back_ = true;
        out.events.push_back(
            {t, EventLevel::Warning,
             fmt("pilot connected: the link-loss landing goes ahead in %.0f s unless the pilot "
                 "sends a command",
                 std::max(left, 0.0))});
    }
    if (!present) pilot_seen_back_ = false;
    if (countdown_ && !reminded_ && config_.link_loss_land_s > 10 && left <= 10) {
        reminded_ = true;
        out.events.push_back({t, EventLevel::Warning, "link lost: landing in 10 s"});
    }
    if (countdown_ && left <= 0) {
        countdown_ = false;
        if (in.state != control::FlightState::Land) out.commands.push_back({SafetyAction::Land});
        out.events.push_back({t, EventLevel::Warning,
                              fmt("link lost for %.0f s: landing", config_.link_loss_land_s)});
    }
}

void SafetyMonitor::watchBattery(double t, const SafetyInput& in, SafetyOutput& out) {
    const bool up = airborne(in.state);
    if (returning_ && (!up || in.state == control::FlightState::Land)) returning_ = false;
    if (!in.battery_percent) return;
    const double pct = *in.battery_percent;
    if (pct <= config_.critical_battery_percent && !critical_battery_ && up) {
        critical_battery_ = true;
        low_battery_ = true;
        returning_ = false;
        out.failsafes.push_back("battery_critical");
        if (in.state != control::FlightState::Land) out.commands.push_back({SafetyAction::Land});
        out.events.push_back(
            {t, EventLevel::Error, fmt("battery critical (%.1f %%): landing now", pct)});
        return;
    }
    if (pct <= config_.low_battery_percent && !low_battery_ && up) {
        low_battery_ = true;
        out.failsafes.push_back("battery_low");
        if (in.state == control::FlightState::Land) {
            out.events.push_back(
                {t, EventLevel::Warning, fmt("battery low (%.1f %%): already landing", pct)});
            return;
        }
        SafetyCommand c{SafetyAction::ReturnHome};
        const Eigen::Vector3d home = home_.value_or(in.position);
        c.target = Eigen::Vector3d(home.x(), home.y(), in.position.z());
        out.commands.push_back(c);
        returning_ = true;
        out.events.push_back(
            {t, EventLevel::Warning,
             fmt("battery low (%.1f %%): returning to the take-off point to land", pct)});
        return;
    }
    if (returning_ && in.target_abandoned && in.state == control::FlightState::Hold) {
        // The way home is blocked: holding would only drain the battery to the critical level
        // away from home anyway, so land here, and say it is not the take-off point.
        returning_ = false;
        out.commands.push_back({SafetyAction::Land});
        out.events.push_back(
            {t, EventLevel::Error,
             "battery low: the return failed, " + *in.target_abandoned + "; landing here"});
        return;
    }
    if (returning_ && in.target_reached && in.state == control::FlightState::Hold) {
        returning_ = false;
        out.commands.push_back({SafetyAction::Land});
        out.events.push_back(
            {t, EventLevel::Warning, "battery low: over the take-off point, landing"});
    }
}

std::vector<control::FlightEvent> SafetyMonitor::onPilotCommand(double t) {
    std::vector<control::FlightEvent> events;
    if (link_lost_since_) {
        if (countdown_)
            events.push_back(
                {t, EventLevel::Info, "pilot command received: link-loss landing cancelled"});
        link_lost_since_.reset();
        countdown_ = false;
    }
    return events;
}

}  // namespace kestrel::safety
