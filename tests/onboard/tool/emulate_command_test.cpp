// kestrel-tool emulate as a process: it makes the device links while it runs, writes the ground
// truth, stops by itself after --duration or cleanly at SIGTERM, and refuses bad faults. Every
// wait is bounded (the links within 20 s of the start, the exit within 20 s).
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "temp_dir.h"

extern char** environ;

namespace {

using namespace std::chrono_literals;

struct Process {
    pid_t pid = -1;
};

Process spawnTool(const std::vector<std::string>& args, const std::string& out_file) {
    std::vector<std::string> argv_s = {KESTREL_TOOL_PATH, "emulate"};
    argv_s.insert(argv_s.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : argv_s)
        argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    Process p;
    if (posix_spawn(&p.pid, argv[0], &actions, nullptr, argv.data(), environ) != 0) p.pid = -1;
    posix_spawn_file_actions_destroy(&actions);
    return p;
}

// The exit status, or -1 after `limit` (then the process is killed).
int waitExit(Process& p, std::chrono::milliseconds limit) {
    const auto end = std::chrono::steady_clock::now() + limit;
    int status = 0;
    while (std::chrono::steady_clock::now() < end) {
        if (::waitpid(p.pid, &status, WNOHANG) == p.pid)
            return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        std::this_thread::sleep_for(20ms);
    }
    ::kill(p.pid, SIGKILL);
    ::waitpid(p.pid, &status, 0);
    return -1;
}

bool waitForLinks(const kestrel::testing::TempDir& dir, std::chrono::milliseconds limit) {
    const auto end = std::chrono::steady_clock::now() + limit;
    while (std::chrono::steady_clock::now() < end) {
        if (std::filesystem::is_symlink(dir.file("lidar")) &&
            std::filesystem::is_symlink(dir.file("imu")) &&
            std::filesystem::is_symlink(dir.file("sonar")) &&
            std::filesystem::is_symlink(dir.file("fc")))
            return true;
        std::this_thread::sleep_for(10ms);
    }
    return false;
}

std::string slurp(const std::string& path) {
    std::ifstream f(path);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

std::size_t lines(const std::string& text) {
    return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

TEST(EmulateCommandTest, RunsForItsDurationWithLinksAndGroundTruth) {
    kestrel::testing::TempDir dir("emulate");
    const std::string log = dir.file("out.txt");
    Process p = spawnTool({"--scenario", "arena", "--dir", dir.path().string(), "--duration", "1.5",
                           "--fault", "sonar:stop:0.5:0.2", "--fault", "fc:heartbeat-stop:0.5:0.2"},
                          log);
    ASSERT_GT(p.pid, 0);
    const bool links = waitForLinks(dir, 20s);
    // While it runs, the links lead to pseudo-terminals a driver can open.
    if (links) {
        EXPECT_EQ(std::filesystem::read_symlink(dir.file("imu")).string().rfind("/dev/pts/", 0),
                  0u);
        const int fd = ::open(dir.file("sonar").c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
        EXPECT_GE(fd, 0);
        if (fd >= 0) ::close(fd);
    }
    const int status = waitExit(p, 20s);
    EXPECT_TRUE(links) << slurp(log);
    ASSERT_EQ(status, 0) << slurp(log);
    const std::string out = slurp(log);
    EXPECT_NE(out.find("lidar: " + dir.file("lidar") + " (UTM-30LX, SCIP 2.0)"), std::string::npos)
        << out;
    EXPECT_NE(out.find("done at t = 1.5"), std::string::npos) << out;
    EXPECT_NE(out.find("imu: 0 bytes in"), std::string::npos) << out;
    EXPECT_NE(
        out.find("fc: " + dir.file("fc") + " (PX4-like flight controller, MAVLink 2, 921600 baud"),
        std::string::npos)
        << out;
    // No host: nothing in, but the flight controller sent its telemetry (dropped at the pty).
    EXPECT_NE(out.find("fc: 0 bytes in, 0 bytes out, 0 commands, "), std::string::npos) << out;
    const std::string truth = slurp(dir.file("truth.csv"));
    EXPECT_EQ(truth.rfind("t,x,y,z,roll,pitch,yaw\n", 0), 0u);
    EXPECT_EQ(lines(truth), 1u + 600u);  // 1.5 s of 400 Hz steps
    // The links go with the process.
    EXPECT_FALSE(std::filesystem::exists(dir.file("lidar")));
}

TEST(EmulateCommandTest, SigtermStopsItCleanly) {
    kestrel::testing::TempDir dir("emulate");
    const std::string log = dir.file("out.txt");
    Process p = spawnTool({"--scenario", "arena", "--dir", dir.path().string()}, log);
    ASSERT_GT(p.pid, 0);
    const bool links = waitForLinks(dir, 20s);
    std::this_thread::sleep_for(100ms);
    ::kill(p.pid, SIGTERM);
    const int status = waitExit(p, 20s);
    EXPECT_TRUE(links) << slurp(log);
    EXPECT_EQ(status, 0) << slurp(log);
    EXPECT_NE(slurp(log).find("stopped by signal"), std::string::npos) << slurp(log);
    EXPECT_GT(lines(slurp(dir.file("truth.csv"))), 1u);
}

TEST(EmulateCommandTest, BadFaultsAreUsageErrors) {
    kestrel::testing::TempDir dir("emulate");
    const std::string log = dir.file("out.txt");
    Process p = spawnTool(
        {"--scenario", "arena", "--dir", dir.path().string(), "--fault", "imu:melt:1:1"}, log);
    ASSERT_GT(p.pid, 0);
    EXPECT_EQ(waitExit(p, 20s), 2);
    EXPECT_NE(slurp(log).find("--fault imu:melt:1:1: unknown fault 'melt'"), std::string::npos)
        << slurp(log);
    // The flight controller's own faults are for fc only, and listed when misspelt.
    Process q = spawnTool(
        {"--scenario", "arena", "--dir", dir.path().string(), "--fault", "imu:refuse-arm:1:1"},
        log);
    ASSERT_GT(q.pid, 0);
    EXPECT_EQ(waitExit(q, 20s), 2);
    EXPECT_NE(slurp(log).find("unknown fault 'refuse-arm'"), std::string::npos) << slurp(log);
    Process r = spawnTool(
        {"--scenario", "arena", "--dir", dir.path().string(), "--fault", "fc:melt:1:1"}, log);
    ASSERT_GT(r.pid, 0);
    EXPECT_EQ(waitExit(r, 20s), 2);
    EXPECT_NE(slurp(log).find("--fault fc:melt:1:1: unknown fault 'melt' (corrupt, split, merge, "
                              "stop, garbage, wrong-baud, unplug, heartbeat-stop, refuse-arm, "
                              "refuse-mode)"),
              std::string::npos)
        << slurp(log);
}

// The command line is CLI11's (command_line.h): a range or an enumeration refused by name.
TEST(EmulateCommandTest, BadValuesNameTheOption) {
    kestrel::testing::TempDir dir("emulate");
    const std::string log = dir.file("out.txt");
    struct Case {
        std::vector<std::string> args;
        std::string first_line;
    };
    for (const auto& c : {
             Case{{"--tcp-port", "70000"}, "kestrel-tool emulate: --tcp-port: must be 0..65535"},
             Case{{"--fc-autopilot", "px5"},
                  "kestrel-tool emulate: --fc-autopilot: px5 not in {px4,ardupilot}"},
             Case{{"--mti-baud", "9600"},
                  "kestrel-tool emulate: --mti-baud: takes 115200, 230400, 460800 or 921600"},
             Case{{"--no-fcc"},
                  "kestrel-tool emulate: unknown option '--no-fcc': did you mean --no-fc? (see "
                  "--help)"},
         }) {
        std::vector<std::string> args = {"--scenario", "arena", "--dir", dir.path().string()};
        args.insert(args.end(), c.args.begin(), c.args.end());
        Process p = spawnTool(args, log);
        ASSERT_GT(p.pid, 0);
        EXPECT_EQ(waitExit(p, 20s), 2);
        const std::string text = slurp(log);
        EXPECT_EQ(text.substr(0, text.find('\n')), c.first_line) << text;
    }
}

}  // namespace
