// CARMEN parser: FLASER and ROBOTLASER1 geometry and no-returns, PARAM laser offsets and maximum
// range, ODOM, comments, and malformed lines reported with file and line number.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>

#include "kestrel/slam/carmen.h"

namespace {

using namespace kestrel::slam;
constexpr double kPi = std::numbers::pi;

CarmenLog parse(const std::string& text) {
    std::istringstream in(text);
    return parseCarmen(in, "test.clf");
}

std::string errorOf(const std::string& text) {
    try {
        parse(text);
    } catch (const CarmenError& e) {
        return e.what();
    }
    return "no error";
}

std::string flaser(int n, double range,
                   const std::string& tail = " 1 2 0.5 3 4 0.25 100.5 host 7.0") {
    std::string s = "FLASER " + std::to_string(n);
    for (int i = 0; i < n; ++i)
        s += " " + std::to_string(range);
    return s + tail;
}

TEST(Carmen, FlaserBeamsAndOdometry) {
    const CarmenLog log = parse("# a comment\n\n" + flaser(180, 2.0) + "\n");
    ASSERT_EQ(log.scans.size(), 1u);
    const CarmenScan& s = log.scans[0];
    EXPECT_DOUBLE_EQ(s.t, 100.5);
    EXPECT_EQ(s.line, 3);
    EXPECT_NEAR(s.scan.first_bearing, -kPi / 2, 1e-12);
    EXPECT_NEAR(s.scan.bearing_step, kPi / 180, 1e-12);
    ASSERT_EQ(s.scan.range.size(), 180u);
    EXPECT_FLOAT_EQ(s.scan.range[0], 2.0f);
    EXPECT_DOUBLE_EQ(s.odometry.x, 3);
    EXPECT_DOUBLE_EQ(s.odometry.y, 4);
    EXPECT_DOUBLE_EQ(s.odometry.yaw, 0.25);
    // 360 beams: half-degree steps; 181 beams: both ends included.
    EXPECT_NEAR(parse(flaser(360, 1.0)).scans[0].scan.bearing_step, kPi / 360, 1e-12);
    EXPECT_NEAR(parse(flaser(181, 1.0)).scans[0].scan.bearing_step, kPi / 180, 1e-12);
}

TEST(Carmen, NoReturnsAtOrBeyondTheMaximumRange) {
    // Default FLASER maximum 50 m: 81.83 (Intel's no-return value) and 50 are no-returns.
    std::string line = "FLASER 4 1.5 81.83 50.0 0.0 0 0 0 0 0 0 1.0 h 1.0\n";
    CarmenLog log = parse(line);
    EXPECT_FLOAT_EQ(log.scans[0].scan.range[0], 1.5f);
    EXPECT_TRUE(std::isnan(log.scans[0].scan.range[1]));
    EXPECT_TRUE(std::isnan(log.scans[0].scan.range[2]));
    EXPECT_TRUE(std::isnan(log.scans[0].scan.range[3]));  // 0 = no return
    // A PARAM maximum applies wherever it appears in the file.
    log = parse(line + "PARAM robot_front_laser_max 80 host 0\n");
    EXPECT_FLOAT_EQ(log.scans[0].scan.range[2], 50.0f);
    EXPECT_TRUE(std::isnan(log.scans[0].scan.range[1]));
}

TEST(Carmen, ParamLaserOffsets) {
    const CarmenLog log = parse(
        "PARAM robot_frontlaser_offset 0.12 host 0\n"
        "PARAM robot_frontlaser_side_offset -0.03 host 0\n"
        "PARAM robot_frontlaser_angular_offset 0.1 host 0\n"
        "PARAM robot_width 0.5 host 0\n" +
        flaser(180, 2.0));
    const Pose2D& m = log.scans[0].laser_offset;
    EXPECT_DOUBLE_EQ(m.x, 0.12);
    EXPECT_DOUBLE_EQ(m.y, -0.03);
    EXPECT_DOUBLE_EQ(m.yaw, 0.1);
    EXPECT_EQ(log.params.at("robot_width"), "0.5");
}

TEST(Carmen, RobotLaser1CarriesItsGeometry) {
    // type start fov res max acc remission n r… m e… laser(3) robot(3) tv rv fwd side turn t h lt
    const std::string line =
        "ROBOTLASER1 0 -1.5 3.0 0.75 20.0 0.01 0 5 1.0 2.0 25.0 20.0 3.0 2 0.5 0.6 "
        "1.087758 2.047943 0.5 1.0 2.0 0.5 0.1 0.0 0.5 0.3 0 55.25 host 56.0\n";
    const CarmenLog log = parse(line + "ODOM 1 2 0.5 0.1 0.0 0 55.2 host 56\n");
    ASSERT_EQ(log.scans.size(), 1u);
    const CarmenScan& s = log.scans[0];
    EXPECT_DOUBLE_EQ(s.t, 55.25);
    EXPECT_DOUBLE_EQ(s.scan.first_bearing, -1.5);
    EXPECT_DOUBLE_EQ(s.scan.bearing_step, 0.75);
    ASSERT_EQ(s.scan.range.size(), 5u);
    EXPECT_FLOAT_EQ(s.scan.range[1], 2.0f);
    EXPECT_TRUE(std::isnan(s.scan.range[2]));  // 25 > max 20
    EXPECT_TRUE(std::isnan(s.scan.range[3]));  // = max
    EXPECT_DOUBLE_EQ(s.max_range, 20.0);
    EXPECT_DOUBLE_EQ(s.odometry.x, 1.0);
    EXPECT_DOUBLE_EQ(s.odometry.yaw, 0.5);
    // The laser sits 0.1 m ahead of the robot (both facing 0.5 rad).
    EXPECT_NEAR(s.laser_offset.x, 0.1, 1e-6);
    EXPECT_NEAR(s.laser_offset.y, 0.0, 1e-6);
    EXPECT_NEAR(s.laser_offset.yaw, 0.0, 1e-12);
    ASSERT_EQ(log.odometry.size(), 1u);
    EXPECT_DOUBLE_EQ(log.odometry[0].t, 55.2);
    EXPECT_DOUBLE_EQ(log.odometry[0].tv, 0.1);
}

TEST(Carmen, MalformedLinesNameFileAndLine) {
    EXPECT_EQ(errorOf("# ok\nFLASER 3 1 2\n"),
              "test.clf:2: FLASER: line ends early (expected range reading)");
    EXPECT_EQ(errorOf("\n\nFLASER 2 1 x 0 0 0 0 0 0 1\n"),
              "test.clf:3: FLASER: bad number 'x' for range reading");
    EXPECT_EQ(errorOf("FLASER -4 1\n"), "test.clf:1: FLASER: bad num_readings '-4'");
    EXPECT_EQ(errorOf("FLASER 1 1 0 0 0 0 0 0 1 h 1 extra\n"),
              "test.clf:1: FLASER: 1 unexpected extra tokens");
    EXPECT_EQ(errorOf("ODOM 1 2 nan 0 0 0 1\n"), "test.clf:1: ODOM: bad number 'nan' for theta");
    EXPECT_EQ(errorOf("ROBOTLASER1 0 0 1 0.1 0 0 0 1 1.0\n"),
              "test.clf:1: ROBOTLASER1: maximum_range must be > 0");
    // Unknown message kinds are skipped, not errors.
    EXPECT_EQ(parse("TRUEPOS 1 2 3\nNMEAGGA x\n").skipped_lines, 2u);
}

}  // namespace
