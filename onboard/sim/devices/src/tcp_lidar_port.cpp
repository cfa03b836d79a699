#include "kestrel/sim/devices/tcp_lidar_port.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace kestrel::sim::devices {
namespace {

std::runtime_error failure(const std::string& what) {
    return std::runtime_error(what + ": " + std::strerror(errno));
}

void setNonBlocking(int fd) {
    ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
}

}  // namespace

TcpLidarPort::TcpLidarPort(std::uint16_t port, std::size_t max_queued) : max_queued_(max_queued) {
    listenOn(port);
}

TcpLidarPort::~TcpLidarPort() {
    unplug();
}

void TcpLidarPort::listenOn(std::uint16_t port) {
    const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    if (fd < 0) throw failure("socket");
    const int one = 1;
    ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(port);
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
        const auto e = failure("bind 127.0.0.1:" + std::to_string(port));
        ::close(fd);
        throw e;
    }
    if (::listen(fd, 4) != 0) {
        const auto e = failure("listen 127.0.0.1:" + std::to_string(port));
        ::close(fd);
        throw e;
    }
    socklen_t len = sizeof a;
    ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
    port_ = ntohs(a.sin_port);
    setNonBlocking(fd);
    listen_fd_ = fd;
}

void TcpLidarPort::accept(bool* connected) {
    if (listen_fd_ < 0) return;
    for (;;) {
        const int fd = ::accept4(listen_fd_, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
        if (fd < 0) return;  // EAGAIN: nobody waiting
        if (client_fd_ >= 0) {
            ::close(fd);  // the sensor serves one host at a time
            continue;
        }
        const int one = 1;
        ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
        client_fd_ = fd;
        ++connections_;
        if (connected) *connected = true;
    }
}

void TcpLidarPort::dropClient() {
    if (client_fd_ >= 0) ::close(client_fd_);
    client_fd_ = -1;
    dropped_ += queue_.size();
    queue_.clear();
}

std::vector<std::uint8_t> TcpLidarPort::read(bool* connected) {
    if (connected) *connected = false;
    std::vector<std::uint8_t> out;
    accept(connected);  // a waiting client: taken, or closed when one is served already
    if (client_fd_ < 0) return out;
    std::uint8_t buf[4096];
    for (;;) {
        const ssize_t n = ::recv(client_fd_, buf, sizeof buf, 0);
        if (n > 0) {
            out.insert(out.end(), buf, buf + n);
            continue;
        }
        if (n == 0 || (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)) dropClient();
        break;
    }
    // A client that left frees the slot for a waiting one.
    if (client_fd_ < 0) accept(connected);
    return out;
}

std::size_t TcpLidarPort::write(std::span<const std::uint8_t> bytes) {
    if (client_fd_ < 0) {
        dropped_ += bytes.size();
        return 0;
    }
    const std::size_t room = max_queued_ > queue_.size() ? max_queued_ - queue_.size() : 0;
    const std::size_t take = std::min(room, bytes.size());
    queue_.insert(queue_.end(), bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(take));
    dropped_ += bytes.size() - take;
    return flush();
}

std::size_t TcpLidarPort::flush() {
    std::size_t done = 0;
    while (client_fd_ >= 0 && done < queue_.size()) {
        const ssize_t n =
            ::send(client_fd_, queue_.data() + done, queue_.size() - done, MSG_NOSIGNAL);
        if (n > 0) {
            done += static_cast<std::size_t>(n);
            continue;
        }
        if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) {
            queue_.erase(queue_.begin(), queue_.begin() + static_cast<std::ptrdiff_t>(done));
            dropClient();
            return done;
        }
        break;
    }
    queue_.erase(queue_.begin(), queue_.begin() + static_cast<std::ptrdiff_t>(done));
    return done;
}

void TcpLidarPort::unplug() {
    dropClient();
    if (listen_fd_ >= 0) ::close(listen_fd_);
    listen_fd_ = -1;
}

void TcpLidarPort::replug() {
    if (listen_fd_ < 0) listenOn(port_);
}

}  // namespace kestrel::sim::devices
