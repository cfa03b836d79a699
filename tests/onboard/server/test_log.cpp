#include "kestrel/server/log.h"

#include <gtest/gtest.h>

#include <regex>

namespace kestrel::server {
namespace {

TEST(Log, LevelsRoundTrip) {
    for (auto l : {LogLevel::Debug, LogLevel::Info, LogLevel::Warning, LogLevel::Error}) {
        EXPECT_EQ(logLevelFromString(toString(l)), l);
    }
    EXPECT_FALSE(logLevelFromString("INFO"));
    EXPECT_FALSE(logLevelFromString("verbose"));
}

TEST(Log, LineHasTimestampLevelSourceAndText) {
    const std::string line = formatLogLine(1700000000123LL, LogLevel::Warning, "Server", "hi");
    EXPECT_TRUE(std::regex_match(
        line, std::regex(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d\.123 \[warning\] Server: hi)")))
        << line;
}

}  // namespace
}  // namespace kestrel::server
