// MAVLink 2 message signing (https://mavlink.io/en/guide/message_signing.html).
//
// A signed frame has incompat flag 0x01 and 13 bytes after its checksum: link id (1 byte),
// timestamp (6 bytes little-endian, units of 10 us since 2015-01-01 00:00:00 UTC) and the
// signature: the first 6 bytes of SHA-256(secret key (32 bytes) ‖ header (10 bytes, magic
// included) ‖ payload (as sent) ‖ checksum (2 bytes) ‖ link id ‖ timestamp (6 bytes)).
// A receiver accepts a frame whose signature matches and whose timestamp is greater than the
// last one accepted from the same stream (system id, component id, link id): an equal or older
// timestamp is a replay.
// Pure: the caller provides timestamps (no clock read here). Not thread-safe.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <tuple>

#include "kestrel/drivers/mavlink/frame.h"
#include "kestrel/drivers/mavlink/result.h"

namespace kestrel::drivers::mavlink {

struct SigningKey {
    std::array<std::uint8_t, 32> secret{};
};

// A key file's contents: 32 raw bytes, or 64 hexadecimal digits (surrounding whitespace
// allowed). Anything else is refused with what was found.
Result<SigningKey> parseSigningKey(std::span<const std::uint8_t> file_bytes);

// The 6 signature bytes of `frame` (its header, payload, checksum, and the signature's link id
// and timestamp; the signature's value is not read).
std::array<std::uint8_t, 6> computeSignature(const SigningKey& key, const Frame& frame);

// Timestamp in signing units (10 us since 2015-01-01) from UNIX microseconds; 0 before 2015.
std::uint64_t signingTimestampFromUnixMicros(std::uint64_t unix_us);

enum class SignatureVerdict {
    Accepted,
    Unsigned,        // no signature on the frame
    BadSignature,    // the 6 bytes do not match the key
    Replayed,        // timestamp not after the last accepted of its stream
    TooManyStreams,  // more than kMaxStreams (sysid, compid, link) seen: memory stays bounded
};

struct SignatureCheck {
    SignatureVerdict verdict = SignatureVerdict::Unsigned;
    std::string reason;  // empty when accepted
    bool ok() const { return verdict == SignatureVerdict::Accepted; }
};

class SignatureVerifier {
  public:
    static constexpr std::size_t kMaxStreams = 256;
    explicit SignatureVerifier(SigningKey key) : key_(key) {}
    // Checks one received frame; an accepted frame moves its stream's last timestamp.
    SignatureCheck check(const Frame& frame);
    std::size_t streams() const { return last_.size(); }

  private:
    SigningKey key_;
    std::map<std::tuple<std::uint8_t, std::uint8_t, std::uint8_t>, std::uint64_t> last_;
};

}  // namespace kestrel::drivers::mavlink
