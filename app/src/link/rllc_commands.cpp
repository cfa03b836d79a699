#include "kestrel/station/link/rllc_commands.h"

#include <cmath>

namespace kestrel::station::commands {

QString number(double value, int decimals) {
    QString text = QString::number(value, 'f', decimals);
    // "-0.00": a tiny negative that rounds to zero reads as a direction it does not have.
    if (text.startsWith(QLatin1Char('-')) && text.mid(1).toDouble() == 0.0) text.remove(0, 1);
    return text;
}

QString takeoff(double height_m) {
    return QStringLiteral("TAKEOFF %1").arg(number(height_m, 2));
}
QString land() {
    return QStringLiteral("LAND");
}
QString hold() {
    return QStringLiteral("HOLD");
}
QString goTo(double x_m, double y_m, double z_m) {
    return QStringLiteral("GOTO %1 %2 %3").arg(number(x_m, 3), number(y_m, 3), number(z_m, 3));
}
QString plan(double x_m, double y_m, double z_m) {
    return QStringLiteral("PLAN %1 %2 %3").arg(number(x_m, 3), number(y_m, 3), number(z_m, 3));
}
QString follow(quint64 route_id) {
    return QStringLiteral("FOLLOW %1").arg(route_id);
}
QString move(double dx_m, double dy_m, double dz_m) {
    return QStringLiteral("MOVE %1 %2 %3").arg(number(dx_m, 3), number(dy_m, 3), number(dz_m, 3));
}
QString rotate(double dyaw_deg) {
    return QStringLiteral("ROTATE %1").arg(number(dyaw_deg, 1));
}
QString vel(double vx_mps, double vy_mps, double vz_mps, double yawrate_dps) {
    return QStringLiteral("VEL %1 %2 %3 %4")
        .arg(number(vx_mps, 2), number(vy_mps, 2), number(vz_mps, 2), number(yawrate_dps, 1));
}
QString estop() {
    return QStringLiteral("ESTOP CONFIRM");
}

}  // namespace kestrel::station::commands
