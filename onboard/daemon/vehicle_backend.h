// VehicleBackend: what the daemon runs for the vehicle. The daemon asks a BackendFactory for one
// (main.cpp picks it: with --lidar, --imu, --sonar, --fc or --vehicle the device backend, the
// generic FlightLoop over the real drivers (device_backend.h); else with --sim SimBackend, the
// same FlightLoop over the simulator; else IdleVehicle, reported landed and idle), then:
//   1. attach(): register command handlers (TAKEOFF, ...) and STATUS components, post start-up
//      MSGs — called once on the main thread before the server accepts clients;
//   2. start(): start the backend's own threads (e.g. the simulation loop);
//   3. stateSource(): read by the TelemetryBroadcaster on the I/O thread at the TEL rate — from
//      just before start() until after the server has stopped, so it must be valid from attach();
//   4. stop(): stop and join those threads — called after the server has stopped.
// Threads: attach/start/stop are called on the daemon's main thread; handlers and reporters run on
// the I/O thread (see CommandDispatcher and ComponentRegistry).
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <string>

#include "flight_report.h"
#include "kestrel/onboard/clock.h"
#include "kestrel/onboard/line_tap.h"
#include "kestrel/server/command_dispatcher.h"
#include "kestrel/server/component_registry.h"
#include "kestrel/server/messenger.h"
#include "kestrel/server/vehicle_state_source.h"
#include "options.h"

namespace kestrel::daemon {

class VehicleBackend {
  public:
    virtual ~VehicleBackend() = default;

    // Whether this backend is the simulator (sim_only verbs such as FAULT are accepted then).
    virtual bool simulating() const = 0;
    virtual void attach(server::CommandDispatcher& dispatcher,
                        server::ComponentRegistry& components, server::Messenger& messenger) = 0;
    virtual void start() = 0;
    virtual void stop() = 0;
    virtual const server::VehicleStateSource& stateSource() const = 0;
    // Streams this backend produces (RLLC `STREAM <name> on`): e.g. {"scan"}. A subscription to
    // any other stream is refused with ERR unsupported.
    virtual std::set<std::string> streams() const { return {}; }
    // Where stream lines go (SCAN, MAP); set by the daemon before start(). Thread-safe sink.
    using Publisher = std::function<void(const std::string& stream, const rllc::Message&)>;
    virtual void setPublisher(Publisher publisher) { (void)publisher; }

    // How the backend learns whether a pilot holds the seat (link-loss failsafe); called by the
    // daemon before start() when it serves RLLC; the function is thread-safe and cheap.
    virtual void setLinkMonitor(std::function<bool()> pilot_present) { (void)pilot_present; }

    // Set once the backend has nothing more to do (a mission finished): the daemon then stops,
    // giving this as the reason. Polled by the daemon's main loop.
    virtual std::optional<std::string> finished() const { return std::nullopt; }
    // The flight's figures (simulation), for --report and the headless summary.
    virtual std::optional<FlightReport> flightReport() const { return std::nullopt; }

    // Where the server reports every RLLC line (the black box); nullptr = nobody. Valid from
    // attach() until the backend is destroyed; called on the I/O thread.
    virtual onboard::LineTap* lineTap() { return nullptr; }

    // One line for the daemon's shutdown summary (after stop()); empty for nothing to say.
    virtual std::string summary() const { return {}; }
};

// `clock` is the daemon's clock (s since start) and outlives the backend.
using BackendFactory =
    std::function<std::unique_ptr<VehicleBackend>(const Options&, const onboard::Clock& clock)>;

}  // namespace kestrel::daemon
