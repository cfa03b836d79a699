#include "kestrel/sim/devices/pty_port.h"

#include <fcntl.h>
#include <poll.h>
#include <stdlib.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace kestrel::sim::devices {
namespace {

std::runtime_error failure(const std::string& what) {
    return std::runtime_error(what + ": " + std::strerror(errno));
}

std::optional<unsigned> speedOf(speed_t s) {
    switch (s) {
        case B1200:
            return 1200;
        case B2400:
            return 2400;
        case B4800:
            return 4800;
        case B9600:
            return 9600;
        case B19200:
            return 19200;
        case B38400:
            return 38400;
        case B57600:
            return 57600;
        case B115200:
            return 115200;
        case B230400:
            return 230400;
        case B460800:
            return 460800;
        case B921600:
            return 921600;
        default:
            return std::nullopt;
    }
}

}  // namespace

PtyPort::PtyPort(std::string dir, std::string name, std::size_t max_queued)
    : dir_(std::move(dir)),
      name_(std::move(name)),
      link_path_(dir_ + "/" + name_),
      max_queued_(max_queued) {
    openMaster();
}

PtyPort::~PtyPort() {
    unplug();
}

void PtyPort::openMaster() {
    const int fd = ::posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK);
    if (fd < 0) throw failure("posix_openpt");
    char name[128];
    if (::grantpt(fd) != 0 || ::unlockpt(fd) != 0 || ::ptsname_r(fd, name, sizeof name) != 0) {
        const auto e = failure("grantpt/unlockpt/ptsname_r for " + link_path_);
        ::close(fd);
        throw e;
    }
    // Raw on the slave side (termios is shared): no echo, no line editing, no CR/LF mapping
    // before the driver sets its own mode.
    termios tio{};
    if (::tcgetattr(fd, &tio) == 0) {
        ::cfmakeraw(&tio);
        ::tcsetattr(fd, TCSANOW, &tio);
    }
    // Open and close the slave once: from now on POLLHUP on the master means "no host".
    const int slave = ::open(name, O_RDWR | O_NOCTTY | O_NONBLOCK);
    if (slave >= 0) ::close(slave);
    const std::string tmp = dir_ + "/." + name_ + ".tmp";
    ::unlink(tmp.c_str());
    if (::symlink(name, tmp.c_str()) != 0) {
        const auto e = failure("symlink " + tmp + " -> " + name);
        ::close(fd);
        throw e;
    }
    if (::rename(tmp.c_str(), link_path_.c_str()) != 0) {
        const auto e = failure("rename " + tmp + " to " + link_path_);
        ::unlink(tmp.c_str());
        ::close(fd);
        throw e;
    }
    fd_ = fd;
    slave_path_ = name;
}

bool PtyPort::hostConnected() const {
    if (fd_ < 0) return false;
    pollfd p{fd_, POLLOUT, 0};
    if (::poll(&p, 1, 0) < 0) return false;
    return (p.revents & POLLHUP) == 0;
}

std::vector<std::uint8_t> PtyPort::read() {
    std::vector<std::uint8_t> out;
    if (fd_ < 0) return out;
    std::uint8_t buf[4096];
    for (;;) {
        const ssize_t n = ::read(fd_, buf, sizeof buf);
        if (n <= 0) break;  // EAGAIN: nothing more; EIO: no slave open
        out.insert(out.end(), buf, buf + n);
        if (static_cast<std::size_t>(n) < sizeof buf) break;
    }
    return out;
}

std::size_t PtyPort::write(std::span<const std::uint8_t> bytes) {
    if (fd_ < 0 || !hostConnected()) {
        // Nobody listens: a real device's bytes would be lost on the wire.
        dropped_ += bytes.size() + queue_.size();
        queue_.clear();
        return 0;
    }
    const std::size_t room = max_queued_ > queue_.size() ? max_queued_ - queue_.size() : 0;
    const std::size_t take = std::min(room, bytes.size());
    queue_.insert(queue_.end(), bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(take));
    dropped_ += bytes.size() - take;
    return flush();
}

std::size_t PtyPort::flush() {
    std::size_t done = 0;
    while (fd_ >= 0 && done < queue_.size()) {
        const ssize_t n = ::write(fd_, queue_.data() + done, queue_.size() - done);
        if (n <= 0) break;  // EAGAIN: the slave's buffer is full; try again next time
        done += static_cast<std::size_t>(n);
    }
    queue_.erase(queue_.begin(), queue_.begin() + static_cast<std::ptrdiff_t>(done));
    return done;
}

void PtyPort::unplug() {
    if (fd_ < 0) return;
    ::unlink(link_path_.c_str());
    ::close(fd_);
    fd_ = -1;
    slave_path_.clear();
    dropped_ += queue_.size();
    queue_.clear();
}

void PtyPort::replug() {
    if (fd_ >= 0) return;
    openMaster();
}

std::optional<unsigned> PtyPort::baud() const {
    if (fd_ < 0) return std::nullopt;
    termios tio{};
    if (::tcgetattr(fd_, &tio) != 0) return std::nullopt;
    return speedOf(::cfgetospeed(&tio));
}

}  // namespace kestrel::sim::devices
