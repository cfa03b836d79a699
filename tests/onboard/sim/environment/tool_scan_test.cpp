// `kestrel-tool scan`: runs the real binary and parses its output.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "temp_dir.h"

namespace {

struct Result {
    int status = -1;
    std::string output;
};

Result run(const std::string& args) {
    Result r;
    const std::string command = std::string(KESTREL_TOOL_PATH) + " " + args + " 2>&1";
    FILE* pipe = popen(command.c_str(), "r");
    if (pipe == nullptr) return r;
    char buffer[4096];
    std::size_t n;
    while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0)
        r.output.append(buffer, n);
    const int raw = pclose(pipe);
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    return r;
}

struct Beam {
    double bearing, range;
};

std::vector<Beam> parse(const std::string& output) {
    std::vector<Beam> beams;
    std::istringstream in(output);
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream words(line);
        std::string b, r, extra;
        words >> b >> r;
        EXPECT_FALSE(words >> extra) << "two fields per line: " << line;
        beams.push_back({std::stod(b), r == "nan" ? NAN : std::stod(r)});
    }
    return beams;
}

TEST(ToolScan, PrintsOneLinePerBeam) {
    const kestrel::sim::test::TempDir dir;
    // A 10 x 6 m room (interior x -5..5, y -3..3) with a 4 m ceiling.
    const std::string scn =
        dir.write("room.scn",
                  "takeoff position=0,0,0\n"
                  "box center=0,0,-0.1 size=10.4,6.4,0.2\nbox center=0,0,4.1 size=10.4,6.4,0.2\n"
                  "box center=5.1,0,2 size=0.2,6.4,4\nbox center=-5.1,0,2 size=0.2,6.4,4\n"
                  "box center=0,3.1,2 size=10,0.2,4\nbox center=0,-3.1,2 size=10,0.2,4\n");
    const Result r = run("scan --scenario " + scn + " --pose 0 0 1 0 0 0 --noise off");
    ASSERT_EQ(r.status, 0) << r.output;
    const auto beams = parse(r.output);
    ASSERT_EQ(beams.size(), 1080u);
    EXPECT_DOUBLE_EQ(beams.front().bearing, -135);
    EXPECT_DOUBLE_EQ(beams.back().bearing, 134.75);
    EXPECT_DOUBLE_EQ(beams[540].bearing, 0);
    EXPECT_NEAR(beams[540].range, 5, 1e-4) << "bearing 0 straight ahead";
    EXPECT_NEAR(beams[900].range, 3, 1e-4) << "positive bearings to the left";
    EXPECT_NEAR(beams[180].range, 3, 1e-4);
    // Yawed 90°: straight ahead is now the world's +y wall.
    const auto turned =
        parse(run("scan --scenario " + scn + " --pose 0 0 1 0 0 90 --noise off").output);
    ASSERT_EQ(turned.size(), 1080u);
    EXPECT_NEAR(turned[540].range, 3, 1e-4);
}

TEST(ToolScan, NanForNoReturnAndSeededNoise) {
    // A floor-only scenario, rolled 20°: beams on the left rise and have nothing to hit.
    const kestrel::sim::test::TempDir dir;
    const std::string scn =
        dir.write("floor.scn", "takeoff position=0,0,0\nbox center=0,0,-0.5 size=100,100,1\n");
    const auto beams =
        parse(run("scan --scenario " + scn + " --pose 0 0 1 20 0 0 --noise off").output);
    ASSERT_EQ(beams.size(), 1080u);
    EXPECT_TRUE(std::isnan(beams[900].range)) << "rising beam, nothing to hit";
    EXPECT_NEAR(beams[180].range, 1 / std::sin(20 * M_PI / 180), 1e-3);
    const Result a = run("scan --scenario arena --pose 0 0 1 0 0 0 --seed 5");
    const Result b = run("scan --scenario arena --pose 0 0 1 0 0 0 --seed 5");
    const Result c = run("scan --scenario arena --pose 0 0 1 0 0 0 --seed 6");
    ASSERT_EQ(a.status, 0) << a.output;
    EXPECT_EQ(a.output, b.output);
    EXPECT_NE(a.output, c.output);
}

TEST(ToolScan, UsageErrors) {
    EXPECT_EQ(run("scan --scenario arena").status, 2);
    EXPECT_EQ(run("scan --pose 0 0 1 0 0 0").status, 2);
    Result r = run("scan --scenario arena --pose 0 0 one 0 0 0");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.output.find("bad number 'one' for Z"), std::string::npos) << r.output;
    r = run("scan --scenario arena --pose 0 0 1 0 0 0 --noise maybe");
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(run("scan --scenario arena --pose 0 0 1 0 0 0 --frobnicate").status, 2);
    EXPECT_EQ(run("frobnicate").status, 2);
    EXPECT_EQ(run("").status, 2);
    r = run("scan --scenario no-such-place --pose 0 0 1 0 0 0");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.output.find("unknown scenario 'no-such-place'"), std::string::npos) << r.output;
}

// The command line is CLI11's (command_line.h): each error names the option, then the help.
TEST(ToolScan, ErrorsNameTheOptionAndTheNearestOne) {
    auto first_line = [](const Result& r) { return r.output.substr(0, r.output.find('\n')); };
    Result r = run("scan --scenario arena --pose 0 0 1 0 0 0 --sede 3");
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(first_line(r),
              "kestrel-tool scan: unknown option '--sede': did you mean --seed? (see --help)");
    EXPECT_NE(r.output.find("Usage: kestrel-tool scan [OPTIONS]"), std::string::npos) << r.output;
    r = run("scan --scenario arena --pose 0 0 1 0 0 0 --noise maybe");
    EXPECT_EQ(first_line(r), "kestrel-tool scan: --noise: maybe not in {on,off}");
    r = run("scan --scenario arena --pose 0 0 1 0 0 0 --seed -1");
    EXPECT_EQ(first_line(r), "kestrel-tool scan: bad whole number '-1' for --seed");
    r = run("scan --pose 0 0 1 0 0 0");
    EXPECT_EQ(first_line(r), "kestrel-tool scan: --scenario is required");
    r = run("scan --scenario arena --pose 0 0 1");
    EXPECT_EQ(first_line(r), "kestrel-tool scan: --pose needs X Y Z ROLL PITCH YAW");
    r = run("scan --scenario arena --pose 0 0 1 0 0 --noise off");
    EXPECT_EQ(first_line(r), "kestrel-tool scan: --pose needs X Y Z ROLL PITCH YAW");
    r = run("scna --scenario arena");
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(first_line(r), "kestrel-tool: unknown command 'scna': did you mean scan?");
    r = run("scenarios --all");
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(first_line(r), "kestrel-tool scenarios: unknown option '--all' (see --help)");
}

TEST(ToolScan, Help) {
    Result r = run("--help");
    EXPECT_EQ(r.status, 0);
    EXPECT_NE(r.output.find("scan"), std::string::npos);
    r = run("scan --help");
    EXPECT_EQ(r.status, 0);
    for (const char* option : {"--scenario SCENARIO REQUIRED", "--pose X Y Z ROLL PITCH YAW",
                               "--noise on|off", "--seed N", "-h,--help"})
        EXPECT_NE(r.output.find(option), std::string::npos) << option << "\n" << r.output;
    EXPECT_NE(r.output.find("noise seed (default 1); the same seed gives the same scan"),
              std::string::npos)
        << r.output;
    r = run("scenarios");
    EXPECT_EQ(r.status, 0);
    EXPECT_NE(r.output.find("chimney"), std::string::npos);
}

}  // namespace
