#include "rllc_test_client.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>

#include "kestrel/protocol/message.h"

namespace kestrel::testing {
namespace {

using Clock = std::chrono::steady_clock;

Clock::time_point deadlineAfter(double s) {
    return Clock::now() +
           std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

int msLeft(Clock::time_point deadline) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    return left < 0 ? 0 : static_cast<int>(left);
}

}  // namespace

RllcTestClient::~RllcTestClient() {
    close();
}

void RllcTestClient::close() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
}

bool RllcTestClient::connect(std::uint16_t port, double timeout_s, int receive_buffer_bytes) {
    close();
    eof_ = false;
    buffer_.clear();
    fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
    if (fd_ < 0) return false;
    if (receive_buffer_bytes > 0) {
        ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &receive_buffer_bytes,
                     sizeof receive_buffer_bytes);
    }
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(port);
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::connect(fd_, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) {
        if (errno != EINPROGRESS) return false;
        pollfd p{fd_, POLLOUT, 0};
        if (::poll(&p, 1, msLeft(deadlineAfter(timeout_s))) != 1) return false;
        int err = 0;
        socklen_t len = sizeof err;
        ::getsockopt(fd_, SOL_SOCKET, SO_ERROR, &err, &len);
        if (err != 0) return false;
    }
    return true;
}

bool RllcTestClient::sendLine(const std::string& line, double timeout_s) {
    return sendRaw(line + "\n", timeout_s);
}

bool RllcTestClient::sendRaw(const std::string& bytes, double timeout_s) {
    if (fd_ < 0) return false;
    const auto deadline = deadlineAfter(timeout_s);
    std::size_t sent = 0;
    while (sent < bytes.size()) {
        const ssize_t n = ::send(fd_, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
        if (n > 0) {
            sent += static_cast<std::size_t>(n);
            continue;
        }
        if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) return false;
        pollfd p{fd_, POLLOUT, 0};
        const int ms = msLeft(deadline);
        if (ms == 0 || ::poll(&p, 1, ms) != 1) return false;
        if (p.revents & (POLLERR | POLLHUP)) return false;
    }
    return true;
}

std::optional<std::string> RllcTestClient::readLine(double timeout_s) {
    const auto deadline = deadlineAfter(timeout_s);
    for (;;) {
        const auto nl = buffer_.find('\n');
        if (nl != std::string::npos) {
            std::string line = buffer_.substr(0, nl);
            buffer_.erase(0, nl + 1);
            if (!line.empty() && line.back() == '\r') line.pop_back();
            return line;
        }
        if (fd_ < 0 || eof_) return std::nullopt;
        pollfd p{fd_, POLLIN, 0};
        const int ms = msLeft(deadline);
        if (ms == 0 || ::poll(&p, 1, ms) != 1) return std::nullopt;
        char chunk[8192];
        const ssize_t n = ::recv(fd_, chunk, sizeof chunk, 0);
        if (n > 0) {
            buffer_.append(chunk, static_cast<std::size_t>(n));
        } else if (n == 0 || (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)) {
            eof_ = true;
        }
    }
}

std::optional<std::string> RllcTestClient::readReply(double timeout_s) {
    const auto deadline = deadlineAfter(timeout_s);
    for (;;) {
        const double left = std::chrono::duration<double>(deadline - Clock::now()).count();
        if (left <= 0) return std::nullopt;
        auto line = readLine(left);
        if (!line) return std::nullopt;
        if (line->rfind("TEL ", 0) == 0) {
            ++skipped_tel_;
        } else if (line->rfind("MSG ", 0) == 0) {
            skipped_msg_.push_back(*line);
        } else if (line->rfind("SCAN ", 0) == 0 || line->rfind("MAP ", 0) == 0) {
            ++skipped_stream_;
        } else {
            return line;
        }
    }
}

bool RllcTestClient::waitForClose(double timeout_s) {
    const auto deadline = deadlineAfter(timeout_s);
    while (!eof_) {
        const double left = std::chrono::duration<double>(deadline - Clock::now()).count();
        if (left <= 0) return false;
        readLine(left);
    }
    return true;
}

RllcTestClient::Login RllcTestClient::login(const std::string& key, double timeout_s) {
    Login result;
    rllc::ClientHandshake handshake(key);
    const auto deadline = deadlineAfter(timeout_s);
    for (;;) {
        const double left = std::chrono::duration<double>(deadline - Clock::now()).count();
        const auto line = left > 0 ? readLine(left) : std::nullopt;
        if (!line) {
            result.error = eof_ ? "server closed during the handshake" : "handshake timed out";
            return result;
        }
        const rllc::ParseResult parsed = rllc::parseLine(*line);
        if (!parsed.ok()) {
            result.error = "unparseable line from server: " + *line;
            return result;
        }
        const rllc::ClientHandshake::Step step = handshake.receive(*parsed.message);
        if (step.send && !sendLine(rllc::formatLine(*step.send))) {
            result.error = "could not send AUTH";
            return result;
        }
        if (step.done) {
            result.ok = handshake.state() == rllc::ClientHandshake::State::Authenticated;
            result.role = handshake.role();
            result.error = step.error;
            return result;
        }
    }
}

}  // namespace kestrel::testing
