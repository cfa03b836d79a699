// Numbers on the wire: fixed decimals, shortest round trip, and the strict reader.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "kestrel/protocol/message.h"

namespace kestrel::rllc {
namespace {

TEST(Numbers, FixedDecimals) {
    EXPECT_EQ(formatNumber(1.5, 3), "1.500");
    EXPECT_EQ(formatNumber(-2.25, 1), "-2.2");  // round half to even on the binary value
    EXPECT_EQ(formatNumber(2.0 / 3.0, 2), "0.67");
    EXPECT_EQ(formatNumber(12345.0, 0), "12345");
    EXPECT_EQ(formatNumber(-0.0001, 3), "0.000");  // no "-0.000"
    EXPECT_EQ(formatNumber(-0.0, 0), "0");
    EXPECT_EQ(formatNumber(-0.0006, 3), "-0.001");
}

TEST(Numbers, ShortestRoundTrip) {
    for (double v : {0.1, -1.0 / 3.0, 1e-7, 6.02214076e23, 123456.789}) {
        const std::string s = formatNumber(v, -1);
        const auto back = parseNumber(s);
        ASSERT_TRUE(back) << s;
        EXPECT_EQ(*back, v) << s;
    }
    EXPECT_EQ(formatNumber(0.1, -1), "0.1");
}

TEST(Numbers, FormatRefusesNonFinite) {
    EXPECT_THROW(formatNumber(std::numeric_limits<double>::infinity(), 2), std::invalid_argument);
    EXPECT_THROW(formatNumber(std::nan(""), 2), std::invalid_argument);
    EXPECT_THROW(formatNumber(1.0, 18), std::invalid_argument);
}

TEST(Numbers, ParseAcceptsTheGrammar) {
    EXPECT_EQ(parseNumber("0"), 0.0);
    EXPECT_EQ(parseNumber("-12.5"), -12.5);
    EXPECT_EQ(parseNumber("007"), 7.0);
    EXPECT_EQ(parseNumber("1e3"), 1000.0);
    EXPECT_EQ(parseNumber("1.5E-2"), 0.015);
    EXPECT_EQ(parseNumber("2e+2"), 200.0);
}

TEST(Numbers, ParseRejectsEverythingElse) {
    for (const char* bad : {"",   "-",   "+1",  ".5",   "5.",    "1.2.3",  "1,5",      " 1",
                            "1 ", "1x",  "inf", "-inf", "nan",   "NaN",    "infinity", "0x10",
                            "1e", "1e+", "e5",  "--1",  "1e400", "-1e400", "١"}) {
        EXPECT_FALSE(parseNumber(bad)) << "'" << bad << "'";
    }
}

}  // namespace
}  // namespace kestrel::rllc
