// MavlinkLink: the thin Boost.Asio part of the flight-controller link — a serial port or a UDP
// socket, the stream decoder over what it reads, frames stamped with the injected clock on
// arrival, and MAVLink 2 frames written with our system / component id and a running sequence.
//
// Endpoints (parseEndpoint):
//   PATH[:BAUD]       a serial port (/dev/ttyAMA0, /dev/serial/by-id/…, a pty), raw 8N1, no
//                     flow control, 921600 baud by default (PX4's TELEM2 and ArduPilot's
//                     companion ports are set to it in the README's parameters). A path may
//                     contain ':'; only a last field of digits is the baud rate.
//   udp:ADDR:PORT     listens on ADDR:PORT (0.0.0.0 for any interface) and replies to the
//                     address of the last datagram received, as PX4 SITL's and MAVROS's udp://
//                     do. Nothing can be sent before the first datagram (counted as
//                     unaddressed); each datagram is fed to the decoder as stream bytes.
// Life cycle: start() → open → Connected; a failure (open, bind, read error, EOF — an unplugged
// USB adapter, a closed pty) closes the endpoint, reports it (once while it repeats), and after
// reconnect_period opens it again, until stop(). The decoder is reset at each open.
// Damage: the first checksum failure of a connection is a Warning; the later ones are counted
// (stats()).
// Signing (optional, `signing_key`): every frame sent is signed (link id `signing_link_id`,
// timestamp from `signing_clock` in UNIX µs, strictly increasing even within one 10 µs tick);
// every frame received must carry a signature that matches the key and a timestamp after the
// last one accepted from its (system, component, link) — unsigned, mis-signed and replayed frames
// are dropped, counted, and the first of each kind per connection is a Warning naming why. The
// documentation's further rule (refuse timestamps a minute behind the local clock) is not
// applied: an indoor flight controller without GPS or RTC signs with timestamps unrelated to the
// wall clock. Timestamps are not kept across restarts (the clock is the only source).
// Threads: everything runs on the caller's io_context; callbacks are called on its thread. send()
// must be called on that thread too (FlightControllerLink dispatches onto it); start() and stop()
// from any thread. Destroy the link before its io_context.
// Time: the clock returns seconds on a monotonic scale; frames of one read share its stamp.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include <boost/asio/io_context.hpp>

#include "kestrel/drivers/mavlink/frame.h"
#include "kestrel/drivers/mavlink/messages.h"
#include "kestrel/drivers/mavlink/result.h"
#include "kestrel/drivers/mavlink/signing.h"
#include "kestrel/sensors/raw_bytes.h"

namespace kestrel::drivers::mavlink {

struct MavlinkEndpoint {
    enum class Kind : std::uint8_t { Serial, Udp };
    Kind kind = Kind::Serial;
    std::string path;  // serial
    unsigned baud = 921600;
    std::string address;  // udp: the local address to bind
    std::uint16_t port = 0;
    std::string text() const;  // "/dev/ttyAMA0 at 921600 baud", "udp 0.0.0.0:14540"
};

// Standard rates a Linux tty sets exactly: 57600, 115200, 230400, 460800, 500000, 921600,
// 1000000, 1500000, 2000000 (PX4's and ArduPilot's telemetry baud choices from 57600 up).
bool isSupportedBaud(unsigned baud);
// "PATH[:BAUD]" or "udp:ADDR:PORT", with a precise error ("udp:127.0.0.1: no port").
Result<MavlinkEndpoint> parseEndpoint(std::string_view spec);

struct MavlinkLinkConfig {
    MavlinkEndpoint endpoint;
    std::uint8_t system_id = 1;
    std::uint8_t component_id = 191;        // MAV_COMP_ID_ONBOARD_COMPUTER
    double reconnect_period = 0.5;          // s between a failure and the next open
    std::optional<SigningKey> signing_key;  // set: sign what is sent, accept signed frames only
    std::uint8_t signing_link_id = 0;
    // UNIX time in µs for the signatures' timestamps; unset: the system clock.
    std::function<std::uint64_t()> signing_clock = {};
};
std::optional<std::string> validate(const MavlinkLinkConfig& config);

enum class LinkEventKind : std::uint8_t { Connected, Error, Reconnecting, Warning };
const char* linkEventKindName(LinkEventKind kind);

struct LinkEvent {
    LinkEventKind kind = LinkEventKind::Error;
    double t = 0;
    std::string text;
};

struct MavlinkLinkStats {
    std::uint64_t bytes_read = 0;
    std::uint64_t bytes_written = 0;
    std::uint64_t frames = 0;            // delivered
    std::uint64_t crc_failures = 0;      // dropped by the decoder
    std::uint64_t unchecked = 0;         // unknown ids (delivered unverified)
    std::uint64_t skipped_bytes = 0;     // garbage between frames
    std::uint64_t sent = 0;              // frames written
    std::uint64_t unaddressed = 0;       // UDP: frames dropped before any peer was heard
    std::uint64_t unsigned_dropped = 0;  // signing: frames without a signature
    std::uint64_t bad_signatures = 0;    // signing: signature not matching the key
    std::uint64_t replayed = 0;          // signing: timestamp not after the last accepted
    std::uint64_t opens = 0;
    std::uint64_t failures = 0;
};

struct MavlinkLinkCallbacks {
    std::function<void(const Frame&, double t)> on_frame;
    std::function<void(const LinkEvent&)> on_event;
    sensors::RawTap on_raw = {};  // every chunk read and written (raw_bytes.h); unset: skipped
};

class MavlinkLink {
  public:
    MavlinkLink(boost::asio::io_context& io, MavlinkLinkConfig config,
                std::function<double()> clock, MavlinkLinkCallbacks callbacks);
    ~MavlinkLink();
    MavlinkLink(const MavlinkLink&) = delete;
    MavlinkLink& operator=(const MavlinkLink&) = delete;

    // An invalid configuration is refused here (the text; nothing started), never thrown.
    std::optional<std::string> start();
    void stop();
    // Encodes `m` as MAVLink 2 and queues it (io_context thread only). Dropped while closed.
    void send(const AnyMessage& m);

    MavlinkLinkStats stats() const;  // any thread
    bool connected() const;          // any thread

    class Impl;

  private:
    std::optional<std::string> invalid_;
    std::shared_ptr<Impl> impl_;
};

}  // namespace kestrel::drivers::mavlink
