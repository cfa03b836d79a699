// The master side of a pseudo-terminal, for emulated serial devices in tests: the driver under
// test opens slavePath() as it would /dev/ttyUSB0, the emulator reads and writes fd(). The master
// is non-blocking; close() is the unplug (the slave side then reads EOF or fails).
// Not thread-safe: one emulator thread uses fd(); close() after that thread has stopped.
// Wire log: every byte writeAll() got into the pty and every byte read() took out of it, for the
// tests of the drivers' raw-bytes taps (wireWritten()/wireRead() from any thread).
#pragma once

#include <fcntl.h>
#include <poll.h>
#include <stdlib.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

namespace kestrel::testing {

class PtyMaster {
  public:
    // Throws std::runtime_error when the system gives no pseudo-terminal.
    PtyMaster() {
        fd_ = ::posix_openpt(O_RDWR | O_NOCTTY);
        if (fd_ < 0 || ::grantpt(fd_) != 0 || ::unlockpt(fd_) != 0)
            throw std::runtime_error(std::string("no pseudo-terminal: ") + std::strerror(errno));
        char name[128];
        if (::ptsname_r(fd_, name, sizeof name) != 0)
            throw std::runtime_error(std::string("ptsname_r: ") + std::strerror(errno));
        slave_path_ = name;
        ::fcntl(fd_, F_SETFL, ::fcntl(fd_, F_GETFL) | O_NONBLOCK);
    }
    ~PtyMaster() { close(); }
    PtyMaster(const PtyMaster&) = delete;
    PtyMaster& operator=(const PtyMaster&) = delete;

    const std::string& slavePath() const { return slave_path_; }
    int fd() const { return fd_; }
    bool open() const { return fd_ >= 0; }

    // Writes every byte, polling `poll_ms` when the slave's buffer is full, for at most 200 ms
    // (a driver that stopped reading must not hang the emulator).
    void writeAll(const std::vector<std::uint8_t>& bytes, int poll_ms = 5) {
        std::size_t done = 0;
        const auto give_up = std::chrono::steady_clock::now() + std::chrono::milliseconds(200);
        while (fd_ >= 0 && done < bytes.size() && std::chrono::steady_clock::now() < give_up) {
            const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
            if (n > 0) {
                {
                    std::lock_guard lock(wire_mutex_);
                    wire_written_.insert(wire_written_.end(), bytes.data() + done,
                                         bytes.data() + done + n);
                }
                done += static_cast<std::size_t>(n);
            } else {
                pollfd p{fd_, POLLOUT, 0};
                ::poll(&p, 1, poll_ms);
            }
        }
    }

    // ::read on the master, logged.
    ssize_t read(void* buffer, std::size_t size) {
        const ssize_t n = ::read(fd_, buffer, size);
        if (n > 0) {
            const auto* p = static_cast<const std::uint8_t*>(buffer);
            std::lock_guard lock(wire_mutex_);
            wire_read_.insert(wire_read_.end(), p, p + n);
        }
        return n;
    }

    // The bytes sent to the driver so far / the bytes the driver wrote that were read so far.
    std::vector<std::uint8_t> wireWritten() const {
        std::lock_guard lock(wire_mutex_);
        return wire_written_;
    }
    std::vector<std::uint8_t> wireRead() const {
        std::lock_guard lock(wire_mutex_);
        return wire_read_;
    }

    void close() {
        if (fd_ >= 0) ::close(fd_);
        fd_ = -1;
    }

  private:
    int fd_ = -1;
    std::string slave_path_;
    mutable std::mutex wire_mutex_;
    std::vector<std::uint8_t> wire_written_, wire_read_;
};

}  // namespace kestrel::testing
