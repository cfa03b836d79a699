// The confined-space missions of resources/missions/ (issue 24 §4) flown by the real daemon,
// headless at --speed max, seed 1: each completes, with no collision, RMSE from target ≤ 0.15 m
// and the vehicle's outer extent never nearer than 0.2 m to anything (the report's
// min_clearance_m, the simulator's truth). The doorway (0.3 m each side of the vehicle), the
// take-off beside the auditorium's stage and the workshop's aisles: ≈ 2 s each here. Seeds 2-5
// and the other missions are the closing report's (each mission's header says how to fly it).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <memory>
#include <ostream>
#include <string>

#include "daemon_process.h"
#include "kestrel/protocol/key_file.h"
#include "temp_dir.h"
#include "test_time_scale.h"

namespace kestrel::testing {
namespace {

struct Mission {
    const char* scenario;
    const char* file;  // in resources/missions/
};

void PrintTo(const Mission& m, std::ostream* os) {
    *os << m.scenario << " " << m.file;
}

// The number after `"key": ` in the report; NaN when absent or null.
double number(const std::string& json, const std::string& key) {
    const auto at = json.find("\"" + key + "\": ");
    if (at == std::string::npos) return std::nan("");
    const char* start = json.c_str() + at + key.size() + 4;
    char* end = nullptr;
    const double v = std::strtod(start, &end);
    return end == start ? std::nan("") : v;
}

class ConfinedMission : public ::testing::TestWithParam<Mission> {};

TEST_P(ConfinedMission, CompletesWithClearance) {
    TempDir dir("kestrel-confined");
    const auto written = rllc::writeKeyFile(dir.file("rllc.key"), rllc::makeRandomKey());
    ASSERT_TRUE(written.ok) << written.error;
    const std::string report = dir.file("report.json");
    DaemonProcess daemon;
    ASSERT_TRUE(daemon.start(
        KESTREL_ONBOARD_BINARY,
        {"--key-file", dir.file("rllc.key"), "--sim", GetParam().scenario, "--seed", "1", "--speed",
         "max", "--headless", "--mission", std::string(KESTREL_MISSIONS_DIR "/") + GetParam().file,
         "--report", report, "--no-blackbox"},
        dir.file("stderr.txt")));
    const auto rc = daemon.waitForExit(scaledSeconds(60.0));
    ASSERT_TRUE(rc) << "the mission did not end; stderr: " << daemon.stderrText();
    EXPECT_EQ(*rc, 0) << daemon.stderrText();
    std::ifstream in(report);
    const std::string json((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(json.find("\"completed\": true"), std::string::npos) << json;
    EXPECT_NE(json.find("\"collisions\": 0,"), std::string::npos) << json;
    EXPECT_LE(number(json, "rmse_target_m"), 0.15) << json;
    EXPECT_GE(number(json, "min_clearance_m"), 0.2) << json;
}

INSTANTIATE_TEST_SUITE_P(Issue24, ConfinedMission,
                         ::testing::Values(Mission{"doorway", "doorway.rllc"},
                                           Mission{"auditorium", "auditorium-stage.rllc"},
                                           Mission{"workshop", "workshop-aisles.rllc"}),
                         [](const auto& info) { return std::string(info.param.scenario); });

}  // namespace
}  // namespace kestrel::testing
