#include "sim_backend.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "kestrel/blackbox/sim_records.h"
#include "kestrel/control/loop_terms.h"
#include "kestrel/protocol/message.h"
#include "kestrel/protocol/stream_codec.h"
#include "kestrel/sim/scenario_config.h"
#include "sim_pacer.h"
#include "thread_priority.h"

namespace kestrel::daemon {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;
constexpr double kDegToRad = std::numbers::pi / 180.0;
// A mission that has not finished after this much simulated time has failed.
constexpr double kMissionTimeLimitS = 1800;

sim::SimulatorConfig configFor(const sim::Scenario& scenario, const Options& options) {
    sim::SimulatorConfig base;
    for (const auto& f : options.sim_faults) {
        sim::ScheduledFault fault;
        fault.sensor = f.sensor;
        fault.kind = f.kind;
        fault.start = f.at;
        base.faults.faults.push_back(fault);
    }
    base.battery.initial_charge = options.battery_start_percent / 100.0;
    return sim::simulatorConfigFor(scenario, options.sim_seed, base);
}

rllc::Level levelFor(sim::EventLevel level) {
    switch (level) {
        case sim::EventLevel::Info:
            return rllc::Level::Info;
        case sim::EventLevel::Warning:
            return rllc::Level::Warning;
        case sim::EventLevel::Error:
            return rllc::Level::Error;
        case sim::EventLevel::Fatal:
            return rllc::Level::Fatal;
    }
    return rllc::Level::Info;
}

rllc::Level levelFor(control::EventLevel level) {
    switch (level) {
        case control::EventLevel::Info:
            return rllc::Level::Info;
        case control::EventLevel::Warning:
            return rllc::Level::Warning;
        case control::EventLevel::Error:
            return rllc::Level::Error;
    }
    return rllc::Level::Info;
}

// "state not airborne" → ERR state not airborne.
rllc::Message refusal(const std::string& error) {
    const auto space = error.find(' ');
    const std::string code = error.substr(0, space);
    const std::string text = space == std::string::npos ? "refused" : error.substr(space + 1);
    return rllc::makeErr(rllc::errorCodeFromString(code).value_or(rllc::ErrorCode::State), text);
}

double arg(const rllc::Message& m, std::size_t i) {
    return rllc::parseNumber(m.args.at(i)).value_or(0);  // the parser validated Number fields
}

bool airborneState(control::FlightState s) {
    return s != control::FlightState::Landed && s != control::FlightState::EStop;
}

}  // namespace

std::optional<sim::Scenario> loadSimScenario(const std::string& name_or_path, std::string* error) {
    return sim::loadScenario(name_or_path, error);
}

VehicleStackConfig stackConfigFor(const sim::Scenario& scenario, const Options& options) {
    VehicleStackConfig c;
    c.slam_mode = options.slam_mode;
    // Paced for an operator (--speed X with the server): SLAM never holds the control loop up.
    // --speed max and headless missions: reproducible, the loop waits for a fix that is due.
    c.slam_timing =
        options.sim_speed && !options.headless ? SlamTiming::RealTime : SlamTiming::Deterministic;
    if (options.slam_timing == "realtime") c.slam_timing = SlamTiming::RealTime;
    if (options.slam_timing == "deterministic") c.slam_timing = SlamTiming::Deterministic;
    if (options.slam_timing == "lockstep") c.slam_timing = SlamTiming::Lockstep;
    const auto mode = control::parseControllerMode(options.controller);
    if (!mode) throw std::invalid_argument("unknown controller '" + options.controller + "'");
    c.flight.controller.mode = *mode;
    c.safety.link_loss_land_s = options.link_loss_land_s;
    c.safety.low_battery_percent = options.low_battery_percent;
    if (scenario.geofence) {
        control::Geofence g;
        g.min = scenario.geofence->min();
        g.max = scenario.geofence->max();
        c.flight.geofence = g;
    }
    return c;
}

SimBackend::SimBackend(const sim::Scenario& scenario, const Options& options,
                       std::optional<mission::MissionScript> mission)
    : scenario_name_(scenario.name),
      options_(options),
      sim_(sim::buildWorld(scenario), configFor(scenario, options)),
      stack_(stackConfigFor(scenario, options)),
      loop_timing_(sim_.stepDt(), options.sim_speed) {
    if (mission) mission_.emplace(std::move(*mission));
    snapshot_.truth = sim_.groundTruth();
}

SimBackend::~SimBackend() {
    stop();
}

server::DispatchResult SimBackend::vehicleCommand(const rllc::Message& m) {
    using control::FlightStack;
    std::function<control::CommandResult(FlightStack&)> action;
    const std::string& v = m.verb;
    if (v == "TAKEOFF") {
        action = [h = arg(m, 0)](FlightStack& f) { return f.takeoff(h); };
    } else if (v == "LAND") {
        action = [](FlightStack& f) { return f.land(); };
    } else if (v == "HOLD") {
        action = [](FlightStack& f) { return f.hold(); };
    } else if (v == "GOTO") {
        action = [p = Eigen::Vector3d(arg(m, 0), arg(m, 1), arg(m, 2))](FlightStack& f) {
            return f.goTo(p);
        };
    } else if (v == "MOVE") {
        action = [d = Eigen::Vector3d(arg(m, 0), arg(m, 1), arg(m, 2))](FlightStack& f) {
            return f.move(d);
        };
    } else if (v == "YAW") {
        action = [y = arg(m, 0) * kDegToRad](FlightStack& f) { return f.yaw(y); };
    } else if (v == "ROTATE") {
        action = [d = arg(m, 0) * kDegToRad](FlightStack& f) { return f.rotate(d); };
    } else if (v == "VEL") {
        action = [vx = arg(m, 0), vy = arg(m, 1), vz = arg(m, 2),
                  r = arg(m, 3) * kDegToRad](FlightStack& f) { return f.vel(vx, vy, vz, r); };
    } else if (v == "ESTOP") {
        if (m.args.at(0) != "CONFIRM") {
            return server::DispatchResult::reply(rllc::makeErr(
                rllc::ErrorCode::Syntax, "ESTOP needs the literal word CONFIRM: ESTOP CONFIRM"));
        }
        action = [](FlightStack& f) { return f.estop(); };
    } else {
        return server::DispatchResult::reply(
            rllc::makeErr(rllc::ErrorCode::Internal, "no vehicle action for " + v));
    }
    // The vehicle-level gates first: the pre-flight checklist, a low-battery return.
    if (const auto why = stack_.refusal(v)) return server::DispatchResult::reply(refusal(*why));
    const control::CommandResult r = stack_.command(action);
    if (!r) return server::DispatchResult::reply(refusal(r.error));
    return server::DispatchResult::reply(rllc::makeOk(v));
}

void SimBackend::registerVehicleCommands(server::CommandDispatcher& dispatcher) {
    for (const char* verb :
         {"TAKEOFF", "LAND", "HOLD", "GOTO", "MOVE", "YAW", "ROTATE", "VEL", "ESTOP"}) {
        dispatcher.registerHandler(verb,
                                   [this](const server::SessionInfo&, const rllc::Message& m) {
                                       return vehicleCommand(m);
                                   });
    }
    dispatcher.registerHandler("WAIT", [](const server::SessionInfo&, const rllc::Message&) {
        return server::DispatchResult::reply(rllc::makeErr(
            rllc::ErrorCode::Unsupported, "WAIT is for mission scripts (--mission), not the link"));
    });
    dispatcher.registerHandler(
        "MAPSYNC", [this](const server::SessionInfo&, const rllc::Message& m) {
            std::uint64_t from = 0;
            if (!m.args.empty()) {
                const auto v = rllc::parseNumber(m.args[0]);
                if (!v || *v < 0 || std::floor(*v) != *v) {
                    return server::DispatchResult::reply(
                        rllc::makeErr(rllc::ErrorCode::Range, "from must be a whole number >= 0"));
                }
                from = static_cast<std::uint64_t>(*v);
            }
            server::DispatchResult result;
            std::uint64_t next = 0;
            {
                std::lock_guard lock(mutex_);
                // map_lines_ holds seq 0..next_map_seq_-1 minus what the bound dropped at the
                // front.
                const std::uint64_t first = next_map_seq_ - map_lines_.size();
                next = std::max(from, first);
                // A page at a time, so a resend never overflows the session's output queue.
                for (; next < next_map_seq_ && result.replies.size() < kMapSyncPage; ++next) {
                    result.replies.push_back(map_lines_[next - first]);
                }
            }
            const std::size_t n = result.replies.size();
            result.replies.push_back(
                rllc::makeOk("MAPSYNC", {std::to_string(n), "next=" + std::to_string(next)}));
            return result;
        });
}

void SimBackend::attach(server::CommandDispatcher& dispatcher,
                        server::ComponentRegistry& components, server::Messenger& messenger) {
    messenger_ = &messenger;
    dispatcher_ = &dispatcher;
    components.add("sim", [this] { return statusReport(); });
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
        kv.set("update_ms_median", rllc::formatNumber(percentile(s.update_ms, 50), 3));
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
        kv.set("rate_hz", rllc::formatNumber(1.0 / sim_.stepDt(), 1));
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
        kv.set("link_loss_land_s", rllc::formatNumber(options_.link_loss_land_s, 1));
        kv.set("low_battery_percent", rllc::formatNumber(options_.low_battery_percent, 1));
        kv.set("slam_resets", std::to_string(stack_.slamResets()));
        std::lock_guard lock(mutex_);
        for (int i = 0; i < 4; ++i)
            kv.set(std::string("reinit_") + sensorKey(static_cast<Sensor>(i)),
                   std::to_string(reinit_counts_[static_cast<std::size_t>(i)]));
        return kv;
    });

    registerVehicleCommands(dispatcher);

    if (options_.blackbox) {
        blackbox::RecorderConfig rc;
        rc.directory = options_.blackbox_dir;
        protocol::blackbox::FlightHeader header;
        header.daemon_version = "kestrel-onboard";
        header.scenario = scenario_name_;
        header.seed = static_cast<std::int64_t>(options_.sim_seed);
        header.config = "controller=" + options_.controller + " slam=" + options_.slam_mode +
                        (options_.mission ? " mission=" + *options_.mission : "");
        // Flight time is simulation time: the recorder reads the simulator's clock.
        blackbox_ = std::make_unique<blackbox::Recorder>(
            rc, header, sim_.clock(), [&messenger](const std::string& error) {
                messenger.post(rllc::Level::Fatal, "Blackbox",
                               "recording stopped: " + error + "; the flight goes on");
            });
        messenger.addObserver([r = blackbox_.get()](const server::Messenger::Entry& e) {
            r->message(e.message.level, e.message.source, e.message.text);
        });
        rllc_tap_ = std::make_unique<blackbox::RllcTap>(*blackbox_);
        if (blackbox_->recording()) {
            messenger.info("Blackbox", "Start-Up - recording to " + blackbox_->path());
        }
        // LOG list|get|sum: the station downloads the logs of this folder, this one included.
        log_store_ = std::make_unique<blackbox::LogStore>(
            blackbox_->directory(), [r = blackbox_.get()] { return r->active(); });
        blackbox::registerLogVerbs(dispatcher, *log_store_);
    }

    // FAULT <sensor> <kind> [at]: validated here (I/O thread), applied by the sim thread.
    dispatcher.registerHandler("FAULT", [this](const server::SessionInfo&, const rllc::Message& m) {
        const auto sensor = sim::parseSensor(m.args[0]);
        if (!sensor) {
            return server::DispatchResult::reply(rllc::makeErr(
                rllc::ErrorCode::Range,
                "unknown sensor '" + m.args[0] + "' (lidar|imu|sonar|baro|dosimeter)"));
        }
        FaultRequest request{*sensor, std::nullopt, std::nullopt};
        if (m.args[1] != "clear") {
            request.kind = sim::parseFault(m.args[1]);
            if (!request.kind) {
                return server::DispatchResult::reply(rllc::makeErr(
                    rllc::ErrorCode::Range,
                    "unknown fault kind '" + m.args[1] + "' (timeout|freeze|garbage|clear)"));
            }
        }
        if (m.args.size() > 2) {
            const auto at = rllc::parseNumber(m.args[2]);
            if (!at || *at < 0) {
                return server::DispatchResult::reply(
                    rllc::makeErr(rllc::ErrorCode::Range, "'at' must be a time >= 0 s"));
            }
            request.at = *at;
        }
        {
            std::lock_guard lock(mutex_);
            fault_requests_.push_back(request);
        }
        std::vector<std::string> detail{m.args[0], m.args[1]};
        if (request.at) detail.push_back("at=" + rllc::formatNumber(*request.at, 3));
        return server::DispatchResult::reply(rllc::makeOk("FAULT", detail));
    });

    const std::string speed =
        options_.sim_speed ? rllc::formatNumber(*options_.sim_speed, 2) + "x" : "max";
    messenger.info("Sim", "Start-Up - Simulator: scenario '" + scenario_name_ + "', seed " +
                              std::to_string(options_.sim_seed) + ", speed " + speed);
    messenger.info("Control", "Start-Up - Flight stack: controller " + options_.controller +
                                  ", SLAM " + options_.slam_mode);
    if (mission_) {
        messenger.info("Mission", "Mission '" + mission_->script().name + "' loaded: " +
                                      std::to_string(mission_->script().steps.size()) + " steps");
    }
}

void SimBackend::start() {
    if (thread_.joinable()) return;
    stop_ = false;
    thread_ = std::thread([this] { loop(); });
}

void SimBackend::stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
    if (blackbox_) blackbox_->stop();
}

std::optional<std::string> SimBackend::finished() const {
    std::lock_guard lock(mutex_);
    return finished_;
}

void SimBackend::stepMission(double t) {
    if (!mission_ || !dispatcher_) return;
    {
        std::lock_guard lock(mutex_);
        if (finished_) return;
    }
    if (!mission_->finished()) {
        mission::MissionProgress progress;
        progress.ready = stack_.ready();
        progress.target_reached = stack_.targetReached();
        progress.target_abandoned = stack_.targetAbandoned();
        const mission::MissionStep* step = mission_->current();
        if (auto command = mission_->poll(t, progress)) {
            // The same dispatcher as the network, as the pilot.
            const server::DispatchResult r =
                dispatcher_->dispatch(server::SessionInfo{0, rllc::Role::Pilot}, *command);
            const rllc::Message reply = r.replies.empty()
                                            ? rllc::makeErr(rllc::ErrorCode::Internal, "no reply")
                                            : r.replies.front();
            if (messenger_) {
                messenger_->info("Mission", "line " + std::to_string(step->line) + ": " +
                                                rllc::formatLine(*command) + " → " +
                                                rllc::formatLine(reply));
            }
            mission_->onReply(t, reply);
        }
        if (mission_->failed() && messenger_) {
            messenger_->error("Mission", "Mission failed: " + mission_->failure());
        }
    }
    const bool landed = stack_.snapshot().state == control::FlightState::Landed;
    std::optional<std::string> done;
    if (mission_->failed()) {
        done = "mission failed: " + mission_->failure();
    } else if (mission_->completed() && landed) {
        done = "mission complete";
    } else if (t > kMissionTimeLimitS) {
        done = "mission failed: not finished after " + rllc::formatNumber(kMissionTimeLimitS, 0) +
               " s of simulated time";
    } else if (sim_.groundTruth().collided) {
        done = "mission failed: collision";
    }
    if (done) {
        if (messenger_) messenger_->info("Mission", *done);
        std::lock_guard lock(mutex_);
        finished_ = done;
    }
}

void SimBackend::loop() {
    using Clock = std::chrono::steady_clock;
    SimPacer pacer(options_.sim_speed, sim_.stepDt());
    // Paced at real time or slower, the loop sleeps between steps: real-time scheduling wakes it
    // ahead of the server's threads and other processes (its period jitter). Not at higher
    // speeds or --speed max, where it may never sleep and would starve the server's threads.
    if (options_.sim_speed && *options_.sim_speed <= 1.0) {
        const auto why = useRealtimeScheduling(kControlPriority);
        if (messenger_) {
            if (why) {
                messenger_->post(
                    rllc::Level::Info, "Control",
                    "control loop keeps normal scheduling (SCHED_FIFO refused: " + *why + ")");
            } else {
                messenger_->info("Control", "control loop runs with SCHED_FIFO priority " +
                                                std::to_string(kControlPriority));
            }
        }
    }
    const auto wall0 = Clock::now();
    auto wall = [&] { return std::chrono::duration<double>(Clock::now() - wall0).count(); };

    sensors::VehicleCommand command;  // the stack's answer to the last frame (motors off first)
    command.armed = false;
    Snapshot local;
    std::optional<sensors::LidarScan> latest_scan;
    struct ScanTruth {
        double t;  // s, scan time
        Eigen::Vector2d xy;
        double yaw;
    };
    std::deque<ScanTruth> scan_truth;  // truth at the scans whose fixes are still to come
    double last_scan_wall = -1.0;
    bool collided = false;
    control::Failsafes seen;

    while (!stop_.load(std::memory_order_relaxed)) {
        std::deque<FaultRequest> requests;
        {
            std::lock_guard lock(mutex_);
            requests.swap(fault_requests_);
            if (finished_) {
                // The mission is over: keep the last state, do not fly on.
                requests.clear();
            }
        }
        for (const auto& r : requests) {
            if (r.kind) {
                sim_.injectFault(r.sensor, *r.kind, r.at);
            } else {
                sim_.clearFault(r.sensor);
            }
        }
        bool done;
        {
            std::lock_guard lock(mutex_);
            done = finished_.has_value();
        }
        // Link loss is watched only when a pilot can hold the seat and no mission flies.
        stack_.setPilotPresent(link_monitor_ && !mission_ ? std::optional<bool>(link_monitor_())
                                                          : std::nullopt);
        const std::uint64_t due = done ? 0 : pacer.stepsDue(wall(), sim_.time());
        for (std::uint64_t i = 0; i < due && !stop_.load(std::memory_order_relaxed); ++i) {
            // One control iteration, timed on the wall clock (STATUS loop).
            const double iteration_start = wall();
            const double iteration_sim_t = sim_.time();
            const sensors::SensorFrame frame = sim_.step(command);
            const sim::Truth truth = sim_.groundTruth();
            // The battery monitor's reading (the simulated pack's voltage and charge).
            stack_.setBattery(truth.battery_voltage, truth.battery_percent);
            command = stack_.process(frame);
            // The SLAM fixes that reached the estimator in this iteration: scans of up to
            // slam_latency_s (or, in real time, longer) ago. Evaluated against the truth at
            // their scan's time.
            const std::vector<slam::SlamFix> fixes = stack_.takeFixes();
            if (frame.lidar) {
                latest_scan = frame.lidar;
                scan_truth.push_back({frame.t, truth.position.head<2>(), truth.yaw});
                // Scans SLAM never gets (no IMU yet, a frozen LiDAR) have no fix to wait for:
                // keep 10 s at 40 Hz, far longer than any fix takes.
                if (scan_truth.size() > 400) scan_truth.pop_front();
            }
            if (frame.dose && std::isfinite(frame.dose->rate) && frame.dose->rate >= 0) {
                local.dose = frame.dose->rate;  // a garbage (NaN, negative) sample is not shown
                ++local.dose_seq;
            }
            if (blackbox_) record(frame, command, truth, fixes);

            // Evaluation only: the stack has already acted on this frame.
            const VehicleSnapshot v = stack_.snapshot();
            {
                std::lock_guard lock(mutex_);
                recorder_.sample(frame.t, airborneState(v.state) && !truth.landed, truth.position,
                                 v.setpoint, sim_.stepDt());
                for (const auto& fix : fixes) {
                    while (!scan_truth.empty() && scan_truth.front().t < fix.t)
                        scan_truth.pop_front();
                    if (scan_truth.empty() || scan_truth.front().t != fix.t) continue;
                    if (fix.accepted)
                        recorder_.fix({fix.x, fix.y}, fix.yaw, scan_truth.front().xy,
                                      scan_truth.front().yaw);
                }
                // A flag counts as a failsafe only while airborne: before take-off a sensor
                // that has not reported yet is the checklist's business (it blocks TAKEOFF),
                // not a failsafe that triggered.
                const bool airborne = airborneState(v.state) && !truth.landed;
                auto note = [&](bool flag, bool& before, const char* name) {
                    const bool now = flag && airborne;
                    if (now && !before) recorder_.failsafe(name);
                    before = before || now;
                };
                note(v.failsafes.imu_lost, seen.imu_lost, "imu_lost");
                note(v.failsafes.height_lost, seen.height_lost, "height_lost");
                note(v.failsafes.localisation_lost, seen.localisation_lost, "localisation_lost");
                note(v.failsafes.avoidance, seen.avoidance, "pie_eye_avoidance");
                note(v.failsafes.vertical_guard, seen.vertical_guard, "vertical_guard");
                for (const auto& name : stack_.takeFailsafes()) {
                    recorder_.failsafe(name);
                    // The safety monitor's one-shot failsafes (link_loss, battery_low, …) as
                    // black-box events too (the flag-like ones are tracked in record()).
                    if (blackbox_) blackbox_->event("failsafe", name, "triggered");
                }
                if (truth.collided && !collided) recorder_.collision();
            }
            collided = truth.collided;
            ++local.steps;
            stepMission(frame.t);
            loop_timing_.record(iteration_start, wall(), iteration_sim_t);
            {
                std::lock_guard lock(mutex_);
                if (finished_) break;
            }
        }
        if (latest_scan && publisher_ && wall() - last_scan_wall >= kScanPeriodS) {
            publishScan(*latest_scan);
            last_scan_wall = wall();
            latest_scan.reset();
        }
        publishMap();
        // Simulated sensors have no port to reopen: a request is counted (STATUS safety) and the
        // sensor comes back when its injected fault ends.
        for (const Sensor s : stack_.takeReinitRequests()) {
            std::lock_guard lock(mutex_);
            ++reinit_counts_[static_cast<int>(s)];
        }
        if (messenger_) {
            for (const auto& e : sim_.takeEvents())
                messenger_->post(levelFor(e.level), "Sim", e.text);
            for (const auto& e : stack_.takeEvents()) {
                messenger_->post(levelFor(e.event.level), e.source, e.event.text);
            }
        }
        local.t = sim_.time();
        local.truth = sim_.groundTruth();
        local.wall_s = wall();
        {
            std::lock_guard lock(mutex_);
            snapshot_ = local;
        }
        if (due == 0) {
            const double wait = std::min(pacer.waitHint(wall(), sim_.time()), 0.005);
            std::this_thread::sleep_for(std::chrono::duration<double>(std::max(wait, 0.0005)));
        }
    }
}

void SimBackend::record(const sensors::SensorFrame& frame, const sensors::VehicleCommand& command,
                        const sim::Truth& truth, const std::vector<slam::SlamFix>& fixes) {
    namespace bb = protocol::blackbox;
    // One log per flight (BLACKBOX.md §1.1): a cut comes before this cycle's records, and the
    // next log starts with every state's initial value again.
    if (frame.imu &&
        blackbox_->observe(frame.t, command.armed || airborneState(stack_.snapshot().state))) {
        changes_ = blackbox::ChangeTracker{};
        if (messenger_)
            messenger_->info("Blackbox", "log " + std::to_string(blackbox_->stats().logs) +
                                             " of this run starts (one log per flight)");
    }
    blackbox_->record(frame);
    // The control law acts on IMU frames: record its inputs and outputs at that rate.
    if (frame.imu) {
        const VehicleSnapshot v = stack_.snapshot();
        const double t = blackbox_->flightTime(frame.t);
        blackbox_->record(command);
        blackbox_->record(bb::EstimatorRecord{t, v.position.x(), v.position.y(), v.position.z(),
                                              v.velocity.x(), v.velocity.y(), v.velocity.z(),
                                              v.roll, v.pitch, v.yaw});
        blackbox_->record(bb::SetpointRecord{t, v.setpoint.x(), v.setpoint.y(), v.setpoint.z(),
                                             v.setpoint_velocity.x(), v.setpoint_velocity.y(),
                                             v.setpoint_velocity.z(), v.setpoint_yaw});
        blackbox_->record(blackbox::truthRecord(truth, blackbox_->startTime()));
        recordControlTerms(t);
        // State changes and failsafes as their own records (the MSGs say it in words).
        std::vector<bb::EventRecord> events;
        changes_.observe(t, "state", "flight_state", control::flightStateName(v.state), events);
        changes_.observe(t, "state", "height_source", v.height_source, events);
        changes_.observe(t, "state", "localisation", v.coasting ? "coasting" : "fixed", events);
        changes_.observe(t, "state", "pie_eye_level", std::to_string(v.pie_eye_level), events);
        changes_.observeFlag(t, "failsafe", "imu_lost", v.failsafes.imu_lost, events);
        changes_.observeFlag(t, "failsafe", "height_lost", v.failsafes.height_lost, events);
        changes_.observeFlag(t, "failsafe", "localisation_lost", v.failsafes.localisation_lost,
                             events);
        changes_.observeFlag(t, "failsafe", "pie_eye_avoidance", v.failsafes.avoidance, events);
        changes_.observeFlag(t, "failsafe", "vertical_guard", v.failsafes.vertical_guard, events);
        changes_.observeFlag(t, "sim", "collided", truth.collided, events);  // ground truth
        for (auto& e : events)
            blackbox_->record(std::move(e));
    }
    for (const slam::SlamFix& f : fixes) {
        // A fix arrives slam_latency_s after its scan: one of a scan before this log's cut
        // belongs to the previous flight's log, which is closed.
        if (f.t < blackbox_->startTime()) continue;
        bb::SlamFixRecord r;
        r.t = blackbox_->flightTime(f.t);
        r.x = f.x;
        r.y = f.y;
        r.z = f.z;
        r.yaw = f.yaw;
        const Eigen::Matrix3d& c = f.covariance;
        r.c00 = c(0, 0), r.c01 = c(0, 1), r.c02 = c(0, 2);
        r.c10 = c(1, 0), r.c11 = c(1, 1), r.c12 = c(1, 2);
        r.c20 = c(2, 0), r.c21 = c(2, 1), r.c22 = c(2, 2);
        r.inliers = f.correspondences;
        r.rms = f.rms;
        r.degenerate = f.degenerate;
        r.update_ms = f.time_ms;  // the per-scan time of the report's slam_update_ms_*
        blackbox_->record(r);
    }
}

void SimBackend::recordControlTerms(double t) {
    namespace bb = protocol::blackbox;
    const control::ControlTerms c = stack_.controlTerms();
    auto pid = [&](const char* loop, const control::PidTerms& p) {
        blackbox_->record(bb::ControlRecord{t, loop, p.p, p.i, p.d, p.out});
    };
    if (c.mode == control::ControllerMode::Kestrel) {
        pid("pos_x", c.pos[0]), pid("pos_y", c.pos[1]), pid("pos_z", c.pos[2]);
        pid("vel_x", c.vel[0]), pid("vel_y", c.vel[1]), pid("vel_z", c.vel[2]);
    } else {
        // The thesis' positional loop: i = Ki·Pos + Kii·∫Pos (its two integral terms).
        const char* names[2] = {"positional_x", "positional_y"};
        for (int k = 0; k < 2; ++k) {
            const control::PositionalTerms& p = c.positional[k];
            blackbox_->record(bb::ControlRecord{t, names[k], p.p, p.i + p.ii, p.d, p.out});
        }
        pid("angle_roll", c.angle[0]), pid("angle_pitch", c.angle[1]), pid("height", c.height);
    }
    pid("yaw", c.yaw);
}

void SimBackend::publishScan(const sensors::LidarScan& scan) {
    const VehicleSnapshot v = stack_.snapshot();
    rllc::ScanLine line;
    line.t = scan.t;
    line.x = v.position.x();
    line.y = v.position.y();
    line.z = v.position.z();
    line.roll = v.roll * kRadToDeg;
    line.pitch = v.pitch * kRadToDeg;
    line.yaw = v.yaw * kRadToDeg;
    line.first = scan.first_bearing * kRadToDeg;
    line.step = scan.bearing_step * kRadToDeg;
    // A garbage attitude sample (simulated IMU fault) can make the pose non-finite; RLLC has no
    // encoding for that, and a SCAN without a pose is useless to the station: skip the line
    // rather than let the formatter's exception end the simulation thread.
    for (const double value :
         {line.x, line.y, line.z, line.roll, line.pitch, line.yaw, line.first, line.step}) {
        if (!std::isfinite(value)) return;
    }
    line.ranges = scan.range;
    if (line.ranges.size() > rllc::kMaxScanBeams) {
        // Keep the line within RLLC's limit: every k-th beam.
        const std::size_t k = (line.ranges.size() + rllc::kMaxScanBeams - 1) / rllc::kMaxScanBeams;
        std::vector<float> kept;
        for (std::size_t i = 0; i < line.ranges.size(); i += k)
            kept.push_back(line.ranges[i]);
        line.ranges = std::move(kept);
        line.step *= static_cast<double>(k);
    }
    publisher_("scan", rllc::toMessage(line));
}

void SimBackend::publishMap() {
    const auto points = stack_.takeNewMapPoints();
    if (points.empty()) return;
    std::vector<rllc::Message> lines;
    {
        std::lock_guard lock(mutex_);
        lines = rllc::toMessages(points, next_map_seq_);
        next_map_seq_ += lines.size();
        map_lines_.insert(map_lines_.end(), lines.begin(), lines.end());
        if (map_lines_.size() > kMaxMapLines) {
            map_lines_.erase(
                map_lines_.begin(),
                map_lines_.begin() + static_cast<std::ptrdiff_t>(map_lines_.size() - kMaxMapLines));
        }
    }
    if (publisher_) {
        for (const auto& l : lines)
            publisher_("map", l);
    }
}

rllc::Telemetry SimBackend::telemetry() const {
    Snapshot s;
    {
        std::lock_guard lock(mutex_);
        s = snapshot_;
    }
    const VehicleSnapshot v = stack_.snapshot();
    rllc::Telemetry tel;
    tel.t = s.t;
    tel.mode = s.truth.collided ? "crashed" : control::flightStateName(v.state);
    tel.x = v.position.x();
    tel.y = v.position.y();
    tel.z = v.position.z();
    tel.roll = v.roll * kRadToDeg;
    tel.pitch = v.pitch * kRadToDeg;
    tel.yaw = v.yaw * kRadToDeg;
    tel.tx = v.target.x();
    tel.ty = v.target.y();
    tel.tz = v.target.z();
    tel.battery = s.truth.battery_percent;
    tel.extra.set("source", "sim");
    tel.extra.set("est", v.coasting ? "coasting" : "slam");
    tel.extra.set("sx", rllc::formatNumber(v.setpoint.x(), 3));
    tel.extra.set("sy", rllc::formatNumber(v.setpoint.y(), 3));
    tel.extra.set("sz", rllc::formatNumber(v.setpoint.z(), 3));
    tel.extra.set("vx", rllc::formatNumber(v.velocity.x(), 3));
    tel.extra.set("vy", rllc::formatNumber(v.velocity.y(), 3));
    tel.extra.set("vz", rllc::formatNumber(v.velocity.z(), 3));
    tel.extra.set("height_src", v.height_source);
    tel.extra.set("pie", std::to_string(v.pie_eye_level));
    if (v.pie_eye_level > 0) {
        std::string slices;
        for (const int level : v.pie_severity)
            slices.push_back(static_cast<char>('0' + level));
        if (!slices.empty()) tel.extra.set("pie_slices", slices);
    }
    tel.extra.set("degenerate", v.slam_degenerate ? "yes" : "no");
    // The control loops' terms: ctl_<loop>=p,i,d,out (loop_terms.h; RLLC.md §5.3).
    for (const auto& l : control::activeLoops(stack_.controlTerms())) {
        tel.extra.set(std::string("ctl_") + l.loop,
                      rllc::formatNumber(l.p, 4) + "," + rllc::formatNumber(l.i, 4) + "," +
                          rllc::formatNumber(l.d, 4) + "," + rllc::formatNumber(l.out, 4));
    }
    // Every TEL repeats the newest sample: a client that misses TEL lines still gets each one,
    // once, by its number (RLLC.md §5.3).
    if (s.dose_seq > 0) {
        tel.extra.set("dose", rllc::formatNumber(s.dose, 2));
        tel.extra.set("dose_seq", std::to_string(s.dose_seq));
    }
    tel.extra.set("gt_x", rllc::formatNumber(s.truth.position.x(), 3));
    tel.extra.set("gt_y", rllc::formatNumber(s.truth.position.y(), 3));
    tel.extra.set("gt_z", rllc::formatNumber(s.truth.position.z(), 3));
    tel.extra.set("gt_yaw", rllc::formatNumber(s.truth.yaw * kRadToDeg, 2));
    return tel;
}

FlightReport SimBackend::report() const {
    FlightReport r;
    Snapshot s;
    {
        std::lock_guard lock(mutex_);
        s = snapshot_;
        recorder_.fill(r);
        if (mission_) {
            r.completed = finished_ && *finished_ == "mission complete";
            if (!r.completed) r.failure = finished_.value_or("not finished");
        }
    }
    r.scenario = scenario_name_;
    r.controller = options_.controller;
    r.slam_mode = options_.slam_mode;
    r.mission = mission_ ? mission_->script().name : "";
    r.seed = options_.sim_seed;
    r.sim_time_s = s.t;
    r.wall_time_s = s.wall_s;
    r.battery_end_percent = s.truth.battery_percent;
    const SlamStats slam = stack_.slamStats();
    r.slam_update_ms_median = percentile(slam.update_ms, 50);
    r.slam_update_ms_p99 = percentile(slam.update_ms, 99);
    r.slam_scans = slam.scans;
    r.slam_degenerate = slam.degenerate;
    r.map_points = slam.map_points;
    return r;
}

std::string SimBackend::summary() const {
    const FlightReport r = report();
    return "simulated " + rllc::formatNumber(r.sim_time_s, 1) + " s of '" + scenario_name_ +
           "' in " + rllc::formatNumber(r.wall_time_s, 1) + " s (" +
           rllc::formatNumber(r.wall_time_s > 0 ? r.sim_time_s / r.wall_time_s : 0, 1) +
           "x real time, seed " + std::to_string(options_.sim_seed) + "); flight time " +
           rllc::formatNumber(r.flight_time_s, 1) + " s, battery " +
           rllc::formatNumber(r.battery_end_percent, 1) + " %, collisions " +
           std::to_string(r.collisions) + blackboxSummary();
}

std::string SimBackend::blackboxSummary() const {
    if (!blackbox_) return "; black box off";
    const blackbox::RecorderStats s = blackbox_->stats();
    return "; black box " + blackbox_->path() + " (" + std::to_string(s.written) +
           " records written, " + std::to_string(s.dropped_sensor + s.dropped_other) + " dropped)";
}

rllc::KeyValues SimBackend::statusReport() const {
    Snapshot s;
    {
        std::lock_guard lock(mutex_);
        s = snapshot_;
    }
    rllc::KeyValues kv;
    kv.set("state", s.truth.collided ? "degraded" : "ok");
    const double rate = s.wall_s > 0 ? static_cast<double>(s.steps) / s.wall_s : 0.0;
    kv.set("rate_hz", rllc::formatNumber(rate, 1));
    kv.set("scenario", scenario_name_);
    kv.set("seed", std::to_string(options_.sim_seed));
    kv.set("speed", options_.sim_speed ? rllc::formatNumber(*options_.sim_speed, 2) : "max");
    kv.set("sim_time", rllc::formatNumber(s.t, 3));
    kv.set("realtime_factor", rllc::formatNumber(s.wall_s > 0 ? s.t / s.wall_s : 0.0, 2));
    kv.set("collided", s.truth.collided ? "yes" : "no");
    return kv;
}

}  // namespace kestrel::daemon
