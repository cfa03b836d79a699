// The stream decoder on what a serial line delivers: frames split anywhere, several per chunk,
// garbage between them, a damaged checksum, unknown message ids, and a bounded buffer.
#include <gtest/gtest.h>

#include "kestrel/drivers/mavlink/messages.h"
#include "kestrel/drivers/mavlink/stream_decoder.h"

namespace km = kestrel::drivers::mavlink;

namespace {

template <class M>
std::vector<std::uint8_t> frameOf(const M& m, std::uint8_t seq) {
    return km::encodeV2({.seq = seq, .sysid = 1, .compid = 1}, M::kId, km::pack(m), M::kCrcExtra);
}

void append(std::vector<std::uint8_t>& out, const std::vector<std::uint8_t>& more) {
    out.insert(out.end(), more.begin(), more.end());
}

std::vector<std::uint8_t> threeFrames() {
    std::vector<std::uint8_t> s;
    append(s, frameOf(km::Heartbeat{.type = 2, .autopilot = 12}, 0));
    km::Attitude a;
    a.roll = 0.1f;
    a.time_boot_ms = 5000;
    append(s, frameOf(a, 1));
    km::StatusText t;
    t.severity = 6;
    t.setText("Ready to fly");
    append(s, frameOf(t, 2));
    return s;
}

}  // namespace

TEST(MavlinkStreamDecoder, FramesSplitAtEveryByteAreAllFound) {
    const auto stream = threeFrames();
    for (std::size_t chunk = 1; chunk <= stream.size(); ++chunk) {
        km::StreamDecoder d;
        std::vector<km::Frame> frames;
        for (std::size_t i = 0; i < stream.size(); i += chunk)
            d.feed(std::span(stream).subspan(i, std::min(chunk, stream.size() - i)), frames);
        ASSERT_EQ(frames.size(), 3u) << "chunk " << chunk;
        EXPECT_EQ(frames[0].msgid, 0u);
        EXPECT_EQ(frames[1].msgid, 30u);
        EXPECT_EQ(frames[2].msgid, 253u);
        EXPECT_EQ(frames[2].seq, 2);
        EXPECT_EQ(d.stats().skipped_bytes, 0u);
        EXPECT_EQ(d.buffered(), 0u);
    }
}

TEST(MavlinkStreamDecoder, GarbageIsSkippedAndCounted) {
    std::vector<std::uint8_t> s{0x00, 0x11, 0x22};
    append(s, threeFrames());
    s.insert(s.begin() + 3 + 5, 0x99);  // inside the first frame: it is lost, the rest found
    s.push_back(0x33);
    km::StreamDecoder d;
    const auto frames = d.feed(s);
    ASSERT_EQ(frames.size(), 2u);
    EXPECT_EQ(frames[0].msgid, 30u);
    EXPECT_EQ(frames[1].msgid, 253u);
    EXPECT_EQ(d.stats().crc_failures, 1u);
    EXPECT_GT(d.stats().skipped_bytes, 3u);
    EXPECT_EQ(km::unpack<km::StatusText>(frames[1].payload).textString(), "Ready to fly");
}

TEST(MavlinkStreamDecoder, BadChecksumIsCountedAndTheNextFrameStillFound) {
    auto bad = frameOf(km::Heartbeat{.type = 2}, 0);
    bad[bad.size() - 1] ^= 0x01;
    std::vector<std::uint8_t> s = bad;
    append(s, frameOf(km::Heartbeat{.type = 13}, 1));
    km::StreamDecoder d;
    const auto frames = d.feed(s);
    ASSERT_EQ(frames.size(), 1u);
    EXPECT_EQ(km::unpack<km::Heartbeat>(frames[0].payload).type, 13);
    EXPECT_EQ(d.stats().crc_failures, 1u);
    EXPECT_EQ(d.stats().skipped_bytes, bad.size());
}

TEST(MavlinkStreamDecoder, AFrameHiddenBehindAFalseMagicIsFound) {
    // 0xFD followed by a length that swallows the real frame: the checksum fails, and the search
    // restarts one byte after the false magic.
    std::vector<std::uint8_t> s{0xFD, 0x20, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00};
    append(s, frameOf(km::Heartbeat{.type = 2}, 9));
    s.resize(s.size() + 40, 0x00);  // enough bytes to complete the false frame
    km::StreamDecoder d;
    const auto frames = d.feed(s);
    ASSERT_EQ(frames.size(), 1u);
    EXPECT_EQ(frames[0].seq, 9);
    EXPECT_EQ(d.stats().crc_failures, 1u);
}

TEST(MavlinkStreamDecoder, UnknownMessageIdIsDeliveredUncheckedAndCountedApart) {
    const std::vector<std::uint8_t> payload{1, 2, 3};
    auto s = km::encodeV2({.seq = 3, .sysid = 1, .compid = 1}, 24 /* GPS_RAW_INT */, payload, 24);
    append(s, frameOf(km::Heartbeat{}, 4));
    km::StreamDecoder d;
    const auto frames = d.feed(s);
    ASSERT_EQ(frames.size(), 2u);
    EXPECT_EQ(frames[0].msgid, 24u);
    EXPECT_FALSE(frames[0].checksum_verified);
    EXPECT_EQ(frames[0].payload, payload);
    EXPECT_TRUE(frames[1].checksum_verified);
    EXPECT_EQ(d.stats().unchecked_frames, 1u);
    EXPECT_EQ(d.stats().crc_failures, 0u);

    km::StreamDecoder quiet({.accept_v1 = true, .deliver_unknown = false});
    const auto known = quiet.feed(s);
    ASSERT_EQ(known.size(), 1u);
    EXPECT_EQ(known[0].msgid, 0u);
    EXPECT_EQ(quiet.stats().unchecked_frames, 1u);
}

TEST(MavlinkStreamDecoder, UnsupportedIncompatFlagIsAFalseMagic) {
    auto s = frameOf(km::Heartbeat{.type = 2}, 0);
    s[2] = 0x02;  // an incompat flag this codec does not know
    km::StreamDecoder d;
    EXPECT_TRUE(d.feed(s).empty());
    EXPECT_EQ(d.stats().bad_flags, 1u);
}

TEST(MavlinkStreamDecoder, Version1CanBeRefused) {
    const auto v1 =
        km::encodeV1({.seq = 1, .sysid = 1, .compid = 1}, 0, km::pack(km::Heartbeat{}), 50);
    km::StreamDecoder d({.accept_v1 = false});
    EXPECT_TRUE(d.feed(v1).empty());
    EXPECT_EQ(d.stats().skipped_bytes, v1.size());
}

TEST(MavlinkStreamDecoder, BufferStaysBoundedOnEndlessPartialFrames) {
    // A magic and a header announcing 255 bytes, then never enough: the buffer must not grow
    // past one frame however much garbage follows.
    km::StreamDecoder d;
    std::vector<std::uint8_t> chunk(1000, 0x00);
    chunk[0] = 0xFD;
    chunk[1] = 0xFF;
    for (int i = 0; i < 50; ++i) {
        d.feed(chunk);
        EXPECT_LE(d.buffered(), km::kMaxFrameSize);
    }
}

TEST(MavlinkStreamDecoder, ResetDropsThePartialFrame) {
    const auto s = threeFrames();
    km::StreamDecoder d;
    d.feed(std::span(s).first(5));
    EXPECT_EQ(d.buffered(), 5u);
    d.reset();
    EXPECT_EQ(d.buffered(), 0u);
    const auto frames = d.feed(std::span(s).subspan(5));
    EXPECT_EQ(frames.size(), 2u);
}
