// TEL and MSG codecs and key=value fields.
#include <gtest/gtest.h>

#include <stdexcept>

#include "kestrel/protocol/telemetry.h"

namespace kestrel::rllc {
namespace {

Telemetry sample() {
    Telemetry t;
    t.t = 12.345;
    t.x = 1.5;
    t.y = -2.25;
    t.z = 0.875;
    t.roll = 1.25;
    t.pitch = -0.5;
    t.yaw = 90;
    t.tx = 2;
    t.ty = -2;
    t.tz = 1;
    t.mode = "goto";
    t.battery = 87.5;
    t.extra.set("vx", "0.10");
    t.extra.set("slam.q", "0.93");
    return t;
}

TEST(Telemetry, WireFormatAndRoundTrip) {
    const Telemetry t = sample();
    const std::string line = formatLine(toMessage(t));
    EXPECT_EQ(line,
              "TEL t=12.345 x=1.500 y=-2.250 z=0.875 roll=1.25 pitch=-0.50 yaw=90.00 tx=2.000 "
              "ty=-2.000 tz=1.000 mode=goto battery=87.5 vx=0.10 slam.q=0.93");
    const ParseResult r = parseLine(line);
    ASSERT_TRUE(r.ok()) << r.error.text;
    std::string error;
    const auto back = telemetryFromMessage(*r.message, &error);
    ASSERT_TRUE(back) << error;
    EXPECT_EQ(*back, t);
}

TEST(Telemetry, KeysInAnyOrderAndExtrasPassThrough) {
    const ParseResult r = parseLine(
        "TEL battery=50 mode=hold tz=1 ty=0 tx=0 yaw=0 pitch=0 roll=0 z=1 y=0 x=0 t=3 future=x");
    ASSERT_TRUE(r.ok());
    const auto t = telemetryFromMessage(*r.message, nullptr);
    ASSERT_TRUE(t);
    EXPECT_EQ(t->battery, 50);
    EXPECT_EQ(t->mode, "hold");
    EXPECT_EQ(t->extra.get("future"), "x");
    EXPECT_EQ(t->extra.items.size(), 1u);
}

TEST(Telemetry, EveryMandatoryKeyIsRequired) {
    const Message full = toMessage(sample());
    for (std::size_t drop = 0; drop < 12; ++drop) {
        Message m = full;
        const std::string key = m.args[drop].substr(0, m.args[drop].find('='));
        m.args.erase(m.args.begin() + static_cast<long>(drop));
        std::string error;
        EXPECT_FALSE(telemetryFromMessage(m, &error)) << key;
        EXPECT_EQ(error, "TEL lacks mandatory key '" + key + "'");
    }
}

TEST(Telemetry, InvalidValuesAreRefused) {
    Message m = toMessage(sample());
    m.args[1] = "x=abc";
    std::string error;
    EXPECT_FALSE(telemetryFromMessage(m, &error));
    EXPECT_EQ(error, "TEL key 'x' is not a number: 'abc'");
    m = toMessage(sample());
    m.args[11] = "battery=full";
    EXPECT_FALSE(telemetryFromMessage(m, &error));
    EXPECT_NE(error.find("'battery' is not a number"), std::string::npos);
    m = toMessage(sample());
    m.args.push_back("x=2");
    EXPECT_FALSE(telemetryFromMessage(m, &error));
    EXPECT_NE(error.find("duplicate key 'x'"), std::string::npos) << error;
    EXPECT_FALSE(telemetryFromMessage(Message{"MSG", {}}, &error));
    EXPECT_NE(error.find("not a TEL"), std::string::npos);
}

TEST(Telemetry, EncoderRefusesClashingExtrasAndNonFiniteValues) {
    Telemetry t = sample();
    t.extra.set("x", "1");
    EXPECT_THROW(toMessage(t), std::invalid_argument);
    t = sample();
    t.z = 1.0 / 0.0;
    EXPECT_THROW(toMessage(t), std::invalid_argument);
}

TEST(KeyValues, SetGetNumber) {
    KeyValues kv;
    kv.set("a", "1.5");
    kv.set("b", "word");
    kv.set("a", "2");
    ASSERT_EQ(kv.items.size(), 2u);
    EXPECT_EQ(kv.items[0].second, "2");
    EXPECT_EQ(kv.number("a"), 2.0);
    EXPECT_FALSE(kv.number("b"));
    EXPECT_FALSE(kv.get("c"));
    EXPECT_EQ(formatKeyValues(kv), (std::vector<std::string>{"a=2", "b=word"}));
    EXPECT_TRUE(isValidKey("rate_hz"));
    EXPECT_FALSE(isValidKey("Rate"));
    EXPECT_FALSE(isValidKey(""));
    kv.set("bad key", "x");
    EXPECT_THROW(formatKeyValues(kv), std::invalid_argument);
}

TEST(KeyValues, ParseErrorsNameTheField) {
    std::string error;
    EXPECT_FALSE(parseKeyValues({"slam", "state=ok", "x"}, 1, &error));
    EXPECT_EQ(error, "field 3 'x' has no '='");
    EXPECT_FALSE(parseKeyValues({"=1"}, 0, &error));
    EXPECT_NE(error.find("key must be"), std::string::npos);
    EXPECT_FALSE(parseKeyValues({"a=b=c"}, 0, &error));
    EXPECT_NE(error.find("value must be"), std::string::npos);
    const auto ok = parseKeyValues({"slam", "state=ok"}, 1, &error);
    ASSERT_TRUE(ok);
    EXPECT_EQ(ok->get("state"), "ok");
}

TEST(LogMessage, RoundTripAndLevels) {
    const LogMessage m{Level::Warning, "Safety", "CheckList: sonar  stale (0.7 s)"};
    const std::string line = formatLine(toMessage(m));
    EXPECT_EQ(line, "MSG warning Safety CheckList: sonar  stale (0.7 s)");
    const auto back = logMessageFromMessage(*parseLine(line).message, nullptr);
    ASSERT_TRUE(back);
    EXPECT_EQ(*back, m);
    for (Level l : {Level::Info, Level::Warning, Level::Error, Level::Fatal}) {
        EXPECT_EQ(levelFromString(toString(l)), l);
    }
    EXPECT_EQ(toString(Level::Fatal), "fatal");
    EXPECT_FALSE(levelFromString("Warning"));
}

TEST(LogMessage, RefusesUnknownLevel) {
    std::string error;
    EXPECT_FALSE(logMessageFromMessage(*parseLine("MSG debug Server hi").message, &error));
    EXPECT_EQ(error, "MSG level 'debug' is not one of info|warning|error|fatal");
    EXPECT_FALSE(logMessageFromMessage(Message{"MSG", {"info", "x"}}, &error));
    EXPECT_FALSE(logMessageFromMessage(Message{"TEL", {}}, &error));
}

}  // namespace
}  // namespace kestrel::rllc
