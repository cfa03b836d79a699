// SimBackend: kestrel-onboard's vehicle when it runs the built-in simulator (`--sim SCENARIO`).
//
// It owns the Simulator (onboard/sim) and the VehicleStack (SLAM + flight stack) and steps them
// together on its own thread, paced by SimPacer (`--speed X|max`): each step the simulator turns
// the last vehicle command into sensor frames and the stack turns the frames into the next
// command. The stack never sees ground truth.
//   - TEL reports the stack's estimate (x y z, heading), the attitude from the orientation sensor,
//     the planner's target, the flight state as `mode`, and the battery monitor; ground truth is
//     published apart, as `gt_*` keys, for display and evaluation only (RLLC.md §5.3). With a
//     dosimeter, `dose` and `dose_seq`: the newest finite, non-negative sample and its number.
//   - The vehicle commands (TAKEOFF LAND HOLD GOTO MOVE YAW ROTATE VEL ESTOP) go to the flight
//     stack; refusals carry its reason (`ERR state not airborne`).
//   - `STREAM scan on`: the latest LiDAR scan 10 times per wall second, all 1080 beams, at the
//     estimated pose. `STREAM map on`: the points each SLAM map insertion adds, as MAP lines
//     (MAPSYNC resends them).
//   - Simulator and flight-stack events become MSG lines (sources `Sim`, `Control`).
//   - `FAULT <sensor> <kind> [at]` and `--fault` inject simulator faults.
//   - `STATUS loop`: the control loop's wall-clock timing (iteration time, period jitter,
//     pacing error) over its last 4000 iterations (loop_timing.h). At --speed <= 1 the loop's
//     thread asks for SCHED_FIFO priority 20 (thread_priority.h; a MSG says whether it got it).
//   - SLAM runs on its own thread (VehicleStack, slam_worker.h): RealTime timing when paced with
//     the server, Deterministic at --speed max and in headless missions (the same seed gives the
//     same flight at any machine speed). `STATUS slam` adds `dropped` and `late`.
//   - Safety (VehicleStack): TAKEOFF waits for the pre-flight checklist; link loss (no pilot in
//     the seat while airborne, no mission) holds, then lands after --link-loss-land; low battery
//     (--low-battery) returns to the take-off point; Table 5.2 sensor timeouts. MSG source
//     `Safety`; `STATUS safety` lists the checklist, the link and the re-initialisation requests.
//   - The black box (onboard/blackbox) records every sensor frame, SLAM fix, estimate, setpoint,
//     vehicle command, MSG and, apart, the ground truth, from t = 0 of the simulation.
//   - `--mission FILE` runs a mission script through the same dispatcher as network commands,
//     as the pilot; when it has finished and the vehicle has landed, finished() turns true and
//     the daemon stops. `--report FILE` writes the flight's figures as JSON (report()).
//
// Threads: attach/start/stop on the daemon's main thread; telemetry() and the command handlers on
// the I/O thread; the simulation, stack and mission on the backend's own thread.
#pragma once

#include <array>
#include <atomic>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>

#include "flight_report.h"
#include "kestrel/blackbox/change_tracker.h"
#include "kestrel/blackbox/log_store.h"
#include "kestrel/blackbox/log_verbs.h"
#include "kestrel/blackbox/recorder.h"
#include "kestrel/blackbox/rllc_tap.h"
#include "kestrel/mission/mission_runner.h"
#include "kestrel/sim/scenario.h"
#include "kestrel/sim/simulator.h"
#include "loop_timing.h"
#include "vehicle_backend.h"
#include "vehicle_stack.h"

namespace kestrel::daemon {

class SimBackend final : public VehicleBackend, private server::VehicleStateSource {
  public:
    // Throws std::invalid_argument when the simulator or the stack refuses the configuration.
    SimBackend(const sim::Scenario& scenario, const Options& options,
               std::optional<mission::MissionScript> mission = std::nullopt);
    ~SimBackend() override;

    bool simulating() const override { return true; }
    void attach(server::CommandDispatcher& dispatcher, server::ComponentRegistry& components,
                server::Messenger& messenger) override;
    void start() override;
    void stop() override;
    const server::VehicleStateSource& stateSource() const override { return *this; }
    std::string summary() const override;
    std::set<std::string> streams() const override { return {"scan", "map"}; }
    void setPublisher(Publisher publisher) override { publisher_ = std::move(publisher); }
    void setLinkMonitor(std::function<bool()> pilot_present) override {
        link_monitor_ = std::move(pilot_present);
    }
    std::optional<std::string> finished() const override;
    server::LineTap* lineTap() override { return rllc_tap_.get(); }
    std::optional<FlightReport> flightReport() const override { return report(); }

    rllc::Telemetry telemetry() const override;
    FlightReport report() const;

  private:
    struct Snapshot {
        double t = 0;  // s, simulation time
        sim::Truth truth;
        std::uint64_t steps = 0;
        double wall_s = 0;  // wall time the loop has run
        // The newest valid dosimeter sample (µSv/h) and its number, 1 for the first, +1 for each
        // later one; 0 = none yet. TEL `dose`/`dose_seq` (RLLC.md §5.3).
        double dose = 0;
        std::uint64_t dose_seq = 0;
    };
    struct FaultRequest {
        sim::SensorId sensor;
        std::optional<sim::FaultKind> kind;  // none = clear
        std::optional<double> at;
    };

    void loop();
    void stepMission(double t);
    void publishScan(const sensors::LidarScan& scan);
    // `fixes`: the SLAM fixes that reached the estimator in this iteration (takeFixes()).
    void record(const sensors::SensorFrame& frame, const sensors::VehicleCommand& command,
                const sim::Truth& truth, const std::vector<slam::SlamFix>& fixes);
    void recordControlTerms(double t);  // every active loop's P/I/D and output, flight time t
    void publishMap();
    rllc::KeyValues statusReport() const;
    std::string blackboxSummary() const;
    server::DispatchResult vehicleCommand(const rllc::Message& m);
    void registerVehicleCommands(server::CommandDispatcher& dispatcher);

    std::string scenario_name_;
    Options options_;
    sim::Simulator sim_;
    VehicleStack stack_;
    std::optional<mission::MissionRunner> mission_;  // sim thread only
    server::Messenger* messenger_ = nullptr;
    const server::CommandDispatcher* dispatcher_ = nullptr;
    Publisher publisher_;                 // set before start(); called from the sim thread
    std::function<bool()> link_monitor_;  // set before start(); called from the sim thread
    std::unique_ptr<blackbox::Recorder> blackbox_;   // created in attach(); thread-safe calls
    std::unique_ptr<blackbox::RllcTap> rllc_tap_;    // into blackbox_; created with it
    blackbox::ChangeTracker changes_;                // sim thread only: state/failsafe events
    std::unique_ptr<blackbox::LogStore> log_store_;  // LOG verb (I/O thread); with blackbox_

    mutable std::mutex mutex_;
    Snapshot snapshot_;
    std::deque<FaultRequest> fault_requests_;
    FlightRecorder recorder_;               // guarded by mutex_
    std::optional<std::string> finished_;   // guarded by mutex_
    std::vector<rllc::Message> map_lines_;  // guarded by mutex_: every MAP line, for MAPSYNC
    std::uint64_t next_map_seq_ = 0;        // guarded by mutex_
    std::array<std::uint64_t, 4> reinit_counts_{};  // guarded by mutex_: per daemon::Sensor
    LoopTiming loop_timing_;  // the sim thread records, STATUS loop reads (its own mutex)

    static constexpr int kControlPriority = 20;  // SCHED_FIFO, at --speed <= 1 (if permitted)
    static constexpr double kScanPeriodS = 0.1;  // wall s between SCAN lines (10 Hz)
    static constexpr std::size_t kMaxMapLines = 40000;  // ≈ 2·10⁷ points, ≈ 120 MB worst case
    static constexpr std::size_t kMapSyncPage = 64;     // MAP lines per MAPSYNC reply (≈ 190 KB)

    std::atomic<bool> stop_{false};
    std::thread thread_;
};

// Loads --sim's scenario (a built-in name or a file). nullopt with `error` set on failure.
std::optional<sim::Scenario> loadSimScenario(const std::string& name_or_path, std::string* error);

// The stack's configuration for a scenario: its geofence (`bounds`), the chosen controller and
// SLAM mode.
VehicleStackConfig stackConfigFor(const sim::Scenario& scenario, const Options& options);

}  // namespace kestrel::daemon
