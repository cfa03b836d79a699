// IdleVehicle: the truthful backend when there is neither a simulator nor vehicle drivers: the
// vehicle is landed and idle at the origin. TEL: mode=landed, zero attitude and position, target =
// position, battery=100, extra key source=none. STATUS component `vehicle`: state=off source=none.
// It accepts no commands (moving verbs get ERR unsupported from the dispatcher).
// Threads: telemetry() only reads the clock; safe from any thread.
#pragma once

#include "vehicle_backend.h"

namespace kestrel::daemon {

class IdleVehicle final : public VehicleBackend, private server::VehicleStateSource {
  public:
    // `requested_scenario`: the --sim scenario, if any (reported in the warning MSG and STATUS).
    IdleVehicle(const onboard::Clock& clock, std::optional<std::string> requested_scenario);

    bool simulating() const override { return false; }
    void attach(server::CommandDispatcher& dispatcher, server::ComponentRegistry& components,
                server::Messenger& messenger) override;
    void start() override {}
    void stop() override {}
    const server::VehicleStateSource& stateSource() const override { return *this; }

    rllc::Telemetry telemetry() const override;

  private:
    const onboard::Clock& clock_;
    std::optional<std::string> scenario_;
};

std::unique_ptr<VehicleBackend> makeIdleVehicle(const Options& options,
                                                const onboard::Clock& clock);

}  // namespace kestrel::daemon
