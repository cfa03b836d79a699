// Handshake: the pure state machine that brings a SCIP 2.0 sensor from whatever state a previous
// session left it in to a continuous MD (or ME) stream, and collects what it says about itself.
//
// Steps, in order, one command each, each waiting at most `reply_timeout` seconds for its reply
// (no retry: a silent sensor fails the handshake, and the device reconnects):
//   QT       stops a stream a previous session left running. Every reply before the QT reply
//            (scans of the old stream, a partial reply) is discarded and counted (flushed()).
//   SCIP2.0  status 00 (switched from SCIP 1.1) or 0E (already in SCIP 2.0): both fine.
//   VV       → VersionInfo (vendor, product, firmware, protocol, serial). Required.
//   PP       → ScanGeometry. Required. start/end steps default to AMIN..AMAX; a configured step
//            outside AMIN..AMAX fails here with a precise text, before any scan is asked for.
//   II       → SensorState. Its failure (a status, a reply that does not parse, a timeout) is
//            only a warning: older firmware answers II differently, and nothing depends on it.
//   BM       laser on: 00, or 02 (already on).
//   MD/ME    start, end, cluster, interval 0, scans 00 (continuous). The 00 acknowledgement
//            ends the handshake (configured); any other status fails it with the sensor's
//            meaning (statusText), e.g. ME refused by a model without intensities.
// A reply for another command than the one waited for is ignored (ignored()); a failure is
// final until start() again.
//
// Timing fact the caller needs (dataLatency()): the scan stamp is the sensor timer at step 0,
// and the sensor sends the reply after its last requested step, so the smallest (arrival −
// stamp) includes end_step steps of the motor turn (60/SCAN s per ARES steps) plus transfer.
//
// No I/O, no clock, no threads: inputs are decoded replies and the caller's time (seconds, any
// monotonic origin); outputs are the bytes to write. The caller calls onTime() regularly (or at
// nextDeadline()) so that the reply timeout fires. Not thread-safe.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "kestrel/drivers/scip2/commands.h"
#include "kestrel/drivers/scip2/info.h"
#include "kestrel/drivers/scip2/stream_decoder.h"

namespace kestrel::drivers::scip2 {

struct HandshakeConfig {
    bool intensities = false;                 // ME (range + intensity) instead of MD
    int cluster = 1;                          // 0..99
    std::optional<int> start_step, end_step;  // default AMIN..AMAX (from PP)
    double reply_timeout = 1.0;               // s per step
};

enum class HandshakeStep : std::uint8_t {
    Idle,  // start() not called yet
    Quit,
    Scip20,
    Version,
    Parameters,
    State,
    LaserOn,
    StartScan,
    Streaming,  // the MD/ME stream is acknowledged
    Failed,     // failure() says why
};
const char* stepName(HandshakeStep step);

// What one call produced.
struct HandshakeOutput {
    std::string write;                  // bytes for the sensor (one command line, or none)
    std::vector<std::string> warnings;  // e.g. II failed
    bool configured = false;            // this call received the MD/ME acknowledgement
    bool failed = false;                // this call ended the handshake in failure
};

// Seconds from the scan's stamp (step 0) to the moment its last requested step is measured:
// end_step steps of the motor turn, end_step · (60/SCAN) / ARES. UTM-30LX, end 1080:
// 1080 · 0.025 / 1440 = 18.75 ms. The constant part of (arrival − stamp) that the clock aligner
// cannot observe (time_filter.h), apart from the transfer time.
double dataLatency(const ScanGeometry& geometry, int end_step);

class Handshake {
  public:
    explicit Handshake(HandshakeConfig config = {});

    // (Re)starts at QT at time `now`; returns its command.
    HandshakeOutput start(double now);
    // A decoded reply (any command); in Streaming it does nothing (the caller handles scans).
    HandshakeOutput onResponse(const Response& response, double now);
    // Fires the current step's timeout when due.
    HandshakeOutput onTime(double now);

    HandshakeStep step() const { return step_; }
    bool streaming() const { return step_ == HandshakeStep::Streaming; }
    const std::optional<std::string>& failure() const { return failure_; }
    std::optional<double> nextDeadline() const;

    // Valid once past Version / Parameters / State (State only when II succeeded).
    const VersionInfo& version() const { return version_; }
    const ScanGeometry& geometry() const { return geometry_; }
    const std::optional<SensorState>& state() const { return state_; }
    // The MD/ME request as sent (valid from StartScan on).
    const ScanRequest& request() const { return request_; }
    ScanEncoding encoding() const {
        return config_.intensities ? ScanEncoding::RangeIntensity : ScanEncoding::Range3;
    }
    const char* scanCommand() const { return config_.intensities ? "ME" : "MD"; }

    std::uint64_t flushed() const { return flushed_; }  // replies discarded before QT's reply
    std::uint64_t ignored() const { return ignored_; }  // replies for another command

  private:
    void enter(HandshakeStep step, double now, HandshakeOutput& out);
    void fail(std::string why, HandshakeOutput& out);
    const char* expectedCommand() const;

    HandshakeConfig config_;
    HandshakeStep step_ = HandshakeStep::Idle;
    double deadline_ = 0;
    VersionInfo version_;
    ScanGeometry geometry_;
    std::optional<SensorState> state_;
    ScanRequest request_;
    std::optional<std::string> failure_;
    std::uint64_t flushed_ = 0;
    std::uint64_t ignored_ = 0;
};

}  // namespace kestrel::drivers::scip2
