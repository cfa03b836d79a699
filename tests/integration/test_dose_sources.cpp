// kestrel-tool dose-sources on a real flight (issue 23 §2): the survey of `sellafield`
// (resources/missions/sellafield-survey.rllc) flown by the real daemon, headless at --speed max,
// seed 1, honest sensors, recorded; the tool's estimate compared with the scenario file's
// sources (read here, never by the tool): two sources, each within 0.5 m, activity within 25 %.
// The flight must complete without a collision and pass no nearer than 3 m to either source
// (the log's ground truth). And the tool's errors: a missing log, a cut one, a log without dose
// readings (an `arena` hover: no sources there), exit 1 with a message.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <Eigen/Core>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "daemon_process.h"
#include "kestrel/protocol/blackbox/log_reader.h"
#include "kestrel/protocol/key_file.h"
#include "temp_dir.h"
#include "test_time_scale.h"

namespace kestrel::testing {
namespace {

namespace fs = std::filesystem;
namespace bb = protocol::blackbox;

struct TruthSource {
    Eigen::Vector3d position;
    double activity = 0;
};

// The `source position=X,Y,Z activity=A` lines of a scenario file.
std::vector<TruthSource> scenarioSources(const std::string& path) {
    std::vector<TruthSource> out;
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line)) {
        if (line.rfind("source ", 0) != 0) continue;
        TruthSource s;
        const auto p = line.find("position=");
        const auto a = line.find("activity=");
        if (p == std::string::npos || a == std::string::npos) continue;
        std::sscanf(line.c_str() + p, "position=%lf,%lf,%lf", &s.position.x(), &s.position.y(),
                    &s.position.z());
        s.activity = std::stod(line.substr(a + 9));
        out.push_back(s);
    }
    return out;
}

// kestrel-tool's exit status; its stdout in *out, stderr in *err.
int tool(const std::string& args, const TempDir& dir, std::string* out, std::string* err) {
    const std::string err_file = dir.file("tool-stderr.txt");
    const std::string cmd = std::string(KESTREL_TOOL) + " " + args + " 2>" + err_file;
    FILE* p = ::popen(cmd.c_str(), "r");
    if (!p) return -1;
    char buf[4096];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, p)) > 0)
        out->append(buf, n);
    const int status = ::pclose(p);
    std::ifstream e(err_file);
    err->assign(std::istreambuf_iterator<char>(e), std::istreambuf_iterator<char>());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The flight's log (the one with a take-off) in `dir`.
std::string flightLog(const std::string& dir) {
    for (const auto& f : fs::directory_iterator(dir)) {
        if (f.path().extension() != ".kbb") continue;
        std::string error;
        auto r = bb::LogReader::open(f.path().string(), &error);
        if (r && r->summary(bb::Stream::Dose).count + r->summary(bb::Stream::Lidar).count > 0 &&
            r->summary(bb::Stream::Truth).count > 0)
            return f.path().string();
    }
    return {};
}

// Flies `mission` in `scenario` with honest sensors, recorded into dir/logs; "" when it failed.
std::string fly(const TempDir& dir, const std::string& scenario, const std::string& mission,
                std::string* why) {
    const auto written = rllc::writeKeyFile(dir.file("rllc.key"), rllc::makeRandomKey());
    if (!written.ok) {
        *why = written.error;
        return {};
    }
    const std::string report = dir.file("report.json");
    DaemonProcess daemon;
    if (!daemon.start(KESTREL_ONBOARD_BINARY,
                      {"--key-file", dir.file("rllc.key"), "--sim", scenario, "--seed", "1",
                       "--speed", "max", "--sensors", "honest", "--headless", "--mission", mission,
                       "--report", report, "--blackbox", dir.file("logs")},
                      dir.file("stderr.txt"))) {
        *why = "the daemon did not start";
        return {};
    }
    const auto rc = daemon.waitForExit(scaledSeconds(240.0));
    if (!rc || *rc != 0) {
        *why = "the mission did not end well: " + daemon.stderrText();
        return {};
    }
    std::ifstream in(report);
    const std::string json((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (json.find("\"completed\": true") == std::string::npos ||
        json.find("\"collisions\": 0,") == std::string::npos) {
        *why = "not completed without collision: " + json;
        return {};
    }
    return flightLog(dir.file("logs"));
}

// One flight for all the survey's checks (each TEST is its own ctest run, and the flight is
// ≈ 30 s).
TEST(DoseSources, TheSellafieldSurveyLocatesBothSources) {
    TempDir dir("kestrel-dose-sources");
    std::string why;
    const std::string log =
        fly(dir, "sellafield", KESTREL_MISSIONS_DIR "/sellafield-survey.rllc", &why);
    ASSERT_FALSE(log.empty()) << why;
    const auto truth = scenarioSources(KESTREL_MISSIONS_DIR "/../scenarios/sellafield.scn");
    ASSERT_EQ(truth.size(), 2u);

    // The survey: no collision, never nearer than 3 m to either source (ground truth).
    std::string error;
    auto reader = bb::LogReader::open(log, &error);
    ASSERT_TRUE(reader) << error;
    std::vector<double> closest(truth.size(), INFINITY);
    bool collided = false;
    reader->forEach<bb::TruthRecord>([&](const bb::TruthRecord& t) {
        for (std::size_t k = 0; k < truth.size(); ++k)
            closest[k] =
                std::min(closest[k], (Eigen::Vector3d(t.x, t.y, t.z) - truth[k].position).norm());
        collided = collided || t.collided;
    });
    EXPECT_FALSE(collided);
    for (std::size_t k = 0; k < truth.size(); ++k) {
        EXPECT_GE(closest[k], 3.0) << "source " << k + 1;
        std::printf("closest approach to source %zu: %.2f m\n", k + 1, closest[k]);
    }
    EXPECT_GT(reader->summary(bb::Stream::Dose).count, 200u);

    // The estimate: two sources, each within 0.5 m, activity within 25 %.
    std::string out, err;
    ASSERT_EQ(tool("dose-sources " + log + " --json", dir, &out, &err), 0) << out << err;
    const auto j = nlohmann::json::parse(out);
    std::printf("%s", out.c_str());
    EXPECT_EQ(j.at("criterion"), "QBIC");
    ASSERT_EQ(j.at("sources").size(), 2u) << out;
    EXPECT_TRUE(j.at("background_usvh").is_number());
    for (const auto& t : truth) {
        double best = INFINITY;  // the estimate nearest this source
        nlohmann::json match;
        for (const auto& s : j.at("sources")) {
            const auto& p = s.at("position_m");
            const double d = (Eigen::Vector3d(p[0], p[1], p[2]) - t.position).norm();
            if (d < best) {
                best = d;
                match = s;
            }
        }
        const double activity = match.at("activity_usvh_1m");
        std::printf(
            "source at (%.1f, %.1f, %.1f) %.0f: found %.2f m away, activity %.1f (%+.1f %%)\n",
            t.position.x(), t.position.y(), t.position.z(), t.activity, best, activity,
            100 * (activity / t.activity - 1));
        EXPECT_LE(best, 0.5) << out;
        EXPECT_NEAR(activity, t.activity, 0.25 * t.activity) << out;
        EXPECT_TRUE(match.at("activity_sigma_usvh_1m").is_number()) << out;
        EXPECT_TRUE(match.at("ellipsoid_95_m")[0].is_number()) << out;
    }

    // The table says the model choice.
    out.clear();
    ASSERT_EQ(tool("dose-sources " + log, dir, &out, &err), 0) << out << err;
    EXPECT_NE(out.find("2 sources"), std::string::npos) << out;
    EXPECT_NE(out.find("(chosen)"), std::string::npos) << out;
    EXPECT_NE(out.find("source 2: position"), std::string::npos) << out;
    EXPECT_NE(out.find("background:"), std::string::npos) << out;
}

TEST(DoseSources, AMissingCutOrDoselessLogIsAnError) {
    TempDir dir("kestrel-dose-none");
    std::string why;
    const std::string log =
        fly(dir, "arena", KESTREL_TEST_MISSION_DIR "/hover-and-land.rllc", &why);
    ASSERT_FALSE(log.empty()) << why;
    std::string out, err;
    EXPECT_EQ(tool("dose-sources " + log + " --json", dir, &out, &err), 1) << out;
    EXPECT_TRUE(out.empty()) << out;
    EXPECT_NE(err.find("holds no dose readings"), std::string::npos) << err;

    EXPECT_EQ(tool("dose-sources " + dir.file("none.kbb"), dir, &out, &err), 1);
    EXPECT_NE(err.find("kestrel-tool dose-sources:"), std::string::npos) << err;
    const std::string cut = dir.file("cut.kbb");
    fs::copy_file(log, cut);
    fs::resize_file(cut, 1000);  // inside the first page
    EXPECT_EQ(tool("dose-sources " + cut + " --json", dir, &out, &err), 1) << out;
    EXPECT_TRUE(out.empty()) << out;
    EXPECT_NE(err.find("kestrel-tool dose-sources:"), std::string::npos) << err;
    EXPECT_EQ(tool("dose-sources", dir, &out, &err), 2) << "no LOG: bad usage";
}

}  // namespace
}  // namespace kestrel::testing
