// Runs the real kestrel-onboard binary as a child process for integration tests: stdout is a pipe
// (to read the `listening ADDR:PORT` line), stderr goes to a file (so a chatty daemon can never
// block on a full pipe). The destructor always ends the child (SIGTERM, then SIGKILL after 3 s).
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace kestrel::testing {

class DaemonProcess {
  public:
    DaemonProcess() = default;
    ~DaemonProcess();
    DaemonProcess(const DaemonProcess&) = delete;
    DaemonProcess& operator=(const DaemonProcess&) = delete;

    bool start(const std::string& binary, const std::vector<std::string>& args,
               const std::string& stderr_path);

    // The port of the `listening 127.0.0.1:<port>` line; nullopt on timeout or early exit.
    std::optional<std::uint16_t> waitForListening(double timeout_s = 10.0);
    // The exit status once the child has exited (-signal when killed); nullopt on timeout.
    std::optional<int> waitForExit(double timeout_s);
    void signal(int sig);

    const std::string& stdoutText() const { return stdout_; }
    std::string stderrText() const;
    pid_t pid() const { return pid_; }

  private:
    pid_t pid_ = -1;
    int stdout_fd_ = -1;
    std::string stdout_;
    std::string stderr_path_;
    std::optional<int> status_;
};

}  // namespace kestrel::testing
