// kill -9 of a process recording at 100 Hz IMU + 40 Hz scans: the log opens and holds records up
// to at most 200 ms before the kill (the last record handed to record() before the kill is known
// from the child's output, which survives it in the pipe).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>

#include "blackbox_test_support.h"
#include "kestrel/protocol/blackbox/log_reader.h"

namespace bb = kestrel::protocol::blackbox;
using kestrel::protocol::blackbox::test::TempDir;

namespace {

struct Killed {
    std::string log;
    double last_t = -1;  // flight time of the last IMU record handed to the recorder
};

// Starts the child, kills it with SIGKILL once it has recorded kill_at seconds of flight.
Killed runAndKill(const std::string& dir, double kill_at) {
    Killed k;
    int fds[2];
    if (::pipe(fds) != 0) return k;
    const pid_t pid = ::fork();
    if (pid == 0) {
        ::dup2(fds[1], STDOUT_FILENO);
        ::close(fds[0]);
        ::close(fds[1]);
        ::execl(KESTREL_BLACKBOX_CRASH_CHILD, KESTREL_BLACKBOX_CRASH_CHILD, dir.c_str(), nullptr);
        ::_exit(127);
    }
    ::close(fds[1]);
    FILE* in = ::fdopen(fds[0], "r");
    char line[512];
    bool killed = false;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (std::fgets(line, sizeof line, in)) {
        std::string s(line);
        if (!s.empty() && s.back() == '\n') s.pop_back();
        if (s.rfind("log ", 0) == 0) {
            k.log = s.substr(4);
        } else {
            k.last_t = std::stod(s);
        }
        if (!killed && (k.last_t >= kill_at || std::chrono::steady_clock::now() > deadline)) {
            ::kill(pid, SIGKILL);
            killed = true;  // keep reading: what the child wrote before dying is still in the pipe
        }
    }
    std::fclose(in);
    int status = 0;
    ::waitpid(pid, &status, 0);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "child status " << status;
    return k;
}

}  // namespace

TEST(BlackboxCrash, KillNineLosesAtMost200ms) {
    // Three kills at different phases of the 100 ms commit cycle.
    for (const double kill_at : {0.55, 0.78, 1.01}) {
        TempDir dir;
        const Killed k = runAndKill(dir.path(), kill_at);
        ASSERT_FALSE(k.log.empty()) << "the child did not start recording";
        ASSERT_GE(k.last_t, kill_at);
        std::string error;
        auto r = bb::LogReader::open(k.log, &error);
        ASSERT_TRUE(r) << error;
        EXPECT_FALSE(r->endedCleanly());
        const auto& imu = r->summary(bb::Stream::Imu);
        const auto& lidar = r->summary(bb::Stream::Lidar);
        ASSERT_GT(imu.count, 0u) << r->damageReport();
        EXPECT_GE(imu.t_last, k.last_t - 0.2)
            << "killed after t=" << k.last_t << " s, log ends at t=" << imu.t_last << " s";
        EXPECT_GE(lidar.t_last, k.last_t - 0.2 - 0.03);
        EXPECT_LE(imu.t_last, k.last_t + 1e-9);
        // Nothing in between is missing: 100 Hz from the start to the end of the log.
        EXPECT_NEAR(static_cast<double>(imu.count), (imu.t_last - imu.t_first) / 0.01 + 1, 3.0);
        std::printf("kill at %.3f s: log ends at %.3f s (%.0f ms lost), %llu IMU, %llu scans\n",
                    k.last_t, imu.t_last, 1000 * (k.last_t - imu.t_last),
                    static_cast<unsigned long long>(imu.count),
                    static_cast<unsigned long long>(lidar.count));
    }
}
