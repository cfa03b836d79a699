// SimBackend: kestrel-onboard's vehicle when it runs the built-in simulator (`--sim SCENARIO`).
//
// It owns the Simulator (onboard/sim) and steps it on its own thread, paced by SimPacer
// (`--speed X|max`). The flight stack (estimator, SLAM, control) is not part of it yet, so the
// vehicle is disarmed and stays landed on its take-off mark; what TEL reports is what the sensors
// and the vehicle's own battery monitor say, never invented motion:
//   - roll, pitch, yaw from the orientation sensor (IMU), heading drift included;
//   - x y z = the take-off mark (the origin) and target = position, with `est=none` because no
//     estimator runs yet;
//   - battery from the simulated battery monitor;
//   - ground truth as separate `gt_*` keys, for display and evaluation only (RLLC.md §5.3).
// With `STREAM scan on` a session receives the latest LiDAR scan 10 times per wall second (at any
// --speed) as SCAN, all 1080 beams, at the reported pose.
// Simulator events (collision, battery empty, faults) become MSG lines from source `Sim`.
// RLLC `FAULT <sensor> <kind> [at]` is accepted (pilot only, simulation only) and queued to the
// simulation thread. `--fault SENSOR:KIND:AT` schedules faults from the command line.
//
// Threads: attach/start/stop on the daemon's main thread; telemetry() and the FAULT handler on the
// I/O thread; the simulation on the backend's own thread. Shared state is behind one mutex,
// held only to copy a small snapshot.
#pragma once

#include <atomic>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>

#include "kestrel/sim/scenario.h"
#include "kestrel/sim/simulator.h"
#include "vehicle_backend.h"

namespace kestrel::daemon {

class SimBackend final : public VehicleBackend, private server::VehicleStateSource {
public:
    // Throws std::invalid_argument when the simulator refuses the scenario or config.
    SimBackend(const sim::Scenario& scenario, const Options& options);
    ~SimBackend() override;

    bool simulating() const override { return true; }
    void attach(server::CommandDispatcher& dispatcher, server::ComponentRegistry& components,
                server::Messenger& messenger) override;
    void start() override;
    void stop() override;
    const server::VehicleStateSource& stateSource() const override { return *this; }
    std::string summary() const override;
    std::set<std::string> streams() const override { return {"scan"}; }
    void setPublisher(Publisher publisher) override { publisher_ = std::move(publisher); }

    rllc::Telemetry telemetry() const override;

private:
    struct Snapshot {
        double t = 0;                         // s, simulation time
        double roll = 0, pitch = 0, yaw = 0;  // rad, from the last IMU sample
        bool imu_seen = false;
        sim::Truth truth;
        std::uint64_t steps = 0;
        double wall_s = 0;  // wall time the loop has run
    };
    struct FaultRequest {
        sim::SensorId sensor;
        std::optional<sim::FaultKind> kind;  // none = clear
        std::optional<double> at;
    };

    void loop();
    void publishScan(const sensors::LidarScan& scan, const Snapshot& pose) const;
    rllc::KeyValues statusReport() const;

    std::string scenario_name_;
    Options options_;
    sim::Simulator sim_;
    server::Messenger* messenger_ = nullptr;
    Publisher publisher_;  // set before start(); called from the sim thread

    mutable std::mutex mutex_;
    Snapshot snapshot_;
    std::deque<FaultRequest> fault_requests_;

    static constexpr double kScanPeriodS = 0.1;  // wall s between SCAN lines (10 Hz)

    std::atomic<bool> stop_{false};
    std::thread thread_;
};

// Loads --sim's scenario (a built-in name or a file). nullopt with `error` set on failure.
std::optional<sim::Scenario> loadSimScenario(const std::string& name_or_path, std::string* error);

}  // namespace kestrel::daemon
