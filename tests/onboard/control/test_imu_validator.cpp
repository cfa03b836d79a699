// ImuValidator: finite-but-implausible orientation-sensor samples (out of the airframe's range,
// or jumps) are refused; plausible ones after them pass again.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "kestrel/control/imu_validator.h"

namespace kestrel::control {
namespace {

sensors::ImuSample hover(double t) {
    sensors::ImuSample s;
    s.t = t;
    s.roll = 0.02;
    s.pitch = -0.03;
    s.yaw = 3.1;
    s.az = 9.81 + 0.01 * std::sin(37.0 * t);  // a real sensor's noise: no two samples equal
    return s;
}

TEST(ImuValidator, AHoveringVehiclePasses) {
    ImuValidator v;
    for (int k = 0; k < 100; ++k)
        EXPECT_FALSE(v.check(hover(k * 0.01)));
    auto wrapped = hover(1.01);
    wrapped.yaw = -3.1;  // across ±π: 0.08 rad, not a jump
    EXPECT_FALSE(v.check(wrapped));
}

TEST(ImuValidator, RefusesOutOfRangeAndJumpsWithTheReason) {
    ImuValidator v;
    ASSERT_FALSE(v.check(hover(0.0)));
    auto s = hover(0.01);
    s.roll = 2.4;  // finite, but no multicopter flies at 137°
    ASSERT_TRUE(v.check(s));
    EXPECT_NE(v.check(s)->find("roll"), std::string::npos);
    s = hover(0.01);
    s.ax = 150;
    EXPECT_NE(v.check(s).value_or("").find("acceleration"), std::string::npos);
    s = hover(0.01);
    s.az = 0.3;  // free fall
    EXPECT_NE(v.check(s).value_or("").find("below"), std::string::npos);
    s = hover(0.01);
    s.gz = 40;
    EXPECT_NE(v.check(s).value_or("").find("body rate"), std::string::npos);
    s = hover(0.01);
    s.yaw = 9.0;
    EXPECT_NE(v.check(s).value_or("").find("yaw"), std::string::npos);
    s = hover(0.01);
    s.pitch = 0.6;  // within range, but 0.63 rad in 10 ms
    EXPECT_NE(v.check(s).value_or("").find("jump"), std::string::npos);
    s = hover(0.01);
    s.gx = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(v.check(s).value_or(""), "non-finite value");
    // A plausible sample after the garbage passes (compared with the last ACCEPTED one).
    EXPECT_FALSE(v.check(hover(0.02)));
    // After a long gap a large but possible change passes.
    auto later = hover(1.0);
    later.pitch = 0.5;
    EXPECT_FALSE(v.check(later));
}

TEST(ImuValidator, AFrozenSensorIsRefusedAndPassesAgainWhenItMoves) {
    ImuValidator v;
    for (int k = 0; k < 50; ++k)
        EXPECT_FALSE(v.check(hover(k * 0.01)));
    sensors::ImuSample frozen = hover(0.49);
    std::optional<std::string> why;
    int accepted = 0;
    for (int k = 50; k < 80; ++k) {
        frozen.t = k * 0.01;  // the same values with new time stamps (a stuck sensor)
        why = v.check(frozen);
        if (!why) ++accepted;
    }
    ASSERT_TRUE(why);
    EXPECT_NE(why->find("frozen"), std::string::npos) << *why;
    EXPECT_EQ(accepted, 9);  // with the original, max_identical equal samples pass; not more
    EXPECT_FALSE(v.check(hover(0.80)));
}

TEST(ImuValidator, InvalidConfigIsRefused) {
    ImuValidatorConfig c;
    c.max_tilt = 2.0;
    EXPECT_TRUE(validate(c));
    EXPECT_THROW(ImuValidator{c}, std::invalid_argument);
}

}  // namespace
}  // namespace kestrel::control
