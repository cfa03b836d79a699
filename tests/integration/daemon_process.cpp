#include "daemon_process.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <fstream>
#include <sstream>
#include <thread>

namespace kestrel::testing {
namespace {

using Clock = std::chrono::steady_clock;

double secondsLeft(Clock::time_point deadline) {
    return std::chrono::duration<double>(deadline - Clock::now()).count();
}

}  // namespace

DaemonProcess::~DaemonProcess() {
    if (pid_ > 0 && !status_) {
        signal(SIGTERM);
        if (!waitForExit(3.0)) {
            signal(SIGKILL);
            waitForExit(3.0);
        }
    }
    if (stdout_fd_ >= 0) ::close(stdout_fd_);
}

bool DaemonProcess::start(const std::string& binary, const std::vector<std::string>& args,
                          const std::string& stderr_path) {
    stderr_path_ = stderr_path;
    int out[2];
    if (::pipe2(out, O_CLOEXEC) != 0) return false;
    const int err = ::open(stderr_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
    if (err < 0) return false;
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(binary.c_str()));
    for (const auto& a : args)
        argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    pid_ = ::fork();
    if (pid_ < 0) return false;
    if (pid_ == 0) {
        ::dup2(out[1], STDOUT_FILENO);
        ::dup2(err, STDERR_FILENO);
        ::execv(binary.c_str(), argv.data());
        ::_exit(127);
    }
    ::close(out[1]);
    ::close(err);
    stdout_fd_ = out[0];
    return true;
}

std::optional<std::uint16_t> DaemonProcess::waitForListening(double timeout_s) {
    const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                             std::chrono::duration<double>(timeout_s));
    for (;;) {
        const auto nl = stdout_.find('\n');
        if (nl != std::string::npos) {
            const std::string line = stdout_.substr(0, nl);
            const std::string prefix = "listening 127.0.0.1:";
            if (line.rfind(prefix, 0) != 0) return std::nullopt;
            const int port = std::stoi(line.substr(prefix.size()));
            if (port <= 0 || port > 65535) return std::nullopt;
            return static_cast<std::uint16_t>(port);
        }
        const double left = secondsLeft(deadline);
        if (left <= 0) return std::nullopt;
        pollfd p{stdout_fd_, POLLIN, 0};
        if (::poll(&p, 1, static_cast<int>(left * 1000) + 1) != 1) return std::nullopt;
        char buf[256];
        const ssize_t n = ::read(stdout_fd_, buf, sizeof buf);
        if (n <= 0) return std::nullopt;  // the daemon closed stdout (exited)
        stdout_.append(buf, static_cast<std::size_t>(n));
    }
}

std::optional<int> DaemonProcess::waitForExit(double timeout_s) {
    if (status_) return status_;
    if (pid_ <= 0) return std::nullopt;
    const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                             std::chrono::duration<double>(timeout_s));
    for (;;) {
        int status = 0;
        const pid_t r = ::waitpid(pid_, &status, WNOHANG);
        if (r == pid_) {
            status_ = WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
            return status_;
        }
        if (secondsLeft(deadline) <= 0) return std::nullopt;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
}

void DaemonProcess::signal(int sig) {
    if (pid_ > 0 && !status_) ::kill(pid_, sig);
}

std::string DaemonProcess::stderrText() const {
    std::ifstream in(stderr_path_);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

}  // namespace kestrel::testing
