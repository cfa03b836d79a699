// Issue 20's chimney climb (resources/missions/chimney-climb.rllc) flown by the real daemon,
// headless at --speed max, seed 1: up the round shaft to 40 m and back. The wall constrains x and
// y, not the heading, so nearly every fix is degenerate in yaw; such a fix must still localise
// (control/position_fix.h heading_free) and the map must never be thrown away. Before, the
// estimator refused every one of them, the safety monitor started a new map every 3 s (11
// resets) and SLAM's ATE was 0.73 m. ≈ 6 s here.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>

#include "daemon_process.h"
#include "kestrel/protocol/key_file.h"
#include "report_number.h"
#include "temp_dir.h"
#include "test_time_scale.h"

namespace kestrel::testing {
namespace {

TEST(ChimneyClimb, LocalisesUpTheShaftWithoutANewMap) {
    TempDir dir("kestrel-chimney");
    const auto written = rllc::writeKeyFile(dir.file("rllc.key"), rllc::makeRandomKey());
    ASSERT_TRUE(written.ok) << written.error;
    const std::string report = dir.file("report.json");
    DaemonProcess daemon;
    ASSERT_TRUE(daemon.start(
        KESTREL_ONBOARD_BINARY,
        {"--key-file", dir.file("rllc.key"), "--sim", "chimney", "--seed", "1", "--speed", "max",
         "--headless", "--mission", KESTREL_MISSIONS_DIR "/chimney-climb.rllc", "--report", report,
         "--no-blackbox"},
        dir.file("stderr.txt")));
    const auto rc = daemon.waitForExit(scaledSeconds(120.0));
    ASSERT_TRUE(rc) << "the mission did not end; stderr: " << daemon.stderrText();
    EXPECT_EQ(*rc, 0) << daemon.stderrText();
    std::ifstream in(report);
    const std::string json((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(json.find("\"completed\": true"), std::string::npos) << json;
    EXPECT_NE(json.find("\"collisions\": 0,"), std::string::npos) << json;
    EXPECT_EQ(json.find("slam_reset"), std::string::npos) << json;
    EXPECT_EQ(json.find("localisation_lost"), std::string::npos) << json;
    EXPECT_LE(number(json, "slam_ate_rmse_m"), 0.10) << json;
    EXPECT_LE(number(json, "slam_heading_error_deg"), 1.0) << json;
}

}  // namespace
}  // namespace kestrel::testing
