// ScanReplay (scan_replay.h): recorded SCIP bytes decoded again as Scip2Device decoded them — a
// stream left running before the session's QT reply is ignored, streaming starts at the MD
// acknowledgement after PP, scans get the driver's clock alignment (a fresh ClockAligner with
// dataLatency(PP, end step) + extra latency) and mount, an error status ends the session until
// the next QT, and the next session streams again with stamps that never go back.
#include "kestrel/drivers/scip2/scan_replay.h"

#include <gtest/gtest.h>

#include <cstring>
#include <numbers>
#include <span>
#include <string>
#include <vector>

#include "kestrel/drivers/scip2/handshake.h"
#include "kestrel/drivers/scip2/responder.h"

namespace kestrel::drivers::scip2 {
namespace {

ScanGeometry utm30() {
    ScanGeometry g;
    g.model = "UTM-30LX";
    g.dmin_mm = 23;
    g.dmax_mm = 60000;
    g.ares = 1440;
    g.amin = 0;
    g.amax = 1080;
    g.afrt = 540;
    g.scan_rpm = 2400;
    return g;
}

Scan sweep(std::uint32_t stamp_ms, std::uint32_t base_mm) {
    Scan s;
    s.command = "MD";
    s.start_step = 0;
    s.end_step = 1080;
    s.timestamp_ms = stamp_ms;
    for (std::size_t i = 0; i < s.expectedValues(); ++i)
        s.range_mm.push_back(base_mm + static_cast<std::uint32_t>(i));
    return s;
}

std::span<const std::uint8_t> bytes(const std::string& s) {
    return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

const std::string kAck = "MD0000108001000\n00P\n\n";

TEST(Scip2ScanReplay, DecodesScansAsTheDriverWithItsAlignmentMountAndSessions) {
    ScanReplayConfig config;
    config.mount.yaw = std::numbers::pi / 2;
    config.extra_latency_s = 0.002;
    ScanReplay replay(config);
    // Session 1: a stream a previous session left running arrives before the QT reply.
    replay.sent(bytes("QT\n"), 0.0);
    EXPECT_TRUE(replay.received(bytes(encodeScanReply(sweep(10, 500))), 0.01).empty());
    EXPECT_TRUE(replay.received(bytes(encodeStatusReply("QT", "00")), 0.02).empty());
    replay.sent(bytes("PP\n"), 0.02);
    // A scan before the acknowledgement is not streamed either.
    EXPECT_TRUE(replay.received(bytes(encodeParametersReply(utm30())), 0.03).empty());
    EXPECT_TRUE(replay.received(bytes(encodeScanReply(sweep(20, 500))), 0.035).empty());
    EXPECT_TRUE(replay.received(bytes(kAck), 0.04).empty());

    AlignerConfig a;
    a.fixed_latency_s = dataLatency(utm30(), 1080) + config.extra_latency_s;
    ClockAligner aligner(a);
    std::vector<DecodedScan> expected;
    std::vector<DecodedScan> got;
    for (int k = 0; k < 4; ++k) {
        const Scan s = sweep(100 + 25 * static_cast<std::uint32_t>(k), 1000);
        const double arrival = 0.1 + 0.025 * k + (k == 2 ? 0.004 : 0.0);  // one late read
        expected.push_back(toLidarScan(s, utm30(), aligner.update(s.timestamp_ms, arrival),
                                       ConvertOptions{config.mount, 0.0}));
        // The reply in two reads, as a pty may deliver it: the scan comes with the second.
        const std::string reply = encodeScanReply(s);
        EXPECT_TRUE(replay.received(bytes(reply.substr(0, 1000)), arrival - 0.001).empty());
        for (auto& d : replay.received(bytes(reply.substr(1000)), arrival))
            got.push_back(std::move(d));
    }
    ASSERT_EQ(got.size(), expected.size());
    for (std::size_t i = 0; i < got.size(); ++i) {
        EXPECT_EQ(got[i].scan.t, expected[i].scan.t) << i;
        EXPECT_EQ(got[i].scan.first_bearing, expected[i].scan.first_bearing) << i;
        ASSERT_EQ(got[i].scan.range.size(), expected[i].scan.range.size());
        EXPECT_EQ(std::memcmp(got[i].scan.range.data(), expected[i].scan.range.data(),
                              got[i].scan.range.size() * sizeof(float)),
                  0)
            << i;
    }
    // The mount turned the bearings by 90°.
    EXPECT_NEAR(got[0].scan.first_bearing, -135 * std::numbers::pi / 180 + std::numbers::pi / 2,
                1e-9);
    // A hardware error: the driver closed the link, the rest of that session is not scans.
    EXPECT_TRUE(replay.received(bytes(encodeStatusReply("MD0000108001000", "52")), 0.3).empty());
    EXPECT_TRUE(replay.received(bytes(encodeScanReply(sweep(300, 1000))), 0.325).empty());
    // Session 2 (the reconnect): its own handshake, a fresh alignment, stamps never back.
    replay.sent(bytes("QT\n"), 0.8);
    replay.received(bytes(encodeStatusReply("QT", "00") + encodeParametersReply(utm30()) + kAck),
                    0.85);
    const auto again = replay.received(bytes(encodeScanReply(sweep(5, 700))), 0.9);
    ASSERT_EQ(again.size(), 1u);
    EXPECT_GE(again[0].scan.t, got.back().scan.t);
    EXPECT_FLOAT_EQ(again[0].scan.range[10], 0.71f);
    const ScanReplayStats& st = replay.stats();
    EXPECT_EQ(st.sessions, 2u);
    EXPECT_EQ(st.streams, 2u);
    EXPECT_EQ(st.scans, 5u);
    EXPECT_EQ(st.bad_scans, 0u);
}

}  // namespace
}  // namespace kestrel::drivers::scip2
