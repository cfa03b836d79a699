// Frames byte by byte: a published MAVLink 1 HEARTBEAT, the MAVLink 2 header layout, payload
// truncation on encode and zero-extension on decode.
#include <gtest/gtest.h>

#include "kestrel/drivers/mavlink/frame.h"
#include "kestrel/drivers/mavlink/messages.h"
#include "kestrel/drivers/mavlink/stream_decoder.h"

namespace km = kestrel::drivers::mavlink;

TEST(MavlinkFrame, PublishedMavlink1HeartbeatDecodes) {
    // A HEARTBEAT from a quadrotor running ArduPilot, as printed in "Mavlink" (Brucebot Studio,
    // 2015-10-17): seq 0x4E, system 1, component 1, custom_mode 0, type 2, autopilot 3,
    // base_mode 0x51, system_status 4, mavlink_version 3, checksum 0x7F1C.
    const std::vector<std::uint8_t> bytes{0xFE, 0x09, 0x4E, 0x01, 0x01, 0x00, 0x00, 0x00, 0x00,
                                          0x00, 0x02, 0x03, 0x51, 0x04, 0x03, 0x1C, 0x7F};
    km::StreamDecoder d;
    const auto frames = d.feed(bytes);
    ASSERT_EQ(frames.size(), 1u) << "crc failures " << d.stats().crc_failures;
    const km::Frame& f = frames[0];
    EXPECT_EQ(f.version, 1);
    EXPECT_EQ(f.seq, 0x4E);
    EXPECT_EQ(f.sysid, 1);
    EXPECT_EQ(f.compid, 1);
    EXPECT_EQ(f.msgid, 0u);
    EXPECT_TRUE(f.checksum_verified);
    const auto hb = km::unpack<km::Heartbeat>(f.payload);
    EXPECT_EQ(hb.custom_mode, 0u);
    EXPECT_EQ(hb.type, 2);
    EXPECT_EQ(hb.autopilot, 3);
    EXPECT_EQ(hb.base_mode, 0x51);
    EXPECT_EQ(hb.system_status, 4);
    EXPECT_EQ(hb.mavlink_version, 3);
    EXPECT_EQ(d.stats().v1_frames, 1u);
    // And our MAVLink 1 encoder writes the same bytes.
    EXPECT_EQ(km::encodeV1({.seq = 0x4E, .sysid = 1, .compid = 1}, 0, km::pack(hb), 50), bytes);
    EXPECT_EQ(km::serialize(f), bytes);
}

TEST(MavlinkFrame, Version2HeaderLayout) {
    km::SetAttitudeTarget t;
    t.time_boot_ms = 1;
    t.q = {1, 0, 0, 0};
    t.thrust = 0.5f;
    // Any payload under a 3-byte message id (331) shows where the id's bytes go.
    const auto bytes = km::encodeV2({.seq = 7, .sysid = 42, .compid = 191, .compat_flags = 0},
                                    km::Odometry::kId, km::pack(t), 91);
    ASSERT_GE(bytes.size(), 12u);
    EXPECT_EQ(bytes[0], 0xFD);
    EXPECT_EQ(bytes[1], bytes.size() - 12);  // payload length
    EXPECT_EQ(bytes[2], 0);                  // incompat flags: not signed
    EXPECT_EQ(bytes[3], 0);
    EXPECT_EQ(bytes[4], 7);
    EXPECT_EQ(bytes[5], 42);
    EXPECT_EQ(bytes[6], 191);
    // Message id 331 = 0x00014B, little-endian in 3 bytes.
    EXPECT_EQ(bytes[7], 0x4B);
    EXPECT_EQ(bytes[8], 0x01);
    EXPECT_EQ(bytes[9], 0x00);
}

TEST(MavlinkFrame, TrailingZerosAreTruncatedAndZeroExtendedBack) {
    km::CommandAck ack;
    ack.command = 400;  // MAV_CMD_COMPONENT_ARM_DISARM
    ack.result = 0;     // MAV_RESULT_ACCEPTED: a zero, and every extension zero after it
    const auto full = km::pack(ack);
    ASSERT_EQ(full.size(), 10u);
    const auto bytes = km::encodeV2({.seq = 1, .sysid = 1, .compid = 1}, km::CommandAck::kId, full,
                                    km::CommandAck::kCrcExtra);
    // command 400 = 0x0190 little-endian: only its two bytes stay.
    EXPECT_EQ(bytes[1], 2);
    EXPECT_EQ(bytes.size(), 12u + 2u);
    const auto frames = km::StreamDecoder().feed(bytes);
    ASSERT_EQ(frames.size(), 1u);
    EXPECT_EQ(frames[0].payload, (std::vector<std::uint8_t>{0x90, 0x01}));
    const auto back = km::unpack<km::CommandAck>(frames[0].payload);
    EXPECT_EQ(back.command, 400);
    EXPECT_EQ(back.result, 0);
    EXPECT_EQ(back.result_param2, 0);
}

TEST(MavlinkFrame, AllZeroPayloadKeepsOneByte) {
    const auto bytes =
        km::encodeV2({}, km::Heartbeat::kId, km::pack(km::Heartbeat{.mavlink_version = 0}),
                     km::Heartbeat::kCrcExtra);
    EXPECT_EQ(bytes[1], 1);
    const auto frames = km::StreamDecoder().feed(bytes);
    ASSERT_EQ(frames.size(), 1u);
    EXPECT_EQ(frames[0].payload.size(), 1u);
}

TEST(MavlinkFrame, Version2RoundTripThroughTheDecoder) {
    km::HighresImu imu;
    imu.time_usec = 123456789012ull;
    imu.zacc = -9.81f;
    imu.fields_updated = 0x1FFF;
    imu.id = 2;
    const auto bytes = km::encodeV2({.seq = 200, .sysid = 1, .compid = 1, .compat_flags = 0},
                                    km::HighresImu::kId, km::pack(imu), km::HighresImu::kCrcExtra);
    const auto frames = km::StreamDecoder().feed(bytes);
    ASSERT_EQ(frames.size(), 1u);
    EXPECT_EQ(km::serialize(frames[0]), bytes);
    const auto back = km::unpack<km::HighresImu>(frames[0].payload);
    EXPECT_EQ(back.time_usec, imu.time_usec);
    EXPECT_EQ(back.zacc, imu.zacc);
    EXPECT_EQ(back.fields_updated, imu.fields_updated);
    EXPECT_EQ(back.id, 2);
}
