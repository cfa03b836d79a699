// The simulator's options of kestrel-onboard: --sensors.
#include <gtest/gtest.h>

#include "options.h"

namespace kestrel::daemon {
namespace {

CommandLine parse(std::vector<std::string> args) {
    return parseCommandLine(args, std::string("/home/test"));
}

TEST(SimOptions, SensorsNamesEverySimulatedSensorsModel) {
    auto cl = parse({"--sim", "arena"});
    ASSERT_EQ(cl.action, CommandLine::Action::Run) << cl.error;
    EXPECT_EQ(cl.options.sim_sensors, "");  // the scenario's own directive
    for (const char* model : {"simple", "honest"}) {
        cl = parse({"--sim", "arena", "--sensors", model});
        ASSERT_EQ(cl.action, CommandLine::Action::Run) << cl.error;
        EXPECT_EQ(cl.options.sim_sensors, model);
    }
    EXPECT_NE(usageText().find("--sensors simple|honest"), std::string::npos);
}

TEST(SimOptions, BadSensorsSayWhy) {
    auto cl = parse({"--sim", "--sensors", "kind"});
    EXPECT_EQ(cl.action, CommandLine::Action::Error);
    EXPECT_EQ(cl.error, "--sensors: kind not in {simple,honest}");
    cl = parse({"--sim", "--sensors"});
    EXPECT_EQ(cl.action, CommandLine::Action::Error);
    EXPECT_EQ(cl.error, "--sensors: 1 required simple|honest missing");
    cl = parse({"--sensors", "honest"});  // the simulated sensors need the simulator
    EXPECT_EQ(cl.action, CommandLine::Action::Error);
    EXPECT_NE(cl.error.find("need --sim"), std::string::npos) << cl.error;
}

}  // namespace
}  // namespace kestrel::daemon
