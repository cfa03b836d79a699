// The RLLC command lines the station's controls send (protocol/RLLC.md §5.2), formatted in one
// place so buttons, keys, the gamepad, the map and the tests agree byte for byte. Units: m, m/s,
// deg, deg/s. Positions carry 3 decimals, velocities 2, angles 1; -0 is written as 0.
// Pure functions, any thread.
#pragma once

#include <QString>

namespace kestrel::station::commands {

QString takeoff(double height_m);                  // TAKEOFF 1.00
QString land();                                    // LAND
QString hold();                                    // HOLD
QString goTo(double x_m, double y_m, double z_m);  // GOTO 2.000 -1.500 1.200
// Routes around obstacles (RLLC.md §5.2.1): plan one, then fly the proposed route by its id.
QString plan(double x_m, double y_m, double z_m);  // PLAN 8.000 -2.000 1.500
QString follow(quint64 route_id);                  // FOLLOW 4
QString move(double dx_m, double dy_m, double dz_m);
QString rotate(double dyaw_deg);  // ROTATE 90.0 (positive anticlockwise)
// Body frame: vx forward, vy left, vz up; yaw rate positive anticlockwise.
QString vel(double vx_mps, double vy_mps, double vz_mps, double yawrate_dps);
QString estop();  // ESTOP CONFIRM

// A number as RLLC writes it: fixed decimals, never "-0.00".
QString number(double value, int decimals);

}  // namespace kestrel::station::commands
