// XbusSerialDevice: the thin Boost.Asio part of the MTi driver. It opens a serial port (8N1, no
// flow control), runs ConfigSequencer over it, reads asynchronously, stamps every message with
// the injected clock at its arrival, and delivers ImuSamples and status events.
//
// Life cycle: start() → open → configure → measuring. Any failure (the port does not open, the
// configuration fails, a read error or EOF — an unplugged USB adapter) closes the port, reports
// it, and after `reconnect_period` opens the path again and re-runs the whole configuration,
// until stop(). A path that is a symlink (a udev name) is resolved again at every open, so a
// re-enumerated adapter is found under the same name.
// Stall: in measurement, no MTData2 for `stall_timeout` seconds reports Stalled once; the next
// sample reports Resumed. The port stays open (the cable may be fine and the device busy). When
// bytes kept arriving without a valid frame, the Stalled text says so (a wrong baud rate or a
// damaged line, not a silent device).
// Damage: the first frame dropped for a bad checksum on a connection is a Warning; the later ones
// are only counted (stats().checksum_failures) — at 100 Hz a bad line would flood the log.
// Timing: every wait is a timer (step timeouts, stall, reconnect); opening a tty is done with
// O_NONBLOCK by Asio and does not wait for a carrier. Nothing blocks the io_context.
// Threads: everything runs on the io_context the caller passes and runs; callbacks are called
// on that thread. start() and stop() may be called from any thread (they are dispatched onto the
// io_context; stop() returns at once, the port is closed by the time the io_context has run the
// stop, and no callback runs after it). Destroy the device before its io_context.
// Time: the clock returns seconds on a monotonic scale that advances with real time (the
// stamps are arrival times; the step and stall bounds are measured on it too). A sample is
// stamped when the read that completed its frame returns, so the frames of one chunk share a
// stamp: a USB adapter that batches (FTDI latency timer, 16 ms by default) shows up as equal
// stamps, not as invented spacing.
// Errors never escape as exceptions: they are Error events with a precise text. The same failure
// repeated at every retry (a device still unplugged) is reported once, until another failure or
// a connection; stats().failures counts them all, and each retry still reports Reconnecting.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include <boost/asio/io_context.hpp>

#include "kestrel/drivers/xbus/config_sequencer.h"
#include "kestrel/sensors/raw_bytes.h"
#include "kestrel/sensors/samples.h"

namespace kestrel::drivers::xbus {

struct XbusSerialConfig {
    std::string path;  // /dev/ttyUSB0, /dev/serial/by-id/..., a pty's slave
    unsigned baud = 115200;
    SequencerConfig sequencer;      // its `baud` is overwritten with the one above
    double stall_timeout = 0.2;     // s without MTData2 in measurement
    double reconnect_period = 0.5;  // s between a failure and the next open
    double tick = 0.01;             // s, how often timeouts are checked
};

// 115200, 230400, 460800, 921600: the MTi rates from 115200 up that a Linux tty sets exactly.
bool isSupportedBaud(unsigned baud);
// nullopt when `config` can be used; otherwise why not ("baud rate 9600 not supported: ...").
std::optional<std::string> validate(const XbusSerialConfig& config);

enum class XbusEventKind : std::uint8_t {
    Connected,     // configured and measuring; `device` is set
    Error,         // `text`: what failed (open, configuration, read, a first bad MTData2)
    Stalled,       // no MTData2 for stall_timeout
    Resumed,       // MTData2 again after a stall
    Reconnecting,  // the port is closed; the next open is in reconnect_period
    Warning,       // not fatal: the first frame dropped for a bad checksum on this connection
};
const char* eventKindName(XbusEventKind kind);

struct XbusEvent {
    XbusEventKind kind = XbusEventKind::Error;
    double t = 0;  // the injected clock when it happened
    std::string text;
    std::optional<DeviceInfo> device;
};

struct XbusSerialStats {
    std::uint64_t bytes_read = 0;
    std::uint64_t messages = 0;
    std::uint64_t checksum_failures = 0;  // frames dropped by the stream decoder
    std::uint64_t skipped_bytes = 0;      // garbage between frames
    std::uint64_t oversize_frames = 0;
    std::uint64_t samples = 0;
    std::uint64_t bad_mtdata2 = 0;
    std::uint64_t opens = 0;     // successful opens
    std::uint64_t failures = 0;  // open, configuration or read failures
    std::uint64_t stalls = 0;
};

struct XbusCallbacks {
    std::function<void(const sensors::ImuSample&)> on_sample;
    std::function<void(const XbusEvent&)> on_event;
    // Every chunk read and written, unchanged (kestrel/sensors/raw_bytes.h: Rx before the
    // samples decoded from it, with their arrival stamp). Unset: skipped.
    sensors::RawTap on_raw = {};  // initialised: {on_x, on_event} initialisers leave it out
};

class XbusSerialDevice {
  public:
    XbusSerialDevice(boost::asio::io_context& io, XbusSerialConfig config,
                     std::function<double()> clock, XbusCallbacks callbacks);
    ~XbusSerialDevice();
    XbusSerialDevice(const XbusSerialDevice&) = delete;
    XbusSerialDevice& operator=(const XbusSerialDevice&) = delete;

    // Begins opening. An invalid configuration is refused here (the text, and no I/O is
    // started), never thrown.
    std::optional<std::string> start();
    void stop();

    // A copy, safe from any thread.
    XbusSerialStats stats() const;
    // Whether it is configured and measuring now (any thread).
    bool connected() const;

    class Impl;

  private:
    std::optional<std::string> invalid_;  // validate(config), kept for start()
    std::shared_ptr<Impl> impl_;
};

}  // namespace kestrel::drivers::xbus
