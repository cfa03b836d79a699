// PtyPort on a real pseudo-terminal: the driver's side is the link path, opened as a driver
// opens its device. Every wait is a bounded poll.
#include "kestrel/sim/devices/pty_port.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <thread>

#include "temp_dir.h"

namespace kestrel::sim::devices {
namespace {

int openSlave(const std::string& path) {
    return ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
}

// Reads from `fd` until `want` bytes came or 100 ms passed.
std::string readSome(int fd, std::size_t want) {
    std::string out;
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(100);
    while (out.size() < want && std::chrono::steady_clock::now() < end) {
        pollfd p{fd, POLLIN, 0};
        if (::poll(&p, 1, 5) <= 0) continue;
        char buf[256];
        const ssize_t n = ::read(fd, buf, sizeof buf);
        if (n <= 0) break;
        out.append(buf, static_cast<std::size_t>(n));
    }
    return out;
}

std::vector<std::uint8_t> portRead(PtyPort& port, std::size_t want) {
    std::vector<std::uint8_t> out;
    for (int i = 0; i < 20 && out.size() < want; ++i) {
        const auto got = port.read();
        out.insert(out.end(), got.begin(), got.end());
        if (out.size() < want) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return out;
}

void setSpeed(int fd, speed_t speed) {
    termios t{};
    ASSERT_EQ(::tcgetattr(fd, &t), 0);
    ::cfmakeraw(&t);
    ::cfsetspeed(&t, speed);
    ASSERT_EQ(::tcsetattr(fd, TCSANOW, &t), 0);
}

TEST(PtyPortTest, BytesGoBothWaysThroughTheLink) {
    testing::TempDir dir("pty-port");
    PtyPort port(dir.path().string(), "dev");
    EXPECT_TRUE(std::filesystem::is_symlink(dir.file("dev")));
    EXPECT_EQ(std::filesystem::read_symlink(dir.file("dev")).string(), port.slavePath());
    EXPECT_FALSE(port.hostConnected());
    const int fd = openSlave(port.linkPath());
    ASSERT_GE(fd, 0) << std::strerror(errno);
    EXPECT_TRUE(port.hostConnected());
    const std::string hello = "hello\n";
    EXPECT_EQ(
        port.write(std::span(reinterpret_cast<const std::uint8_t*>(hello.data()), hello.size())),
        hello.size());
    EXPECT_EQ(readSome(fd, hello.size()), hello);  // raw: no CR added
    ASSERT_EQ(::write(fd, "ab\n", 3), 3);
    const auto got = portRead(port, 3);
    EXPECT_EQ(std::string(got.begin(), got.end()), "ab\n");  // no echo, no line discipline
    ::close(fd);
}

TEST(PtyPortTest, BytesWithoutAHostAreDroppedNotBuffered) {
    testing::TempDir dir("pty-port");
    PtyPort port(dir.path().string(), "dev");
    const std::vector<std::uint8_t> stale = {1, 2, 3};
    EXPECT_EQ(port.write(stale), 0u);
    EXPECT_EQ(port.dropped(), 3u);
    const int fd = openSlave(port.linkPath());
    ASSERT_GE(fd, 0);
    EXPECT_EQ(readSome(fd, 1), "");  // nothing stale arrives
    ::close(fd);
}

TEST(PtyPortTest, BaudIsWhatTheSlaveSideSet) {
    testing::TempDir dir("pty-port");
    PtyPort port(dir.path().string(), "dev");
    EXPECT_EQ(port.baud(), 38400u);  // a pty's default
    const int fd = openSlave(port.linkPath());
    ASSERT_GE(fd, 0);
    setSpeed(fd, B921600);
    EXPECT_EQ(port.baud(), 921600u);
    setSpeed(fd, B9600);
    EXPECT_EQ(port.baud(), 9600u);
    ::close(fd);
    EXPECT_EQ(port.baud(), 9600u);  // kept after the driver closes
}

TEST(PtyPortTest, UnplugRemovesTheLinkAndFailsTheSlaveReplugMakesANewOne) {
    testing::TempDir dir("pty-port");
    PtyPort port(dir.path().string(), "dev");
    const int fd = openSlave(port.linkPath());
    ASSERT_GE(fd, 0);
    port.unplug();
    struct stat st {};
    EXPECT_NE(::lstat(dir.file("dev").c_str(), &st), 0);  // the link is gone
    EXPECT_FALSE(port.plugged());
    char c;
    const ssize_t n = ::read(fd, &c, 1);
    EXPECT_TRUE(n == 0 || (n < 0 && errno == EIO)) << n << " " << std::strerror(errno);
    ::close(fd);
    EXPECT_TRUE(port.read().empty());
    EXPECT_EQ(port.write(std::vector<std::uint8_t>{1}), 0u);

    port.replug();
    ASSERT_TRUE(port.plugged());
    EXPECT_TRUE(std::filesystem::is_symlink(dir.file("dev")));
    EXPECT_FALSE(std::filesystem::exists(dir.file(".dev.tmp")));
    const int fd2 = openSlave(port.linkPath());
    ASSERT_GE(fd2, 0);
    EXPECT_EQ(port.write(std::vector<std::uint8_t>{'x'}), 1u);
    EXPECT_EQ(readSome(fd2, 1), "x");
    ::close(fd2);
}

}  // namespace
}  // namespace kestrel::sim::devices
