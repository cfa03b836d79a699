#include "flight_loop.h"

#include <chrono>
#include <cmath>
#include <numbers>
#include <span>
#include <stdexcept>

#include "kestrel/blackbox/log_verbs.h"
#include "kestrel/control/loop_terms.h"
#include "kestrel/protocol/message.h"
#include "kestrel/protocol/stream_codec.h"
#include "kestrel/sensors/frames.h"
#include "kestrel/slam/projection.h"
#include "thread_priority.h"

namespace kestrel::daemon {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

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

rllc::Level levelFor(sensors::SourceEventLevel level) {
    switch (level) {
        case sensors::SourceEventLevel::Info:
            return rllc::Level::Info;
        case sensors::SourceEventLevel::Warning:
            return rllc::Level::Warning;
        case sensors::SourceEventLevel::Error:
            return rllc::Level::Error;
        case sensors::SourceEventLevel::Fatal:
            return rllc::Level::Fatal;
    }
    return rllc::Level::Info;
}

bool airborneState(control::FlightState s) {
    return s != control::FlightState::Landed && s != control::FlightState::EStop;
}

}  // namespace

VehicleStackConfig stackConfigFor(const Options& options,
                                  std::optional<control::Geofence> geofence) {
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
    c.flight.geofence = geofence;
    c.slam_extra_delay_s = options.slam_delay_ms / 1000.0;
    return c;
}

FlightLoopConfig loopConfigFor(const Options& options, std::optional<control::Geofence> geofence) {
    FlightLoopConfig c;
    c.stack = stackConfigFor(options, std::move(geofence));
    c.header_config = "controller=" + options.controller + " slam=" + options.slam_mode +
                      (options.mission ? " mission=" + *options.mission : "");
    c.blackbox = options.blackbox;
    c.blackbox_dir = options.blackbox_dir;
    c.record_raw = options.record_raw;  // only with devices or --through-devices (options.cpp)
    c.controller = options.controller;
    c.slam_mode = options.slam_mode;
    c.link_loss_land_s = options.link_loss_land_s;
    c.low_battery_percent = options.low_battery_percent;
    return c;
}

FlightLoop::FlightLoop(FlightLoopConfig config, std::unique_ptr<sensors::SensorSource> source,
                       std::unique_ptr<sensors::Actuator> actuator, FlightEvaluator* evaluator,
                       std::optional<mission::MissionScript> mission)
    : config_(std::move(config)),
      source_(std::move(source)),
      actuator_(std::move(actuator)),
      evaluator_(evaluator),
      stack_(config_.stack),
      loop_timing_(source_ ? source_->period() : 0.0, source_ ? source_->speed() : std::nullopt) {
    if (!source_) throw std::invalid_argument("the flight loop needs a sensor source");
    if (!actuator_) throw std::invalid_argument("the flight loop needs an actuator");
    if (mission) mission_.emplace(std::move(*mission));
    command_.armed = false;
}

FlightLoop::~FlightLoop() {
    stop();
}

void FlightLoop::attach(server::CommandDispatcher& dispatcher,
                        server::ComponentRegistry& components, server::Messenger& messenger) {
    messenger_ = &messenger;
    dispatcher_ = &dispatcher;
    addComponents(components);
    registerVehicleCommands(dispatcher);
    if (config_.blackbox) startBlackbox(dispatcher, messenger);
    messenger.info("Control", "Start-Up - Flight stack: controller " + config_.controller +
                                  ", SLAM " + config_.slam_mode);
    if (mission_) {
        messenger.info("Mission", "Mission '" + mission_->script().name + "' loaded: " +
                                      std::to_string(mission_->script().steps.size()) + " steps");
    }
}

void FlightLoop::startBlackbox(server::CommandDispatcher& dispatcher,
                               server::Messenger& messenger) {
    blackbox::RecorderConfig rc;
    rc.directory = config_.blackbox_dir;
    protocol::blackbox::FlightHeader header;
    header.daemon_version = "kestrel-onboard";
    header.scenario = config_.scenario;
    header.seed = config_.seed;
    header.config = config_.header_config;
    if (config_.record_raw) header.raw_devices = source_->rawDevices();
    const slam::ProjectionConfig& lidar = stack_.config().slam.projection;
    header.lidar_mount = {lidar.mount_offset.x(), lidar.mount_offset.y(), lidar.mount_offset.z(),
                          lidar.mount_yaw};
    // Flight time is the source's time: the recorder reads the source's clock.
    blackbox_ = std::make_unique<blackbox::Recorder>(
        rc, header, source_->clock(), [&messenger](const std::string& error) {
            messenger.post(rllc::Level::Fatal, "Blackbox",
                           "recording stopped: " + error + "; the flight goes on");
        });
    messenger.addObserver([r = blackbox_.get()](const server::Messenger::Entry& e) {
        r->message(e.message.level, e.message.source, e.message.text);
    });
    rllc_tap_ = std::make_unique<blackbox::RllcTap>(*blackbox_);
    if (config_.record_raw) {
        // Called inside source_->next() on this loop thread, the thread that calls observe():
        // flightTime() is taken against the log the record goes into (recorder.h). One queue
        // push per chunk: ≈ 250 chunks/s with a LiDAR, an IMU and a sonar (BLACKBOX.md §4.3).
        source_->setRawSink([r = blackbox_.get()](const char* device, sensors::RawDirection dir,
                                                  std::span<const std::uint8_t> bytes, double t) {
            r->record(protocol::blackbox::RawRecord{r->flightTime(t),
                                                    device,
                                                    sensors::rawDirectionName(dir),
                                                    {bytes.begin(), bytes.end()}});
        });
        messenger.info("Blackbox",
                       "Start-Up - recording the devices' raw bytes (" + header.raw_devices + ")");
    }
    if (blackbox_->recording()) {
        messenger.info("Blackbox", "Start-Up - recording to " + blackbox_->path());
    }
    // LOG list|get|sum: the station downloads the logs of this folder, this one included.
    log_store_ = std::make_unique<blackbox::LogStore>(
        blackbox_->directory(), [r = blackbox_.get()] { return r->active(); });
    dispatcher.registerHandler(
        "LOG", [store = log_store_.get()](const server::SessionInfo&, const rllc::Message& m) {
            return server::DispatchResult{blackbox::handleLog(*store, m), false};
        });
}

void FlightLoop::start() {
    if (thread_.joinable()) return;
    stop_ = false;
    thread_ = std::thread([this] { run(); });
}

void FlightLoop::stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
    // The source outlives the recorder (members) and its drivers still write at their stop (the
    // LiDAR's QT): the sink must not reach a destroyed recorder. The loop thread has ended.
    if (config_.record_raw) source_->setRawSink({});
    if (blackbox_) blackbox_->stop();
}

std::optional<std::string> FlightLoop::finished() const {
    std::lock_guard lock(mutex_);
    return finished_;
}

void FlightLoop::post(rllc::Level level, const std::string& source, const std::string& text) {
    if (messenger_) messenger_->post(level, source, text);
}

void FlightLoop::stepMission(double t) {
    if (!mission_ || !dispatcher_) return;
    {
        std::lock_guard lock(mutex_);
        if (finished_) return;
    }
    // After the actuator was lost in flight no further step is sent: the flight only lands.
    if (!mission_->finished() && !actuator_lost_in_flight_) {
        mission::MissionProgress progress;
        // Ready to fly: the stack's checks and an actuator that reaches the vehicle (a flight
        // controller seen, fresh and armable).
        progress.ready = stack_.ready() && actuator_->health().ok;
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
    } else if (actuator_lost_in_flight_ && landed) {
        done = "mission failed: actuator lost in flight (" + *actuator_lost_in_flight_ + ")";
    } else if (mission_->completed() && landed) {
        done = "mission complete";
    } else if (t > config_.mission_time_limit_s) {
        done = "mission failed: not finished after " +
               rllc::formatNumber(config_.mission_time_limit_s, 0) + " s of flight time";
    } else if (const auto why = evaluator_ ? evaluator_->failure() : std::nullopt) {
        done = "mission failed: " + *why;
    }
    if (done) {
        if (messenger_) messenger_->info("Mission", *done);
        std::lock_guard lock(mutex_);
        finished_ = done;
    }
}

void FlightLoop::run(bool until_finished) {
    // Paced at real time or slower, the loop sleeps between frames: real-time scheduling wakes
    // it ahead of the server's threads and other processes (its period jitter). Not faster, where
    // it may never sleep and would starve the server's threads.
    const std::optional<double> speed = source_->speed();
    if (speed && *speed <= 1.0 && !until_finished) {
        const auto why = useRealtimeScheduling(kControlPriority);
        if (why) {
            post(rllc::Level::Info, "Control",
                 "control loop keeps normal scheduling (SCHED_FIFO refused: " + *why + ")");
        } else if (messenger_) {
            messenger_->info("Control", "control loop runs with SCHED_FIFO priority " +
                                            std::to_string(kControlPriority));
        }
    }
    wall0_ = std::chrono::steady_clock::now();
    const onboard::Clock& clock = source_->clock();
    last_frame_t_ = clock.now();

    while (!stop_.load(std::memory_order_relaxed)) {
        bool done;
        {
            std::lock_guard lock(mutex_);
            done = finished_.has_value();
        }
        if (done && until_finished) break;
        // Link loss is watched only when a pilot can hold the seat and no mission flies.
        stack_.setPilotPresent(link_monitor_ && !mission_ ? std::optional<bool>(link_monitor_())
                                                          : std::nullopt);
        if (done) {
            // The mission is over: keep the last state, do not fly on.
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        } else {
            while (!stop_.load(std::memory_order_relaxed)) {
                const double start = wall();
                std::optional<sensors::SensorFrame> frame = source_->next();
                if (!frame) {
                    // The source's devices are silent but its clock runs: an empty frame at
                    // clock time, so the watchdogs see the silence and the actuator gets a
                    // fresh command (never a stale one).
                    const double now = clock.now();
                    if (now - last_frame_t_ < kStallFrameS) break;
                    if (!stall_noted_) {
                        stall_noted_ = true;
                        post(rllc::Level::Warning, "Sensors",
                             "no sensor frame for " + rllc::formatNumber(now - last_frame_t_, 3) +
                                 " s: the loop goes on with empty frames");
                    }
                    frame = sensors::SensorFrame{};
                    frame->t = now;
                } else if (stall_noted_) {
                    stall_noted_ = false;
                    post(rllc::Level::Info, "Sensors", "sensor frames back");
                }
                iterate(*frame, start);
                std::lock_guard lock(mutex_);
                if (finished_) break;
            }
        }
        housekeeping(wall());
    }
}

double FlightLoop::wall() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0_).count();
}

void FlightLoop::iterate(const sensors::SensorFrame& raw, double wall_start) {
    const double iteration_t = last_frame_t_;
    std::optional<sensors::SensorFrame> checked = guard_.check(raw);
    if (!checked) return;
    const sensors::SensorFrame& frame = *checked;
    last_frame_t_ = frame.t;
    command_ = stack_.process(frame);
    actuator_->send(command_);
    // The SLAM fixes that reached the estimator in this iteration: scans of up to
    // slam_latency_s (or, in real time, longer) ago.
    const std::vector<slam::SlamFix> fixes = stack_.takeFixes();
    // Each accepted fix to the flight controller's estimator (MAVLink ODOMETRY; the simulator's
    // actuator ignores it).
    for (const slam::SlamFix& f : fixes) {
        if (!f.accepted) continue;
        sensors::PoseReport p;
        p.t = f.t;
        p.x = f.x;
        p.y = f.y;
        p.z = f.z;
        p.yaw = f.yaw;
        p.var_x = f.covariance(0, 0);
        p.var_y = f.covariance(1, 1);
        p.var_yaw = f.covariance(2, 2);
        actuator_->pose(p);
    }
    if (frame.lidar) latest_scan_ = frame.lidar;
    if (frame.dose) {  // FrameGuard passed only finite, non-negative rates
        local_.dose = frame.dose->rate;
        ++local_.dose_seq;
    }
    const std::vector<std::string> failsafes = stack_.takeFailsafes();
    if (blackbox_) {
        record(frame, command_, fixes);
        // The safety monitor's one-shot failsafes (link_loss, battery_low, …) as black-box
        // events too (the flag-like ones are tracked in record()).
        for (const auto& name : failsafes)
            blackbox_->event("failsafe", name, "triggered");
    }
    const VehicleSnapshot v = stack_.snapshot();
    {
        std::lock_guard lock(mutex_);
        calculated_.sample(frame.t, airborneState(v.state), true, v.position, v.setpoint,
                           source_->period());
    }
    if (evaluator_) {
        evaluator_->observe(
            FlightObservation{frame, command_, v, fixes, failsafes, source_->period()});
    }
    ++local_.steps;
    if (route_flying_.load(std::memory_order_relaxed)) trackRoute();
    stepMission(frame.t);
    loop_timing_.record(wall_start, wall(), iteration_t);
}

void FlightLoop::housekeeping(double wall_s) {
    if (latest_scan_ && publisher_ && wall_s - last_scan_wall_ >= kScanPeriodS) {
        publishScan(*latest_scan_);
        last_scan_wall_ = wall_s;
        latest_scan_.reset();
    }
    publishMap();
    for (const safety::Sensor s : stack_.takeReinitRequests()) {
        source_->reinitialise(safety::sensorKey(s));
        std::lock_guard lock(mutex_);
        ++reinit_counts_[static_cast<int>(s)];
    }
    for (const auto& e : source_->takeEvents())
        post(levelFor(e.level), e.source, e.text);
    for (const auto& n : guard_.takeNotices())
        post(rllc::Level::Warning, n.source, n.text);
    for (const auto& e : stack_.takeEvents())
        post(levelFor(e.event.level), e.source, e.event.text);
    const sensors::ActuatorHealth health = actuator_->health();
    if (health.ok != actuator_ok_) {
        actuator_ok_ = health.ok;
        if (health.ok) {
            post(rllc::Level::Info, "Control", "actuator " + health.name + " ready");
        } else {
            post(rllc::Level::Error, "Control",
                 "actuator " + health.name + " not ready: " + health.detail);
            const control::FlightState state = stack_.snapshot().state;
            if (state != control::FlightState::Landed && state != control::FlightState::EStop &&
                !actuator_lost_in_flight_) {
                // Commands no longer reach the vehicle: the flight is over. The flight
                // controller's own failsafe takes it when the setpoints stop arriving (PX4:
                // COM_OF_LOSS_T, then COM_OBL_RC_ACT); should they reach it again, they say
                // land, never the mission's next step.
                actuator_lost_in_flight_ = health.name + ": " + health.detail;
                stack_.command([](control::FlightStack& s) { return s.land(); });
                post(rllc::Level::Error, "Control",
                     "actuator lost in flight (" + *actuator_lost_in_flight_ +
                         "): landing; the flight controller's failsafe acts while it hears "
                         "nothing");
            }
        }
    }
    if (wall_s - last_devices_wall_ >= 0.5) {
        last_devices_wall_ = wall_s;
        for (const sensors::DeviceStatus& d : source_->devices()) {
            if (d.sensor == "fc") continue;  // no checklist item: the actuator's health gates it
            const char* item = d.sensor == "imu" ? "IMU" : d.sensor == "lidar" ? "LiDAR" : "sonar";
            stack_.describeDevice(item, d.describe());
        }
    }
    if (blackbox_ && wall_s - last_finish_check_wall_ >= 1.0) {
        last_finish_check_wall_ = wall_s;
        reportFinishedLogs();
    }
    local_.t = last_frame_t_;
    local_.wall_s = wall_s;
    std::lock_guard lock(mutex_);
    snapshot_ = local_;
}

void FlightLoop::reportFinishedLogs() {
    const auto reports = blackbox_->finishReports();
    for (; finish_reports_seen_ < reports.size(); ++finish_reports_seen_) {
        const auto& r = reports[finish_reports_seen_];
        // A log this daemon closed cleanly is the normal case; a killed daemon's log repaired at
        // start, or one that could not be made whole, is for the operator to know.
        if (r.ok() && r.ended_cleanly) continue;
        post(r.ok() ? rllc::Level::Warning : rllc::Level::Error, "Blackbox", r.message);
    }
}

void FlightLoop::publishScan(const sensors::LidarScan& scan) {
    const VehicleSnapshot v = stack_.snapshot();
    // The sensor's pose, so that a client needs no mount: its origin (position + R·offset) and
    // bearings from the body's forward axis (the mount's yaw added), RLLC.md §5.6.
    const slam::ProjectionConfig& mount = stack_.config().slam.projection;
    const Eigen::Vector3d origin =
        v.position + frames::bodyToWorld(v.roll, v.pitch, v.yaw) * mount.mount_offset;
    rllc::ScanLine line;
    line.t = scan.t;
    line.x = origin.x();
    line.y = origin.y();
    line.z = origin.z();
    line.roll = v.roll * kRadToDeg;
    line.pitch = v.pitch * kRadToDeg;
    line.yaw = v.yaw * kRadToDeg;
    line.first = (scan.first_bearing + mount.mount_yaw) * kRadToDeg;
    line.step = scan.bearing_step * kRadToDeg;
    // A garbage attitude sample can make the pose non-finite; RLLC has no encoding for that, and
    // a SCAN without a pose is useless to the station: skip the line rather than let the
    // formatter's exception end the loop's thread.
    for (const double value :
         {line.x, line.y, line.z, line.roll, line.pitch, line.yaw, line.first, line.step}) {
        if (!std::isfinite(value)) return;
    }
    line.ranges = scan.range;
    rllc::fitScanToLine(line);  // within RLLC's line limit: every k-th beam
    publisher_("scan", rllc::toMessage(line));
}

void FlightLoop::publishMap() {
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

}  // namespace kestrel::daemon
