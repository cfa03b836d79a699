// ScanReplay: a SCIP 2.0 LiDAR's recorded bytes (kestrel-onboard --record-raw, the black box's
// `raw` stream) turned back into the DecodedScans Scip2Device delivered from them, through the
// same codec: StreamDecoder, the PP reply's geometry, decodeScan, ClockAligner with the same
// fixed latency (dataLatency(PP, end step) + extra_latency_s) and toLidarScan with the same
// mount — so a scan decoded here equals the live one (ranges bit for bit; the time from the same
// arithmetic on the same arrival stamps).
//
// What it mirrors of Scip2Device (device.cpp), from the bytes alone:
//   - A written chunk that starts with "QT\n" is the start of a session (the handshake's first
//     command at every open) or the stop: the decoder is reset and streaming is off. Replies
//     before the QT reply (a stream a previous session left running) are ignored.
//   - Streaming starts at the status-00 acknowledgement of MD/ME after that session's QT and PP
//     replies; its echo gives the end step, so a fresh ClockAligner gets the live fixed latency.
//   - While streaming, status-99 replies of that command are scans (stamps never decrease, also
//     across sessions); 00 and 98 are ignored; any other status ends the session's streaming
//     (the live driver closes the link); a scan that does not decode is counted and skipped.
// Not mirrored: a live handshake that failed on a timeout (the bytes cannot show the timer); a
// live stall restart shows as its next session's QT and is followed.
// Time: `t` is the chunk's arrival stamp as recorded (any origin, seconds); scan times are on
// the same scale. Pure, no I/O; not thread-safe.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "kestrel/drivers/scip2/scan.h"
#include "kestrel/drivers/scip2/stream_decoder.h"
#include "kestrel/drivers/scip2/time_filter.h"

namespace kestrel::drivers::scip2 {

// The Scip2Config fields that shape a scan beyond the bytes (the recorded raw_devices header).
struct ScanReplayConfig {
    Mount mount;
    AlignerConfig aligner;       // its fixed_latency_s is replaced, as in the driver
    double extra_latency_s = 0;  // s
};

struct ScanReplayStats {
    std::uint64_t sessions = 0;   // QT written
    std::uint64_t streams = 0;    // MD/ME acknowledgements that started a stream
    std::uint64_t scans = 0;      // delivered
    std::uint64_t bad_scans = 0;  // status-99 replies that did not decode
    std::uint64_t ignored = 0;    // replies outside a stream (handshake, a stale stream)
};

class ScanReplay {
  public:
    explicit ScanReplay(ScanReplayConfig config = {});

    // A chunk the driver wrote at t.
    void sent(std::span<const std::uint8_t> bytes, double t);
    // A chunk the driver read, arrived at t: the scans it completed, in order.
    std::vector<DecodedScan> received(std::span<const std::uint8_t> bytes, double t);

    const ScanReplayStats& stats() const { return stats_; }
    // The latest PP reply's geometry (nullopt before one).
    const std::optional<ScanGeometry>& geometry() const { return geometry_; }

  private:
    void handle(const Response& r, double t, std::vector<DecodedScan>& out);

    ScanReplayConfig config_;
    StreamDecoder decoder_;
    ClockAligner aligner_;
    std::optional<ScanGeometry> geometry_;
    bool quit_seen_ = false;  // this session's QT reply arrived
    bool streaming_ = false;
    bool closed_ = false;  // the live driver closed this session's link: ignore until the next QT
    std::string command_;  // "MD" or "ME" while streaming
    double last_t_ = -1e300;
    ScanReplayStats stats_;
};

}  // namespace kestrel::drivers::scip2
