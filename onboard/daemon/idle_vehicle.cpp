#include "idle_vehicle.h"

namespace kestrel::daemon {

IdleVehicle::IdleVehicle(const onboard::Clock& clock, std::optional<std::string> requested_scenario)
    : clock_(clock), scenario_(std::move(requested_scenario)) {}

void IdleVehicle::attach(server::CommandDispatcher&, server::ComponentRegistry& components,
                         server::Messenger& messenger) {
    components.add("vehicle", [this] {
        rllc::KeyValues kv;
        kv.set("state", "off");
        kv.set("rate_hz", "0");
        kv.set("source", "none");
        kv.set("mode", "landed");
        if (scenario_) kv.set("requested_scenario", *scenario_);
        return kv;
    });
    if (scenario_) {
        messenger.warning("Sim",
                          "simulator not built into this daemon yet; vehicle reported landed "
                          "and idle (requested scenario: " +
                              *scenario_ + ")");
    } else {
        messenger.warning("Vehicle",
                          "No simulator (--sim) and no vehicle drivers; vehicle reported landed "
                          "and idle");
    }
}

rllc::Telemetry IdleVehicle::telemetry() const {
    rllc::Telemetry tel;  // landed at the origin, level, target = position, battery 100 %
    tel.t = clock_.now();
    tel.mode = "landed";
    tel.battery = 100;
    tel.extra.set("source", "none");
    return tel;
}

std::unique_ptr<VehicleBackend> makeIdleVehicle(const Options& options,
                                                const onboard::Clock& clock) {
    return std::make_unique<IdleVehicle>(clock, options.sim_scenario);
}

}  // namespace kestrel::daemon
