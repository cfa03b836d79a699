// The safety options of kestrel-onboard: --link-loss-land, --low-battery, --battery.
#include <gtest/gtest.h>

#include "options.h"

namespace kestrel::daemon {
namespace {

CommandLine parse(std::vector<std::string> args) {
    return parseCommandLine(args, std::string("/home/test"));
}

TEST(SafetyOptions, DefaultsAndValues) {
    auto cl = parse({});
    ASSERT_EQ(cl.action, CommandLine::Action::Run) << cl.error;
    EXPECT_EQ(cl.options.link_loss_land_s, 30.0);
    EXPECT_EQ(cl.options.low_battery_percent, 20.0);
    EXPECT_EQ(cl.options.battery_start_percent, 100.0);
    cl = parse({"--sim", "--link-loss-land", "4", "--low-battery=25", "--battery", "40"});
    ASSERT_EQ(cl.action, CommandLine::Action::Run) << cl.error;
    EXPECT_EQ(cl.options.link_loss_land_s, 4.0);
    EXPECT_EQ(cl.options.low_battery_percent, 25.0);
    EXPECT_EQ(cl.options.battery_start_percent, 40.0);
    const std::string usage = usageText();
    for (const char* opt : {"--link-loss-land", "--low-battery", "--battery"})
        EXPECT_NE(usage.find(opt), std::string::npos) << opt;
}

TEST(SafetyOptions, BadValuesSayWhy) {
    auto cl = parse({"--link-loss-land", "-1"});
    EXPECT_EQ(cl.action, CommandLine::Action::Error);
    EXPECT_EQ(cl.error, "--link-loss-land: must be from 0 to 3600 s");
    cl = parse({"--low-battery", "5"});
    EXPECT_EQ(cl.action, CommandLine::Action::Error);
    EXPECT_NE(cl.error.find("critical level"), std::string::npos) << cl.error;
    cl = parse({"--sim", "--battery", "120"});
    EXPECT_EQ(cl.action, CommandLine::Action::Error);
    EXPECT_EQ(cl.error, "--battery: must be from 0 to 100 %");
    cl = parse({"--battery", "50"});  // the simulated battery needs the simulator
    EXPECT_EQ(cl.action, CommandLine::Action::Error);
    EXPECT_NE(cl.error.find("need --sim"), std::string::npos) << cl.error;
    cl = parse({"--link-loss-land", "soon"});
    EXPECT_EQ(cl.action, CommandLine::Action::Error);
    EXPECT_NE(cl.error.find("is not a number"), std::string::npos) << cl.error;
}

}  // namespace
}  // namespace kestrel::daemon
