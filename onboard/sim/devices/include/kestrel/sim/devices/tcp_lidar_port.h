// TcpLidarPort: the Ethernet side of an emulated UTM-30LX-EW — a TCP listener on 127.0.0.1:port
// (port 0: an ephemeral port, port() says which), one client at a time, as the sensor serves
// one host: a second client is accepted and closed at once. Plain POSIX sockets, all
// non-blocking, polled (read/write/flush) from one thread; the same read/write shape as PtyPort.
// A client that closes (read returns 0) or fails frees the slot. unplug() closes the client and
// the listener (a sensor losing power: connects are refused); replug() listens again on the same
// port. Output the socket cannot take now is queued (at most `max_queued` bytes, newest dropped
// beyond that); it is dropped while no client is connected. Not thread-safe.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace kestrel::sim::devices {

class TcpLidarPort {
  public:
    // Throws std::runtime_error naming the failing call (e.g. "bind 127.0.0.1:10940: Address
    // already in use").
    explicit TcpLidarPort(std::uint16_t port = 0, std::size_t max_queued = 1 << 20);
    ~TcpLidarPort();
    TcpLidarPort(const TcpLidarPort&) = delete;
    TcpLidarPort& operator=(const TcpLidarPort&) = delete;

    std::uint16_t port() const { return port_; }
    bool plugged() const { return listen_fd_ >= 0; }
    bool hostConnected() const { return client_fd_ >= 0; }
    std::uint64_t connections() const { return connections_; }  // clients accepted and kept

    // Accepts a waiting client, then returns what it sent (empty: nothing or no client). A new
    // client starts a new session: `connected` (optional) is set true when this call accepted it.
    std::vector<std::uint8_t> read(bool* connected = nullptr);
    std::size_t write(std::span<const std::uint8_t> bytes);
    std::size_t flush();
    std::size_t queued() const { return queue_.size(); }
    std::uint64_t dropped() const { return dropped_; }

    void unplug();
    void replug();

  private:
    void listenOn(std::uint16_t port);
    void accept(bool* connected);
    void dropClient();

    std::uint16_t port_ = 0;
    std::size_t max_queued_;
    int listen_fd_ = -1;
    int client_fd_ = -1;
    std::vector<std::uint8_t> queue_;
    std::uint64_t dropped_ = 0;
    std::uint64_t connections_ = 0;
};

}  // namespace kestrel::sim::devices
