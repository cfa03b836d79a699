#include "kestrel/sim/scenario_config.h"

namespace kestrel::sim {

SimulatorConfig simulatorConfigFor(const Scenario& scenario, std::uint64_t seed,
                                   SimulatorConfig base) {
    base.seed = seed;
    base.takeoff_position = scenario.takeoff.position;
    base.takeoff_yaw = scenario.takeoff.yaw;
    base.dosimeter.sources.clear();
    for (const auto& s : scenario.sources)
        base.dosimeter.sources.push_back({s.position, s.activity});
    base.dosimeter.enabled = !scenario.sources.empty();
    return base;
}

}  // namespace kestrel::sim
