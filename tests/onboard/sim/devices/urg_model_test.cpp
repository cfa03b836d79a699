// UrgModel against the SCIP 2.0 driver's own decoders: StreamDecoder, parseParameters,
// decodeScan and toLidarScan must give back the sim's scan, stamped as the real sensor stamps.
#include "kestrel/sim/devices/urg_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "kestrel/drivers/scip2/info.h"
#include "kestrel/drivers/scip2/scan.h"
#include "kestrel/drivers/scip2/stream_decoder.h"

namespace kestrel::sim::devices {
namespace {
namespace scip2 = drivers::scip2;

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

std::vector<scip2::Response> decodeAll(scip2::StreamDecoder& d, const std::string& bytes) {
    std::vector<scip2::Response> out;
    for (auto& e : d.feed(bytes)) {
        if (auto* r = std::get_if<scip2::Response>(&e))
            out.push_back(*r);
        else
            ADD_FAILURE() << std::get<scip2::DecodeError>(e).message;
    }
    return out;
}

sensors::LidarScan simScan(const sim::LidarConfig& c, double t) {
    sensors::LidarScan s;
    s.t = t;
    s.first_bearing = c.first_bearing;
    s.bearing_step = c.bearing_step;
    for (int i = 0; i < c.beams; ++i)
        s.range.push_back(0.5f + 0.01234f * static_cast<float>(i));
    s.range[7] = kNaN;
    s.range[8] = 0.01f;  // below DMIN: "too near"
    return s;
}

class UrgModelTest : public ::testing::Test {
  protected:
    sim::LidarConfig config;
    scip2::ScanGeometry geometry = geometryFor(config);
    UrgModel model{UrgIdentity{}, geometry};
    scip2::StreamDecoder decoder;
};

TEST_F(UrgModelTest, GeometryMapsTheSimBeamsOntoSteps) {
    EXPECT_EQ(geometry.ares, 1440);
    EXPECT_EQ(geometry.afrt, 540);
    EXPECT_EQ(geometry.amin, 0);
    EXPECT_EQ(geometry.amax, 1079);
    EXPECT_EQ(geometry.scan_rpm, 2400);
    EXPECT_EQ(geometry.dmin_mm, 23);
    EXPECT_EQ(geometry.dmax_mm, 60000);
    for (int k : {0, 540, 1079})
        EXPECT_NEAR(geometry.bearingOfStep(k), config.first_bearing + k * config.bearing_step,
                    1e-12);
    // PP through the driver's parser gives the same geometry.
    const auto replies = decodeAll(decoder, model.receive("PP\n", 0));
    ASSERT_EQ(replies.size(), 1u);
    const auto pp = scip2::parseParameters(replies[0]);
    ASSERT_TRUE(pp.ok()) << pp.error();
    EXPECT_EQ(pp->ares, 1440);
    EXPECT_EQ(pp->afrt, 540);
    EXPECT_EQ(pp->amax, 1079);
    EXPECT_EQ(pp->model, "UTM-30LX");
}

TEST_F(UrgModelTest, MdScanRoundTripsThroughTheDriverWithTheSensorsTiming) {
    auto ack = decodeAll(decoder, model.receive("MD0000107901000\n", 0.5));
    ASSERT_EQ(ack.size(), 1u);
    EXPECT_EQ(ack[0].status, "00");
    EXPECT_TRUE(model.laserOn());  // MD switches the laser on (§8.1)

    const auto sweep = simScan(config, 1.0);
    model.publish(sweep);
    // Stamp at step 0 = t − midSweepOffset; the reply leaves after the last requested step.
    const double period = 60.0 / 2400.0;
    const double stamp = 1.0 - 0.5 * (0 + 1079) / 1440.0 * period;
    const double due_at = stamp + 1079 / 1440.0 * period;
    EXPECT_TRUE(model.due(due_at - 1e-4).empty());
    const auto replies = decodeAll(decoder, model.due(due_at + 1e-9));
    ASSERT_EQ(replies.size(), 1u);
    EXPECT_EQ(replies[0].status, "99");
    const auto scan = scip2::decodeScan(replies[0]);
    ASSERT_TRUE(scan.ok()) << scan.error();
    EXPECT_EQ(scan->timestamp_ms, static_cast<std::uint32_t>(std::lround(stamp * 1000)));
    EXPECT_EQ(scan->range_mm[7], 1u);  // NaN: no object
    EXPECT_EQ(scan->range_mm[8], 2u);  // too near
    // The driver's conversion with the host time of the stamp gives the sim's scan back.
    const auto got = scip2::toLidarScan(*scan, geometry, stamp);
    EXPECT_NEAR(got.scan.t, 1.0, 1e-9);
    EXPECT_NEAR(got.scan.first_bearing, sweep.first_bearing, 1e-12);
    EXPECT_NEAR(got.scan.bearing_step, sweep.bearing_step, 1e-12);
    ASSERT_EQ(got.scan.range.size(), sweep.range.size());
    for (std::size_t i = 0; i < sweep.range.size(); ++i) {
        if (i == 7 || i == 8) {
            EXPECT_TRUE(std::isnan(got.scan.range[i])) << i;
            continue;
        }
        EXPECT_NEAR(got.scan.range[i], sweep.range[i], 0.001) << i;
    }
    EXPECT_EQ(model.scansSent(), 1u);
}

TEST_F(UrgModelTest, TimerOffsetAndWrap) {
    UrgOptions o;
    o.timer_offset_ms = (1 << 24) - 10;
    const UrgModel m(UrgIdentity{}, geometry, o);
    EXPECT_EQ(m.timerAt(0.0), static_cast<std::uint32_t>((1 << 24) - 10));
    EXPECT_EQ(m.timerAt(0.011), 1u);  // wrapped
    EXPECT_EQ(model.timerAt(-0.002), static_cast<std::uint32_t>((1 << 24) - 2));
}

TEST_F(UrgModelTest, CountedScansCarryTheRemainingCountThenStop) {
    decodeAll(decoder, model.receive("MD0100020001102\n", 0));  // 2 scans, interval 1
    for (int k = 1; k <= 6; ++k)
        model.publish(simScan(config, 0.025 * k));
    const auto replies = decodeAll(decoder, model.due(10));
    ASSERT_EQ(replies.size(), 2u);
    EXPECT_EQ(replies[0].params, "0100020001101");
    EXPECT_EQ(replies[1].params, "0100020001100");
    const auto first = scip2::decodeScan(replies[0]);
    ASSERT_TRUE(first.ok());
    // Interval 1: the first and third sweeps were sent.
    const auto second = scip2::decodeScan(replies[1]);
    ASSERT_TRUE(second.ok());
    EXPECT_NEAR(static_cast<double>(second->timestamp_ms) - first->timestamp_ms, 50.0, 1.0);
    EXPECT_FALSE(model.streaming());
    EXPECT_FALSE(model.laserOn());  // off after the last of N scans
}

TEST_F(UrgModelTest, QtStopsTheStreamAndDropsWhatIsPending) {
    decodeAll(decoder, model.receive("MD0000107901000\n", 0));
    model.publish(simScan(config, 0.025));
    const auto qt = decodeAll(decoder, model.receive("QT\n", 0.026));
    ASSERT_EQ(qt.size(), 1u);
    EXPECT_EQ(qt[0].status, "00");
    EXPECT_FALSE(model.laserOn());
    model.publish(simScan(config, 0.05));
    EXPECT_TRUE(model.due(10).empty());
}

TEST_F(UrgModelTest, GdNeedsTheLaserOnAndSendsTheLastScan) {
    model.publish(simScan(config, 0.025));
    auto off = decodeAll(decoder, model.receive("GD0000107900\n", 0.03));
    ASSERT_EQ(off.size(), 1u);
    EXPECT_EQ(off[0].status, "10");  // laser off
    auto bm = decodeAll(decoder, model.receive("BM\nBM\n", 0.03));
    ASSERT_EQ(bm.size(), 2u);
    EXPECT_EQ(bm[0].status, "00");
    EXPECT_EQ(bm[1].status, "02");  // already on
    auto gd = decodeAll(decoder, model.receive("GD0000107902\n", 0.03));
    ASSERT_EQ(gd.size(), 1u);
    EXPECT_EQ(gd[0].status, "00");
    const auto scan = scip2::decodeScan(gd[0]);
    ASSERT_TRUE(scan.ok()) << scan.error();
    ASSERT_EQ(scan->range_mm.size(), 540u);
    // Cluster 2 keeps the smaller range; steps 6/7 (7 NaN) give step 6's; 8/9 (8 too near) 9's.
    auto mm = [](float i) {
        return static_cast<std::uint32_t>(
            std::lround(static_cast<double>(0.5f + 0.01234f * i) * 1e3));
    };
    EXPECT_EQ(scan->range_mm[3], mm(6));
    EXPECT_EQ(scan->range_mm[4], mm(9));
}

TEST_F(UrgModelTest, MeSendsTheConstantIntensity) {
    decodeAll(decoder, model.receive("ME0000000901000\n", 0));
    model.publish(simScan(config, 0.025));
    const auto replies = decodeAll(decoder, model.due(1));
    ASSERT_EQ(replies.size(), 1u);
    const auto scan = scip2::decodeScan(replies[0]);
    ASSERT_TRUE(scan.ok()) << scan.error();
    ASSERT_EQ(scan->intensity.size(), 10u);
    EXPECT_EQ(scan->intensity[0], 1000u);
    EXPECT_EQ(scan->range_mm[0], 500u);
}

TEST_F(UrgModelTest, SplitAndMergedLinesAndUnknownCommands) {
    std::string out = model.receive("V", 0);
    EXPECT_TRUE(out.empty());
    out += model.receive("V;ab\r\nII\nXX\nMD0000200001000\nSCIP2.0\r", 0);
    const auto replies = decodeAll(decoder, out);
    ASSERT_EQ(replies.size(), 5u);
    EXPECT_EQ(replies[0].command, "VV");
    EXPECT_EQ(replies[0].tag, "ab");
    const auto vv = scip2::parseVersion(replies[0]);
    ASSERT_TRUE(vv.ok()) << vv.error();
    EXPECT_EQ(vv->protocol, "SCIP 2.0");
    const auto ii = scip2::parseState(replies[1]);
    ASSERT_TRUE(ii.ok()) << ii.error();
    EXPECT_FALSE(ii->laser_on);
    EXPECT_EQ(replies[2].status, "0E");  // undefined command
    EXPECT_EQ(replies[3].status, "04");  // end step beyond AMAX
    EXPECT_EQ(replies[4].status, "0E");  // already in SCIP 2.0
    EXPECT_EQ(model.commands(), 5u);
}

}  // namespace
}  // namespace kestrel::sim::devices
