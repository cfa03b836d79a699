// TcpLidarPort on the loopback: one client at a time, bytes both ways, unplug refuses
// connections, replug listens on the same port again. Bounded polls only.
#include "kestrel/sim/devices/tcp_lidar_port.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <thread>

namespace kestrel::sim::devices {
namespace {

int connectTo(std::uint16_t port) {
    const int s = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(port);
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::connect(s, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
        ::close(s);
        return -1;
    }
    return s;
}

// Reads `s` until `want` bytes or 100 ms; -1 when the peer closed before anything came.
std::string recvSome(int s, std::size_t want, bool* closed = nullptr) {
    std::string out;
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(100);
    while (out.size() < want && std::chrono::steady_clock::now() < end) {
        pollfd p{s, POLLIN, 0};
        if (::poll(&p, 1, 5) <= 0) continue;
        char buf[256];
        const ssize_t n = ::recv(s, buf, sizeof buf, 0);
        if (n <= 0) {
            if (closed) *closed = true;
            break;
        }
        out.append(buf, static_cast<std::size_t>(n));
    }
    return out;
}

std::vector<std::uint8_t> portRead(TcpLidarPort& port, std::size_t want) {
    std::vector<std::uint8_t> out;
    for (int i = 0; i < 20 && out.size() < want; ++i) {
        const auto got = port.read();
        out.insert(out.end(), got.begin(), got.end());
        if (out.size() < want) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return out;
}

TEST(TcpLidarPortTest, OneClientAtATimeBothWays) {
    TcpLidarPort port(0);
    ASSERT_GT(port.port(), 0);
    const int a = connectTo(port.port());
    ASSERT_GE(a, 0);
    ASSERT_EQ(::send(a, "VV\n", 3, 0), 3);
    const auto got = portRead(port, 3);
    EXPECT_EQ(std::string(got.begin(), got.end()), "VV\n");
    EXPECT_TRUE(port.hostConnected());
    const std::vector<std::uint8_t> reply = {'o', 'k'};
    EXPECT_EQ(port.write(reply), 2u);
    EXPECT_EQ(recvSome(a, 2), "ok");
    // A second client is closed at once.
    const int b = connectTo(port.port());
    ASSERT_GE(b, 0);
    port.read();
    bool closed = false;
    EXPECT_EQ(recvSome(b, 1, &closed), "");
    EXPECT_TRUE(closed);
    EXPECT_EQ(port.connections(), 1u);
    ::close(b);
    ::close(a);
}

TEST(TcpLidarPortTest, UnplugRefusesConnectionsReplugListensOnTheSamePort) {
    TcpLidarPort port(0);
    const std::uint16_t number = port.port();
    const int a = connectTo(number);
    ASSERT_GE(a, 0);
    port.read();
    port.unplug();
    bool closed = false;
    recvSome(a, 1, &closed);
    EXPECT_TRUE(closed);  // the client sees the connection end
    ::close(a);
    EXPECT_LT(connectTo(number), 0);  // refused
    EXPECT_EQ(port.write(std::vector<std::uint8_t>{1}), 0u);
    port.replug();
    EXPECT_EQ(port.port(), number);
    const int c = connectTo(number);
    ASSERT_GE(c, 0);
    port.read();
    EXPECT_TRUE(port.hostConnected());
    ::close(c);
}

}  // namespace
}  // namespace kestrel::sim::devices
