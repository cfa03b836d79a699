// SCAN and MAP payloads: base64, the worked examples of RLLC.md §5.6, round trips and refusals.
#include "kestrel/protocol/stream_codec.h"

#include <gtest/gtest.h>

#include <cmath>

namespace kestrel::rllc {
namespace {

Message parsed(const std::string& line) {
    const auto r = parseLine(line);
    EXPECT_TRUE(r.ok()) << r.error.text;
    return r.ok() ? *r.message : Message{};
}

TEST(Base64, Rfc4648TestVectors) {
    const std::pair<const char*, const char*> vectors[] = {
        {"", ""},
        {"f", "Zg=="},
        {"fo", "Zm8="},
        {"foo", "Zm9v"},
        {"foob", "Zm9vYg=="},
        {"fooba", "Zm9vYmE="},
        {"foobar", "Zm9vYmFy"},
    };
    for (const auto& [plain, coded] : vectors) {
        EXPECT_EQ(base64Encode(plain), coded);
        EXPECT_EQ(base64Decode(coded), std::string(plain)) << coded;
    }
}

TEST(Base64, RefusesNonCanonicalText) {
    for (const char* bad : {"Zg=", "Zm9", "Z===", "Zm9v!A==", "Zg==Zg==", "=Zg=", "Zm 9v"}) {
        EXPECT_FALSE(base64Decode(bad)) << bad;
    }
}

TEST(ScanLine, SpecExampleDecodes) {
    const auto scan = scanFromMessage(
        parsed("SCAN 3.100 0.000 0.000 1.000 0.00 0.00 0.00 -135.00 90.00 3AUAAMoI//8="), nullptr);
    ASSERT_TRUE(scan);
    EXPECT_DOUBLE_EQ(scan->t, 3.1);
    EXPECT_DOUBLE_EQ(scan->z, 1.0);
    EXPECT_DOUBLE_EQ(scan->first, -135.0);
    EXPECT_DOUBLE_EQ(scan->step, 90.0);
    ASSERT_EQ(scan->ranges.size(), 4u);
    EXPECT_FLOAT_EQ(scan->ranges[0], 1.5f);
    EXPECT_TRUE(std::isnan(scan->ranges[1]));
    EXPECT_FLOAT_EQ(scan->ranges[2], 2.25f);
    EXPECT_FLOAT_EQ(scan->ranges[3], 65.535f);
}

TEST(ScanLine, FullHokuyoScanRoundTripsWithinAMillimetreAndFitsOneLine) {
    ScanLine s;
    s.t = 12.5;
    s.x = 1.25;
    s.yaw = -30.5;
    s.first = -135.0;
    s.step = 0.25;
    for (int i = 0; i < 1080; ++i) {
        s.ranges.push_back(i % 97 == 0 ? NAN : 0.1f + 0.027f * static_cast<float>(i));
    }
    const Message m = toMessage(s);
    const std::string line = formatLine(m);  // throws if it would not fit
    EXPECT_LE(line.size(), kMaxLineBytes);
    const auto back = scanFromMessage(parsed(line), nullptr);
    ASSERT_TRUE(back);
    ASSERT_EQ(back->ranges.size(), s.ranges.size());
    for (std::size_t i = 0; i < s.ranges.size(); ++i) {
        if (std::isnan(s.ranges[i])) {
            EXPECT_TRUE(std::isnan(back->ranges[i])) << i;
        } else {
            EXPECT_NEAR(back->ranges[i], s.ranges[i], 0.0005) << i;
        }
    }
    EXPECT_DOUBLE_EQ(back->step, 0.25);
    EXPECT_DOUBLE_EQ(back->yaw, -30.5);
}

TEST(ScanLine, FitScanToLineKeepsEveryKthBeamAndScalesTheStep) {
    ScanLine scan;
    scan.step = 0.25;
    for (int i = 0; i < 3000; ++i)
        scan.ranges.push_back(static_cast<float>(i));
    fitScanToLine(scan);  // k = ceil(3000 / 1440) = 3
    ASSERT_EQ(scan.ranges.size(), 1000u);
    EXPECT_EQ(scan.ranges[1], 3.0f);
    EXPECT_DOUBLE_EQ(scan.step, 0.75);
    ScanLine fits;
    fits.step = 0.25;
    fits.ranges.assign(1440, 1.0f);
    fitScanToLine(fits);
    EXPECT_EQ(fits.ranges.size(), 1440u);
    EXPECT_DOUBLE_EQ(fits.step, 0.25);
}

TEST(ScanLine, RefusesTooManyBeamsAndBadPayloads) {
    ScanLine s;
    s.ranges.assign(kMaxScanBeams + 1, 1.0f);
    EXPECT_THROW(toMessage(s), std::invalid_argument);
    std::string error;
    EXPECT_FALSE(scanFromMessage(parsed("SCAN 1 0 0 0 0 0 0 -135 90 3AUA"), &error));  // 3 bytes
    EXPECT_NE(error.find("odd number of bytes"), std::string::npos) << error;
    EXPECT_FALSE(scanFromMessage(parsed("SCAN 1 0 0 0 0 0 0 -135 90 3AU"), &error));
    EXPECT_NE(error.find("base64"), std::string::npos) << error;
}

TEST(MapUpdate, SpecExampleDecodes) {
    const auto map = mapFromMessage(parsed("MAP 17 2 ZADO/3gA/f8AAPoA"), nullptr);
    ASSERT_TRUE(map);
    EXPECT_EQ(map->seq, 17u);
    ASSERT_EQ(map->points.size(), 2u);
    EXPECT_FLOAT_EQ(map->points[0][0], 1.0f);
    EXPECT_FLOAT_EQ(map->points[0][1], -0.5f);
    EXPECT_FLOAT_EQ(map->points[0][2], 1.2f);
    EXPECT_FLOAT_EQ(map->points[1][0], -0.03f);
    EXPECT_FLOAT_EQ(map->points[1][1], 0.0f);
    EXPECT_FLOAT_EQ(map->points[1][2], 2.5f);
}

TEST(MapUpdate, LargeUpdatesSplitIntoNumberedLinesAndRoundTrip) {
    std::vector<std::array<float, 3>> points;
    for (int i = 0; i < 1234; ++i) {
        points.push_back({0.01f * static_cast<float>(i), -2.0f, 125.0f});
    }
    const auto lines = toMessages(points, 40);
    ASSERT_EQ(lines.size(), 3u);
    std::size_t n = 0;
    for (std::size_t k = 0; k < lines.size(); ++k) {
        const std::string line = formatLine(lines[k]);
        EXPECT_LE(line.size(), kMaxLineBytes);
        const auto u = mapFromMessage(parsed(line), nullptr);
        ASSERT_TRUE(u);
        EXPECT_EQ(u->seq, 40 + k);
        for (const auto& p : u->points) {
            EXPECT_NEAR(p[0], points[n][0], 0.005);
            EXPECT_NEAR(p[2], 125.0, 0.005);
            ++n;
        }
    }
    EXPECT_EQ(n, points.size());
}

TEST(MapUpdate, RefusesCountMismatchAndClampsFarPoints) {
    std::string error;
    EXPECT_FALSE(mapFromMessage(parsed("MAP 1 3 ZADO/3gA/f8AAPoA"), &error));
    EXPECT_NE(error.find("expected 6 x 3"), std::string::npos) << error;
    EXPECT_FALSE(mapFromMessage(parsed("MAP 1.5 2 ZADO/3gA/f8AAPoA"), &error));
    EXPECT_NE(error.find("whole number"), std::string::npos) << error;
    const auto lines = toMessages({{1000.0f, -1000.0f, 0.0f}}, 0);
    const auto u = mapFromMessage(lines.at(0), nullptr);
    ASSERT_TRUE(u);
    EXPECT_FLOAT_EQ(u->points[0][0], 327.67f);
    EXPECT_FLOAT_EQ(u->points[0][1], -327.68f);
}

}  // namespace
}  // namespace kestrel::rllc
