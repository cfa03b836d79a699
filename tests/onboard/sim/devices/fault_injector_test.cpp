// FaultInjector on real device output, judged by the drivers' decoders.
#include "kestrel/sim/devices/fault_injector.h"

#include <gtest/gtest.h>

#include <set>

#include "kestrel/drivers/scip2/responder.h"
#include "kestrel/drivers/scip2/stream_decoder.h"
#include "kestrel/drivers/xbus/encoder.h"
#include "kestrel/drivers/xbus/stream_decoder.h"

namespace kestrel::sim::devices {
namespace {
namespace xbus = drivers::xbus;
namespace scip2 = drivers::scip2;

using Pieces = std::vector<std::vector<std::uint8_t>>;

std::vector<std::uint8_t> join(const Pieces& pieces) {
    std::vector<std::uint8_t> out;
    for (const auto& p : pieces)
        out.insert(out.end(), p.begin(), p.end());
    return out;
}

std::vector<std::uint8_t> bytesOf(const std::string& s) {
    return {s.begin(), s.end()};
}

const std::vector<std::uint8_t> kFrame =
    xbus::encode(xbus::mid::kDeviceId, std::vector<std::uint8_t>{3, 0x70, 3, 0xF2});

TEST(FaultInjectorTest, NoFaultPassesTheBytesInOnePiece) {
    FaultInjector f;
    const auto out = f.apply(kFrame, 0);
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out[0], kFrame);
}

TEST(FaultInjectorTest, CorruptMakesTheXbusChecksumFail) {
    FaultInjector f;
    f.set(FaultKind::Corrupt, 1.0, 0.5);
    xbus::StreamDecoder d;
    EXPECT_EQ(d.feed(join(f.apply(kFrame, 0.9))).size(), 1u);  // before the window
    EXPECT_TRUE(d.feed(join(f.apply(kFrame, 1.0))).empty());
    EXPECT_EQ(d.stats().checksum_failures, 1u);
    EXPECT_EQ(d.feed(join(f.apply(kFrame, 1.5))).size(), 1u);  // the window is over
}

TEST(FaultInjectorTest, CorruptMakesTheScip2SumFail) {
    FaultInjector f;
    f.set(FaultKind::Corrupt, 0, 1);
    scip2::StreamDecoder d;
    // A data line's sum, and a status line's sum when the reply has no data.
    for (const auto& reply : {scip2::encodeInfoReply("VV", "00", {{"VEND", "Hokuyo"}}),
                              scip2::encodeReply("BM", "00")}) {
        const auto events = d.feed(join(f.apply(bytesOf(reply), 0)));
        ASSERT_EQ(events.size(), 1u);
        ASSERT_TRUE(std::holds_alternative<scip2::DecodeError>(events[0]));
    }
    EXPECT_EQ(d.stats().checksum_failures, 2u);
}

TEST(FaultInjectorTest, SplitGivesSmallPiecesThatDecodeTheSame) {
    FaultInjector f(7);
    f.set(FaultKind::Split, 0, 1);
    const auto out = f.apply(kFrame, 0.5);
    EXPECT_GT(out.size(), 2u);
    for (const auto& p : out) {
        EXPECT_GE(p.size(), 1u);
        EXPECT_LE(p.size(), 3u);
    }
    EXPECT_EQ(join(out), kFrame);
    xbus::StreamDecoder d;
    std::size_t messages = 0;
    for (const auto& p : out)
        messages += d.feed(p).size();
    EXPECT_EQ(messages, 1u);
}

TEST(FaultInjectorTest, MergeHoldsFiftyMillisecondsThenDeliversAtOnce) {
    FaultInjector f;
    f.set(FaultKind::Merge, 0, 1);
    EXPECT_TRUE(f.apply(kFrame, 0.100).empty());
    EXPECT_TRUE(f.apply(kFrame, 0.120).empty());
    EXPECT_TRUE(f.poll(0.149).empty());
    const auto out = f.poll(0.150);
    ASSERT_EQ(out.size(), 1u);
    xbus::StreamDecoder d;
    EXPECT_EQ(d.feed(out[0]).size(), 2u);
}

TEST(FaultInjectorTest, StopDropsEverything) {
    FaultInjector f;
    f.set(FaultKind::Stop, 0, 1);
    EXPECT_TRUE(f.apply(kFrame, 0.5).empty());
    EXPECT_EQ(f.dropped(), kFrame.size());
    EXPECT_EQ(f.apply(kFrame, 1.0).size(), 1u);
}

TEST(FaultInjectorTest, GarbageIsSkippedByTheDecodersResync) {
    FaultInjector f(3);
    f.set(FaultKind::Garbage, 0, 1);
    xbus::StreamDecoder d;
    for (int i = 0; i < 10; ++i)
        EXPECT_EQ(d.feed(join(f.apply(kFrame, 0.1))).size(), 1u);
    EXPECT_GT(d.stats().skipped_bytes, 0u);
    // SCIP: the garbage spoils the reply it lands on; the next clean one decodes.
    scip2::StreamDecoder s;
    const auto reply = bytesOf(scip2::encodeReply("BM", "00"));
    s.feed(join(f.apply(reply, 0.5)));
    const auto events = s.feed(join(f.apply(reply, 2.0)));
    ASSERT_EQ(events.size(), 1u);
    EXPECT_TRUE(std::holds_alternative<scip2::Response>(events[0]));
}

TEST(FaultInjectorTest, WrongBaudGarblesDeterministically) {
    FaultInjector f;
    f.set(FaultKind::WrongBaud, 0, 1);
    const auto out = join(f.apply(kFrame, 0));
    ASSERT_EQ(out.size(), kFrame.size());
    for (std::size_t i = 0; i < out.size(); ++i)
        EXPECT_EQ(out[i], garbleByte(kFrame[i]));
    std::set<int> images;
    for (int b = 0; b < 256; ++b) {
        EXPECT_NE(garbleByte(static_cast<std::uint8_t>(b)), b);
        images.insert(garbleByte(static_cast<std::uint8_t>(b)));
    }
    EXPECT_EQ(images.size(), 256u);
    xbus::StreamDecoder d;
    EXPECT_TRUE(d.feed(out).empty());
}

TEST(FaultInjectorTest, NamesParseAndUnknownOnesSayWhy) {
    for (const auto k : {FaultKind::Corrupt, FaultKind::Split, FaultKind::Merge, FaultKind::Stop,
                         FaultKind::Garbage, FaultKind::WrongBaud, FaultKind::Unplug})
        EXPECT_EQ(parseFaultKind(faultName(k)), k);
    std::string error;
    EXPECT_FALSE(parseFaultKind("melt", &error));
    EXPECT_EQ(error,
              "unknown fault 'melt' (corrupt, split, merge, stop, garbage, wrong-baud, unplug)");
}

}  // namespace
}  // namespace kestrel::sim::devices
