// The simulator's ground truth as a black-box record: every field, in flight time.
#include <gtest/gtest.h>

#include "sim_truth_record.h"

TEST(SimTruthRecord, TruthRecordCopiesEveryFieldInFlightTime) {
    kestrel::sim::Truth t;
    t.t = 105.25;
    t.position = {1, 2, 3};
    t.velocity = {0.1, 0.2, 0.3};
    t.roll = 0.01;
    t.pitch = 0.02;
    t.yaw = 0.03;
    t.battery_percent = 77;
    t.battery_voltage = 11.5;
    t.collided = true;
    const auto r = kestrel::daemon::truthRecord(t, 100.0);
    EXPECT_DOUBLE_EQ(r.t, 5.25);
    EXPECT_EQ(r.x, 1);
    EXPECT_EQ(r.y, 2);
    EXPECT_EQ(r.z, 3);
    EXPECT_EQ(r.vx, 0.1);
    EXPECT_EQ(r.vy, 0.2);
    EXPECT_EQ(r.vz, 0.3);
    EXPECT_EQ(r.roll, 0.01);
    EXPECT_EQ(r.pitch, 0.02);
    EXPECT_EQ(r.yaw, 0.03);
    EXPECT_EQ(r.battery_percent, 77);
    EXPECT_EQ(r.battery_voltage, 11.5);
    EXPECT_TRUE(r.collided);
}
