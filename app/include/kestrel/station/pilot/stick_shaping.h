// Stick shaping for the gamepad: a deadzone around the centre and an exponential ("expo") curve
// that makes small deflections finer without losing full scale. Pure, any thread.
//
//   r   = (|raw| - deadzone) / (1 - deadzone)      for |raw| > deadzone, else 0
//   out = sign(raw) * ((1 - expo) * r + expo * r³)
// so out is 0 inside the deadzone, continuous at its edge, monotonic, and ±1 at full deflection.
#pragma once

#include <QString>

#include <cstdint>
#include <optional>

namespace kestrel::station {

struct StickShapingConfig {
    double deadzone = 0.12;  // fraction of full deflection, [0, 0.5]
    double expo = 0.35;      // 0 = linear, 1 = cubic, [0, 1]
};

// An error text naming the bad value, or nullopt when the config is usable.
std::optional<QString> validate(const StickShapingConfig& config);

// raw in [-1, 1] (clamped) → shaped value in [-1, 1]. Requires a valid config.
double shapeAxis(double raw, const StickShapingConfig& config);

// An SDL axis value (-32768..32767) as [-1, 1].
double axisFromSdl(std::int16_t value);

}  // namespace kestrel::station
