#include "sim_backend.h"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "kestrel/protocol/message.h"
#include "kestrel/protocol/stream_codec.h"
#include "kestrel/sim/scenario_config.h"
#include "sim_pacer.h"

namespace kestrel::daemon {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

sim::SimulatorConfig configFor(const sim::Scenario& scenario, const Options& options) {
    sim::SimulatorConfig base;
    for (const auto& f : options.sim_faults) {
        sim::ScheduledFault fault;
        fault.sensor = f.sensor;
        fault.kind = f.kind;
        fault.start = f.at;
        base.faults.faults.push_back(fault);
    }
    return sim::simulatorConfigFor(scenario, options.sim_seed, base);
}

rllc::Level levelFor(sim::EventLevel level) {
    switch (level) {
        case sim::EventLevel::Info: return rllc::Level::Info;
        case sim::EventLevel::Warning: return rllc::Level::Warning;
        case sim::EventLevel::Error: return rllc::Level::Error;
        case sim::EventLevel::Fatal: return rllc::Level::Fatal;
    }
    return rllc::Level::Info;
}

}  // namespace

std::optional<sim::Scenario> loadSimScenario(const std::string& name_or_path, std::string* error) {
    return sim::loadScenario(name_or_path, error);
}

SimBackend::SimBackend(const sim::Scenario& scenario, const Options& options)
    : scenario_name_(scenario.name),
      options_(options),
      sim_(sim::buildWorld(scenario), configFor(scenario, options)) {
    snapshot_.truth = sim_.groundTruth();
}

SimBackend::~SimBackend() { stop(); }

void SimBackend::attach(server::CommandDispatcher& dispatcher,
                        server::ComponentRegistry& components, server::Messenger& messenger) {
    messenger_ = &messenger;
    components.add("sim", [this] { return statusReport(); });

    // FAULT <sensor> <kind> [at]: validated here (I/O thread), applied by the sim thread.
    dispatcher.registerHandler(
        "FAULT", [this](const server::SessionInfo&, const rllc::Message& m) {
            const auto sensor = sim::parseSensor(m.args[0]);
            if (!sensor) {
                return server::DispatchResult::reply(rllc::makeErr(
                    rllc::ErrorCode::Range, "unknown sensor '" + m.args[0] +
                                                "' (lidar|imu|sonar|baro|dosimeter)"));
            }
            FaultRequest request{*sensor, std::nullopt, std::nullopt};
            if (m.args[1] != "clear") {
                request.kind = sim::parseFault(m.args[1]);
                if (!request.kind) {
                    return server::DispatchResult::reply(rllc::makeErr(
                        rllc::ErrorCode::Range, "unknown fault kind '" + m.args[1] +
                                                    "' (timeout|freeze|garbage|clear)"));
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
    messenger.warning("Sim",
                      "No flight stack yet (estimator, SLAM and control are not built in): the "
                      "vehicle stays disarmed on its take-off mark; TEL est=none");
}

void SimBackend::start() {
    if (thread_.joinable()) return;
    stop_ = false;
    thread_ = std::thread([this] { loop(); });
}

void SimBackend::stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
}

void SimBackend::loop() {
    using Clock = std::chrono::steady_clock;
    SimPacer pacer(options_.sim_speed, sim_.stepDt());
    const auto wall0 = Clock::now();
    auto wall = [&] { return std::chrono::duration<double>(Clock::now() - wall0).count(); };

    // No flight stack yet: motors off. This is a fresh command every step, not a replay.
    sensors::VehicleCommand command;
    command.armed = false;
    command.throttle = 0;

    Snapshot local;
    std::optional<sensors::LidarScan> latest_scan;
    double last_scan_wall = -1.0;
    while (!stop_.load(std::memory_order_relaxed)) {
        std::deque<FaultRequest> requests;
        {
            std::lock_guard lock(mutex_);
            requests.swap(fault_requests_);
        }
        for (const auto& r : requests) {
            if (r.kind) {
                sim_.injectFault(r.sensor, *r.kind, r.at);
            } else {
                sim_.clearFault(r.sensor);
            }
        }

        const std::uint64_t due = pacer.stepsDue(wall(), sim_.time());
        for (std::uint64_t i = 0; i < due && !stop_.load(std::memory_order_relaxed); ++i) {
            command.t = sim_.time();
            const sensors::SensorFrame frame = sim_.step(command);
            if (frame.lidar) latest_scan = frame.lidar;
            if (frame.imu) {
                local.roll = frame.imu->roll;
                local.pitch = frame.imu->pitch;
                local.yaw = frame.imu->yaw;
                local.imu_seen = true;
            }
            ++local.steps;
        }
        // At most 10 SCAN lines per wall second, whatever the speed: the link is the limit.
        if (latest_scan && publisher_ && wall() - last_scan_wall >= kScanPeriodS) {
            publishScan(*latest_scan, local);
            last_scan_wall = wall();
            latest_scan.reset();
        }
        for (const auto& e : sim_.takeEvents()) {
            if (messenger_) {
                messenger_->post(levelFor(e.level), "Sim", e.text);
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

void SimBackend::publishScan(const sensors::LidarScan& scan, const Snapshot& pose) const {
    rllc::ScanLine line;
    line.t = scan.t;
    // The reported pose (TEL): the take-off mark, attitude from the orientation sensor.
    line.roll = pose.roll * kRadToDeg;
    line.pitch = pose.pitch * kRadToDeg;
    line.yaw = pose.yaw * kRadToDeg;
    line.first = scan.first_bearing * kRadToDeg;
    line.step = scan.bearing_step * kRadToDeg;
    line.ranges = scan.range;
    if (line.ranges.size() > rllc::kMaxScanBeams) {
        // Keep the line within RLLC's limit: every k-th beam.
        const std::size_t k = (line.ranges.size() + rllc::kMaxScanBeams - 1) / rllc::kMaxScanBeams;
        std::vector<float> kept;
        for (std::size_t i = 0; i < line.ranges.size(); i += k) kept.push_back(line.ranges[i]);
        line.ranges = std::move(kept);
        line.step *= static_cast<double>(k);
    }
    publisher_("scan", rllc::toMessage(line));
}

rllc::Telemetry SimBackend::telemetry() const {
    Snapshot s;
    {
        std::lock_guard lock(mutex_);
        s = snapshot_;
    }
    rllc::Telemetry tel;
    tel.t = s.t;
    // Landed on the take-off mark, which is the world origin; nothing moves a disarmed vehicle.
    tel.mode = s.truth.collided ? "crashed" : "landed";
    tel.roll = s.roll * kRadToDeg;
    tel.pitch = s.pitch * kRadToDeg;
    tel.yaw = s.yaw * kRadToDeg;
    tel.battery = s.truth.battery_percent;
    tel.extra.set("source", "sim");
    tel.extra.set("est", "none");
    tel.extra.set("imu", s.imu_seen ? "ok" : "none");
    tel.extra.set("gt_x", rllc::formatNumber(s.truth.position.x(), 3));
    tel.extra.set("gt_y", rllc::formatNumber(s.truth.position.y(), 3));
    tel.extra.set("gt_z", rllc::formatNumber(s.truth.position.z(), 3));
    tel.extra.set("gt_yaw", rllc::formatNumber(s.truth.yaw * kRadToDeg, 2));
    return tel;
}

std::string SimBackend::summary() const {
    Snapshot s;
    {
        std::lock_guard lock(mutex_);
        s = snapshot_;
    }
    const double factor = s.wall_s > 0 ? s.t / s.wall_s : 0.0;
    return "simulated " + rllc::formatNumber(s.t, 1) + " s of '" + scenario_name_ + "' in " +
           rllc::formatNumber(s.wall_s, 1) + " s (" + rllc::formatNumber(factor, 1) +
           "x real time, " + std::to_string(s.steps) + " steps, seed " +
           std::to_string(options_.sim_seed) + "); vehicle " +
           (s.truth.collided ? "collided" : (s.truth.landed ? "landed" : "airborne")) +
           ", battery " + rllc::formatNumber(s.truth.battery_percent, 1) + " %";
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
