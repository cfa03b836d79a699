// The X.25 checksum on its standard check value, and CRC_EXTRA computed from each message's field
// list (the generator's rule) against the published constant: a field missing, misnamed, of the
// wrong type or in the wrong order changes the computed value and fails here.
#include <gtest/gtest.h>

#include <string>

#include "kestrel/drivers/mavlink/crc.h"
#include "kestrel/drivers/mavlink/messages.h"

namespace km = kestrel::drivers::mavlink;

TEST(MavlinkCrc, CheckValueOfCrc16Mcrf4xx) {
    // CRC-16/MCRF4XX (the "X.25" of MAVLink) of the ASCII digits 1..9 is 0x6F91.
    EXPECT_EQ(km::crcAccumulate(std::string_view("123456789")), 0x6F91);
    EXPECT_EQ(km::crcAccumulate(std::span<const std::uint8_t>{}), 0xFFFF);
}

TEST(MavlinkCrc, ByteAndBlockFormsAgree) {
    const std::uint8_t bytes[] = {0xFD, 0x09, 0x00, 0x42, 0xFF};
    std::uint16_t crc = km::kCrcInit;
    for (std::uint8_t b : bytes)
        crc = km::crcAccumulate(b, crc);
    EXPECT_EQ(crc, km::crcAccumulate(bytes));
}

namespace {

template <class M>
void expectCrcExtra(int published) {
    EXPECT_EQ(km::computedCrcExtra<M>(), published) << M::kName;
    EXPECT_EQ(M::kCrcExtra, published) << M::kName;
}

}  // namespace

TEST(MavlinkCrcExtra, ComputedFromTheFieldListsMatchesThePublishedValues) {
    expectCrcExtra<km::Heartbeat>(50);
    expectCrcExtra<km::SysStatus>(124);
    expectCrcExtra<km::ScaledImu>(170);
    expectCrcExtra<km::ScaledPressure>(115);
    expectCrcExtra<km::Attitude>(39);
    expectCrcExtra<km::CommandLong>(152);
    expectCrcExtra<km::CommandAck>(143);
    expectCrcExtra<km::SetAttitudeTarget>(49);
    expectCrcExtra<km::VisionPositionEstimate>(158);
    expectCrcExtra<km::HighresImu>(93);
    expectCrcExtra<km::DistanceSensor>(85);
    expectCrcExtra<km::BatteryStatus>(154);
    expectCrcExtra<km::StatusText>(83);
    expectCrcExtra<km::Odometry>(91);
}

TEST(MavlinkCrcExtra, ExtensionsDoNotTakePartButBaseFieldsDo) {
    // Dropping an extension leaves CRC_EXTRA alone; renaming a base field changes it.
    auto order = km::wireOrder<km::ScaledImu>();
    std::vector<km::FieldInfo> base;
    for (const auto& f : order)
        if (!f.extension) base.push_back(f);
    EXPECT_EQ(km::crcExtraOf("SCALED_IMU", base), 170);
    base[0].name = "time_boot_us";
    EXPECT_NE(km::crcExtraOf("SCALED_IMU", base), 170);
}

TEST(MavlinkCrcExtra, EveryKnownMessageIsInTheTableWithItsLengths) {
    const auto known = km::knownMessages();
    ASSERT_EQ(known.size(), 14u);
    for (std::size_t i = 1; i < known.size(); ++i)
        EXPECT_LT(known[i - 1].id, known[i].id);
    const km::MessageInfo* hb = km::messageInfo(0);
    ASSERT_NE(hb, nullptr);
    EXPECT_EQ(hb->name, "HEARTBEAT");
    EXPECT_EQ(hb->base_length, 9u);
    EXPECT_EQ(hb->max_length, 9u);
    const km::MessageInfo* att = km::messageInfo(82);
    ASSERT_NE(att, nullptr);
    EXPECT_EQ(att->base_length, 39u);
    EXPECT_EQ(att->max_length, 51u);
    EXPECT_EQ(km::messageInfo(331)->base_length, 230u);
    EXPECT_EQ(km::messageInfo(147)->base_length, 36u);
    EXPECT_EQ(km::messageInfo(2), nullptr);
}
