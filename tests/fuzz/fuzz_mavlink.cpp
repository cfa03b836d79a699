// MAVLink (onboard/drivers/mavlink): the flight controller's serial or UDP stream, which a loose
// connector, a wrong baud rate or another sender on the network turns into anything. The stream
// decoder must stay bounded and deliver only frames that re-encode to themselves; every known
// message must unpack any payload and pack it back to the same bytes (zero-extended or cut to its
// length); signature checks and key parsing must answer, never crash or throw.
#include <algorithm>
#include <vector>

#include "fuzz_target.h"
#include "kestrel/drivers/mavlink/messages.h"
#include "kestrel/drivers/mavlink/signing.h"
#include "kestrel/drivers/mavlink/stream_decoder.h"

namespace km = kestrel::drivers::mavlink;

namespace {

void checkPayload(std::span<const std::uint8_t> payload) {
    for (const km::MessageInfo& info : km::knownMessages()) {
        const auto m = km::unpackMessage(info.id, payload);
        fuzzCheck(m.has_value(), "a known message id was not unpacked");
        fuzzCheck(km::messageId(*m) == info.id, "unpacked into another message");
        std::vector<std::uint8_t> expected(info.max_length, 0);
        std::copy_n(payload.begin(), std::min(payload.size(), expected.size()), expected.begin());
        fuzzCheck(km::packMessage(*m) == expected, "message does not pack back to its payload");
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    // The first byte picks the chunk size and the decoder's options, the rest is the stream.
    const std::size_t chunk = 1 + data[0] % 64;
    const std::span<const std::uint8_t> stream(data + 1, size - 1);

    km::StreamDecoder decoder(
        {.accept_v1 = (data[0] & 0x80) == 0, .deliver_unknown = (data[0] & 0x40) == 0});
    std::vector<km::Frame> frames;
    for (std::size_t i = 0; i < stream.size(); i += chunk) {
        decoder.feed(stream.subspan(i, std::min(chunk, stream.size() - i)), frames);
        fuzzCheck(decoder.buffered() <= km::kMaxFrameSize, "MAVLink decoder buffer unbounded");
    }
    const auto& s = decoder.stats();
    fuzzCheck(s.frames == frames.size(), "MAVLink decoder: frame count");
    fuzzCheck(s.skipped_bytes + decoder.buffered() <= stream.size(), "MAVLink decoder: byte count");

    km::SigningKey key;
    key.secret.fill(0x5A);
    km::SignatureVerifier verifier(key);
    for (const km::Frame& f : frames) {
        // A delivered frame re-serialises to bytes that decode to the same frame.
        const auto round = km::StreamDecoder().feed(km::serialize(f));
        fuzzCheck(round.size() == 1 && round[0] == f, "MAVLink frame does not round-trip");
        if (f.checksum_verified) {
            const km::MessageInfo* info = km::messageInfo(f.msgid);
            fuzzCheck(info != nullptr, "checked frame of an unknown id");
            fuzzCheck(km::frameChecksum(f, info->crc_extra) == f.checksum, "bad checksum passed");
        }
        const auto check = verifier.check(f);
        fuzzCheck(check.ok() == check.reason.empty(), "signature verdict without its reason");
        fuzzCheck(f.signature.has_value() == ((f.incompat_flags & km::kIncompatSigned) != 0),
                  "signature and flag disagree");
        checkPayload(f.payload);
    }
    checkPayload(stream.first(std::min<std::size_t>(stream.size(), km::kMaxPayload)));
    const auto k = km::parseSigningKey(stream);
    fuzzCheck(k.ok() == k.error().empty(), "key parse: neither or both key and error");
    return 0;
}
