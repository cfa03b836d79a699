// CameraMotion: a held interaction moves until released, a step moves until its rest time after
// the latest step, a release refines at once.
#include <gtest/gtest.h>

#include <cmath>

#include "kestrel/widgets/cloud_motion.h"

using kestrel::widgets::CameraMotion;

TEST(CloudMotion, HeldUntilReleased) {
    CameraMotion m(300);
    EXPECT_FALSE(m.moving(0));
    m.hold();
    EXPECT_TRUE(m.moving(0));
    EXPECT_TRUE(m.moving(1e9));  // a drag paused for long is still a drag
    EXPECT_FALSE(m.restsAt());
    m.release();
    EXPECT_FALSE(m.moving(0));
}

TEST(CloudMotion, StepsRestAfterTheLatestStep) {
    CameraMotion m(300);
    m.step(1000);
    EXPECT_TRUE(m.moving(1000));
    EXPECT_TRUE(m.moving(1299));
    m.step(1200);  // a burst of wheel notches stays interactive
    EXPECT_TRUE(m.moving(1450));
    ASSERT_TRUE(m.restsAt());
    EXPECT_DOUBLE_EQ(*m.restsAt(), 1500);
    EXPECT_FALSE(m.moving(1500));
    m.step(NAN);  // ignored
    EXPECT_FALSE(m.moving(1500));
}

TEST(CloudMotion, ReleaseEndsAPendingStepToo) {
    CameraMotion m(300);
    m.step(0);
    m.hold();
    EXPECT_TRUE(m.moving(1000));
    m.release();
    EXPECT_FALSE(m.moving(10));
    EXPECT_FALSE(m.restsAt());
    CameraMotion bad(-5);  // a bad rest time falls back to the default
    bad.step(0);
    EXPECT_TRUE(bad.moving(CameraMotion::kDefaultRestMs - 1));
    EXPECT_FALSE(bad.moving(CameraMotion::kDefaultRestMs));
}
