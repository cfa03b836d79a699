#include "kestrel/station/pilot/stick_shaping.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>

namespace kestrel::station {

std::optional<QString> validate(const StickShapingConfig& config) {
    if (!(config.deadzone >= 0.0 && config.deadzone <= 0.5)) {
        return QCoreApplication::translate("StickShaping", "deadzone %1 is outside 0..0.5")
            .arg(config.deadzone);
    }
    if (!(config.expo >= 0.0 && config.expo <= 1.0)) {
        return QCoreApplication::translate("StickShaping", "expo %1 is outside 0..1")
            .arg(config.expo);
    }
    return std::nullopt;
}

double shapeAxis(double raw, const StickShapingConfig& config) {
    if (!std::isfinite(raw)) return 0.0;
    const double clamped = std::clamp(raw, -1.0, 1.0);
    const double magnitude = std::abs(clamped);
    if (magnitude <= config.deadzone) return 0.0;
    const double r = (magnitude - config.deadzone) / (1.0 - config.deadzone);
    const double shaped = (1.0 - config.expo) * r + config.expo * r * r * r;
    return std::copysign(std::min(shaped, 1.0), clamped);
}

double axisFromSdl(std::int16_t value) {
    // SDL's range is asymmetric (-32768..32767); both ends map to full deflection.
    return std::clamp(static_cast<double>(value) / 32767.0, -1.0, 1.0);
}

}  // namespace kestrel::station
