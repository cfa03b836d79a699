// MAVLink 2 signing: a signed frame verifies with its key, a changed byte or a wrong key is
// refused, a replayed or older timestamp is refused, and key files are read or refused precisely.
#include <gtest/gtest.h>

#include <openssl/sha.h>

#include "kestrel/drivers/mavlink/messages.h"
#include "kestrel/drivers/mavlink/signing.h"
#include "kestrel/drivers/mavlink/stream_decoder.h"

namespace km = kestrel::drivers::mavlink;

namespace {

km::SigningKey testKey(std::uint8_t seed) {
    km::SigningKey k;
    for (std::size_t i = 0; i < k.secret.size(); ++i)
        k.secret[i] = static_cast<std::uint8_t>(seed + i * 7);
    return k;
}

std::vector<std::uint8_t> signedHeartbeat(const km::SigningKey& key, std::uint64_t timestamp,
                                          std::uint8_t link = 3) {
    const km::SignParams sign{&key, link, timestamp};
    return km::encodeV2({.seq = 5, .sysid = 1, .compid = 191}, km::Heartbeat::kId,
                        km::pack(km::Heartbeat{.type = 18, .autopilot = 8}),
                        km::Heartbeat::kCrcExtra, &sign);
}

km::Frame decodeOne(const std::vector<std::uint8_t>& bytes) {
    const auto frames = km::StreamDecoder().feed(bytes);
    EXPECT_EQ(frames.size(), 1u);
    return frames.empty() ? km::Frame{} : frames[0];
}

}  // namespace

TEST(MavlinkSigning, SignedFrameCarriesFlagLinkTimestampAndVerifies) {
    const auto key = testKey(1);
    const auto bytes = signedHeartbeat(key, 0x0000123456789ABCull);
    const km::Frame f = decodeOne(bytes);
    EXPECT_EQ(f.incompat_flags & km::kIncompatSigned, km::kIncompatSigned);
    ASSERT_TRUE(f.signature.has_value());
    EXPECT_EQ(f.signature->link_id, 3);
    EXPECT_EQ(f.signature->timestamp, 0x0000123456789ABCull);
    EXPECT_EQ(bytes.size(), 12u + f.payload.size() + 13u);
    // The timestamp is 6 bytes little-endian right after the link id.
    const std::size_t t = bytes.size() - 12;
    EXPECT_EQ(bytes[t], 0xBC);
    EXPECT_EQ(bytes[t + 5], 0x12);
    km::SignatureVerifier v(key);
    const auto check = v.check(f);
    EXPECT_TRUE(check.ok()) << check.reason;
}

TEST(MavlinkSigning, SignatureIsTheFirstSixBytesOfSha256OverKeyHeaderPayloadCrcLinkTimestamp) {
    const auto key = testKey(9);
    const km::Frame f = decodeOne(signedHeartbeat(key, 1000));
    std::vector<std::uint8_t> msg(key.secret.begin(), key.secret.end());
    const auto wire = km::serialize(f);
    // Header (10 bytes from the magic), payload and checksum are the frame's first bytes; then
    // link id and timestamp: the signature's first 7 bytes.
    msg.insert(msg.end(), wire.begin(), wire.end() - 13 + 7);
    std::uint8_t digest[SHA256_DIGEST_LENGTH];
    SHA256(msg.data(), msg.size(), digest);
    EXPECT_TRUE(std::equal(f.signature->value.begin(), f.signature->value.end(), digest));
}

TEST(MavlinkSigning, TamperedByteOrWrongKeyIsRejected) {
    const auto key = testKey(1);
    auto bytes = signedHeartbeat(key, 5000);
    // Change a payload byte and fix the checksum so the frame passes framing: only the signature
    // can tell.
    km::Frame f = decodeOne(bytes);
    f.payload[0] ^= 0x01;
    f.checksum = km::frameChecksum(f, km::Heartbeat::kCrcExtra);
    const km::Frame tampered = decodeOne(km::serialize(f));
    km::SignatureVerifier v(key);
    const auto c = v.check(tampered);
    EXPECT_EQ(c.verdict, km::SignatureVerdict::BadSignature);
    EXPECT_EQ(c.reason,
              "signature does not match the key (system 1 component 191 link 3, message 0)");
    km::SignatureVerifier other(testKey(2));
    EXPECT_EQ(other.check(decodeOne(bytes)).verdict, km::SignatureVerdict::BadSignature);
    // A changed timestamp is covered too.
    km::Frame later = decodeOne(bytes);
    later.signature->timestamp += 1;
    EXPECT_EQ(v.check(later).verdict, km::SignatureVerdict::BadSignature);
}

TEST(MavlinkSigning, ReplayedOrOlderTimestampIsRejectedPerStream) {
    const auto key = testKey(1);
    km::SignatureVerifier v(key);
    EXPECT_TRUE(v.check(decodeOne(signedHeartbeat(key, 2000))).ok());
    const auto again = v.check(decodeOne(signedHeartbeat(key, 2000)));
    EXPECT_EQ(again.verdict, km::SignatureVerdict::Replayed);
    EXPECT_EQ(again.reason,
              "timestamp 2000 not after 2000 already accepted from system 1 component 191 link 3 "
              "(replayed or reordered)");
    EXPECT_EQ(v.check(decodeOne(signedHeartbeat(key, 1999))).verdict,
              km::SignatureVerdict::Replayed);
    EXPECT_TRUE(v.check(decodeOne(signedHeartbeat(key, 2001))).ok());
    // Another link is another stream with its own last timestamp.
    EXPECT_TRUE(v.check(decodeOne(signedHeartbeat(key, 100, 4))).ok());
    EXPECT_EQ(v.streams(), 2u);
}

TEST(MavlinkSigning, UnsignedFrameIsReportedAsSuch) {
    const auto bytes =
        km::encodeV2({}, km::Heartbeat::kId, km::pack(km::Heartbeat{}), km::Heartbeat::kCrcExtra);
    km::SignatureVerifier v(testKey(1));
    const auto c = v.check(decodeOne(bytes));
    EXPECT_EQ(c.verdict, km::SignatureVerdict::Unsigned);
    EXPECT_EQ(c.reason, "frame is not signed");
}

TEST(MavlinkSigning, TimestampFromUnixTime) {
    // 2015-01-01 00:00:00 UTC is 1420070400 s after the UNIX epoch; one second later is 100000
    // units of 10 us.
    EXPECT_EQ(km::signingTimestampFromUnixMicros(1420070400ull * 1000000), 0u);
    EXPECT_EQ(km::signingTimestampFromUnixMicros(1420070401ull * 1000000), 100000u);
    EXPECT_EQ(km::signingTimestampFromUnixMicros(5), 0u);
}

TEST(MavlinkSigning, KeyFilesRawOrHexAreReadOthersRefused) {
    std::vector<std::uint8_t> raw(32);
    for (std::size_t i = 0; i < raw.size(); ++i)
        raw[i] = static_cast<std::uint8_t>(i);
    const auto r = km::parseSigningKey(raw);
    ASSERT_TRUE(r.ok()) << r.error();
    EXPECT_EQ(r->secret[31], 31);

    std::string hex;
    for (std::size_t i = 0; i < 32; ++i)
        hex += "0123456789abcdef"[i % 16], hex += 'F';
    hex += "\n";
    const auto h = km::parseSigningKey(std::vector<std::uint8_t>(hex.begin(), hex.end()));
    ASSERT_TRUE(h.ok()) << h.error();
    EXPECT_EQ(h->secret[0], 0x0F);
    EXPECT_EQ(h->secret[1], 0x1F);

    const auto short_key = km::parseSigningKey(std::vector<std::uint8_t>(31, 1));
    ASSERT_FALSE(short_key.ok());
    EXPECT_EQ(short_key.error(),
              "signing key: expected 32 raw bytes or 64 hexadecimal digits, found 31 bytes");
    std::string bad = std::string(63, 'a') + "g";
    const auto b = km::parseSigningKey(std::vector<std::uint8_t>(bad.begin(), bad.end()));
    ASSERT_FALSE(b.ok());
    EXPECT_EQ(b.error(), "signing key: not a hexadecimal digit at offset 63");
}
