// "did you mean --speed?": the edit distance and the choice of the nearest option.
#include "kestrel/cli/nearest_option.h"

#include <gtest/gtest.h>
#include <CLI/CLI.hpp>

namespace kestrel::cli {
namespace {

TEST(EditDistance, CountsInsertionsDeletionsAndSubstitutions) {
    EXPECT_EQ(editDistance("", ""), 0u);
    EXPECT_EQ(editDistance("speed", "speed"), 0u);
    EXPECT_EQ(editDistance("sped", "speed"), 1u);    // an insertion
    EXPECT_EQ(editDistance("speeed", "speed"), 1u);  // a deletion
    EXPECT_EQ(editDistance("spaed", "speed"), 1u);   // a substitution
    EXPECT_EQ(editDistance("tsl", "tls"), 1u);       // a swap
    EXPECT_EQ(editDistance("kitten", "sitting"), 3u);
    EXPECT_EQ(editDistance("", "seed"), 4u);
}

class NearestOption : public ::testing::Test {
  protected:
    NearestOption() {
        app.add_option("--speed", value);
        app.add_option("--seed", value);
        app.add_option("--telemetry-hz", value);
        app.add_flag("--tls");
    }
    CLI::App app{"test"};
    std::string value;
};

TEST_F(NearestOption, SuggestsTheClosestLongName) {
    EXPECT_EQ(nearestOption(app, "--sped"), "--speed");  // --seed is 1 edit too: shares less
    EXPECT_EQ(nearestOption(app, "--sede"), "--seed");
    EXPECT_EQ(nearestOption(app, "--speeed=3"), "--speed");  // the value is not part of the name
    EXPECT_EQ(nearestOption(app, "--telemtry-hz"), "--telemetry-hz");
    EXPECT_EQ(nearestOption(app, "--hepl"), "--help");      // --help is an option too
    EXPECT_EQ(nearestOption(app, "--hxlq"), std::nullopt);  // 2 edits from --help: too far for 4
    EXPECT_EQ(nearestOption(app, "-tls"), "--tls");
}

TEST_F(NearestOption, AnUnambiguousAbbreviation) {
    EXPECT_EQ(nearestOption(app, "--tele"), "--telemetry-hz");
    EXPECT_EQ(nearestOption(app, "--s"), std::nullopt);  // --speed or --seed
}

TEST_F(NearestOption, NothingNearNoGuess) {
    EXPECT_EQ(nearestOption(app, "--bogus"), std::nullopt);
    EXPECT_EQ(nearestOption(app, "--"), std::nullopt);
    EXPECT_EQ(nearestOption(app, "--frobnicate"), std::nullopt);
}

// kestrel-tool's commands are plain names: the same choice.
TEST(NearestName, AmongPlainNames) {
    const std::vector<std::string> commands = {"scan", "scenarios", "slam-eval", "export"};
    EXPECT_EQ(nearestName("scna", commands), "scan");
    EXPECT_EQ(nearestName("exprot", commands), "export");
    EXPECT_EQ(nearestName("slam", commands), "slam-eval");  // the only one starting so
    EXPECT_EQ(nearestName("frobnicate", commands), std::nullopt);
    EXPECT_EQ(nearestName("", commands), std::nullopt);
}

}  // namespace
}  // namespace kestrel::cli
