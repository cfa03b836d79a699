// Conversions between Kestrel's FLU/ENU types and MAVLink's FRD/NED messages: the Euler map
// checked against rotation matrices built independently (Eigen), the attitude target's fields,
// and each telemetry message to its sample, with the invalid values each definition names.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "kestrel/drivers/mavlink/conversions.h"
#include "kestrel/sensors/frames.h"

namespace km = kestrel::drivers::mavlink;

namespace {

constexpr double kPi = std::numbers::pi;

Eigen::Matrix3d zyx(double roll, double pitch, double yaw) {
    return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
            Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
            Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
        .toRotationMatrix();
}

// ENU → NED and FLU → FRD as matrices: the definition of the frames, not of the angle map.
const Eigen::Matrix3d kNedFromEnu = (Eigen::Matrix3d() << 0, 1, 0, 1, 0, 0, 0, 0, -1).finished();
const Eigen::Matrix3d kFluFromFrd = Eigen::Vector3d(1, -1, -1).asDiagonal();

}  // namespace

TEST(MavlinkConversions, EulerMapEqualsTheFrameChangeOfTheRotation) {
    for (double roll : {-0.6, 0.0, 0.3})
        for (double pitch : {-0.4, 0.0, 0.5})
            for (double yaw : {-3.0, -1.0, 0.0, 0.7, 2.5}) {
                const Eigen::Matrix3d enu_flu = zyx(roll, pitch, yaw);
                const Eigen::Matrix3d expected = kNedFromEnu * enu_flu * kFluFromFrd;
                const km::Euler ned = km::enuFluToNedFrd({roll, pitch, yaw});
                EXPECT_TRUE(zyx(ned.roll, ned.pitch, ned.yaw).isApprox(expected, 1e-12))
                    << roll << " " << pitch << " " << yaw;
                const km::Euler back = km::nedFrdToEnuFlu(ned);
                EXPECT_NEAR(back.roll, roll, 1e-12);
                EXPECT_NEAR(back.pitch, pitch, 1e-12);
                EXPECT_NEAR(kestrel::frames::wrapAngle(back.yaw - yaw), 0.0, 1e-12);
            }
}

TEST(MavlinkConversions, HeadingsMapAsCompassAndMath) {
    // Facing world +x (East): NED yaw pi/2; facing +y (North): NED yaw 0.
    EXPECT_NEAR(km::enuFluToNedFrd({0, 0, 0}).yaw, kPi / 2, 1e-12);
    EXPECT_NEAR(km::enuFluToNedFrd({0, 0, kPi / 2}).yaw, 0.0, 1e-12);
    EXPECT_NEAR(km::enuFluToNedFrd({0, 0, -kPi / 2 - 2 * kPi}).yaw, kPi, 1e-12);  // (−π, π]
}

TEST(MavlinkConversions, QuaternionIsTheZyxRotation) {
    const km::Euler e{0.2, -0.3, 1.1};
    const auto q = km::quaternionFromEuler(e);
    const Eigen::Quaterniond eq(q[0], q[1], q[2], q[3]);
    EXPECT_TRUE(eq.toRotationMatrix().isApprox(zyx(e.roll, e.pitch, e.yaw), 1e-6));
    EXPECT_NEAR(eq.norm(), 1.0, 1e-6);
}

TEST(MavlinkConversions, AttitudeTargetCarriesRollPitchYawRateAndThrust) {
    kestrel::sensors::VehicleCommand c;
    c.roll = 0.1;      // left side up
    c.pitch = 0.2;     // nose down (Kestrel)
    c.yaw_rate = 0.5;  // anticlockwise from above
    c.throttle = 0.55;
    const double fc_yaw = 1.3;
    const auto m = km::attitudeTargetFor(c, fc_yaw, 1234, 1, 1);
    EXPECT_EQ(m.type_mask, 3);
    EXPECT_EQ(m.time_boot_ms, 1234u);
    EXPECT_EQ(m.target_system, 1);
    EXPECT_EQ(m.target_component, 1);
    EXPECT_FLOAT_EQ(m.body_yaw_rate, -0.5f);  // NED: clockwise positive
    EXPECT_FLOAT_EQ(m.thrust, 0.55f);
    const Eigen::Quaterniond q(m.q[0], m.q[1], m.q[2], m.q[3]);
    EXPECT_TRUE(q.toRotationMatrix().isApprox(zyx(0.1, -0.2, fc_yaw), 1e-6));
}

TEST(MavlinkConversions, AttitudeTargetClampsThrustAndNeverSendsNaN) {
    kestrel::sensors::VehicleCommand c;
    c.throttle = 1.7;
    EXPECT_FLOAT_EQ(km::attitudeTargetFor(c, 0, 0, 1, 1).thrust, 1.0f);
    c.throttle = -0.2;
    EXPECT_FLOAT_EQ(km::attitudeTargetFor(c, 0, 0, 1, 1).thrust, 0.0f);
    c.throttle = NAN;
    c.roll = NAN;
    c.yaw_rate = INFINITY;
    const auto m = km::attitudeTargetFor(c, NAN, 0, 1, 1);
    EXPECT_FLOAT_EQ(m.thrust, 0.0f);
    EXPECT_FLOAT_EQ(m.body_yaw_rate, 0.0f);
    for (float v : m.q)
        EXPECT_TRUE(std::isfinite(v));
    EXPECT_FLOAT_EQ(m.q[0], 1.0f);
}

TEST(MavlinkConversions, HighresImuNeedsAttitudeThenConvertsToFlu) {
    km::FcTelemetry t;
    km::HighresImu imu;
    imu.xacc = 0.5f;
    imu.yacc = 0.25f;
    imu.zacc = -9.81f;  // FRD at rest: specific force up = -z
    imu.xgyro = 0.1f;
    imu.ygyro = 0.2f;
    imu.zgyro = 0.3f;
    EXPECT_FALSE(t.onHighresImu(imu, 1.0)) << "no orientation yet";
    km::Attitude a;
    a.roll = 0.05f;
    a.pitch = 0.1f;  // nose up (FRD)
    a.yaw = 0.0f;    // North
    t.onAttitude(a, 1.0);
    const auto s = t.onHighresImu(imu, 1.01);
    ASSERT_TRUE(s);
    EXPECT_DOUBLE_EQ(s->t, 1.01);
    EXPECT_NEAR(s->roll, 0.05, 1e-6);
    EXPECT_NEAR(s->pitch, -0.1, 1e-6);
    EXPECT_NEAR(s->yaw, kPi / 2, 1e-6);
    EXPECT_NEAR(s->ax, 0.5, 1e-6);
    EXPECT_NEAR(s->ay, -0.25, 1e-6);
    EXPECT_NEAR(s->az, 9.81, 1e-5);
    EXPECT_NEAR(s->gx, 0.1, 1e-6);
    EXPECT_NEAR(s->gy, -0.2, 1e-6);
    EXPECT_NEAR(s->gz, -0.3, 1e-6);
    imu.xacc = NAN;
    EXPECT_FALSE(t.onHighresImu(imu, 1.02));
    EXPECT_EQ(t.rejected(), 1u);
}

TEST(MavlinkConversions, ScaledImuUnits) {
    km::FcTelemetry t;
    t.onAttitude(km::Attitude{}, 0);
    km::ScaledImu m;
    m.zacc = -1000;  // mG
    m.xgyro = 500;   // mrad/s
    const auto s = t.onScaledImu(m, 2.0);
    ASSERT_TRUE(s);
    EXPECT_NEAR(s->az, 9.80665, 1e-9);
    EXPECT_NEAR(s->gx, 0.5, 1e-9);
}

TEST(MavlinkConversions, BarometerHeightIsHypsometricAboveTheFirstPressure) {
    km::FcTelemetry t;
    km::ScaledPressure p;
    p.press_abs = 1013.25f;
    p.temperature = 1500;  // 15 °C
    const auto first = t.onScaledPressure(p, 0);
    ASSERT_TRUE(first);
    EXPECT_DOUBLE_EQ(first->height, 0.0);
    p.press_abs = 1001.3f;  // ≈ 100 m up in the standard atmosphere
    const auto up = t.onScaledPressure(p, 1);
    ASSERT_TRUE(up);
    EXPECT_NEAR(up->height, 287.053 * 288.15 / 9.80665 * std::log(1013.25 / 1001.3), 0.05);
    EXPECT_NEAR(up->height, 100.0, 2.0);
    t.rezeroBarometer();
    EXPECT_NEAR(t.onScaledPressure(p, 2)->height, 0.0, 1e-9);
    p.press_abs = -3;
    EXPECT_FALSE(t.onScaledPressure(p, 3));
    EXPECT_FALSE(km::hypsometricHeight(1000, 1000, 0));
    EXPECT_FALSE(km::hypsometricHeight(NAN, 1000, 288));
}

TEST(MavlinkConversions, BatteryFromSysStatusAndBatteryStatus) {
    km::FcTelemetry t;
    km::SysStatus s;
    s.voltage_battery = 16800;
    s.current_battery = 1250;
    s.battery_remaining = 87;
    auto b = t.onSysStatus(s, 1);
    ASSERT_TRUE(b);
    EXPECT_DOUBLE_EQ(b->voltage, 16.8);
    EXPECT_DOUBLE_EQ(b->current, 12.5);
    EXPECT_DOUBLE_EQ(b->percent, 87);
    s.voltage_battery = UINT16_MAX;
    EXPECT_FALSE(t.onSysStatus(s, 2)) << "voltage not sent";
    s.voltage_battery = 16000;
    s.current_battery = -1;
    s.battery_remaining = -1;
    b = t.onSysStatus(s, 3);
    ASSERT_TRUE(b);
    EXPECT_DOUBLE_EQ(b->current, 0.0);
    EXPECT_TRUE(std::isnan(b->percent));

    km::BatteryStatus bs;
    bs.voltages.fill(UINT16_MAX);
    bs.voltages[0] = 4100;
    bs.voltages[1] = 4150;
    bs.voltages[2] = 4050;
    bs.voltages[3] = 4000;
    bs.current_battery = 300;
    bs.battery_remaining = 70;
    b = t.onBatteryStatus(bs, 4);
    ASSERT_TRUE(b);
    EXPECT_DOUBLE_EQ(b->voltage, 16.3);
    EXPECT_DOUBLE_EQ(b->current, 3.0);
    EXPECT_DOUBLE_EQ(b->percent, 70);
    EXPECT_TRUE(t.onSysStatus(s, 5)) << "both feed the monitor";
    bs.id = 1;
    EXPECT_FALSE(t.onBatteryStatus(bs, 6)) << "only battery 0";
}

TEST(MavlinkConversions, DistanceSensorFacingDownIsTheSonar) {
    km::FcTelemetry t;
    km::DistanceSensor d;
    d.min_distance = 20;
    d.max_distance = 600;
    d.current_distance = 137;
    d.orientation = 25;
    auto s = t.onDistanceSensor(d, 1);
    ASSERT_TRUE(s);
    EXPECT_DOUBLE_EQ(s->range, 1.37);
    d.current_distance = 601;
    s = t.onDistanceSensor(d, 2);
    ASSERT_TRUE(s);
    EXPECT_TRUE(std::isnan(s->range)) << "out of range: no lock";
    d.orientation = 0;  // forward-facing: not the height sonar
    EXPECT_FALSE(t.onDistanceSensor(d, 3));
}

TEST(MavlinkConversions, StatusTextBecomesAnFcMessage) {
    km::FcTelemetry t;
    km::StatusText m;
    m.severity = 2;
    m.setText("Preflight Fail: Accel Calibration");
    const auto e = t.onStatusText(m);
    ASSERT_TRUE(e);
    EXPECT_EQ(e->source, "FC");
    EXPECT_EQ(e->text, "Preflight Fail: Accel Calibration");
    EXPECT_EQ(e->level, kestrel::sensors::SourceEventLevel::Error);
    EXPECT_EQ(km::severityLevel(4), kestrel::sensors::SourceEventLevel::Warning);
    EXPECT_EQ(km::severityLevel(6), kestrel::sensors::SourceEventLevel::Info);
}

TEST(MavlinkConversions, OdometryIsTheSlamPoseInLocalFrd) {
    kestrel::sensors::PoseReport p;
    p.t = 3.0;
    p.x = 1.5;    // forward of the take-off point
    p.y = 0.5;    // left
    p.z = 1.2;    // up
    p.yaw = 0.3;  // anticlockwise
    p.var_x = 0.01;
    p.var_y = 0.02;
    p.var_yaw = 0.001;
    const auto m = km::odometryFor(p, 0.05, -0.02, 3000000);
    EXPECT_EQ(m.time_usec, 3000000u);
    EXPECT_EQ(m.frame_id, 20);        // MAV_FRAME_LOCAL_FRD
    EXPECT_EQ(m.child_frame_id, 12);  // MAV_FRAME_BODY_FRD
    EXPECT_FLOAT_EQ(m.x, 1.5f);
    EXPECT_FLOAT_EQ(m.y, -0.5f);  // right
    EXPECT_FLOAT_EQ(m.z, -1.2f);  // down
    const Eigen::Quaterniond q(m.q[0], m.q[1], m.q[2], m.q[3]);
    EXPECT_TRUE(q.toRotationMatrix().isApprox(zyx(0.05, -0.02, -0.3), 1e-6));
    // The same attitude through the frame change: FLU in the take-off frame → FRD in local FRD.
    const Eigen::Matrix3d flip = Eigen::Vector3d(1, -1, -1).asDiagonal();
    EXPECT_TRUE((flip * zyx(0.05, 0.02, 0.3) * flip).isApprox(zyx(0.05, -0.02, -0.3), 1e-12));
    EXPECT_FLOAT_EQ(m.pose_covariance[0], 0.01f);
    EXPECT_FLOAT_EQ(m.pose_covariance[6], 0.02f);
    EXPECT_FLOAT_EQ(m.pose_covariance[20], 0.001f);
    EXPECT_TRUE(std::isnan(m.vx)) << "velocity not measured";
    EXPECT_TRUE(std::isnan(m.velocity_covariance[0]));
    EXPECT_EQ(m.estimator_type, 2);
    p.var_x = NAN;
    EXPECT_TRUE(std::isnan(km::odometryFor(p, 0, 0, 0).pose_covariance[0])) << "no covariance";
}

TEST(MavlinkConversions, ChunkedStatusTextIsJoinedAndALostChunkIsMarked) {
    km::FcTelemetry t;
    const std::string first(50, 'a'), second(50, 'b');
    km::StatusText m;
    m.severity = 4;
    m.id = 7;
    m.chunk_seq = 0;
    m.setText(first);
    EXPECT_FALSE(t.onStatusText(m)) << "a full chunk: more follows";
    m.chunk_seq = 1;
    m.setText(second);
    EXPECT_FALSE(t.onStatusText(m));
    m.chunk_seq = 2;
    m.setText("end");
    auto e = t.onStatusText(m);
    ASSERT_TRUE(e);
    EXPECT_EQ(e->text, first + second + "end");
    EXPECT_EQ(e->level, kestrel::sensors::SourceEventLevel::Warning);

    // Chunk 1 of the next text is lost: what came is shown, marked.
    m.id = 8;
    m.chunk_seq = 0;
    m.setText(first);
    EXPECT_FALSE(t.onStatusText(m));
    m.chunk_seq = 2;
    m.setText("tail");
    e = t.onStatusText(m);
    ASSERT_TRUE(e);
    EXPECT_EQ(e->text, first + " [...] | [...] tail");
    // A single-message text is never held back.
    km::StatusText single;
    single.setText("Takeoff detected");
    e = t.onStatusText(single);
    ASSERT_TRUE(e);
    EXPECT_EQ(e->text, "Takeoff detected");
}
