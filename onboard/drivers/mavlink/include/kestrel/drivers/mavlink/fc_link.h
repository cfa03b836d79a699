// FlightControllerLink: the flight-controller device — MavlinkLink (link.h: serial or UDP) +
// OffboardSession (offboard_session.h: heartbeats, watchdog, mode, arming) + FcTelemetry
// (conversions.h: the flight controller's telemetry as Kestrel samples), on one io_context.
//
// Out of it come ImuSample (HIGHRES_IMU / SCALED_IMU with ATTITUDE's orientation), BaroSample
// (SCALED_PRESSURE, height above the pressure when the link saw its first one, re-zeroed when the
// flight controller arms), BatterySample (BATTERY_STATUS and SYS_STATUS), SonarSample
// (DISTANCE_SENSOR facing down) and operator messages (source "FC": the link's events, the
// session's, STATUSTEXT). Into it go VehicleCommands, one per control tick, each becoming one
// SET_ATTITUDE_TARGET at once.
// Failsafe: if the link drops, status() says so (ok false) at once on a closed port, after
// heartbeat_timeout on a silent one; the flight controller's own failsafe (PX4 COM_OF_LOSS_T /
// COM_OBL_RC_ACT, ArduPilot's GUIDED timeout) acts when the setpoint stream stops reaching it.
// Threads: callbacks run on the io_context's thread (the owner runs it). command(), start(),
// stop(), status() and stats() may be called from any thread (command() is dispatched onto the
// io_context; it runs inside the owner's next poll or run). Destroy before the io_context.
// Time: `clock` (s, monotonic, advancing with real time: the tick is a wall-clock timer).
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include <boost/asio/io_context.hpp>

#include "kestrel/drivers/mavlink/link.h"
#include "kestrel/drivers/mavlink/offboard_session.h"
#include "kestrel/sensors/raw_bytes.h"
#include "kestrel/sensors/samples.h"
#include "kestrel/sensors/sensor_source.h"
#include "kestrel/sensors/vehicle_command.h"

namespace kestrel::drivers::mavlink {

struct FcLinkConfig {
    MavlinkLinkConfig link;
    OffboardSessionConfig session;  // its system / component ids are the link's
    double tick = 0.02;             // s: the session's timers (heartbeat, watchdog, acks)
};
std::optional<std::string> validate(const FcLinkConfig& config);

struct FcLinkCallbacks {
    std::function<void(const sensors::ImuSample&)> on_imu = {};
    std::function<void(const sensors::BaroSample&)> on_baro = {};
    std::function<void(const sensors::BatterySample&)> on_battery = {};
    std::function<void(const sensors::SonarSample&)> on_sonar = {};
    std::function<void(const sensors::SourceEvent&)> on_event = {};
    sensors::RawTap on_raw = {};
};

class FlightControllerLink {
  public:
    FlightControllerLink(boost::asio::io_context& io, FcLinkConfig config,
                         std::function<double()> clock, FcLinkCallbacks callbacks);
    ~FlightControllerLink();
    FlightControllerLink(const FlightControllerLink&) = delete;
    FlightControllerLink& operator=(const FlightControllerLink&) = delete;

    std::optional<std::string> start();  // an invalid configuration: the text, nothing started
    void stop();
    void command(const sensors::VehicleCommand& command);
    // SLAM's pose as one ODOMETRY (conversions.h: odometryFor, with the flight controller's latest
    // roll and pitch), time_usec = the pose's time on the caller's clock in µs (no TIMESYNC is
    // run, so the flight controller cannot map it onto its own clock). Dropped while the link
    // is down. Any thread (dispatched like command()).
    void pose(const sensors::PoseReport& pose);

    // The session's status (offboard_session.h), plus the link's: a closed port is "not ok"
    // with the link's last error at once.
    OffboardStatus status() const;
    MavlinkLinkStats stats() const;
    const MavlinkEndpoint& endpoint() const { return endpoint_; }

    class Impl;

  private:
    std::optional<std::string> invalid_;
    MavlinkEndpoint endpoint_;
    std::shared_ptr<Impl> impl_;
};

}  // namespace kestrel::drivers::mavlink
