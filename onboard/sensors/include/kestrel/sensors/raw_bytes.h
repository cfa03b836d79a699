// The raw-bytes tap of the device drivers (scip2, xbus, srf02 I/O parts) and the sink a sensor
// source forwards it to (kestrel-onboard --record-raw, BLACKBOX.md §4.3).
//
// Contract of a RawTap (each driver's Callbacks::on_raw):
//   - Rx: every chunk one read returned, unchanged and in order, before the samples decoded from
//     it are delivered; `t` is the same arrival stamp those samples get (the injected clock when
//     the read returned). The Rx chunks of one link, concatenated, are the device's byte stream
//     from the link's open on (handshake included).
//   - Tx: every chunk the driver writes (commands), when it is queued for writing, `t` = the
//     injected clock then. A best-effort write at stop() (SCIP's QT) is reported too.
//   - Called on the driver's io_context thread; `bytes` is valid only during the call. Unset (an
//     empty std::function): the driver skips it at the cost of one test per chunk.
// Time: s on the driver's injected clock.
#pragma once

#include <cstdint>
#include <functional>
#include <span>

namespace kestrel::sensors {

enum class RawDirection : std::uint8_t {
    Rx,  // read from the device
    Tx,  // written to the device
};

inline const char* rawDirectionName(RawDirection d) {
    return d == RawDirection::Rx ? "rx" : "tx";
}

using RawTap = std::function<void(RawDirection dir, std::span<const std::uint8_t> bytes, double t)>;

// A source's sink for every device's tap: `device` is "lidar", "imu" or "sonar" (a string
// literal, valid for ever). Same direction, bytes and t as RawTap; called on the loop thread
// (inside the source's next()).
using RawSink = std::function<void(const char* device, RawDirection dir,
                                   std::span<const std::uint8_t> bytes, double t)>;

}  // namespace kestrel::sensors
