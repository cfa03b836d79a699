// kestrel-tool dose-sources on a real flight (issue 23 §2): the survey of `sellafield`
// (resources/missions/sellafield-survey.rllc) flown by the real daemon, headless at --speed max,
// seed 1, honest sensors, recorded; the tool's estimate compared with the scenario file's
// sources (read here, never by the tool): two sources, each within 0.5 m, activity within 25 %.
// The flight must complete without a collision and pass no nearer than 3 m to either source
// (the log's ground truth). And the tool's errors: a missing log, a cut one, a log without dose
// readings (an `arena` hover: no sources there), exit 1 with a message.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "daemon_process.h"
#include "kestrel/protocol/blackbox/log_reader.h"
#include "kestrel/protocol/key_file.h"
#include "shell_command.h"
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
    const int status = runCommand(std::string(KESTREL_TOOL) + " " + args + " 2>" + err_file, out);
    std::ifstream e(err_file);
    err->assign(std::istreambuf_iterator<char>(e), std::istreambuf_iterator<char>());
    return status;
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

// The station's live estimate hands the tool its readings and map points as files
// (--readings, --shield-points): a source behind a wall of the given points is found with its
// activity; malformed input is named with its line; a log and --readings at once is bad usage.
TEST(DoseSources, ReadingsAndShieldPointsFromFiles) {
    TempDir dir("kestrel-dose-files");
    // A wall 2 m high along x = 5, y 0..6, swept by a LiDAR: one point per 0.1 m voxel (inside
    // it, as the daemon's MAP keeps the first return of each), stacked 0.1 m apart.
    {
        std::ofstream xyz(dir.file("map.xyz"));
        for (int k = 0; k < 60; ++k)
            for (int h = 3; h < 20; ++h)
                xyz << 5.05 << ' ' << 0.05 + 0.1 * k << ' ' << 0.05 + 0.1 * h << '\n';
    }
    // Source (8, 3, 0.5), 200 µSv/h at 1 m; lanes at 1.5 m across x 0..10, those beyond the wall
    // seen through it (τ 0.5); Poisson counts at 100 counts/s per µSv/h, 1 s each.
    const Eigen::Vector3d src(8, 3, 0.5);
    std::mt19937_64 rng(7);
    std::ofstream csv(dir.file("readings.csv"));
    csv << "t,x,y,z,rate\n";
    double t = 0;
    for (double y = -1; y <= 7.001; y += 1.0)
        for (double x = 0; x <= 10.001; x += 0.25) {
            const Eigen::Vector3d p(x, y, 1.5);
            // Behind: the line to the source crosses the wall (x = 5, y 0..6, below its top).
            const double y_cross = y + (src.y() - y) * (5.05 - x) / (src.x() - x);
            const bool behind = x < 5.05 && y_cross >= 0 && y_cross <= 6;
            const double rate = 0.1 + 200 / (p - src).squaredNorm() * (behind ? 0.5 : 1.0);
            std::poisson_distribution<long long> counts(rate * 100);
            csv << t << ',' << x << ',' << y << ',' << 1.5 << ',' << counts(rng) / 100.0 << '\n';
            t += 1;
        }
    csv.close();
    std::string out, err;
    ASSERT_EQ(tool("dose-sources --readings " + dir.file("readings.csv") + " --shield-points " +
                       dir.file("map.xyz") + " --cell 0.1 --json",
                   dir, &out, &err),
              0)
        << err;
    const auto j = nlohmann::json::parse(out);
    ASSERT_EQ(j.at("sources").size(), 1u) << out;
    const auto& s = j.at("sources")[0];
    const auto& p = s.at("position_m");
    EXPECT_LT((Eigen::Vector3d(p[0], p[1], p[2]) - src).norm(), 0.2) << out;
    EXPECT_NEAR(s.at("activity_usvh_1m").get<double>(), 200, 20) << out;
    EXPECT_NEAR(j.at("transmission_per_surface").get<double>(), 0.5, 0.1) << out;
    EXPECT_EQ(j.at("sweeps"), 0);
    EXPECT_EQ(j.at("shield_cells").get<int>(), 60);
    // Counting noise alone: no relative error is found; fixed by the option, it is the one used.
    EXPECT_LT(j.at("relative_error").get<double>(), 0.02) << out;
    out.clear();
    ASSERT_EQ(tool("dose-sources --readings " + dir.file("readings.csv") + " --shield-points " +
                       dir.file("map.xyz") + " --cell 0.1 --relative-error 0.05 --json",
                   dir, &out, &err),
              0)
        << err;
    EXPECT_EQ(nlohmann::json::parse(out).at("relative_error").get<double>(), 0.05) << out;
    EXPECT_EQ(tool("dose-sources --readings " + dir.file("readings.csv") + " --relative-error -1",
                   dir, &out, &err),
              2)
        << "a negative relative error: bad usage";
    EXPECT_NE(err.find("--relative-error"), std::string::npos) << err;
    // Without the points nothing shields: the fit is worse.
    out.clear();
    ASSERT_EQ(
        tool("dose-sources --readings " + dir.file("readings.csv") + " --json", dir, &out, &err), 0)
        << err;
    const auto blind = nlohmann::json::parse(out);
    EXPECT_EQ(blind.at("shield_cells"), 0);
    EXPECT_GT(blind.at("models")[1].at("deviance").get<double>(),
              j.at("models")[1].at("deviance").get<double>() + 100);

    // Malformed input: the file and line, nothing on stdout.
    {
        std::ofstream bad(dir.file("bad.csv"));
        bad << "t,x,y,z,rate\n0,1,2,3,0.5\n1,1,2,x,0.5\n";
    }
    out.clear();
    EXPECT_EQ(tool("dose-sources --readings " + dir.file("bad.csv"), dir, &out, &err), 1);
    EXPECT_TRUE(out.empty()) << out;
    EXPECT_NE(err.find("bad.csv:3: 'x' is not a number"), std::string::npos) << err;
    {
        std::ofstream bad(dir.file("order.csv"));
        bad << "t,x,y,z,rate\n5,1,2,3,0.5\n4,1,2,3,0.5\n";
    }
    EXPECT_EQ(tool("dose-sources --readings " + dir.file("order.csv"), dir, &out, &err), 1);
    EXPECT_NE(err.find("order.csv:3: out of time order"), std::string::npos) << err;
    {
        std::ofstream bad(dir.file("header.csv"));
        bad << "x,y,z,rate\n1,2,3,0.5\n";
    }
    EXPECT_EQ(tool("dose-sources --readings " + dir.file("header.csv"), dir, &out, &err), 1);
    EXPECT_NE(err.find("header.csv:1: the header must be 't,x,y,z,rate'"), std::string::npos)
        << err;
    {
        std::ofstream bad(dir.file("map_bad.xyz"));
        bad << "1 2 3\n4 5\n";
    }
    EXPECT_EQ(tool("dose-sources --readings " + dir.file("readings.csv") + " --shield-points " +
                       dir.file("map_bad.xyz"),
                   dir, &out, &err),
              1);
    EXPECT_NE(err.find("map_bad.xyz:2: not 'x y z'"), std::string::npos) << err;
    EXPECT_EQ(tool("dose-sources --readings " + dir.file("missing.csv"), dir, &out, &err), 1);
    EXPECT_NE(err.find("missing.csv: cannot be opened"), std::string::npos) << err;
    // Bad usage: a log and readings; shield points without readings.
    EXPECT_EQ(tool("dose-sources x.kbb --readings " + dir.file("readings.csv"), dir, &out, &err),
              2);
    EXPECT_EQ(tool("dose-sources x.kbb --shield-points " + dir.file("map.xyz"), dir, &out, &err),
              2);
}

}  // namespace
}  // namespace kestrel::testing
