// ImuReplay (imu_replay.h): recorded Xbus bytes decoded again as XbusSerialDevice delivered them
// — MTData2 becomes a sample only in measurement (from a GoToMeasurementAck read until a
// GoToConfig written or a WakeUp read), stamped with its chunk's arrival; a frame split over two
// reads arrives with the second; a bad MTData2 is counted, not delivered.
#include "kestrel/drivers/xbus/imu_replay.h"

#include <gtest/gtest.h>

#include <vector>

#include "kestrel/drivers/xbus/config_sequencer.h"
#include "kestrel/drivers/xbus/encoder.h"
#include "kestrel/drivers/xbus/imu_conversion.h"
#include "kestrel/drivers/xbus/message.h"
#include "kestrel/drivers/xbus/mtdata2.h"
#include "kestrel/sim/devices/mti_model.h"

namespace kestrel::drivers::xbus {
namespace {

// One MTData2 frame as the emulated MTi sends it (the simulator's MtiModel) with the driver's
// output configuration, in measurement.
std::vector<std::uint8_t> mtData2Frame() {
    sim::devices::MtiModel model;
    model.receive(encodeGoToConfig(), 0.0);
    model.receive(encodeSetOutputConfiguration(kestrelOutputConfiguration(SequencerConfig{})),
                  0.01);
    model.receive(encodeGoToMeasurement(), 0.02);
    sensors::ImuSample s;
    s.t = 0.03;
    s.roll = 0.1;
    s.pitch = -0.05;
    s.yaw = 1.0;
    s.az = 9.81;
    s.gz = 0.02;
    return model.sample(s);
}

TEST(XbusImuReplay, SamplesOnlyInMeasurementStampedWithTheirChunksArrival) {
    const auto frame = mtData2Frame();
    ASSERT_FALSE(frame.empty());
    const auto parsed = parseMtData2(StreamDecoder().feed(frame).at(0).data);
    ASSERT_TRUE(parsed.data);
    const auto live = toImuSample(*parsed.data, 1.25);
    ASSERT_TRUE(live.sample);

    ImuReplay replay;
    EXPECT_TRUE(replay.received(frame, 0.5).empty());  // before GoToMeasurementAck: ignored
    replay.sent(encode(mid::kGoToMeasurement), 0.9);
    EXPECT_TRUE(replay.received(encode(mid::kGoToMeasurementAck), 1.0).empty());
    // Split over two reads: the sample comes with the second, stamped with its arrival.
    const std::vector<std::uint8_t> head(frame.begin(), frame.begin() + 5),
        tail(frame.begin() + 5, frame.end());
    EXPECT_TRUE(replay.received(head, 1.2).empty());
    const auto samples = replay.received(tail, 1.25);
    ASSERT_EQ(samples.size(), 1u);
    EXPECT_EQ(samples[0].t, 1.25);
    EXPECT_EQ(samples[0].roll, live.sample->roll);
    EXPECT_EQ(samples[0].yaw, live.sample->yaw);
    EXPECT_EQ(samples[0].az, live.sample->az);
    EXPECT_EQ(samples[0].gz, live.sample->gz);
    // Two frames in one read share its stamp.
    std::vector<std::uint8_t> two = frame;
    two.insert(two.end(), frame.begin(), frame.end());
    const auto pair = replay.received(two, 1.3);
    ASSERT_EQ(pair.size(), 2u);
    EXPECT_EQ(pair[0].t, 1.3);
    EXPECT_EQ(pair[1].t, 1.3);
    // A MTData2 without what a sample needs is counted, not delivered.
    EXPECT_TRUE(replay.received(encode(mid::kMtData2, {}), 1.31).empty());
    // The next configuration (a reopen) ends the measurement; so does a WakeUp.
    replay.sent(encode(mid::kGoToConfig), 1.4);
    EXPECT_TRUE(replay.received(frame, 1.45).empty());
    replay.received(encode(mid::kGoToMeasurementAck), 1.5);
    EXPECT_EQ(replay.received(frame, 1.55).size(), 1u);
    replay.received(encode(mid::kWakeUp), 1.6);
    EXPECT_TRUE(replay.received(frame, 1.65).empty());
    const ImuReplayStats& st = replay.stats();
    EXPECT_EQ(st.samples, 4u);
    EXPECT_EQ(st.bad_mtdata2, 1u);
    EXPECT_EQ(st.outside, 3u);
    EXPECT_EQ(st.measurements, 2u);
}

}  // namespace
}  // namespace kestrel::drivers::xbus
