// Scip2Device: the Boost.Asio part of the SCIP 2.0 LiDAR driver (Hokuyo UTM-30LX and family),
// over a serial/USB-ACM port or TCP. It runs Handshake (handshake.h) over the link, then streams
// MD (or ME) scans continuously and delivers them as DecodedScans with host-time stamps.
//
// Transports: `Endpoint` (parseEndpoint). Serial: boost::asio::serial_port, 115200 8N1, no flow
// control. The UTM-30LX is USB-ACM, where the line settings change nothing (data moves at USB
// speed); they are set for a real RS-232 sensor. A path that is not a terminal at all (ENOTTY)
// fails; any other error from setting them is a Warning and the handshake goes on, because on
// ACM (and a pty) a refused setting is harmless, and the handshake proves the link anyway.
// TCP (UST/UTM Ethernet models, port 10940): async_connect, with reply_timeout as the connect
// timeout. Both sit behind one internal transport interface: the sequence logic is written once.
//
// Life cycle: start() → open → handshake (each step bounded by reply_timeout) → Connected
// (carries Scip2DeviceInfo: VV, PP, endpoint) → streaming. A failure — the open, a handshake
// step, a read or write error, EOF (USB unplugged, TCP closed), an MD/ME status 21..97 during
// streaming (the sensor stopped to verify or reports hardware trouble; the status's meaning is in
// the text) — is an Error event; the link is closed, Reconnecting is reported, and after
// `reconnect_period` the endpoint is opened again (a serial symlink such as a udev name is
// resolved again at every open) and the whole handshake re-runs with a fresh clock aligner.
// Status 98 (resumed after an error) is a Warning. Decode errors (bad sums, malformed replies)
// and scans that do not decode are never fatal: the first of each per connection is a Warning,
// the rest are only counted (stats().rejected, checksum_failures, bad_scans).
// Stall: streaming and no scan for stall_timeout → Stalled once (the link stays open); the next
// scan → Resumed. No scan for 4 × stall_timeout → Error and a full reconnect: a sensor that was
// power-cycled behind a USB hub or a TCP link keeps the link open but never streams again
// without a new MD.
//
// Time: the injected clock returns seconds on a monotonic scale advancing with real time. A
// scan's arrival is the clock when the read that completed its reply returned. The stamp is the
// sensor timer at step 0 (scan.h); ClockAligner (time_filter.h) maps it to host time with, as its
// fixed latency, dataLatency(PP, end_step) + extra_latency_s: the sensor sends a scan only after
// its last requested step, so the smallest (arrival − stamp) is end_step steps of the motor turn
// (60/SCAN s per ARES steps; UTM-30LX, all steps: 18.75 ms) plus the transfer time, and the
// latter (USB, network; `extra_latency_s`) is measured on the bench. toLidarScan then stamps the
// sweep's middle. Scan stamps never decrease (clamped, also across reconnects). Timeouts are
// measured on timers and the clock; events are stamped by the clock.
// Threads: everything runs on the io_context the caller passes and runs; callbacks are called on
// that thread. start() and stop() may be called from any thread (dispatched onto the io_context;
// stop() returns at once; when the io_context has run the stop, `QT` has been written without
// waiting — a best-effort, non-blocking write — the link is closed, and no callback runs after
// it). Destroy the device before its io_context; the destructor calls stop().
// Errors never escape as exceptions: they are Error events with a precise text. The same failure
// repeated at every retry (a device still unplugged) is reported once, until another failure or
// a connection; stats().failures counts them all, and each retry still reports Reconnecting.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include <boost/asio/io_context.hpp>

#include "kestrel/drivers/scip2/info.h"
#include "kestrel/drivers/scip2/result.h"
#include "kestrel/drivers/scip2/scan.h"
#include "kestrel/drivers/scip2/time_filter.h"
#include "kestrel/sensors/raw_bytes.h"

namespace kestrel::drivers::scip2 {

inline constexpr unsigned kDefaultTcpPort = 10940;  // Hokuyo Ethernet models

struct Endpoint {
    enum class Kind { Serial, Tcp } kind = Kind::Serial;
    std::string path;  // Serial
    std::string host;  // Tcp: a name or an address
    unsigned port = kDefaultTcpPort;
};

// "tcp:HOST:PORT" or "tcp:HOST" (port 10940) → Tcp; anything else → a serial path. Errors: an
// empty text, "tcp:" without a host, a port that is not a number in 1..65535.
Result<Endpoint> parseEndpoint(std::string_view text);
// "/dev/ttyACM0" or "tcp:192.168.0.10:10940".
std::string describe(const Endpoint& endpoint);

struct Scip2Config {
    std::string endpoint;      // as parseEndpoint reads it
    bool intensities = false;  // ME instead of MD; a sensor that refuses ME fails the handshake
    int cluster = 1;           // MD/ME cluster count, 0..99 (0 and 1: every step)
    std::optional<int> start_step, end_step;  // default: PP's AMIN..AMAX; outside it: Error
    Mount mount;
    AlignerConfig aligner;          // its fixed_latency_s is replaced by the computed latency
    double extra_latency_s = 0;     // s, bench-measured transfer time, added to dataLatency()
    double reply_timeout = 1.0;     // s for each handshake reply, and the TCP connect
    double stall_timeout = 0.25;    // s without a scan while streaming → Stalled once
    double reconnect_period = 0.5;  // s between a failure and the next open
    double tick = 0.01;             // s, how often timeouts are checked
};

// nullopt when `config` can be used; otherwise why not ("cluster count 100 outside 0..99").
std::optional<std::string> validate(const Scip2Config& config);

enum class Scip2EventKind : std::uint8_t {
    Connected,     // handshake done, streaming; `device` is set
    Error,         // `text`: what failed (open, handshake, read, write, a sensor status)
    Warning,       // not fatal: II failed, line settings refused, first decode error, status 98
    Stalled,       // no scan for stall_timeout while streaming
    Resumed,       // a scan again after a stall
    Reconnecting,  // the link is closed; the next open is in reconnect_period
};
const char* eventKindName(Scip2EventKind kind);

struct Scip2DeviceInfo {
    VersionInfo version;    // VV
    ScanGeometry geometry;  // PP
    std::string endpoint;   // describe(endpoint)
};

struct Scip2Event {
    Scip2EventKind kind = Scip2EventKind::Error;
    double t = 0;  // the injected clock when it happened
    std::string text;
    std::optional<Scip2DeviceInfo> device;  // Connected only
};

struct Scip2Stats {
    std::uint64_t bytes_read = 0;
    std::uint64_t responses = 0;          // replies whose sums checked
    std::uint64_t checksum_failures = 0;  // replies dropped for a bad sum
    std::uint64_t rejected = 0;           // every reply the decoder dropped (sums included)
    std::uint64_t scans = 0;              // delivered
    std::uint64_t bad_scans = 0;          // status-99 replies that did not decode
    std::uint64_t status_errors = 0;      // MD/ME statuses 21..97 while streaming
    std::uint64_t opens = 0;              // links opened
    std::uint64_t failures = 0;           // open, handshake, read, write, status, stall failures
    std::uint64_t stalls = 0;
    std::uint64_t clock_resets = 0;  // ClockAligner fits restarted (backwards stamp, clock step)
};

struct Scip2Callbacks {
    std::function<void(const DecodedScan&)> on_scan;
    std::function<void(const Scip2Event&)> on_event;
    // Every chunk read and written, unchanged (kestrel/sensors/raw_bytes.h: Rx before the
    // samples decoded from it, with their arrival stamp). Unset: skipped.
    sensors::RawTap on_raw = {};  // initialised: {on_x, on_event} initialisers leave it out
};

class Scip2Device {
  public:
    Scip2Device(boost::asio::io_context& io, Scip2Config config, std::function<double()> clock,
                Scip2Callbacks callbacks);
    ~Scip2Device();
    Scip2Device(const Scip2Device&) = delete;
    Scip2Device& operator=(const Scip2Device&) = delete;

    // Begins opening. An invalid configuration is refused here (the text, and no I/O is
    // started), never thrown.
    std::optional<std::string> start();
    void stop();

    // A copy, safe from any thread.
    Scip2Stats stats() const;
    // Whether it is streaming now (any thread).
    bool connected() const;

    class Impl;

  private:
    std::optional<std::string> invalid_;  // validate(config), kept for start()
    std::shared_ptr<Impl> impl_;
};

}  // namespace kestrel::drivers::scip2
