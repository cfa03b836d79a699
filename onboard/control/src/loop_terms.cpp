#include "kestrel/control/loop_terms.h"

namespace kestrel::control {
namespace {

LoopTerms of(const char* name, const PidTerms& t) {
    return {name, t.p, t.i, t.d, t.out, t.saturated};
}

}  // namespace

std::vector<LoopTerms> activeLoops(const ControlTerms& terms) {
    std::vector<LoopTerms> out;
    if (terms.mode == ControllerMode::Kestrel) {
        static const char* const pos[3] = {"pos_x", "pos_y", "pos_z"};
        static const char* const vel[3] = {"vel_x", "vel_y", "vel_z"};
        for (int k = 0; k < 3; ++k)
            out.push_back(of(pos[k], terms.pos[k]));
        for (int k = 0; k < 3; ++k)
            out.push_back(of(vel[k], terms.vel[k]));
    } else {
        static const char* const positional[2] = {"positional_x", "positional_y"};
        for (int k = 0; k < 2; ++k) {
            const PositionalTerms& p = terms.positional[k];
            out.push_back({positional[k], p.p, p.i + p.ii, p.d, p.out, false});
        }
        out.push_back(of("angle_roll", terms.angle[0]));
        out.push_back(of("angle_pitch", terms.angle[1]));
        out.push_back(of("height", terms.height));
    }
    out.push_back(of("yaw", terms.yaw));
    return out;
}

}  // namespace kestrel::control
