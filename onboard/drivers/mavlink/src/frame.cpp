#include "kestrel/drivers/mavlink/frame.h"

#include "kestrel/drivers/mavlink/crc.h"
#include "kestrel/drivers/mavlink/signing.h"

namespace kestrel::drivers::mavlink {

namespace {

void appendLittleEndian(std::vector<std::uint8_t>& out, std::uint64_t v, int bytes) {
    for (int i = 0; i < bytes; ++i)
        out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

}  // namespace

std::array<std::uint8_t, kHeaderV2> headerBytesV2(const Frame& f) {
    return {kMagicV2,
            static_cast<std::uint8_t>(f.payload.size()),
            f.incompat_flags,
            f.compat_flags,
            f.seq,
            f.sysid,
            f.compid,
            static_cast<std::uint8_t>(f.msgid),
            static_cast<std::uint8_t>(f.msgid >> 8),
            static_cast<std::uint8_t>(f.msgid >> 16)};
}

std::uint16_t frameChecksum(const Frame& f, std::uint8_t crc_extra) {
    std::uint16_t crc = kCrcInit;
    if (f.version == 1) {
        const std::uint8_t h[5] = {static_cast<std::uint8_t>(f.payload.size()), f.seq, f.sysid,
                                   f.compid, static_cast<std::uint8_t>(f.msgid)};
        crc = crcAccumulate(h, crc);
    } else {
        const auto h = headerBytesV2(f);
        crc = crcAccumulate(std::span(h).subspan(1), crc);  // the magic is not checksummed
    }
    crc = crcAccumulate(f.payload, crc);
    return crcAccumulate(crc_extra, crc);
}

std::vector<std::uint8_t> serialize(const Frame& f) {
    std::vector<std::uint8_t> out;
    if (f.version == 1) {
        out = {kMagicV1, static_cast<std::uint8_t>(f.payload.size()), f.seq, f.sysid,
               f.compid, static_cast<std::uint8_t>(f.msgid)};
    } else {
        const auto h = headerBytesV2(f);
        out.assign(h.begin(), h.end());
    }
    out.insert(out.end(), f.payload.begin(), f.payload.end());
    appendLittleEndian(out, f.checksum, 2);
    if (f.version == 2 && f.signature) {
        out.push_back(f.signature->link_id);
        appendLittleEndian(out, f.signature->timestamp, 6);
        out.insert(out.end(), f.signature->value.begin(), f.signature->value.end());
    }
    return out;
}

std::vector<std::uint8_t> encodeV2(const FrameHeader& header, std::uint32_t msgid,
                                   std::span<const std::uint8_t> payload, std::uint8_t crc_extra,
                                   const SignParams* sign) {
    Frame f;
    f.version = 2;
    f.compat_flags = header.compat_flags;
    f.seq = header.seq;
    f.sysid = header.sysid;
    f.compid = header.compid;
    f.msgid = msgid & 0xFFFFFF;
    // Trailing zeros are not sent; the receiver zero-extends. The first byte always stays.
    std::size_t len = payload.size();
    while (len > 1 && payload[len - 1] == 0)
        --len;
    f.payload.assign(payload.begin(), payload.begin() + static_cast<long>(len));
    if (sign && sign->key) f.incompat_flags |= kIncompatSigned;  // before the checksum: covered
    f.checksum = frameChecksum(f, crc_extra);
    if (sign && sign->key) {
        Signature s;
        s.link_id = sign->link_id;
        s.timestamp = sign->timestamp & 0xFFFFFFFFFFFFull;
        f.signature = s;
        f.signature->value = computeSignature(*sign->key, f);
    }
    return serialize(f);
}

std::vector<std::uint8_t> encodeV1(const FrameHeader& header, std::uint8_t msgid,
                                   std::span<const std::uint8_t> payload, std::uint8_t crc_extra) {
    Frame f;
    f.version = 1;
    f.seq = header.seq;
    f.sysid = header.sysid;
    f.compid = header.compid;
    f.msgid = msgid;
    f.payload.assign(payload.begin(), payload.end());
    f.checksum = frameChecksum(f, crc_extra);
    return serialize(f);
}

}  // namespace kestrel::drivers::mavlink
