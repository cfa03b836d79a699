// Every active control loop's P, I, D terms and output under one name each — the one list that
// STATUS control, the TEL `ctl_*` keys and the black box's control records are made from (issue 5
// §4: the seed tuned its gains from exactly these logs).
//
// Names (the active mode's loops only, in this order):
//   kestrel  pos_x pos_y pos_z (P only: m/s out) · vel_x vel_y vel_z (PID: m/s² out) · yaw
//   thesis   positional_x positional_y (eq. 5.1: p = Kp·vel, d = Kd·acc, i = Ki·pos + Kii·∫pos,
//            rad out) · angle_roll angle_pitch (rad) · height (throttle) · yaw
// Units: those of each loop's output (controller.h). Pure.
#pragma once

#include <vector>

#include "kestrel/control/controller.h"

namespace kestrel::control {

struct LoopTerms {
    const char* loop = "";  // static string, e.g. "vel_x"
    double p = 0, i = 0, d = 0;
    double out = 0;  // after clamping
    bool saturated = false;
};

std::vector<LoopTerms> activeLoops(const ControlTerms& terms);

}  // namespace kestrel::control
