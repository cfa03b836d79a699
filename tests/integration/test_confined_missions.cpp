// The confined-space missions of resources/missions/ (issue 24 §4) flown by the real daemon,
// headless at --speed max, seed 1: each completes, with no collision, RMSE from target ≤ 0.15 m
// and the vehicle's outer extent never nearer than 0.2 m to anything (the report's
// min_clearance_m, the simulator's truth). The doorway (0.3 m each side of the vehicle), the
// take-off beside the auditorium's stage and the workshop's aisles: ≈ 2 s each here. With honest
// sensors (merged echoes, dropouts, biased IMU) the workshop's aisles and the gap between the
// sellafield tanks: merged echoes in the blind sector once pushed the vehicle into a workshop wall
// and stopped it beside a tank (slam/obstacle_memory.h). Routes around obstacles (`GOTO …
// around`) in `arena`: round a column and a ledge's corner. Seeds 2-5 and the other missions are
// the closing report's (each mission's header says how to fly it).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <ostream>
#include <string>

#include "daemon_process.h"
#include "kestrel/protocol/key_file.h"
#include "report_number.h"
#include "temp_dir.h"
#include "test_time_scale.h"

namespace kestrel::testing {
namespace {

struct Mission {
    const char* scenario;
    const char* file;     // in resources/missions/
    bool honest = false;  // the scenario with `sensors model=honest` added
};

void PrintTo(const Mission& m, std::ostream* os) {
    *os << m.scenario << " " << m.file << (m.honest ? " honest" : "");
}

// A copy of the built-in scenario with honest sensors, beside a link to its meshes.
std::string honestCopy(const TempDir& dir, const std::string& scenario) {
    const std::filesystem::path scenarios = KESTREL_MISSIONS_DIR "/../scenarios";
    std::ifstream in(scenarios / (scenario + ".scn"));
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string out = dir.file(scenario + "-honest.scn");
    std::ofstream(out) << text << "\nsensors model=honest\n";
    std::filesystem::create_directory_symlink(std::filesystem::absolute(scenarios / "meshes"),
                                              dir.file("meshes"));
    return out;
}

class ConfinedMission : public ::testing::TestWithParam<Mission> {};

TEST_P(ConfinedMission, CompletesWithClearance) {
    TempDir dir("kestrel-confined");
    const auto written = rllc::writeKeyFile(dir.file("rllc.key"), rllc::makeRandomKey());
    ASSERT_TRUE(written.ok) << written.error;
    const std::string report = dir.file("report.json");
    const std::string scenario =
        GetParam().honest ? honestCopy(dir, GetParam().scenario) : GetParam().scenario;
    DaemonProcess daemon;
    ASSERT_TRUE(daemon.start(
        KESTREL_ONBOARD_BINARY,
        {"--key-file", dir.file("rllc.key"), "--sim", scenario, "--seed", "1", "--speed", "max",
         "--headless", "--mission", std::string(KESTREL_MISSIONS_DIR "/") + GetParam().file,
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
                                           Mission{"workshop", "workshop-aisles.rllc"},
                                           Mission{"workshop", "workshop-aisles.rllc", true},
                                           Mission{"sellafield", "sellafield-tanks.rllc", true},
                                           Mission{"arena", "arena-around.rllc"}),
                         [](const auto& info) {
                             return std::string(info.param.scenario) +
                                    (info.param.honest ? "Honest" : "");
                         });

}  // namespace
}  // namespace kestrel::testing
