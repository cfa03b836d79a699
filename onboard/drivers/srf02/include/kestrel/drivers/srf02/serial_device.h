// Srf02SerialDevice: the thin Boost.Asio part of the SRF02 sonar driver (serial mode). It opens a
// serial port at 9600 baud, 8 data bits, no parity, 2 stop bits, no flow control, and polls one
// sonar: every `period` it sends the two bytes [address, 0x54] (RangeCentimetresAutoTx: a real
// ranging in centimetres whose 2-byte result the sonar sends by itself when the ranging is done,
// command.h), waits at most `reply_timeout` for the 2-byte reply, decodes it with the pure codec
// (reply.h: metres, NaN = no lock, i.e. a 0 reply or a range outside `limits`) and delivers it.
//
// Polling: one request at a time. The next request is sent `period` after the previous one was
// sent (at once if that time has passed). The SRF02 ranges for up to ~66 ms, so period must be
// >= 0.07 s on a real sonar (the default) and reply_timeout > the ranging time plus the two bytes
// (~2.3 ms at 9600 8N2) plus the adapter's latency (FTDI: 16 ms by default).
// Missed replies: a request unanswered after reply_timeout is a miss (a partial reply is
// dropped); `stall_after` misses in a row report Stalled once, the next reply reports Resumed.
// The port stays open (the sonar may be fine and the wiring loose). Bytes that arrive while no
// request is pending, or beyond the 2 of a reply, are discarded and counted (stats().garbage):
// a late reply that arrives after its timeout and before the next request ends up there too.
// Limitation: the replies carry no framing, so a reply later than the timeout that arrives after
// the next request was sent is taken as that request's reply (an early, older range); keep
// reply_timeout well above the ranging time plus the adapter's latency.
// Life cycle: start() → open (Connected: the port is open and configured — the SRF02 has no
// handshake, so this says nothing about the sonar; the samples or Stalled do) → polling. A failed
// open, a read or write error or EOF (an unplugged USB adapter) closes the port, reports it, and
// after `reconnect_period` opens the path again, until stop(). A symlink path (a udev name) is
// resolved again at every open, so a re-enumerated adapter is found under the same name.
// Time: the injected clock returns seconds on a monotonic scale that advances with real time.
// A sample is stamped with the clock when the read that completed its 2-byte reply returns,
// minus nothing: the stamp is the reply's arrival, i.e. the end of the ranging plus ~2.3 ms of
// transmission plus the adapter's latency — the echo itself was measured up to ~66 ms earlier
// (the closer the target, the earlier). No correction is applied; the consumer knows the period.
// Stamps never decrease. The timeouts are measured on timers, the events are stamped by the clock.
// Threads: everything runs on the io_context the caller passes and runs; callbacks are called on
// that thread. start() and stop() may be called from any thread (dispatched onto the io_context;
// stop() returns at once, the port is closed by the time the io_context has run the stop, and no
// callback runs after it). Destroy the device before its io_context.
// Errors never escape as exceptions: they are Error events with a precise text. The same failure
// repeated at every retry (a device still unplugged) is reported once, until another failure or a
// connection; stats().failures counts them all, and each retry still reports Reconnecting.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include <boost/asio/io_context.hpp>

#include "kestrel/drivers/srf02/reply.h"
#include "kestrel/sensors/raw_bytes.h"
#include "kestrel/sensors/samples.h"

namespace kestrel::drivers::srf02 {

struct Srf02SerialConfig {
    std::string path;               // /dev/ttyUSB0, /dev/serial/by-id/..., a pty's slave
    std::uint8_t address = 0x00;    // the sonar's serial address, 0x00-0x0F
    double period = 0.07;           // s between requests (the SRF02 ranges for up to ~66 ms)
    double reply_timeout = 0.1;     // s after a request without its 2-byte reply: a miss
    unsigned stall_after = 3;       // misses in a row that report Stalled
    double reconnect_period = 0.5;  // s between a failure and the next open
    RangeLimits limits;             // outside: no lock (NaN)
};

// nullopt when `config` can be used; otherwise why not ("address 0x10 above 0x0F").
std::optional<std::string> validate(const Srf02SerialConfig& config);

enum class Srf02EventKind : std::uint8_t {
    Connected,     // the port is open at 9600 8N2 and polling starts
    Error,         // `text`: what failed (open, line settings, read, write)
    Stalled,       // stall_after requests in a row without a reply
    Resumed,       // a reply again after a stall
    Reconnecting,  // the port is closed; the next open is in reconnect_period
};
const char* eventKindName(Srf02EventKind kind);

struct Srf02Event {
    Srf02EventKind kind = Srf02EventKind::Error;
    double t = 0;  // the injected clock when it happened
    std::string text;
};

struct Srf02SerialStats {
    std::uint64_t bytes_read = 0;
    std::uint64_t requests = 0;  // ranging commands written
    std::uint64_t replies = 0;   // complete 2-byte replies
    std::uint64_t samples = 0;   // delivered (with or without lock)
    std::uint64_t no_lock = 0;   // of which NaN
    std::uint64_t missed = 0;    // requests unanswered within reply_timeout
    std::uint64_t garbage = 0;   // bytes discarded: no request pending, or beyond the reply
    std::uint64_t opens = 0;     // successful opens
    std::uint64_t failures = 0;  // open, read or write failures
    std::uint64_t stalls = 0;
};

struct Srf02Callbacks {
    std::function<void(const sensors::SonarSample&)> on_sample;
    std::function<void(const Srf02Event&)> on_event;
    // Every chunk read and written, unchanged (kestrel/sensors/raw_bytes.h: Rx before the
    // samples decoded from it, with their arrival stamp). Unset: skipped.
    sensors::RawTap on_raw = {};  // initialised: {on_x, on_event} initialisers leave it out
};

class Srf02SerialDevice {
  public:
    Srf02SerialDevice(boost::asio::io_context& io, Srf02SerialConfig config,
                      std::function<double()> clock, Srf02Callbacks callbacks);
    ~Srf02SerialDevice();
    Srf02SerialDevice(const Srf02SerialDevice&) = delete;
    Srf02SerialDevice& operator=(const Srf02SerialDevice&) = delete;

    // Begins opening. An invalid configuration is refused here (the text, and no I/O is
    // started), never thrown.
    std::optional<std::string> start();
    void stop();

    // A copy, safe from any thread.
    Srf02SerialStats stats() const;
    // Whether the port is open now (any thread).
    bool connected() const;

    class Impl;

  private:
    std::optional<std::string> invalid_;  // validate(config), kept for start()
    std::shared_ptr<Impl> impl_;
};

}  // namespace kestrel::drivers::srf02
