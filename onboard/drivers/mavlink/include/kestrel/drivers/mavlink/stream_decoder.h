// MAVLink stream decoder: turns a byte stream (serial, or UDP datagrams fed one after another),
// in chunks of any size, into frames.
//
// - Resynchronises on the magic bytes 0xFD (MAVLink 2) and 0xFE (MAVLink 1): bytes before one
//   are skipped and counted.
// - A frame of a known message id (messages.h) whose checksum fails is counted and dropped; the
//   search resumes one byte after its magic, so a real frame hidden inside a corrupt one is
//   still found.
// - A frame of an unknown message id is delivered raw with checksum_verified = false and counted
//   apart: its CRC_EXTRA is unknown, so its checksum cannot be checked — its bytes may be garbage
//   that happened to start with a magic byte.
// - A v2 frame with an incompat flag other than 0x01 (signed) cannot be parsed (the flag may
//   change the layout): counted, and treated as a false magic.
// - Signatures are not checked here (signing.h: SignatureVerifier); a signed frame is delivered
//   with its Signature.
// - Never throws (beyond std::bad_alloc); the buffer never holds more than kMaxFrameSize bytes
//   between calls.
// Not thread-safe: one decoder per stream, fed from one thread.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "kestrel/drivers/mavlink/frame.h"

namespace kestrel::drivers::mavlink {

struct StreamDecoderConfig {
    bool accept_v1 = true;        // false: 0xFE is not a magic (a MAVLink-2-only link)
    bool deliver_unknown = true;  // false: unknown ids are counted and skipped, not delivered
};

struct StreamDecoderStats {
    std::uint64_t frames = 0;            // frames delivered (checked or not)
    std::uint64_t v1_frames = 0;         // of which MAVLink 1
    std::uint64_t crc_failures = 0;      // known ids whose checksum did not match
    std::uint64_t unchecked_frames = 0;  // unknown ids: checksum not checkable
    std::uint64_t bad_flags = 0;         // v2 headers with unsupported incompat flags
    std::uint64_t skipped_bytes = 0;     // bytes discarded while looking for a magic
};

class StreamDecoder {
  public:
    explicit StreamDecoder(StreamDecoderConfig config = {});

    // Consumes `bytes` and appends every frame they complete to `out`, in stream order.
    void feed(std::span<const std::uint8_t> bytes, std::vector<Frame>& out);
    std::vector<Frame> feed(std::span<const std::uint8_t> bytes);

    // Forgets a partial frame (after a reopen); statistics stay.
    void reset();

    const StreamDecoderStats& stats() const { return stats_; }
    std::size_t buffered() const { return buffer_.size(); }

  private:
    StreamDecoderConfig config_;
    StreamDecoderStats stats_;
    std::vector<std::uint8_t> buffer_;
};

}  // namespace kestrel::drivers::mavlink
