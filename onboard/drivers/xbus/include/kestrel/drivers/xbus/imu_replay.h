// ImuReplay: an MTi's recorded bytes (kestrel-onboard --record-raw, the black box's `raw`
// stream) turned back into the ImuSamples XbusSerialDevice delivered from them, through the same
// codec: StreamDecoder, parseMtData2 and toImuSample, each sample stamped with its chunk's
// arrival time (as the driver stamps it) — so a replayed sample equals the live one.
//
// What it mirrors of the driver (ConfigSequencer), from the bytes alone: samples come only in
// measurement — from a GoToMeasurementAck read until a GoToConfig written (the next
// configuration, at every open) or a WakeUp read (the device restarted). MTData2 that does not
// parse or convert is counted, not delivered. Not mirrored: a decoder reset at a reopen (the
// decoder resynchronises on the next frame instead; the live driver dropped the same bytes).
// Time: `t` is the chunk's arrival stamp as recorded (any origin, s). Pure; not thread-safe.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "kestrel/drivers/xbus/stream_decoder.h"
#include "kestrel/sensors/samples.h"

namespace kestrel::drivers::xbus {

struct ImuReplayStats {
    std::uint64_t messages = 0;
    std::uint64_t samples = 0;
    std::uint64_t bad_mtdata2 = 0;   // MTData2 in measurement that gave no sample
    std::uint64_t outside = 0;       // MTData2 outside measurement (ignored, as live)
    std::uint64_t measurements = 0;  // GoToMeasurementAck read
};

class ImuReplay {
  public:
    // A chunk the driver wrote at t.
    void sent(std::span<const std::uint8_t> bytes, double t);
    // A chunk the driver read, arrived at t: its samples, in order, all stamped t.
    std::vector<sensors::ImuSample> received(std::span<const std::uint8_t> bytes, double t);

    const ImuReplayStats& stats() const { return stats_; }

  private:
    StreamDecoder rx_, tx_;
    bool measuring_ = false;
    ImuReplayStats stats_;
};

}  // namespace kestrel::drivers::xbus
