#include "kestrel/drivers/mavlink/signing.h"

#include <openssl/sha.h>

#include <algorithm>
#include <cctype>
#include <string>
#include <vector>

namespace kestrel::drivers::mavlink {

namespace {

int hexValue(std::uint8_t c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

std::string streamName(const Frame& f) {
    return "system " + std::to_string(f.sysid) + " component " + std::to_string(f.compid) +
           " link " + std::to_string(f.signature->link_id);
}

// Seconds from 1970-01-01 to 2015-01-01 00:00:00 UTC (45 years, 11 of them leap years).
constexpr std::uint64_t kUnix2015Seconds = 1420070400;

}  // namespace

Result<SigningKey> parseSigningKey(std::span<const std::uint8_t> bytes) {
    SigningKey key;
    if (bytes.size() == key.secret.size()) {
        std::copy(bytes.begin(), bytes.end(), key.secret.begin());
        return Result<SigningKey>::success(key);
    }
    std::size_t b = 0, e = bytes.size();
    while (b < e && std::isspace(bytes[b]))
        ++b;
    while (e > b && std::isspace(bytes[e - 1]))
        --e;
    if (e - b != 2 * key.secret.size()) {
        return Result<SigningKey>::failure(
            "signing key: expected 32 raw bytes or 64 hexadecimal digits, found " +
            std::to_string(bytes.size()) + " bytes");
    }
    for (std::size_t i = 0; i < key.secret.size(); ++i) {
        const int hi = hexValue(bytes[b + 2 * i]);
        const int lo = hexValue(bytes[b + 2 * i + 1]);
        if (hi < 0 || lo < 0) {
            return Result<SigningKey>::failure("signing key: not a hexadecimal digit at offset " +
                                               std::to_string(b + 2 * i + (hi < 0 ? 0 : 1)));
        }
        key.secret[i] = static_cast<std::uint8_t>(hi * 16 + lo);
    }
    return Result<SigningKey>::success(key);
}

std::array<std::uint8_t, 6> computeSignature(const SigningKey& key, const Frame& f) {
    std::vector<std::uint8_t> msg(key.secret.begin(), key.secret.end());
    const auto header = headerBytesV2(f);
    msg.insert(msg.end(), header.begin(), header.end());
    msg.insert(msg.end(), f.payload.begin(), f.payload.end());
    msg.push_back(static_cast<std::uint8_t>(f.checksum));
    msg.push_back(static_cast<std::uint8_t>(f.checksum >> 8));
    const Signature s = f.signature.value_or(Signature{});
    msg.push_back(s.link_id);
    for (int i = 0; i < 6; ++i)
        msg.push_back(static_cast<std::uint8_t>(s.timestamp >> (8 * i)));
    std::array<std::uint8_t, SHA256_DIGEST_LENGTH> digest{};
    SHA256(msg.data(), msg.size(), digest.data());
    std::array<std::uint8_t, 6> out{};
    std::copy_n(digest.begin(), out.size(), out.begin());
    return out;
}

std::uint64_t signingTimestampFromUnixMicros(std::uint64_t unix_us) {
    const std::uint64_t epoch_us = kUnix2015Seconds * 1000000;
    return unix_us < epoch_us ? 0 : (unix_us - epoch_us) / 10;
}

SignatureCheck SignatureVerifier::check(const Frame& f) {
    if (f.version != 2 || !f.signature) return {SignatureVerdict::Unsigned, "frame is not signed"};
    if (computeSignature(key_, f) != f.signature->value)
        return {SignatureVerdict::BadSignature, "signature does not match the key (" +
                                                    streamName(f) + ", message " +
                                                    std::to_string(f.msgid) + ")"};
    const auto stream = std::make_tuple(f.sysid, f.compid, f.signature->link_id);
    const auto it = last_.find(stream);
    if (it != last_.end() && f.signature->timestamp <= it->second) {
        return {SignatureVerdict::Replayed, "timestamp " + std::to_string(f.signature->timestamp) +
                                                " not after " + std::to_string(it->second) +
                                                " already accepted from " + streamName(f) +
                                                " (replayed or reordered)"};
    }
    if (it == last_.end() && last_.size() >= kMaxStreams)
        return {SignatureVerdict::TooManyStreams, "more than " + std::to_string(kMaxStreams) +
                                                      " signed streams; " + streamName(f) +
                                                      " refused"};
    last_[stream] = f.signature->timestamp;
    return {SignatureVerdict::Accepted, {}};
}

}  // namespace kestrel::drivers::mavlink
