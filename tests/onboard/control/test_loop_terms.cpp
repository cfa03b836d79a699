// activeLoops: the active mode's loops, named once for STATUS, TEL and the black box.
#include <gtest/gtest.h>

#include <string>

#include "kestrel/control/loop_terms.h"

namespace kestrel::control {
namespace {

std::vector<std::string> names(const std::vector<LoopTerms>& loops) {
    std::vector<std::string> out;
    for (const auto& l : loops)
        out.emplace_back(l.loop);
    return out;
}

TEST(LoopTerms, KestrelModeListsPositionVelocityAndYawLoops) {
    ControlTerms t;
    t.mode = ControllerMode::Kestrel;
    t.vel[1] = PidTerms{0.1, 0.5, 0.25, -0.125, 0.625, true};
    const auto loops = activeLoops(t);
    EXPECT_EQ(names(loops), (std::vector<std::string>{"pos_x", "pos_y", "pos_z", "vel_x", "vel_y",
                                                      "vel_z", "yaw"}));
    EXPECT_DOUBLE_EQ(loops[4].p, 0.5);
    EXPECT_DOUBLE_EQ(loops[4].i, 0.25);
    EXPECT_DOUBLE_EQ(loops[4].d, -0.125);
    EXPECT_DOUBLE_EQ(loops[4].out, 0.625);
    EXPECT_TRUE(loops[4].saturated);
}

TEST(LoopTerms, ThesisModeFoldsBothIntegralsOfEquation51) {
    ControlTerms t;
    t.mode = ControllerMode::Thesis;
    t.positional[0].p = 0.01;
    t.positional[0].i = 0.02;
    t.positional[0].ii = 0.005;
    t.positional[0].d = -0.03;
    t.positional[0].out = 0.005;
    const auto loops = activeLoops(t);
    EXPECT_EQ(names(loops), (std::vector<std::string>{"positional_x", "positional_y", "angle_roll",
                                                      "angle_pitch", "height", "yaw"}));
    EXPECT_DOUBLE_EQ(loops[0].i, 0.025);
    EXPECT_DOUBLE_EQ(loops[0].d, -0.03);
}

}  // namespace
}  // namespace kestrel::control
