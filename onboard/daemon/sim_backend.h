// SimBackend: kestrel-onboard's vehicle when it runs the built-in simulator (`--sim SCENARIO`):
// the generic FlightLoop (flight_loop.h) over the simulator as its sensor source and actuator,
// with the simulator's ground truth as the flight's evaluator. Only what is the simulator's own
// lives here:
//   - SimSource steps the Simulator under the actuator's last command, paced by SimPacer
//     (`--speed X|max`); the simulator's events (collision, battery, faults) become MSGs from
//     source `Sim`. Simulated sensors have no port to reopen: a re-initialisation request is
//     counted by the loop, and the sensor comes back when its injected fault ends.
//   - SimActuator hands each command to the next step.
//   - SimEvaluator: the report's truth figures (the minimum true clearance among them), the
//     black box's truth stream, TEL `gt_*` keys and `mode=crashed`, a collision failing a
//     mission (flight_evaluator.h).
//   - `FAULT <sensor> <kind> [at]` and `--fault` inject simulator faults; STATUS `sim`.
//   - `--through-devices`: the source is ThroughDevicesSource (through_devices_source.h) — the
//     simulator behind emulated devices, read back through the real drivers; `FAULT <sensor>
//     device-<kind> [at] [duration]` and `--device-fault` damage the devices' bytes.
// Threads: as FlightLoop; FAULT requests are queued from the I/O thread to the loop's.
#pragma once

#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>

#include "flight_evaluator.h"
#include "flight_loop.h"
#include "kestrel/sim/scenario.h"
#include "kestrel/sim/simulator.h"
#include "sim_pacer.h"
#include "vehicle_backend.h"

namespace kestrel::daemon {

// A fault for the simulator, from the I/O thread (FAULT) to the loop thread.
struct SimFaultRequest {
    sim::SensorId sensor = sim::SensorId::Imu;
    std::optional<sim::FaultKind> kind;  // none = clear
    std::optional<double> at;
};

class SimSource final : public sensors::SensorSource {
  public:
    // `command` is the SimActuator's last command; both outlive this source.
    SimSource(sim::Simulator& sim, const sensors::VehicleCommand& command,
              std::optional<double> speed);
    std::optional<sensors::SensorFrame> next() override;
    const onboard::Clock& clock() const override { return sim_.clock(); }
    double period() const override { return sim_.stepDt(); }
    std::optional<double> speed() const override { return speed_; }
    void reinitialise(const std::string&) override {}
    std::vector<sensors::SourceEvent> takeEvents() override;
    void requestFault(const SimFaultRequest& r);  // any thread

  private:
    sim::Simulator& sim_;
    const sensors::VehicleCommand& command_;
    std::optional<double> speed_;
    SimPacer pacer_;
    std::chrono::steady_clock::time_point wall0_;
    std::uint64_t due_ = 0;
    std::mutex mutex_;
    std::deque<SimFaultRequest> faults_;  // guarded by mutex_
};

class SimActuator final : public sensors::Actuator {
  public:
    SimActuator() { command_.armed = false; }
    void send(const sensors::VehicleCommand& command) override { command_ = command; }
    sensors::ActuatorHealth health() const override { return {true, "sim", ""}; }
    const sensors::VehicleCommand& command() const { return command_; }

  private:
    sensors::VehicleCommand command_;
};

class SimEvaluator final : public FlightEvaluator {
  public:
    explicit SimEvaluator(const sim::Simulator& sim);
    void observe(const FlightObservation& o) override;
    void record(blackbox::Recorder& recorder, double t, blackbox::ChangeTracker& changes,
                std::vector<protocol::blackbox::EventRecord>& events) override;
    void telemetry(rllc::Telemetry& tel) const override;
    void fill(FlightReport& report) const override;
    std::optional<std::string> failure() const override;
    sim::Truth truth() const;

  private:
    struct ScanTruth {
        double t;  // s, scan time
        Eigen::Vector2d xy;
        double yaw;
    };
    const sim::Simulator& sim_;
    // Loop thread only.
    std::deque<ScanTruth> scan_truth_;  // truth at the scans whose fixes are still to come
    bool collided_ = false;
    mutable std::mutex mutex_;
    sim::Truth truth_;         // guarded by mutex_
    FlightRecorder recorder_;  // guarded by mutex_
};

struct DeviceFaultOption;  // through_devices_source.h

class SimBackend final : public VehicleBackend {
  public:
    // Throws std::invalid_argument when the simulator or the stack refuses the configuration.
    SimBackend(const sim::Scenario& scenario, const Options& options,
               std::optional<mission::MissionScript> mission = std::nullopt);
    ~SimBackend() override;

    bool simulating() const override { return true; }
    void attach(server::CommandDispatcher& dispatcher, server::ComponentRegistry& components,
                server::Messenger& messenger) override;
    void start() override { loop_->start(); }
    void stop() override { loop_->stop(); }
    const server::VehicleStateSource& stateSource() const override { return loop_->stateSource(); }
    std::string summary() const override;
    std::set<std::string> streams() const override { return loop_->streams(); }
    void setPublisher(Publisher publisher) override { loop_->setPublisher(std::move(publisher)); }
    void setLinkMonitor(std::function<bool()> pilot_present) override {
        loop_->setLinkMonitor(std::move(pilot_present));
    }
    std::optional<std::string> finished() const override { return loop_->finished(); }
    onboard::LineTap* lineTap() override { return loop_->lineTap(); }
    std::optional<FlightReport> flightReport() const override { return report(); }

    rllc::Telemetry telemetry() const { return loop_->telemetry(); }
    FlightReport report() const;

  private:
    rllc::KeyValues statusReport() const;
    server::DispatchResult deviceFault(const rllc::Message& m);

    std::string scenario_name_;
    std::string sensors_;  // the simulated sensors' models, as the report names them
    Options options_;
    sim::Simulator sim_;
    // FAULT requests to the source (SimSource, or ThroughDevicesSource), owned by loop_.
    std::function<void(const SimFaultRequest&)> request_fault_;
    // FAULT <sensor> device-<kind>: to the ThroughDevicesSource; empty in process.
    std::function<void(const DeviceFaultOption&)> request_device_fault_;
    std::string devices_text_;  // --through-devices: where the emulated devices are
    SimEvaluator evaluator_;
    std::unique_ptr<FlightLoop> loop_;  // last: stopped and destroyed before the rest
};

// Loads --sim's scenario (a built-in name or a file). nullopt with `error` set on failure.
std::optional<sim::Scenario> loadSimScenario(const std::string& name_or_path, std::string* error);

// The stack's configuration for a scenario: its geofence (`bounds`), the chosen controller and
// SLAM mode.
VehicleStackConfig stackConfigFor(const sim::Scenario& scenario, const Options& options);

}  // namespace kestrel::daemon
