#include "sim_backend.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <thread>

#include "kestrel/drivers/mavlink/mavlink_actuator.h"
#include "kestrel/protocol/message.h"
#include "kestrel/sim/scenario_config.h"
#include "sim_truth_record.h"
#include "through_devices_source.h"

namespace kestrel::daemon {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

// The scenario's `sensors` directive, or --sensors for all three.
sim::SensorModels sensorModelsFor(const sim::Scenario& scenario, const Options& options) {
    if (const auto m = sim::parseSensorModel(options.sim_sensors)) return {*m, *m, *m};
    return scenario.sensors;
}

std::string sensorsLabel(const sim::SensorModels& m) {
    if (m.imu == m.lidar && m.lidar == m.sonar) return sim::sensorModelName(m.imu);
    return std::string("imu=") + sim::sensorModelName(m.imu) +
           " lidar=" + sim::sensorModelName(m.lidar) + " sonar=" + sim::sensorModelName(m.sonar);
}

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
    sim::Scenario with = scenario;
    with.sensors = sensorModelsFor(scenario, options);
    return sim::simulatorConfigFor(with, options.sim_seed, base);
}

sensors::SourceEventLevel levelFor(sim::EventLevel level) {
    switch (level) {
        case sim::EventLevel::Info:
            return sensors::SourceEventLevel::Info;
        case sim::EventLevel::Warning:
            return sensors::SourceEventLevel::Warning;
        case sim::EventLevel::Error:
            return sensors::SourceEventLevel::Error;
        case sim::EventLevel::Fatal:
            return sensors::SourceEventLevel::Fatal;
    }
    return sensors::SourceEventLevel::Info;
}

bool airborneState(control::FlightState s) {
    return s != control::FlightState::Landed && s != control::FlightState::EStop;
}

FlightLoopConfig loopConfigFor(const sim::Scenario& scenario, const Options& options) {
    FlightLoopConfig c = daemon::loopConfigFor(options, std::nullopt);
    c.stack = stackConfigFor(scenario, options);
    c.source_name = "sim";
    c.scenario = scenario.name;
    c.seed = static_cast<std::int64_t>(options.sim_seed);
    return c;
}

}  // namespace

std::optional<sim::Scenario> loadSimScenario(const std::string& name_or_path, std::string* error) {
    return sim::loadScenario(name_or_path, error);
}

VehicleStackConfig stackConfigFor(const sim::Scenario& scenario, const Options& options) {
    std::optional<control::Geofence> fence;
    if (scenario.geofence) {
        control::Geofence g;
        g.min = scenario.geofence->min();
        g.max = scenario.geofence->max();
        fence = g;
    }
    return stackConfigFor(options, fence);
}

// --- SimSource -----------------------------------------------------------------------------

SimSource::SimSource(sim::Simulator& sim, const sensors::VehicleCommand& command,
                     std::optional<double> speed)
    : sim_(sim),
      command_(command),
      speed_(speed),
      pacer_(speed, sim.stepDt()),
      wall0_(std::chrono::steady_clock::now()) {}

std::optional<sensors::SensorFrame> SimSource::next() {
    if (due_ == 0) {
        std::deque<SimFaultRequest> requests;
        {
            std::lock_guard lock(mutex_);
            requests.swap(faults_);
        }
        for (const auto& r : requests) {
            if (r.kind) {
                sim_.injectFault(r.sensor, *r.kind, r.at);
            } else {
                sim_.clearFault(r.sensor);
            }
        }
        const double wall =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0_).count();
        due_ = pacer_.stepsDue(wall, sim_.time());
        if (due_ == 0) {
            const double wait = std::min(pacer_.waitHint(wall, sim_.time()), kMaxWaitS);
            std::this_thread::sleep_for(std::chrono::duration<double>(std::max(wait, 0.0005)));
        }
        return std::nullopt;  // a batch ends (or none is due): the loop's housekeeping
    }
    --due_;
    return sim_.step(command_);
}

std::vector<sensors::SourceEvent> SimSource::takeEvents() {
    std::vector<sensors::SourceEvent> out;
    for (const auto& e : sim_.takeEvents())
        out.push_back({levelFor(e.level), "Sim", e.text});
    return out;
}

void SimSource::requestFault(const SimFaultRequest& r) {
    std::lock_guard lock(mutex_);
    faults_.push_back(r);
}

// --- SimEvaluator --------------------------------------------------------------------------

SimEvaluator::SimEvaluator(const sim::Simulator& sim) : sim_(sim), truth_(sim.groundTruth()) {}

sim::Truth SimEvaluator::truth() const {
    std::lock_guard lock(mutex_);
    return truth_;
}

void SimEvaluator::observe(const FlightObservation& o) {
    const sim::Truth truth = sim_.groundTruth();
    if (o.frame.lidar) {
        // Keyed by the scan's own stamp, which its fix carries (a real LiDAR's stamp jitters
        // around the sweep's middle, before the frame that delivers it); the truth is the
        // frame's, a few ms later at most.
        scan_truth_.push_back({o.frame.lidar->t, truth.position.head<2>(), truth.yaw});
        // Scans SLAM never gets (no IMU yet, a frozen LiDAR) have no fix to wait for: keep 10 s
        // at 40 Hz, far longer than any fix takes.
        if (scan_truth_.size() > 400) scan_truth_.pop_front();
    }
    const VehicleSnapshot& v = o.vehicle;
    std::lock_guard lock(mutex_);
    truth_ = truth;
    // Flight time, RMSE and drift while the command is armed: the definition a black-box
    // log can reproduce (the station's report of the log gives the same figures).
    recorder_.sample(o.frame.t, o.command.armed, o.frame.imu.has_value(), truth.position,
                     v.setpoint, o.dt);
    for (const auto& fix : o.fixes) {
        while (!scan_truth_.empty() && scan_truth_.front().t < fix.t)
            scan_truth_.pop_front();
        if (scan_truth_.empty() || scan_truth_.front().t != fix.t) continue;
        if (fix.accepted)
            recorder_.fix({fix.x, fix.y}, fix.yaw, scan_truth_.front().xy, scan_truth_.front().yaw);
    }
    // Failsafes by failsafe_episodes.h: a flag counts from when it turns on in flight (armed or
    // airborne, the black box's in_flight); before take-off a sensor that has not reported yet is
    // the checklist's business (it blocks TAKEOFF), not a failsafe that triggered.
    const double t = o.frame.t;
    recorder_.inFlight(t, o.command.armed || airborneState(v.state));
    recorder_.failsafeFlag(t, "imu_lost", v.failsafes.imu_lost);
    recorder_.failsafeFlag(t, "height_lost", v.failsafes.height_lost);
    recorder_.failsafeFlag(t, "localisation_lost", v.failsafes.localisation_lost);
    recorder_.failsafeFlag(t, "pie_eye_avoidance", v.failsafes.avoidance);
    recorder_.failsafeFlag(t, "vertical_guard", v.failsafes.vertical_guard);
    for (const auto& name : o.new_failsafes)
        recorder_.failsafe(t, name);
    const bool airborne = airborneState(v.state) && !truth.landed;
    if (truth.collided && !collided_) recorder_.collision();
    collided_ = truth.collided;
    // The true clearance of the outer extent (flight_report.h: min_clearance_m). Only a frame
    // nearer than the smallest so far needs the bisection; the others cost one sphere test.
    if (airborne && !truth.collided && truth.height_above_ground >= kClearanceFeetHeight) {
        const double known = std::min(recorder_.minClearance(), kClearanceCap);
        const sim::VehicleDynamics& vehicle = sim_.vehicle();
        if (vehicle.touchesWithin(known))
            recorder_.clearance(vehicle.extentClearance(known), truth.position);
        else if (!std::isfinite(recorder_.minClearance()))
            recorder_.clearance(kClearanceCap, truth.position);
    }
}

void SimEvaluator::record(blackbox::Recorder& recorder, double t, blackbox::ChangeTracker& changes,
                          std::vector<protocol::blackbox::EventRecord>& events) {
    const sim::Truth truth = sim_.groundTruth();
    recorder.record(truthRecord(truth, recorder.startTime()));
    changes.observeFlag(t, "sim", "collided", truth.collided, events);
}

void SimEvaluator::telemetry(rllc::Telemetry& tel) const {
    const sim::Truth s = truth();
    if (s.collided) tel.mode = "crashed";
    tel.extra.set("gt_x", rllc::formatNumber(s.position.x(), 3));
    tel.extra.set("gt_y", rllc::formatNumber(s.position.y(), 3));
    tel.extra.set("gt_z", rllc::formatNumber(s.position.z(), 3));
    tel.extra.set("gt_yaw", rllc::formatNumber(s.yaw * kRadToDeg, 2));
    tel.extra.set("gt_battery", rllc::formatNumber(s.battery_percent, 1));
}

void SimEvaluator::fill(FlightReport& report) const {
    std::lock_guard lock(mutex_);
    recorder_.fill(report);
    report.battery_end_percent = truth_.battery_percent;
}

std::optional<std::string> SimEvaluator::failure() const {
    if (truth().collided) return std::string("collision");
    return std::nullopt;
}

// --- SimBackend ----------------------------------------------------------------------------

SimBackend::SimBackend(const sim::Scenario& scenario, const Options& options,
                       std::optional<mission::MissionScript> mission)
    : scenario_name_(scenario.name),
      sensors_(sensorsLabel(sensorModelsFor(scenario, options))),
      options_(options),
      sim_(sim::buildWorld(scenario), configFor(scenario, options)),
      evaluator_(sim_) {
    auto sim_actuator = std::make_unique<SimActuator>();
    std::unique_ptr<sensors::Actuator> actuator;
    std::unique_ptr<sensors::SensorSource> source;
    if (options.through_devices) {
        std::vector<DeviceFaultOption> faults;
        for (const std::string& text : options.device_faults) {
            std::string error;
            auto f = parseDeviceFault(text, &error);
            if (!f) throw std::invalid_argument("--device-fault '" + text + "': " + error);
            faults.push_back(*f);
        }
        auto through = std::make_unique<ThroughDevicesSource>(
            sim_, configFor(scenario, options).lidar, std::move(faults));
        actuator = std::make_unique<drivers::mavlink::MavlinkActuator>(through->flightController());
        request_fault_ = [s = through.get()](const SimFaultRequest& r) { s->requestFault(r); };
        request_device_fault_ = [s = through.get()](const DeviceFaultOption& f) {
            s->requestDeviceFault(f);
        };
        const auto& p = through->paths();
        devices_text_ = "LiDAR " + p.lidar + " (UTM-30LX, SCIP 2.0), IMU " + p.imu +
                        " (MTi-G-710, Xbus), sonar " + p.sonar +
                        " (SRF02, serial), flight controller " + p.fc + " (PX4-like, MAVLink 2)";
        source = std::move(through);
    } else {
        auto sim_source =
            std::make_unique<SimSource>(sim_, sim_actuator->command(), options.sim_speed);
        request_fault_ = [s = sim_source.get()](const SimFaultRequest& r) { s->requestFault(r); };
        source = std::move(sim_source);
        actuator = std::move(sim_actuator);
    }
    loop_ = std::make_unique<FlightLoop>(loopConfigFor(scenario, options), std::move(source),
                                         std::move(actuator), &evaluator_, std::move(mission));
}

SimBackend::~SimBackend() {
    loop_->stop();
}

void SimBackend::attach(server::CommandDispatcher& dispatcher,
                        server::ComponentRegistry& components, server::Messenger& messenger) {
    components.add("sim", [this] { return statusReport(); });
    // FAULT <sensor> <kind> [at]: validated here (I/O thread), applied by the loop thread.
    dispatcher.registerHandler("FAULT", [this](const server::SessionInfo&, const rllc::Message& m) {
        if (m.args[1].rfind("device-", 0) == 0) return deviceFault(m);
        if (m.args.size() > 3) {
            return server::DispatchResult::reply(rllc::makeErr(
                rllc::ErrorCode::Range, "a duration is for device faults (device-<kind>) only"));
        }
        const auto sensor = sim::parseSensor(m.args[0]);
        if (!sensor) {
            return server::DispatchResult::reply(rllc::makeErr(
                rllc::ErrorCode::Range,
                "unknown sensor '" + m.args[0] + "' (lidar|imu|sonar|baro|dosimeter|battery)"));
        }
        SimFaultRequest request{*sensor, std::nullopt, std::nullopt};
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
        request_fault_(request);
        std::vector<std::string> detail{m.args[0], m.args[1]};
        if (request.at) detail.push_back("at=" + rllc::formatNumber(*request.at, 3));
        return server::DispatchResult::reply(rllc::makeOk("FAULT", detail));
    });
    const std::string speed =
        options_.sim_speed ? rllc::formatNumber(*options_.sim_speed, 2) + "x" : "max";
    messenger.info("Sim", "Start-Up - Simulator: scenario '" + scenario_name_ + "', seed " +
                              std::to_string(options_.sim_seed) + ", speed " + speed +
                              ", sensors " + sensors_);
    if (!devices_text_.empty())
        messenger.info("Sim",
                       "Start-Up - Emulated devices, read through the drivers: " + devices_text_);
    loop_->attach(dispatcher, components, messenger);
}

// FAULT <sensor> device-<kind> [at] [duration]: a byte-level fault on an emulated device.
server::DispatchResult SimBackend::deviceFault(const rllc::Message& m) {
    if (!request_device_fault_) {
        return server::DispatchResult::reply(
            rllc::makeErr(rllc::ErrorCode::Unsupported,
                          "device faults need --through-devices (the simulator runs in process)"));
    }
    std::string error;
    const auto device = sim::devices::parseDevice(m.args[0], &error);
    const auto kind = sim::devices::parseFaultKind(m.args[1].substr(7), &error);
    if (!device || !kind || *device == sim::devices::Device::LidarTcp)
        return server::DispatchResult::reply(
            rllc::makeErr(rllc::ErrorCode::Range,
                          error.empty() ? "device faults are for lidar, imu, sonar, fc" : error));
    DeviceFaultOption f;
    f.device = *device;
    f.kind = *kind;
    f.at = 0;  // now: applied at the loop's next step
    if (m.args.size() > 2) {
        const auto at = rllc::parseNumber(m.args[2]);
        if (!at || *at < 0) {
            return server::DispatchResult::reply(
                rllc::makeErr(rllc::ErrorCode::Range, "'at' must be a time >= 0 s"));
        }
        f.at = *at;
    }
    if (m.args.size() > 3) {
        const auto duration = rllc::parseNumber(m.args[3]);
        if (!duration || !(*duration > 0) || *duration > 3600) {
            return server::DispatchResult::reply(
                rllc::makeErr(rllc::ErrorCode::Range, "'duration' must be from 0 to 3600 s"));
        }
        f.duration = *duration;
    }
    request_device_fault_(f);
    std::vector<std::string> detail{m.args[0], m.args[1]};
    if (m.args.size() > 2) detail.push_back("at=" + rllc::formatNumber(f.at, 3));
    detail.push_back("duration=" + rllc::formatNumber(f.duration, 3));
    return server::DispatchResult::reply(rllc::makeOk("FAULT", detail));
}

FlightReport SimBackend::report() const {
    FlightReport r = loop_->report();
    r.scenario = scenario_name_;
    r.sensors = sensors_;
    r.seed = options_.sim_seed;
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
           std::to_string(r.collisions) + loop_->blackboxSummary();
}

rllc::KeyValues SimBackend::statusReport() const {
    const FlightReport r = loop_->report();
    const sim::Truth truth = evaluator_.truth();
    rllc::KeyValues kv;
    kv.set("state", truth.collided ? "degraded" : "ok");
    const double rate = loop_->iterations() / std::max(r.wall_time_s, 1e-9);
    kv.set("rate_hz", rllc::formatNumber(r.wall_time_s > 0 ? rate : 0.0, 1));
    kv.set("scenario", scenario_name_);
    kv.set("seed", std::to_string(options_.sim_seed));
    kv.set("speed", options_.sim_speed ? rllc::formatNumber(*options_.sim_speed, 2) : "max");
    kv.set("sim_time", rllc::formatNumber(r.sim_time_s, 3));
    kv.set("realtime_factor",
           rllc::formatNumber(r.wall_time_s > 0 ? r.sim_time_s / r.wall_time_s : 0.0, 2));
    kv.set("collided", truth.collided ? "yes" : "no");
    return kv;
}

}  // namespace kestrel::daemon
