// Write errors: a folder the daemon may not write into, a folder that is a file, and a full disk
// (a file size limit, RLIMIT_FSIZE, in a child process) → one callback with a precise message,
// recording stops cleanly, record() keeps returning, and what was committed stays readable.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <fstream>
#include <thread>

#include "blackbox_test_support.h"
#include "kestrel/blackbox/recorder.h"
#include "kestrel/protocol/blackbox/log_reader.h"

namespace bb = kestrel::protocol::blackbox;
using kestrel::blackbox::Recorder;
using kestrel::blackbox::RecorderConfig;
using kestrel::protocol::blackbox::test::TempDir;

namespace {

// Runs body() in a forked child; returns its exit status and what it wrote to `out` (a pipe).
struct ChildResult {
    int status = -1;
    std::string output;
};

template <class F>
ChildResult inChild(F body) {
    int fds[2];
    if (::pipe(fds) != 0) return {};
    const pid_t pid = ::fork();
    if (pid == 0) {
        ::close(fds[0]);
        const int code = body(fds[1]);
        ::_exit(code);
    }
    ::close(fds[1]);
    ChildResult r;
    char buf[512];
    ssize_t n;
    while ((n = ::read(fds[0], buf, sizeof buf)) > 0)
        r.output.append(buf, static_cast<std::size_t>(n));
    ::close(fds[0]);
    int wstatus = 0;
    ::waitpid(pid, &wstatus, 0);
    r.status = WIFEXITED(wstatus) ? WEXITSTATUS(wstatus) : 128 + WTERMSIG(wstatus);
    return r;
}

void put(int fd, const std::string& s) {
    if (::write(fd, s.data(), s.size()) < 0) ::_exit(3);
}

}  // namespace

TEST(BlackboxRecorderErrors, PermissionDeniedFolderCallsBackAndRecordsNothing) {
    TempDir dir;
    const std::string locked = dir.file("locked");
    ASSERT_EQ(::mkdir(locked.c_str(), 0500), 0);
    const auto r = inChild([&](int out) {
        // As root, permissions do not apply: become nobody (the folder stays root's, mode 0500).
        if (::geteuid() == 0 && (::setgid(65534) != 0 || ::setuid(65534) != 0)) return 77;
        kestrel::onboard::SimClock clock;
        RecorderConfig config;
        config.directory = locked;
        std::atomic<int> calls{0};
        Recorder rec(config, {}, clock, [&](const std::string& m) {
            ++calls;
            put(out, m);
        });
        rec.record(bb::BaroRecord{0, 1});  // must simply return
        rec.stop();
        if (rec.recording() || !rec.path().empty()) return 4;
        return calls == 1 ? 0 : 5;
    });
    if (r.status == 77) GTEST_SKIP() << "cannot drop root privileges here";
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("cannot create"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("not recorded"), std::string::npos) << r.output;
    EXPECT_TRUE(std::filesystem::is_empty(locked));
}

TEST(BlackboxRecorderErrors, FolderThatIsAFileCallsBack) {
    TempDir dir;
    std::ofstream(dir.file("file")) << "x";
    kestrel::onboard::SimClock clock;
    RecorderConfig config;
    config.directory = dir.file("file");
    std::vector<std::string> errors;
    Recorder rec(config, {}, clock, [&](const std::string& m) { errors.push_back(m); });
    EXPECT_FALSE(rec.recording());
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_NE(errors[0].find("cannot create the log folder"), std::string::npos) << errors[0];
}

TEST(BlackboxRecorderErrors, DiskFullStopsRecordingCleanlyAndKeepsWhatWasCommitted) {
    TempDir dir;
    const auto r = inChild([&](int out) {
        ::signal(SIGXFSZ, SIG_IGN);  // a write past the limit fails with EFBIG, like ENOSPC
        const rlimit limit{256 * 1024, 256 * 1024};
        if (::setrlimit(RLIMIT_FSIZE, &limit) != 0) return 6;
        kestrel::onboard::SteadyClock clock;
        RecorderConfig config;
        config.directory = dir.path();
        std::atomic<int> calls{0};
        std::string message;
        Recorder rec(config, {}, clock, [&](const std::string& m) {
            message = m;
            ++calls;
        });
        if (!rec.recording()) return 7;
        // ≈ 4.4 KB per scan at 400 Hz: the limit is reached within a fraction of a second.
        for (int k = 0; k < 2000 && rec.recording(); ++k) {
            rec.record(bb::LidarRecord{clock.now(), 0, 0.01, std::vector<float>(1080, 1.0f)});
            std::this_thread::sleep_for(std::chrono::microseconds(2500));
        }
        rec.record(bb::BaroRecord{clock.now(), 1});  // after the failure: returns, is ignored
        rec.stop();
        put(out, rec.path() + "\n" + std::to_string(rec.stats().written) + "\n" + message);
        return calls == 1 && !rec.recording() && rec.stats().ignored >= 1 ? 0 : 8;
    });
    ASSERT_EQ(r.status, 0) << r.output;
    const auto nl1 = r.output.find('\n'), nl2 = r.output.find('\n', nl1 + 1);
    const std::string path = r.output.substr(0, nl1);
    const auto written = std::stoull(r.output.substr(nl1 + 1, nl2 - nl1 - 1));
    const std::string message = r.output.substr(nl2 + 1);
    EXPECT_NE(message.find("recording stopped"), std::string::npos) << message;
    EXPECT_NE(message.find("the flight continues"), std::string::npos) << message;
    EXPECT_GT(written, 0u);
    std::string error;
    auto log = bb::LogReader::open(path, &error);
    ASSERT_TRUE(log) << error;
    EXPECT_EQ(log->summary(bb::Stream::Lidar).count, written) << log->damageReport();
    EXPECT_FALSE(log->endedCleanly());
}
