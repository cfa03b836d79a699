// PtyPort: one emulated serial device's end of a pseudo-terminal. The emulator holds the master;
// the driver opens linkPath() (DIR/NAME, a symlink to the slave, /dev/pts/N) as it would
// /dev/ttyUSB0. POSIX only; everything non-blocking.
//
// What a Linux pty really does (checked on the build machine, Debian 12, and relied on here):
//  - termios is shared: tcgetattr on the master returns what the slave side set, so baud() is the
//    speed the driver configured (cfgetospeed, decoded from the B-constant); 38400 until the
//    driver sets one, and it persists across the driver's close and reopen. No byte is ever
//    slowed down or garbled by a pty: EmulatedDevices garbles on a mismatch itself.
//  - bytes written to the master while no one has the slave open are NOT lost: the slave buffers
//    them and a later open reads them as stale data. A real device talking into an unplugged
//    host loses them, so write() drops them while no slave is open (detected by POLLHUP on the
//    master: the constructor opens and closes the slave once so that "never opened" reads the
//    same as "closed").
//  - closing the master makes the slave's read() return 0 (EOF) or fail with EIO.
// unplug(): removes the link first (a driver retrying the path then finds nothing, never a bare
// pts number a later pty may reuse), then closes the master. replug(): a new master, a new slave,
// the link replaced atomically (symlink to DIR/.NAME.tmp, then rename over DIR/NAME).
// Output that the slave's buffer cannot take now is queued, at most `max_queued` bytes; beyond
// that the newest bytes are dropped and counted (a host that stopped reading, as a UART's FIFO
// overflows). Not thread-safe: one thread uses the port.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace kestrel::sim::devices {

class PtyPort {
  public:
    // Throws std::runtime_error with the failing call and errno text.
    PtyPort(std::string dir, std::string name, std::size_t max_queued = 1 << 20);
    ~PtyPort();
    PtyPort(const PtyPort&) = delete;
    PtyPort& operator=(const PtyPort&) = delete;

    const std::string& linkPath() const { return link_path_; }
    const std::string& slavePath() const { return slave_path_; }  // empty while unplugged
    bool plugged() const { return fd_ >= 0; }
    // Whether a driver has the slave open now.
    bool hostConnected() const;

    // What the driver wrote, as much as is there now (empty: nothing, or unplugged).
    std::vector<std::uint8_t> read();
    // Queues `bytes` and writes what the slave takes now; returns the bytes that went now (of
    // the queue, which may hold older bytes first). Dropped while unplugged or no host.
    std::size_t write(std::span<const std::uint8_t> bytes);
    // Writes what is queued; returns the bytes that went.
    std::size_t flush();
    std::size_t queued() const { return queue_.size(); }
    std::uint64_t dropped() const { return dropped_; }

    void unplug();
    // Throws std::runtime_error as the constructor does.
    void replug();

    // The speed the driver set (baud), nullopt while unplugged or for an unknown constant.
    std::optional<unsigned> baud() const;

  private:
    void openMaster();

    std::string dir_, name_, link_path_;
    std::size_t max_queued_;
    int fd_ = -1;
    std::string slave_path_;
    std::vector<std::uint8_t> queue_;
    std::uint64_t dropped_ = 0;
};

}  // namespace kestrel::sim::devices
