// Srf02Model against the SRF02 driver's codec: commands from srf02::encode, replies through
// decodeRange / decodeVersion.
#include "kestrel/sim/devices/srf02_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "kestrel/drivers/srf02/command.h"
#include "kestrel/drivers/srf02/reply.h"

namespace kestrel::sim::devices {
namespace {
namespace srf02 = drivers::srf02;

std::vector<std::uint8_t> cmd(std::uint8_t address, srf02::Command c) {
    const auto b = srf02::encode(address, c);
    return {(*b)[0], (*b)[1]};
}

TEST(Srf02ModelTest, AutoTxRangingRepliesAfterTheRangingTime) {
    Srf02Model model;
    model.setRange({0.9, 1.234});
    EXPECT_TRUE(model.receive(cmd(0, srf02::Command::RangeCentimetresAutoTx), 1.0).empty());
    EXPECT_TRUE(model.ranging());
    EXPECT_TRUE(model.due(1.064).empty());
    const auto reply = model.due(1.065);
    ASSERT_EQ(reply.size(), 2u);
    const auto d = srf02::decodeRange(reply, srf02::Unit::Centimetres, 1.065);
    ASSERT_TRUE(d.sample);
    EXPECT_TRUE(d.lock);
    EXPECT_NEAR(d.sample->range, 1.23, 1e-9);
    EXPECT_TRUE(model.due(2.0).empty());  // one reply per ranging
    EXPECT_EQ(model.commands(), 1u);
    EXPECT_EQ(model.rangings(), 1u);
}

TEST(Srf02ModelTest, NoLockIsZeroAndTheRangingTimeIsConfigurable) {
    Srf02Config c;
    c.ranging_time = 0.02;
    Srf02Model model(c);
    model.setRange({0, std::numeric_limits<double>::quiet_NaN()});
    model.receive(cmd(0, srf02::Command::RangeCentimetresAutoTx), 0);
    const auto reply = model.due(0.02);
    ASSERT_EQ(reply.size(), 2u);
    EXPECT_EQ(reply[0], 0);
    EXPECT_EQ(reply[1], 0);
    EXPECT_FALSE(srf02::decodeRange(reply, srf02::Unit::Centimetres, 0).lock);
}

TEST(Srf02ModelTest, OtherAddressesAreIgnoredAndBytePairsMayArriveSplit) {
    Srf02Config c;
    c.address = 3;
    Srf02Model model(c);
    model.setRange({0, 2.0});
    model.receive(cmd(0, srf02::Command::RangeCentimetresAutoTx), 0);
    EXPECT_FALSE(model.ranging());
    const auto bytes = cmd(3, srf02::Command::RangeCentimetresAutoTx);
    model.receive(std::span(bytes).first(1), 0);
    model.receive(std::span(bytes).subspan(1), 0.001);
    EXPECT_TRUE(model.ranging());
    EXPECT_EQ(srf02::rangeValue(model.due(0.1)), 200);
}

TEST(Srf02ModelTest, VersionRangeUnitsAndAddressChange) {
    Srf02Model model;
    model.setRange({0, 1.27});
    const auto v = model.receive(cmd(0, srf02::Command::GetVersion), 0);
    EXPECT_EQ(srf02::decodeVersion(v), 6);
    // A ranging without AutoTx keeps its result for GetRange; inches here.
    model.receive(cmd(0, srf02::Command::RangeInches), 0);
    EXPECT_TRUE(model.due(0.1).empty());
    EXPECT_EQ(srf02::rangeValue(model.receive(cmd(0, srf02::Command::GetRange), 0.1)), 50);
    model.receive(cmd(0, srf02::Command::RangeMicrosecondsAutoTx), 0.2);
    EXPECT_EQ(srf02::rangeValue(model.due(0.3)), 7405);  // 2 · 1.27 m / 343 m/s
    // A fake ranging hears no other sonar: 0.
    model.receive(cmd(0, srf02::Command::FakeRangeCentimetresAutoTx), 0.4);
    EXPECT_EQ(srf02::rangeValue(model.due(0.5)), 0);
    for (const auto& pair : srf02::encodeChangeAddress(0, 5))
        model.receive(std::vector<std::uint8_t>{pair[0], pair[1]}, 0.6);
    EXPECT_EQ(model.address(), 5);
    EXPECT_TRUE(model.receive(cmd(0, srf02::Command::GetVersion), 0.7).empty());
    EXPECT_EQ(model.receive(cmd(5, srf02::Command::GetVersion), 0.7).size(), 1u);
}

TEST(Srf02ModelTest, ALoneByteIsDroppedAfterThePairTimeout) {
    Srf02Model model;
    model.receive(std::vector<std::uint8_t>{0x07}, 0);  // noise
    model.receive(cmd(0, srf02::Command::GetVersion), 0.5);
    EXPECT_EQ(model.commands(), 1u);
}

}  // namespace
}  // namespace kestrel::sim::devices
