// Which error models the simulated sensors use: the scenario directive `sensors`
// (resources/scenarios/FORMAT.md), applied by simulatorConfigFor() (physics/scenario_config.h).
//
//   Simple: white noise only (and the orientation output's linear heading drift) — the default,
//           and what every built-in scenario uses; a scenario file opts into Honest.
//   Honest: the datasheet error models on top (onboard/sim/physics/README.md, "Honest sensors"):
//           IMU turn-on biases, bias random walks and motor vibration; LiDAR range noise by range,
//           mixed pixels, glancing and dark-surface dropouts, time-stamp jitter; sonar wide cone,
//           datasheet minimum range, multipath echoes.
// Pure values; no threads.
#pragma once

#include <optional>
#include <string_view>

namespace kestrel::sim {

enum class SensorModel { Simple, Honest };

struct SensorModels {
    SensorModel imu = SensorModel::Simple;
    SensorModel lidar = SensorModel::Simple;
    SensorModel sonar = SensorModel::Simple;
};

// "simple" / "honest"; anything else is nullopt.
std::optional<SensorModel> parseSensorModel(std::string_view word);
const char* sensorModelName(SensorModel model);

}  // namespace kestrel::sim
