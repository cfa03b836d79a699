// VehicleStack: the onboard flight stack as the daemon runs it — SLAM (onboard/slam) feeding the
// flight stack (onboard/control: height, estimator, planner, controller, PieEye) — behind one
// sensor-source-agnostic call: process(SensorFrame) → VehicleCommand. The simulator's backend
// uses it today; real drivers will hand it the same frames.
//
// SLAM runs in lockstep with the frames (one scan, one process() call) and its fix reaches the
// estimator `slam_latency_s` later in frame time, stamped with the scan's time, so the estimator
// compensates a real delay — and a run is deterministic for a given seed, at any --speed. (On the
// vehicle, with real time, SLAM will run on its own thread; the estimator's delayed-fix handling
// is the same.)
//
// Threads: process() on the control thread; commands, telemetry() and the stats from any thread
// (one mutex guards the flight stack; SLAM is touched by process() only).
#pragma once

#include <array>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_set>
#include <vector>

#include "kestrel/control/flight_stack.h"
#include "kestrel/protocol/telemetry.h"
#include "kestrel/sensors/samples.h"
#include "kestrel/sensors/vehicle_command.h"
#include "kestrel/slam/slam.h"

namespace kestrel::daemon {

struct VehicleStackConfig {
    std::string slam_mode = "kestrel";  // kestrel | thesis (slam.h)
    double slam_latency_s = 0.02;       // s from scan time to the fix reaching the estimator
    double thesis_fix_sigma = 0.05;     // m, fix noise when the SLAM mode gives no covariance
    double map_publish_voxel = 0.10;    // m; MAP lines carry one point per cell of this, once
    control::FlightStackConfig flight;
    slam::SlamConfig slam;
};

// What the operator sees of the stack (TEL); copied under the lock.
struct VehicleSnapshot {
    double t = 0;
    control::FlightState state = control::FlightState::Landed;
    Eigen::Vector3d position{0, 0, 0};  // m, estimate
    Eigen::Vector3d velocity{0, 0, 0};
    double roll = 0, pitch = 0, yaw = 0;  // rad: IMU attitude, estimated heading
    Eigen::Vector3d target{0, 0, 0};      // m, where the vehicle is going
    Eigen::Vector3d setpoint{0, 0, 0};    // m, the planner's ramped setpoint now
    bool setpoint_moving = false;
    bool coasting = true;
    control::Failsafes failsafes;
    int pie_eye_level = 0;
    std::vector<int> pie_severity;  // per PieEye slice, 0 = clear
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
};

class VehicleStack {
  public:
    // Throws std::invalid_argument for an unknown SLAM mode or an invalid config.
    explicit VehicleStack(VehicleStackConfig config);

    sensors::VehicleCommand process(const sensors::SensorFrame& frame);

    // Commands from the operator or a mission: "" when accepted, else "<code> <text>".
    control::CommandResult command(
        const std::function<control::CommandResult(control::FlightStack&)>& action);

    // The battery monitor's reading, for the controller's sag compensation.
    void setBatteryVoltage(double volts);

    VehicleSnapshot snapshot() const;
    // The target is reached: holding, setpoint at rest, estimate within 0.15 m and slow.
    bool targetReached() const;
    // Pre-flight: the orientation sensor and the height have data and SLAM has an accepted fix.
    bool ready() const;
    std::vector<control::FlightEvent> takeEvents();
    // Map points added since the last call (world frame, thinned), for MAP lines.
    std::vector<std::array<float, 3>> takeNewMapPoints();
    // Latest SLAM fix (world frame) for evaluation: time, x, y, yaw.
    std::optional<slam::SlamFix> lastFix() const;
    SlamStats slamStats() const;
    control::ControlTerms controlTerms() const;
    const VehicleStackConfig& config() const { return config_; }

  private:
    struct PendingFix {
        double deliver_at;
        control::PositionFix fix;
    };
    void processScan(const sensors::LidarScan& scan);

    VehicleStackConfig config_;
    std::unique_ptr<slam::SlamEngine> slam_;             // control thread only
    std::optional<sensors::ImuSample> last_imu_;         // control thread only
    std::vector<PendingFix> pending_;                    // control thread only
    std::unordered_set<std::uint64_t> published_cells_;  // control thread only: MAP dedup

    mutable std::mutex mutex_;
    control::FlightStack flight_;
    std::vector<std::array<float, 3>> new_map_points_;
    std::optional<slam::SlamFix> last_fix_;
    SlamStats slam_stats_;
};

}  // namespace kestrel::daemon
