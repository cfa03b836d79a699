// FlightLoop: kestrel-onboard's vehicle, whatever flies it. One generic loop over a SensorSource
// (sensor_source.h) and an Actuator (actuator.h): the simulator in process, the simulator behind
// emulated devices and real drivers are implementations of those two; the loop cannot tell them
// apart. It owns the VehicleStack (SLAM + flight stack + safety + checklist), the mission runner,
// the black box, TEL, STATUS, the SCAN/MAP streams and the flight report.
//
// Each iteration: the source's next frame → FrameGuard (time going back, NaN, absurd values are
// dropped with a MSG naming the sensor) → VehicleStack::process → the command to the actuator →
// black box → the evaluator, if any (flight_evaluator.h: ground truth observes, never feeds the
// stack) → the mission. Between batches of frames (the source's nullopt): SCAN lines (10 per wall
// second), MAP lines, the source's and the stack's MSGs, re-initialisation requests to the source.
// A real-time source whose devices fall silent still lets its clock run: the loop then processes
// an empty frame at clock time every `kStallFrameS`, so the watchdogs act (Table 5.2) and the
// actuator always gets a fresh command.
//
//   - TEL: the stack's estimate, attitude, target, flight state as `mode`, the battery monitor's
//     charge (`battery`; `battery_state` ok|stale|none), and the evaluator's keys (`gt_*`).
//     With a dosimeter, `dose` and `dose_seq`: the newest finite, non-negative sample, numbered.
//   - Vehicle commands (TAKEOFF LAND HOLD GOTO MOVE YAW ROTATE VEL ESTOP) go to the flight stack;
//     TAKEOFF is refused while the actuator is not healthy; refusals carry the reason.
//   - STATUS slam, control, loop, safety, actuator, and one component per device behind the
//     source (`lidar`, `imu`, `sonar`: driver, endpoint, model, firmware, serial, rate, errors,
//     last sample); the checklist names each device in its lines.
//   - `--mission FILE`: a mission script through the same dispatcher as network commands, as the
//     pilot; finished() once it has finished and the vehicle has landed (or failed).
// Threads: attach/start/stop on the daemon's main thread; telemetry() and the command handlers on
// the I/O thread; the source, stack, actuator, evaluator and mission on the loop's own thread.
#pragma once

#include <array>
#include <atomic>
#include <chrono>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>

#include "flight_evaluator.h"
#include "flight_report.h"
#include "kestrel/blackbox/change_tracker.h"
#include "kestrel/blackbox/log_store.h"
#include "kestrel/blackbox/recorder.h"
#include "kestrel/blackbox/rllc_tap.h"
#include "kestrel/mission/mission_runner.h"
#include "kestrel/protocol/route_line.h"
#include "kestrel/safety/frame_guard.h"
#include "kestrel/sensors/actuator.h"
#include "kestrel/sensors/sensor_source.h"
#include "loop_timing.h"
#include "vehicle_backend.h"
#include "vehicle_stack.h"

namespace kestrel::daemon {

struct FlightLoopConfig {
    VehicleStackConfig stack;
    std::string source_name = "sim";  // TEL `source`
    std::string scenario;             // black-box header; "" = a real flight
    std::int64_t seed = 0;            // black-box header (simulation)
    std::string header_config;        // black-box header: controller, SLAM, mission
    bool blackbox = true;
    std::string blackbox_dir;  // "" = the recorder's default
    // --record-raw: the source's device bytes into the black box's `raw` stream (BLACKBOX.md
    // §4.3), the header's raw_devices from the source.
    bool record_raw = false;
    std::string controller = "kestrel", slam_mode = "kestrel";
    double link_loss_land_s = 30, low_battery_percent = 20;  // STATUS safety
    // A mission that has not finished after this much frame time has failed.
    double mission_time_limit_s = 1800;
};

class FlightLoop final : public VehicleBackend, private server::VehicleStateSource {
  public:
    static constexpr double kStallFrameS = 0.02;  // s of source clock without a frame

    // The evaluator may be null (a real flight); it must outlive the loop.
    FlightLoop(FlightLoopConfig config, std::unique_ptr<sensors::SensorSource> source,
               std::unique_ptr<sensors::Actuator> actuator, FlightEvaluator* evaluator = nullptr,
               std::optional<mission::MissionScript> mission = std::nullopt);
    ~FlightLoop() override;

    bool simulating() const override { return false; }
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
    onboard::LineTap* lineTap() override { return rllc_tap_.get(); }
    std::optional<FlightReport> flightReport() const override;

    rllc::Telemetry telemetry() const override;
    FlightReport report() const;
    std::uint64_t iterations() const {
        std::lock_guard lock(mutex_);
        return snapshot_.steps;
    }
    // "; black box PATH (N records written, M dropped)", or "; black box off".
    std::string blackboxSummary() const;

    // Runs the loop on the calling thread until stop() (another thread) or, with
    // `until_finished`, until finished(). start() runs it on the loop's own thread instead.
    void run(bool until_finished = false);

  private:
    struct Snapshot {
        double t = 0;  // s, frame time
        std::uint64_t steps = 0;
        double wall_s = 0;           // wall time the loop has run
        double dose = 0;             // µSv/h, the newest valid dosimeter sample
        std::uint64_t dose_seq = 0;  // its number (1 for the first); 0 = none yet
    };

    void iterate(const sensors::SensorFrame& frame, double wall_start);
    double wall() const;  // s since run() began
    void housekeeping(double wall_s);
    void stepMission(double t);
    void record(const sensors::SensorFrame& frame, const sensors::VehicleCommand& command,
                const std::vector<slam::SlamFix>& fixes);
    void recordControlTerms(double t);
    void publishScan(const sensors::LidarScan& scan);
    void publishMap();
    void reportFinishedLogs();  // MSGs for crashed logs repaired (or not) by the black box
    void post(rllc::Level level, const std::string& source, const std::string& text);
    server::DispatchResult vehicleCommand(const rllc::Message& m);
    void registerVehicleCommands(server::CommandDispatcher& dispatcher);
    // Routes around obstacles (flight_loop_routes.cpp, RLLC.md §5.2.1).
    struct Route {
        rllc::RouteLine line;
        Eigen::Vector3d from{0, 0, 0};  // the estimate it was planned from
        double planned_t = 0;           // s, frame time
    };
    server::DispatchResult planCommand(const rllc::Message& m);
    server::DispatchResult followCommand(const rllc::Message& m);
    server::DispatchResult goAround(const rllc::Message& m);
    // The plan for `target`, or the ERR that refuses it; refusal is set when not ok.
    planning::RoutePlan planOrRefuse(const Eigen::Vector3d& target,
                                     std::optional<server::DispatchResult>& refusal);
    void endRoutes(rllc::RouteState state);  // under routes_mutex_: proposed and flying end
    void trackRoute();                       // loop thread: done or abandoned
    void publishRoute(const rllc::RouteLine& line);
    void addComponents(server::ComponentRegistry& components);
    void startBlackbox(server::CommandDispatcher& dispatcher, server::Messenger& messenger);

    FlightLoopConfig config_;
    std::unique_ptr<sensors::SensorSource> source_;  // loop thread (clock(): any)
    std::unique_ptr<sensors::Actuator> actuator_;    // send(): loop thread; health(): any
    FlightEvaluator* evaluator_;
    VehicleStack stack_;
    safety::FrameGuard guard_;                       // loop thread only
    std::optional<mission::MissionRunner> mission_;  // loop thread only
    server::Messenger* messenger_ = nullptr;
    const server::CommandDispatcher* dispatcher_ = nullptr;
    Publisher publisher_;                 // set before start(); called from the loop thread
    std::function<bool()> link_monitor_;  // set before start(); called from the loop thread
    std::unique_ptr<blackbox::Recorder> blackbox_;   // created in attach(); thread-safe calls
    std::unique_ptr<blackbox::RllcTap> rllc_tap_;    // into blackbox_; created with it
    blackbox::ChangeTracker changes_;                // loop thread only
    std::unique_ptr<blackbox::LogStore> log_store_;  // LOG verb (I/O thread); with blackbox_

    // Loop thread only.
    sensors::VehicleCommand command_;  // the stack's answer to the last frame (motors off first)
    std::optional<sensors::LidarScan> latest_scan_;
    double last_scan_wall_ = -1.0;
    double last_frame_t_ = 0;
    bool stall_noted_ = false;
    bool actuator_ok_ = true;
    // Set when the actuator stopped reaching the vehicle while it flew (loop thread): the
    // flight lands and a mission fails once it is down.
    std::optional<std::string> actuator_lost_in_flight_;
    double last_finish_check_wall_ = -1e9;
    double last_devices_wall_ = -1e9;  // the checklist's device names, refreshed twice a second
    std::size_t finish_reports_seen_ = 0;
    Snapshot local_;
    FlightRecorder calculated_;  // the estimate against the setpoint (guarded by mutex_)
    std::chrono::steady_clock::time_point wall0_ = std::chrono::steady_clock::now();

    mutable std::mutex mutex_;
    Snapshot snapshot_;                     // guarded by mutex_
    std::optional<std::string> finished_;   // guarded by mutex_
    std::vector<rllc::Message> map_lines_;  // guarded by mutex_: every MAP line, for MAPSYNC
    std::uint64_t next_map_seq_ = 0;        // guarded by mutex_
    std::array<std::uint64_t, 4> reinit_counts_{};  // guarded by mutex_: per daemon::Sensor
    LoopTiming loop_timing_;  // the loop thread records, STATUS loop reads (its own mutex)
    // Held across a vehicle command and a route check, so a route's end is decided once.
    std::mutex routes_mutex_;
    std::optional<Route> proposed_, flying_;  // guarded by routes_mutex_
    std::uint64_t next_route_id_ = 1;         // guarded by routes_mutex_
    std::atomic<bool> route_flying_{false};   // flying_ is set: the loop checks it per frame

    static constexpr int kControlPriority = 20;         // SCHED_FIFO, when paced at <= real time
    static constexpr double kScanPeriodS = 0.1;         // wall s between SCAN lines (10 Hz)
    static constexpr std::size_t kMaxMapLines = 40000;  // ≈ 2·10⁷ points, ≈ 120 MB worst case
    static constexpr std::size_t kMapSyncPage = 64;     // MAP lines per MAPSYNC reply (≈ 190 KB)

    std::atomic<bool> stop_{false};
    std::thread thread_;
};

// The stack's configuration from the command line: controller, SLAM mode and timing, safety
// levels; `geofence` from the scenario or the vehicle's configuration.
VehicleStackConfig stackConfigFor(const Options& options,
                                  std::optional<control::Geofence> geofence = std::nullopt);

// The loop's configuration from the command line, whatever the source: the stack (as
// stackConfigFor), the black box, the safety options; the caller sets what is its own (source
// name, scenario, seed).
FlightLoopConfig loopConfigFor(const Options& options, std::optional<control::Geofence> geofence);

}  // namespace kestrel::daemon
