// Handshake without I/O: the replies are the sensor's exact bytes (responder.h) through the
// stream decoder, the time is passed in. The order of the commands, the statuses that are fine
// (SCIP2.0 0E, BM 02), the flush before QT's reply, the steps checked against PP, II's failure as
// a warning, ME refused, the reply timeout, and dataLatency().
#include "kestrel/drivers/scip2/handshake.h"

#include <gtest/gtest.h>

#include <string>
#include <variant>
#include <vector>

#include "kestrel/drivers/scip2/responder.h"
#include "kestrel/drivers/scip2/stream_decoder.h"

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

VersionInfo version() {
    VersionInfo v;
    v.vendor = "Hokuyo Automatic Co.,Ltd.";
    v.product = "SOKUIKI Sensor TOP-URG UTM-30LX";
    v.firmware = "1.19.3";
    v.protocol = "SCIP 2.0";
    v.serial = "H0906078";
    return v;
}

SensorState state() {
    SensorState s;
    s.model = "UTM-30LX";
    s.laser = "OFF";
    return s;
}

// Bytes → the one reply they hold.
Response reply(const std::string& bytes) {
    StreamDecoder d;
    const auto events = d.feed(bytes);
    EXPECT_EQ(events.size(), 1u);
    if (events.size() != 1 || !std::holds_alternative<Response>(events[0])) return {};
    return std::get<Response>(events[0]);
}

class HandshakeTest : public ::testing::Test {
  protected:
    // Runs the steps up to (not including) the scan command's answer; the writes in order.
    std::vector<std::string> upToScan(Handshake& h, const std::string& bm_status = "00") {
        std::vector<std::string> writes;
        writes.push_back(h.start(0).write);
        writes.push_back(h.onResponse(reply(encodeStatusReply("QT", "00")), 0.1).write);
        writes.push_back(h.onResponse(reply(encodeStatusReply("SCIP2.0", "0E")), 0.2).write);
        writes.push_back(h.onResponse(reply(encodeVersionReply(version())), 0.3).write);
        writes.push_back(h.onResponse(reply(encodeParametersReply(utm30())), 0.4).write);
        writes.push_back(h.onResponse(reply(encodeStateReply(state())), 0.5).write);
        writes.push_back(h.onResponse(reply(encodeStatusReply("BM", bm_status)), 0.6).write);
        return writes;
    }
};

TEST_F(HandshakeTest, SendsTheCommandsInOrderAndStreamsAfterTheAcknowledgement) {
    Handshake h;
    const auto writes = upToScan(h);
    const std::vector<std::string> expected = {"QT\n", "SCIP2.0\n",        "VV\n", "PP\n", "II\n",
                                               "BM\n", "MD0000108001000\n"};
    EXPECT_EQ(writes, expected);
    EXPECT_EQ(h.step(), HandshakeStep::StartScan);
    const auto out = h.onResponse(reply(encodeStatusReply("MD0000108001000", "00")), 0.7);
    EXPECT_TRUE(out.configured);
    EXPECT_TRUE(out.write.empty());
    EXPECT_TRUE(h.streaming());
    EXPECT_EQ(h.version().serial, "H0906078");
    EXPECT_EQ(h.geometry().amax, 1080);
    ASSERT_TRUE(h.state());
    EXPECT_EQ(h.state()->laser, "OFF");
    EXPECT_FALSE(h.nextDeadline());
    EXPECT_EQ(h.request().end_step, 1080);
}

TEST_F(HandshakeTest, RepliesBeforeQtsReplyAreFlushedAndBm02IsFine) {
    Handshake h;
    h.start(0);
    Scan old;
    old.command = "MD";
    old.start_step = 100;
    old.end_step = 200;
    old.range_mm.assign(101, 1000);
    EXPECT_TRUE(h.onResponse(reply(encodeScanReply(old)), 0.01).write.empty());
    EXPECT_TRUE(
        h.onResponse(reply(encodeStatusReply("MD0100020001000", "00")), 0.02).write.empty());
    EXPECT_EQ(h.flushed(), 2u);
    EXPECT_EQ(h.step(), HandshakeStep::Quit);
    EXPECT_EQ(h.onResponse(reply(encodeStatusReply("QT", "00")), 0.03).write, "SCIP2.0\n");
    Handshake h2;
    upToScan(h2, "02");
    EXPECT_EQ(h2.step(), HandshakeStep::StartScan);
}

TEST_F(HandshakeTest, ConfiguredStepsAndClusterGoIntoMeAndAreCheckedAgainstPp) {
    HandshakeConfig c;
    c.intensities = true;
    c.cluster = 3;
    c.start_step = 180;
    c.end_step = 900;
    Handshake h(c);
    EXPECT_EQ(upToScan(h).back(), "ME0180090003000\n");
    c.start_step = 0;
    c.end_step = 1081;
    Handshake out_of_range(c);
    out_of_range.start(0);
    out_of_range.onResponse(reply(encodeStatusReply("QT", "00")), 0);
    out_of_range.onResponse(reply(encodeStatusReply("SCIP2.0", "00")), 0);
    out_of_range.onResponse(reply(encodeVersionReply(version())), 0);
    const auto out = out_of_range.onResponse(reply(encodeParametersReply(utm30())), 0);
    EXPECT_TRUE(out.failed);
    EXPECT_TRUE(out.write.empty());
    EXPECT_EQ(out_of_range.failure(), "end step 1081 outside AMIN..AMAX 0..1080 of the UTM-30LX");
}

TEST_F(HandshakeTest, MeRefusedFailsWithTheSensorsMeaning) {
    HandshakeConfig c;
    c.intensities = true;
    Handshake h(c);
    upToScan(h);
    const auto out = h.onResponse(reply(encodeStatusReply("ME0000108001000", "0E")), 0.7);
    EXPECT_TRUE(out.failed);
    EXPECT_EQ(h.failure(), "ME refused by the UTM-30LX: status 0E (undefined command (2))");
}

TEST_F(HandshakeTest, IiFailureIsOnlyAWarning) {
    Handshake h;
    h.start(0);
    h.onResponse(reply(encodeStatusReply("QT", "00")), 0);
    h.onResponse(reply(encodeStatusReply("SCIP2.0", "0E")), 0);
    h.onResponse(reply(encodeVersionReply(version())), 0);
    h.onResponse(reply(encodeParametersReply(utm30())), 0);
    const auto refused = h.onResponse(reply(encodeStatusReply("II", "0E")), 0);
    ASSERT_EQ(refused.warnings.size(), 1u);
    EXPECT_EQ(refused.warnings[0],
              "II refused: status 0E (undefined command (2)) (sensor state unknown)");
    EXPECT_EQ(refused.write, "BM\n");
    EXPECT_FALSE(h.state());
    // A silent II: the timeout moves on too.
    Handshake t;
    t.start(0);
    t.onResponse(reply(encodeStatusReply("QT", "00")), 0);
    t.onResponse(reply(encodeStatusReply("SCIP2.0", "0E")), 0);
    t.onResponse(reply(encodeVersionReply(version())), 0);
    t.onResponse(reply(encodeParametersReply(utm30())), 2.0);
    EXPECT_TRUE(t.onTime(2.9).write.empty());
    const auto late = t.onTime(3.0);
    EXPECT_EQ(late.write, "BM\n");
    ASSERT_EQ(late.warnings.size(), 1u);
    EXPECT_EQ(late.warnings[0], "no reply to II within 1 s (sensor state unknown)");
}

TEST_F(HandshakeTest, ASilentSensorFailsAtTheReplyTimeout) {
    HandshakeConfig c;
    c.reply_timeout = 0.5;
    Handshake h(c);
    h.start(10.0);
    EXPECT_EQ(h.nextDeadline(), 10.5);
    EXPECT_FALSE(h.onTime(10.49).failed);
    const auto out = h.onTime(10.5);
    EXPECT_TRUE(out.failed);
    EXPECT_EQ(h.failure(), "no reply to QT within 0.5 s");
    EXPECT_EQ(h.step(), HandshakeStep::Failed);
    // A bad SCIP2.0 status is a failure with its meaning.
    Handshake s;
    s.start(0);
    s.onResponse(reply(encodeStatusReply("QT", "00")), 0);
    EXPECT_TRUE(s.onResponse(reply(encodeStatusReply("SCIP2.0", "0I")), 0).failed);
    EXPECT_EQ(s.failure(), "SCIP2.0 refused: status 0I (sensor is in firmware update mode)");
}

TEST(DataLatency, IsTheEndStepsShareOfTheTurn) {
    // 1080 of 1440 steps of a 25 ms turn.
    EXPECT_NEAR(dataLatency(utm30(), 1080), 0.01875, 1e-12);
    EXPECT_NEAR(dataLatency(utm30(), 0), 0.0, 1e-12);
    EXPECT_EQ(dataLatency(ScanGeometry{}, 1080), 0.0);
}

}  // namespace
}  // namespace kestrel::drivers::scip2
