// MAVLink frames (MAVLink serialisation, https://mavlink.io/en/guide/serialization.html).
//
// MAVLink 2 (magic 0xFD), 12 bytes of framing plus the payload and an optional 13-byte signature:
//   0 magic 0xFD | 1 payload length | 2 incompat flags | 3 compat flags | 4 sequence |
//   5 system id | 6 component id | 7..9 message id, 24 bits little-endian | payload |
//   checksum, 2 bytes little-endian | signature (when incompat flag 0x01): link id, 6-byte
//   timestamp little-endian, 6-byte signature.
// MAVLink 1 (magic 0xFE), 8 bytes of framing:
//   0 magic 0xFE | 1 length | 2 sequence | 3 system id | 4 component id | 5 message id | payload |
//   checksum.
// The checksum (crc.h) covers bytes 1 .. end of payload, then the message's CRC_EXTRA.
// Multi-byte payload fields are little-endian (message_codec.h).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace kestrel::drivers::mavlink {

inline constexpr std::uint8_t kMagicV2 = 0xFD;
inline constexpr std::uint8_t kMagicV1 = 0xFE;
inline constexpr std::uint8_t kIncompatSigned = 0x01;  // the only incompat flag defined
inline constexpr std::size_t kHeaderV2 = 10;           // magic .. message id
inline constexpr std::size_t kHeaderV1 = 6;
inline constexpr std::size_t kChecksumSize = 2;
inline constexpr std::size_t kSignatureSize = 13;
inline constexpr std::size_t kMaxPayload = 255;
inline constexpr std::size_t kMaxFrameSize =
    kHeaderV2 + kMaxPayload + kChecksumSize + kSignatureSize;

// The 13 bytes after a signed frame's checksum.
struct Signature {
    std::uint8_t link_id = 0;
    std::uint64_t timestamp = 0;          // 48 bits: units of 10 us since 2015-01-01 00:00:00 UTC
    std::array<std::uint8_t, 6> value{};  // first 6 bytes of the SHA-256 (signing.h)
    bool operator==(const Signature&) const = default;
};

struct Frame {
    int version = 2;                  // 1 or 2
    std::uint8_t incompat_flags = 0;  // v2 only
    std::uint8_t compat_flags = 0;    // v2 only
    std::uint8_t seq = 0;
    std::uint8_t sysid = 0;
    std::uint8_t compid = 0;
    std::uint32_t msgid = 0;            // 24 bits (v2), 8 bits (v1)
    std::vector<std::uint8_t> payload;  // as on the wire: a v2 payload may be truncated
    std::uint16_t checksum = 0;         // as on the wire
    // False when the message id is unknown to this codec: without its CRC_EXTRA the checksum
    // cannot be checked, so the frame's bytes are unverified.
    bool checksum_verified = true;
    std::optional<Signature> signature;  // present iff incompat_flags has kIncompatSigned
    bool operator==(const Frame&) const = default;
};

// Source and sequence of a frame to encode.
struct FrameHeader {
    std::uint8_t seq = 0;
    std::uint8_t sysid = 0;
    std::uint8_t compid = 0;
    std::uint8_t compat_flags = 0;
};

struct SigningKey;  // signing.h

// What signing a frame needs: the key, the link, and the caller's timestamp (no clock here).
struct SignParams {
    const SigningKey* key = nullptr;
    std::uint8_t link_id = 0;
    std::uint64_t timestamp = 0;  // 10 us units since 2015-01-01; only the low 48 bits are sent
};

// A MAVLink 2 frame: the payload's trailing zero bytes dropped (at least one byte is kept, as
// the serialisation rules say), checksum with `crc_extra`, signed when `sign` is given.
// Precondition: payload.size() <= 255, msgid < 2^24.
std::vector<std::uint8_t> encodeV2(const FrameHeader& header, std::uint32_t msgid,
                                   std::span<const std::uint8_t> payload, std::uint8_t crc_extra,
                                   const SignParams* sign = nullptr);
// A MAVLink 1 frame (Kestrel sends MAVLink 2; this is for tests and tools). The payload is sent
// as given, not truncated. Precondition: payload.size() <= 255, msgid < 256.
std::vector<std::uint8_t> encodeV1(const FrameHeader& header, std::uint8_t msgid,
                                   std::span<const std::uint8_t> payload, std::uint8_t crc_extra);

// The frame's bytes exactly as they were on the wire (its own checksum and signature).
std::vector<std::uint8_t> serialize(const Frame& frame);

// The checksum a frame should carry, given its message's CRC_EXTRA.
std::uint16_t frameChecksum(const Frame& frame, std::uint8_t crc_extra);

// The 10 header bytes of a v2 frame (magic .. message id), as signed.
std::array<std::uint8_t, kHeaderV2> headerBytesV2(const Frame& frame);

}  // namespace kestrel::drivers::mavlink
