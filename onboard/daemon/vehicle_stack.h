// VehicleStack: the onboard flight stack as the daemon runs it — SLAM (onboard/slam) feeding the
// flight stack (onboard/control: height, estimator, planner, controller, PieEye) — behind one
// sensor-source-agnostic call: process(SensorFrame) → VehicleCommand. The flight loop runs it
// over every sensor source alike: the simulator, the emulated devices, the real drivers.
//
// SLAM runs on its own thread (SlamWorker, slam_worker.h): process() hands it each scan with the
// attitude and height of that moment and goes on; a fix reaches the estimator at the first frame
// at or after scan time + `slam_latency_s` at which it is finished, stamped with the scan's time,
// so the estimator compensates the delay. The fix's other effects (lastFix(), takeFixes(),
// slamStats(), the MAP points, the checklist's SLAM item) take effect at that same frame.
// `slam_timing` (SlamTiming below):
//   RealTime       never waits: a fix slower than the latency arrives later (slamStats().late);
//                  when SLAM is busy, the newest scan wins (slamStats().dropped). Paced runs.
//   Deterministic  at frame time scan time + slam_latency_s the control thread waits for that
//                  scan's fix, scans are never dropped, and a vertical-guard refresh waits for the
//                  scans before it: a seed gives the same flight as Lockstep, at any machine speed
//                  (--speed max, headless missions, tests, tools). A wait is bounded by
//                  `slam_wait_limit_s` (then the run goes on without that fix, with an Error).
//   Lockstep       no SLAM thread: the scan is matched inside process() (the reference).
//
// Safety (safety_monitor.h, preflight_checklist.h): every frame also goes through the
// SafetyMonitor (Table 5.2 watchdog, link loss, low battery), whose actions are applied here: to
// the flight stack (HOLD, LAND, return to the take-off point), to SLAM (a new map, done by the
// SLAM thread between two scans: the new map's frame is tied to the world frame at the INS
// estimate, so fixes, MAP lines and the vertical guard stay in one world frame) and, as
// requests, to the sensor drivers (takeReinitRequests()).
// The pre-flight checklist (IMU, LiDAR, sonar, barometer, height, SLAM, battery) gates TAKEOFF:
// refusal("TAKEOFF") says which item failed.
// Vertical guard (seed's Figure 7.22) and PieEye's blind sector (pie_eye.h): the obstacle points
// near the vehicle's column (the SLAM thread's obstacle memory, slam_worker.h) are handed to
// FlightStack::setObstaclePoints, refreshed every `guard_refresh_s` or when the vehicle has moved
// `guard_refresh_move` since the last query — a message to the SLAM thread, which reads the
// memory between scans (real time: the answer is applied when it comes, one query at a time).
//
// Threads: process() on the control thread; commands, telemetry() and the stats from any thread
// (one mutex guards the flight stack, the safety monitor, the checklist and the SLAM results;
// it is never held while waiting for SLAM). The SLAM engine is used by the SLAM thread only.
#pragma once

#include <array>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "kestrel/control/flight_stack.h"
#include "kestrel/protocol/telemetry.h"
#include "kestrel/safety/battery_monitor.h"
#include "kestrel/safety/preflight_checklist.h"
#include "kestrel/safety/safety_monitor.h"
#include "kestrel/sensors/samples.h"
#include "kestrel/sensors/vehicle_command.h"
#include "kestrel/slam/pose2d.h"
#include "kestrel/slam/slam.h"
#include "slam_worker.h"

namespace kestrel::daemon {

// How process() and the SLAM thread keep time (see the top of this file).
enum class SlamTiming { RealTime, Deterministic, Lockstep };

struct VehicleStackConfig {
    std::string slam_mode = "kestrel";  // kestrel | thesis (slam.h)
    double slam_latency_s = 0.02;       // s from scan time to the fix reaching the estimator
    SlamTiming slam_timing = SlamTiming::Deterministic;
    double slam_wait_limit_s = 10;    // s, Deterministic: longest wait for one fix or map query
    double slam_extra_delay_s = 0;    // s added to every scan match (SlamWorkerConfig)
    double thesis_fix_sigma = 0.05;   // m, fix noise when the SLAM mode gives no covariance
    double map_publish_voxel = 0.10;  // m; MAP lines carry one point per cell of this, once
    double guard_query_radius =
        2.0;                       // m horizontally: obstacle points kept (guard, PieEye's blind)
    double guard_refresh_s = 0.5;  // s between map queries while airborne
    double guard_refresh_move = 0.5;  // m moved since the last query → query again
    control::FlightStackConfig flight;
    planning::RoutePlannerConfig route;  // PLAN, FOLLOW, GOTO … around (RLLC.md §5.2.1)
    slam::SlamConfig slam;
    safety::SafetyConfig safety;
    safety::BatteryMonitorConfig battery;
};

// An operator message from the stack; source "Control" (flight stack) or "Safety".
struct StackEvent {
    std::string source;
    control::FlightEvent event;
};

// What the operator sees of the stack (TEL); copied under the lock.
struct VehicleSnapshot {
    double t = 0;
    control::FlightState state = control::FlightState::Landed;
    Eigen::Vector3d position{0, 0, 0};  // m, estimate
    Eigen::Vector3d velocity{0, 0, 0};
    double roll = 0, pitch = 0, yaw = 0;         // rad: IMU attitude, estimated heading
    Eigen::Vector3d target{0, 0, 0};             // m, where the vehicle is going
    Eigen::Vector3d setpoint{0, 0, 0};           // m, the planner's ramped setpoint now
    Eigen::Vector3d setpoint_velocity{0, 0, 0};  // m/s, the ramp's velocity now
    double setpoint_yaw = 0;                     // rad, the ramped yaw setpoint now
    bool setpoint_moving = false;
    bool coasting = true;
    control::Failsafes failsafes;
    int pie_eye_level = 0;
    std::vector<int> pie_severity;  // per PieEye slice, 0 = clear
    // Per PieEye slice, where its distance came from: 's' the scan, 'm' the obstacle memory
    // (the scanner's blind sector), 'u' unknown (never observed). Empty before the first scan.
    std::string pie_sources;
    std::string pie_mode = "clear";          // pieEyeModeName: clear, centre, stop, push
    std::optional<double> pie_push_bearing;  // rad, heading frame, while a push is on
    bool slam_degenerate = false;
    double slam_rms = 0;
    double height = 0;
    std::string height_source = "none";
    std::string controller = "kestrel";
};

struct SlamStats {
    std::vector<double> update_ms;  // per processed scan
    std::size_t scans = 0, accepted = 0, degenerate = 0, inserted = 0;
    std::size_t map_points = 0;
    // Scans the SLAM thread never matched because a newer one arrived while it was busy
    // (RealTime), and fixes that reached the estimator after more than slam_latency_s of frame
    // time because SLAM was slower than that (RealTime; Deterministic waits instead).
    std::size_t dropped = 0, late = 0;
    // Deterministic: waits that ran out (slam_wait_limit_s); the run then is no longer
    // reproducible.
    std::size_t wait_timeouts = 0;
};

class VehicleStack {
  public:
    // Throws std::invalid_argument for an unknown SLAM mode or an invalid config.
    explicit VehicleStack(VehicleStackConfig config);
    // With a given engine (config.slam_mode is then only a label), e.g. a test double.
    VehicleStack(VehicleStackConfig config, std::unique_ptr<slam::SlamEngine> engine);
    ~VehicleStack();

    sensors::VehicleCommand process(const sensors::SensorFrame& frame);

    // Commands from the operator or a mission: "" when accepted, else "<code> <text>".
    control::CommandResult command(
        const std::function<control::CommandResult(control::FlightStack&)>& action);

    // The battery monitor's reading, from the frames' battery samples (battery_monitor.h): volts
    // for the controller's sag compensation, the state of charge (%) for the low-battery
    // failsafe, the checklist and TEL; nullopt when stale or never seen.
    std::optional<double> batteryPercent() const;
    std::string batteryState() const;  // BatteryMonitor::state(): ok|unknown|stale|none
    // Whether a pilot holds the seat (link monitoring); nullopt = not monitored (a mission flies).
    void setPilotPresent(std::optional<bool> present);
    // Why the stack refuses `verb` now (pre-flight checklist for TAKEOFF, low-battery return for
    // everything but LAND and ESTOP), as "<code> <text>"; nullopt = let the flight stack decide.
    std::optional<std::string> refusal(const std::string& verb) const;
    // The checklist's results now (STATUS safety).
    std::vector<safety::PreflightChecklist::Result> checklist() const;
    std::size_t checklistSize() const { return checklist_.size(); }
    // The device behind a checklist item ("IMU", "LiDAR", "sonar"), named in its lines.
    void describeDevice(const std::string& item, std::string description);

    VehicleSnapshot snapshot() const;
    // The target is reached: holding, setpoint at rest, estimate within 0.15 m and slow, and the
    // goal was not abandoned (below); or collision avoidance stopped the motion within 0.15 m of
    // its goal (reached then, whatever PieEye's push does after it, until the next goal).
    bool targetReached() const;
    // Why the last commanded goal will not be reached: collision avoidance, or a failsafe hold
    // with a cause (SafetyCommand::cause, e.g. a LiDAR timeout), interrupted the GOTO, TAKEOFF or
    // VEL and the vehicle now holds where it stopped (e.g. "collision avoidance stopped the GOTO
    // at (x, y, z), 1.20 m short of (x, y, z)", "LiDAR timeout stopped the GOTO at …"). nullopt:
    // not abandoned. The next accepted command that sets a new goal or state clears it.
    std::optional<std::string> targetAbandoned() const;
    // Pre-flight: every checklist item passes (Good-to-Go).
    bool ready() const;
    std::vector<StackEvent> takeEvents();
    // Failsafe kinds triggered since the last call (report names, e.g. "link_loss").
    std::vector<std::string> takeFailsafes();
    // Sensors the safety monitor asks the drivers to re-initialise, since the last call.
    std::vector<safety::Sensor> takeReinitRequests();
    // SLAM resets (new maps) so far.
    std::size_t slamResets() const;
    bool linkLost() const;
    // Map points added since the last call (world frame, thinned), for MAP lines.
    std::vector<std::array<float, 3>> takeNewMapPoints();
    // Latest SLAM fix (world frame) for evaluation: time, x, y, yaw.
    std::optional<slam::SlamFix> lastFix() const;
    // Every SLAM fix (world frame) that reached the estimator since the last call, in scan order;
    // fix.t is the scan's time (evaluation, black box).
    std::vector<slam::SlamFix> takeFixes();
    SlamStats slamStats() const;
    // A route from the vehicle's estimated position to `target` over the SLAM thread's
    // free-space map (slam_worker.h), waiting at most slam_wait_limit_s for it. Refused (!ok,
    // with why) while the estimate coasts without SLAM. Any thread (it only queues the request
    // and waits for its answer).
    planning::RoutePlan planRoute(const Eigen::Vector3d& target);
    control::ControlTerms controlTerms() const;
    const VehicleStackConfig& config() const { return config_; }

  private:
    struct InFlight {
        std::uint64_t seq;
        double due;  // frame time at which the fix is due at the estimator
    };
    void submitScan(const sensors::LidarScan& scan);  // control thread
    // The fix due at frame time t (the newest one), after applying every finished due result.
    std::optional<control::PositionFix> collectSlam(double t);  // control thread
    control::PositionFix positionFix(const slam::SlamFix& f) const;
    bool lidarFrozen(const sensors::LidarScan& scan);   // control thread; true: drop the scan
    void applySafety(const safety::SafetyOutput& out);  // under mutex_
    bool goalReached() const;                           // targetReached(), under mutex_
    void newGoal();                // nothing abandoned or reached yet; under mutex_
    bool holdingAtTarget() const;  // under mutex_
    void noteAbandonedGoal(control::FlightState state_before,
                           const std::optional<Eigen::Vector3d>& goal_before);  // under mutex_
    // The motion interrupted by `cause` is abandoned, said by `component` (under mutex_).
    void abandon(const std::string& cause, const char* component, control::FlightState state_before,
                 const std::optional<Eigen::Vector3d>& goal_before);
    void refreshGuard(double t);  // control thread
    void buildChecklist();
    void error(double t, const std::string& text);  // takes mutex_

    VehicleStackConfig config_;
    SlamWorker slam_;                               // calls from the control thread only
    std::deque<InFlight> in_flight_;                // control thread only, by seq
    std::map<std::uint64_t, SlamResult> finished_;  // control thread only, by seq
    std::optional<std::uint64_t> guard_query_;      // control thread only: unanswered
    std::optional<sensors::ImuSample> last_imu_;    // plausible; written under mutex_ (control)
    control::ImuValidator imu_check_;               // control thread only
    std::vector<float> last_scan_ranges_;           // control thread only: freeze check
    bool lidar_frozen_ = false;                     // control thread only
    bool reset_pending_ = false;  // control thread only: tie the next map to the estimate
    slam::Pose2D map_to_world_;   // control thread only: current SLAM map → world
    double guard_t_ = -1e9;       // control thread only
    Eigen::Vector3d guard_at_{1e9, 1e9, 1e9};
    std::vector<Eigen::Vector3d> guard_points_;  // control thread only, world, near the column

    mutable std::mutex mutex_;
    control::FlightStack flight_;
    safety::SafetyMonitor safety_;
    safety::PreflightChecklist checklist_;
    double now_ = 0;
    std::uint64_t frames_ = 0;  // frames processed
    std::optional<bool> pilot_present_;
    std::optional<std::string> abandoned_;  // see targetAbandoned()
    bool reached_at_stop_ = false;          // see targetReached()
    safety::BatteryMonitor battery_;
    std::vector<StackEvent> events_;
    std::vector<std::string> failsafes_;
    std::vector<safety::Sensor> reinit_requests_;
    std::size_t slam_resets_ = 0;
    bool reset_requested_ = false;  // set under mutex_, taken by process()
    std::vector<std::array<float, 3>> new_map_points_;
    std::optional<slam::SlamFix> last_fix_;
    std::vector<slam::SlamFix> new_fixes_;
    SlamStats slam_stats_;
};

}  // namespace kestrel::daemon
