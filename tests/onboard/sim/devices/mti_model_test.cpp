// MtiModel against the Xbus driver: its own ConfigSequencer configures the model, and the
// MTData2 the model sends goes back through the StreamDecoder, parseMtData2 and toImuSample.
#include "kestrel/sim/devices/mti_model.h"

#include <gtest/gtest.h>

#include <cmath>

#include "kestrel/drivers/xbus/config_sequencer.h"
#include "kestrel/drivers/xbus/encoder.h"
#include "kestrel/drivers/xbus/error_message.h"
#include "kestrel/drivers/xbus/imu_conversion.h"
#include "kestrel/drivers/xbus/mtdata2.h"
#include "kestrel/drivers/xbus/stream_decoder.h"

namespace kestrel::sim::devices {
namespace {
namespace xbus = drivers::xbus;

// Runs the driver's sequencer against the model until it measures (or a bounded number of
// exchanges pass).
void configure(MtiModel& model, xbus::ConfigSequencer& seq) {
    xbus::StreamDecoder decoder;
    auto out = seq.start(0);
    double t = 0;
    for (int i = 0; i < 20 && !seq.measuring(); ++i) {
        t += 0.01;
        const auto reply = model.receive(out.write, t);
        out.write.clear();
        for (const auto& m : decoder.feed(reply)) {
            auto o = seq.onMessage(m, t);
            out.write.insert(out.write.end(), o.write.begin(), o.write.end());
        }
    }
}

sensors::ImuSample sample(double t) {
    sensors::ImuSample s;
    s.t = t;
    s.roll = 0.1;
    s.pitch = -0.2;
    s.yaw = 2.5;
    s.ax = 0.3;
    s.ay = -0.4;
    s.az = 9.81;
    s.gx = 0.01;
    s.gy = -0.02;
    s.gz = 0.5;
    return s;
}

xbus::MtData2 parseOne(const std::vector<std::uint8_t>& frame) {
    xbus::StreamDecoder decoder;
    const auto messages = decoder.feed(frame);
    EXPECT_EQ(messages.size(), 1u);
    if (messages.empty()) return {};
    EXPECT_EQ(messages[0].mid, xbus::mid::kMtData2);
    const auto parse = xbus::parseMtData2(messages[0].data);
    EXPECT_TRUE(parse.data) << parse.error.value_or("");
    return parse.data.value_or(xbus::MtData2{});
}

void expectSame(const sensors::ImuSample& got, const sensors::ImuSample& want) {
    constexpr double kTol = 1e-6;  // float32 on the wire
    EXPECT_NEAR(got.roll, want.roll, kTol);
    EXPECT_NEAR(got.pitch, want.pitch, kTol);
    EXPECT_NEAR(got.yaw, want.yaw, kTol);
    EXPECT_NEAR(got.ax, want.ax, 1e-5);
    EXPECT_NEAR(got.ay, want.ay, 1e-5);
    EXPECT_NEAR(got.az, want.az, 1e-5);
    EXPECT_NEAR(got.gx, want.gx, kTol);
    EXPECT_NEAR(got.gy, want.gy, kTol);
    EXPECT_NEAR(got.gz, want.gz, kTol);
}

TEST(MtiModelTest, TheDriversSequencerConfiguresItAndItsSamplesRoundTrip) {
    MtiModel model;
    xbus::ConfigSequencer seq;
    EXPECT_TRUE(model.sample(sample(0)).empty());  // config mode: nothing
    configure(model, seq);
    ASSERT_TRUE(seq.measuring()) << seq.failure().value_or("not configured");
    ASSERT_TRUE(seq.deviceInfo());
    EXPECT_EQ(seq.deviceInfo()->device_id, 0x037003F2u);
    EXPECT_EQ(seq.deviceInfo()->product_code, "MTi-G-710-2A8G4");
    EXPECT_EQ(seq.deviceInfo()->firmware.major, 1);
    EXPECT_TRUE(model.measuring());
    EXPECT_EQ(model.outputConfiguration(),
              xbus::kestrelOutputConfiguration(xbus::SequencerConfig{}));

    const auto want = sample(1.0);
    const auto data = parseOne(model.sample(want));
    ASSERT_TRUE(data.packet_counter);
    EXPECT_EQ(*data.packet_counter, 0u);
    ASSERT_TRUE(data.sample_time_fine);
    EXPECT_EQ(*data.sample_time_fine, 10000u);
    ASSERT_TRUE(data.status_word);
    const auto conv = xbus::toImuSample(data, want.t);
    ASSERT_TRUE(conv.sample) << conv.error.value_or("");
    expectSame(*conv.sample, want);
    // The sequencer itself takes it as a sample too.
    xbus::StreamDecoder decoder;
    const auto frames = decoder.feed(model.sample(sample(1.01)));
    ASSERT_EQ(frames.size(), 1u);
    const auto o = seq.onMessage(frames[0], 1.01);
    ASSERT_TRUE(o.sample) << o.sample_error.value_or("");
    EXPECT_EQ(model.samplesSent(), 2u);
}

TEST(MtiModelTest, QuaternionOutputGivesTheSameAngles) {
    MtiModel model;
    xbus::SequencerConfig c;
    c.quaternion = true;
    xbus::ConfigSequencer seq(c);
    configure(model, seq);
    ASSERT_TRUE(seq.measuring());
    double t = 1;
    for (const double yaw : {-3.0, -1.0, 0.0, 2.5}) {
        auto want = sample(t += 1);
        want.yaw = yaw;
        const auto data = parseOne(model.sample(want));
        ASSERT_TRUE(data.quaternion);
        EXPECT_FALSE(data.euler_angles);
        const auto conv = xbus::toImuSample(data, want.t);
        ASSERT_TRUE(conv.sample) << conv.error.value_or("");
        expectSame(*conv.sample, want);
    }
}

TEST(MtiModelTest, TheConfiguredRateDecimatesTheSimsSamples) {
    MtiModel model;
    xbus::SequencerConfig c;
    c.rate_hz = 50;
    xbus::ConfigSequencer seq(c);
    configure(model, seq);
    ASSERT_TRUE(seq.measuring());
    int sent = 0;
    for (int k = 1; k <= 100; ++k)  // 1 s of a 100 Hz IMU
        sent += model.sample(sample(0.01 * k)).empty() ? 0 : 1;
    EXPECT_EQ(sent, 50);
}

TEST(MtiModelTest, OtherRequestsGetTheErrorMessage) {
    MtiModel model;
    xbus::StreamDecoder decoder;
    auto error = [&](const std::vector<std::uint8_t>& request) -> int {
        const auto m = decoder.feed(model.receive(request, 0));
        if (m.size() != 1 || m[0].mid != xbus::mid::kError) return -1;
        const auto e = xbus::parseError(m[0].data);
        return e ? e->code : -1;
    };
    EXPECT_EQ(error(xbus::encode(0x18, std::vector<std::uint8_t>{0x02})),  // SetBaudrate
              xbus::error_code::kInvalidMessage);
    // An orientation in NED is refused: this model produces ENU only.
    const std::vector<xbus::OutputConfigEntry> ned = {{xbus::xdi::kEulerAngles | 0x4, 100}};
    EXPECT_EQ(error(xbus::encodeSetOutputConfiguration(ned)), xbus::error_code::kInvalidParameter);
    // In measurement, a configuration request is refused.
    decoder.feed(model.receive(xbus::encodeGoToMeasurement(), 0));
    EXPECT_EQ(error(xbus::encodeReqDid()), xbus::error_code::kInvalidMessage);
    const auto ack = decoder.feed(model.receive(xbus::encodeGoToConfig(), 0));
    ASSERT_EQ(ack.size(), 1u);
    EXPECT_EQ(ack[0].mid, xbus::mid::kGoToConfigAck);
    EXPECT_FALSE(model.measuring());
}

}  // namespace
}  // namespace kestrel::sim::devices
