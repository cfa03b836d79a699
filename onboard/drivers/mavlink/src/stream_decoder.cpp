#include "kestrel/drivers/mavlink/stream_decoder.h"

#include <algorithm>

#include "kestrel/drivers/mavlink/messages.h"

namespace kestrel::drivers::mavlink {

StreamDecoder::StreamDecoder(StreamDecoderConfig config) : config_(config) {}

void StreamDecoder::reset() {
    buffer_.clear();
}

std::vector<Frame> StreamDecoder::feed(std::span<const std::uint8_t> bytes) {
    std::vector<Frame> out;
    feed(bytes, out);
    return out;
}

void StreamDecoder::feed(std::span<const std::uint8_t> bytes, std::vector<Frame>& out) {
    // Appended in slices of at most one frame and parsed after each, so the buffer stays within
    // two frames during a call and within one between calls.
    while (!bytes.empty()) {
        const std::size_t n = std::min(kMaxFrameSize, bytes.size());
        buffer_.insert(buffer_.end(), bytes.begin(), bytes.begin() + static_cast<long>(n));
        bytes = bytes.subspan(n);

        std::size_t pos = 0;
        for (;;) {
            const auto it = std::find_if(
                buffer_.begin() + static_cast<long>(pos), buffer_.end(), [&](std::uint8_t b) {
                    return b == kMagicV2 || (config_.accept_v1 && b == kMagicV1);
                });
            const auto found = static_cast<std::size_t>(it - buffer_.begin());
            stats_.skipped_bytes += found - pos;
            pos = found;
            const std::size_t avail = buffer_.size() - pos;
            if (avail < 2) break;
            const std::uint8_t* p = buffer_.data() + pos;
            const bool v2 = p[0] == kMagicV2;
            const std::size_t header = v2 ? kHeaderV2 : kHeaderV1;
            if (avail < header) break;

            Frame f;
            f.version = v2 ? 2 : 1;
            const std::size_t len = p[1];
            std::size_t total = header + len + kChecksumSize;
            if (v2) {
                f.incompat_flags = p[2];
                if ((f.incompat_flags & ~kIncompatSigned) != 0) {
                    ++stats_.bad_flags;
                    ++stats_.skipped_bytes;
                    ++pos;
                    continue;
                }
                f.compat_flags = p[3];
                f.seq = p[4];
                f.sysid = p[5];
                f.compid = p[6];
                f.msgid = static_cast<std::uint32_t>(p[7]) |
                          (static_cast<std::uint32_t>(p[8]) << 8) |
                          (static_cast<std::uint32_t>(p[9]) << 16);
                if (f.incompat_flags & kIncompatSigned) total += kSignatureSize;
            } else {
                f.seq = p[2];
                f.sysid = p[3];
                f.compid = p[4];
                f.msgid = p[5];
            }
            if (avail < total) break;

            f.payload.assign(p + header, p + header + len);
            f.checksum = static_cast<std::uint16_t>(p[header + len] | (p[header + len + 1] << 8));
            const MessageInfo* info = messageInfo(f.msgid);
            if (info) {
                if (frameChecksum(f, info->crc_extra) != f.checksum) {
                    ++stats_.crc_failures;
                    ++stats_.skipped_bytes;
                    ++pos;
                    continue;
                }
            } else {
                f.checksum_verified = false;
                ++stats_.unchecked_frames;
            }
            if (v2 && (f.incompat_flags & kIncompatSigned)) {
                const std::uint8_t* s = p + header + len + kChecksumSize;
                Signature sig;
                sig.link_id = s[0];
                for (int i = 0; i < 6; ++i)
                    sig.timestamp |= static_cast<std::uint64_t>(s[1 + i]) << (8 * i);
                std::copy_n(s + 7, 6, sig.value.begin());
                f.signature = sig;
            }
            pos += total;
            if (!info && !config_.deliver_unknown) continue;
            ++stats_.frames;
            if (!v2) ++stats_.v1_frames;
            out.push_back(std::move(f));
        }
        buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<long>(pos));
    }
}

}  // namespace kestrel::drivers::mavlink
