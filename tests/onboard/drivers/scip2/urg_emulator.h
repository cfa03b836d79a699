// UrgEmulator: an emulated Hokuyo UTM-30LX for the Scip2Device tests, behind a pseudo-terminal
// (the driver opens slavePath(), as it would /dev/ttyACM0) or a TCP listener on 127.0.0.1 with an
// ephemeral port (the driver connects to endpoint(), as to an Ethernet model). A thread parses
// the host's commands (command_parser.h) and answers with the sensor's exact bytes
// (responder.h): QT, SCIP2.0 (0E: already SCIP 2.0), VV, PP, II, BM (00, then 02), MD/ME
// (00 acknowledgement, then a continuous stream), anything else 0E.
// Streaming like a real sensor: one turn every 25 ms (2400 rpm); step 0 is measured at a whole
// millisecond of the 24-bit timer (the scan's stamp) and the scan is sent when its last requested
// step is measured, end_step · 25 ms / 1440 later. Ranges are fixed: rangeOfStep(step) mm, and
// intensityOfStep(step) for ME (a cluster sends its first, i.e. smallest, value).
// Failure modes: silent (nothing answered, nothing streamed), paused (the stream is not sent),
// bytes injected, a one-shot hardware error (the next scan is replaced by status 52 and the
// stream stops, as the sensor does), an unplug, and a stream left running from an earlier
// session (stream_before_qt: an MD 0100..0200 stream runs from the start; at QT the sensor
// finishes the scan in progress before its QT reply). Every wait in the thread is a poll of at
// most 1 ms; the destructor joins promptly.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "kestrel/drivers/scip2/command_parser.h"
#include "kestrel/drivers/scip2/info.h"
#include "pty_master.h"

namespace kestrel::drivers::scip2::testing {

class UrgEmulator {
  public:
    using Clock = std::chrono::steady_clock;
    enum class Link { Pty, Tcp };
    struct Options {
        bool me_supported = true;
        bool stream_before_qt = false;
        std::uint32_t timer_start_ms = 0;  // the 24-bit timer's value at construction
    };

    // throws std::runtime_error when no pty or socket can be made (the test fails)
    explicit UrgEmulator(Link link, Options options);
    explicit UrgEmulator(Link link = Link::Pty) : UrgEmulator(link, Options{}) {}
    ~UrgEmulator();
    UrgEmulator(const UrgEmulator&) = delete;
    UrgEmulator& operator=(const UrgEmulator&) = delete;

    // Pty: the slave's path; Tcp: "tcp:127.0.0.1:PORT".
    std::string endpoint() const;
    const std::string& slavePath() const { return pty_.slavePath(); }
    // Pty link: every byte sent to the driver / read from it so far (any thread).
    std::vector<std::uint8_t> wireWritten() const { return pty_.wireWritten(); }
    std::vector<std::uint8_t> wireRead() const { return pty_.wireRead(); }
    unsigned port() const { return port_; }

    static ScanGeometry geometry();  // UTM-30LX: ARES 1440, AMIN 0, AMAX 1080, AFRT 540, 2400 rpm
    static VersionInfo version();
    static std::uint32_t rangeOfStep(int step) { return 1000 + static_cast<std::uint32_t>(step); }
    static std::uint32_t intensityOfStep(int step) {
        return 100 + 2 * static_cast<std::uint32_t>(step);
    }
    static constexpr int kTurnMs = 25;

    std::atomic<bool> silent{false};
    std::atomic<bool> paused{false};
    std::atomic<bool> hardware_error{false};  // one shot: cleared when sent
    std::atomic<int> commands{0};             // command lines received
    std::atomic<int> quits{0};                // QT received
    std::atomic<int> scan_commands{0};        // MD/ME accepted
    std::atomic<int> scans_sent{0};
    std::atomic<int> old_scans_sent{0};  // of the stream_before_qt stream
    std::atomic<int> connections{0};     // Tcp: accepted

    void inject(std::string bytes);
    // Pty: stops the thread and closes the master (the slave path goes away). Tcp: closes the
    // current connection only; the listener stays, so the driver can connect again.
    void unplug();

    // The times step 0 was measured for the scans sent since the last accepted MD/ME, in order.
    std::vector<Clock::time_point> stepZeroTimes() const;

  private:
    struct Stream {
        bool on = false;
        bool old = false;  // the stream_before_qt stream
        HostCommand command;
        Clock::time_point next_step0{};
    };

    void run();
    void handle(const std::string& line);
    void sendScan(Clock::time_point step0);
    void send(const std::string& bytes);
    void closeClient();
    std::uint32_t timerAt(Clock::time_point t) const;
    Clock::time_point nextTurnAfter(Clock::time_point t) const;
    Clock::time_point sendTimeOf(Clock::time_point step0) const;

    Link link_;
    Options options_;
    kestrel::testing::PtyMaster pty_;
    int listen_fd_ = -1;
    int client_fd_ = -1;
    unsigned port_ = 0;
    Clock::time_point origin_ = Clock::now();
    Stream stream_;
    bool laser_ = false;
    bool slave_open_ = false;
    std::string line_;
    std::atomic<bool> quit_{false};
    std::atomic<bool> unplug_client_{false};
    mutable std::mutex mutex_;  // injected_, step0_
    std::string injected_;
    std::vector<Clock::time_point> step0_;
    std::thread thread_;
};

}  // namespace kestrel::drivers::scip2::testing
