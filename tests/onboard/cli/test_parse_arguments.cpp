// The command-line conventions over CLI11 (parse_arguments.h), on a small app.
#include "kestrel/cli/parse_arguments.h"

#include <gtest/gtest.h>
#include <CLI/CLI.hpp>

namespace kestrel::cli {
namespace {

using Kind = ParseOutcome::Kind;

class ParseArguments : public ::testing::Test {
  protected:
    ParseArguments() {
        app.add_option("--speed", speed, "simulation speed")
            ->type_name("X")
            ->check(CLI::Range(0, 1000).description(""));
        app.add_option("--mode", mode)->check(CLI::IsMember({"kestrel", "thesis"}));
        app.add_flag("--tls", tls, "serve over TLS");
    }
    CLI::App app{"test", "test-app"};
    double speed = 1;
    std::string mode = "kestrel";
    bool tls = false;
};

TEST_F(ParseArguments, ValuesNextOrAfterEquals) {
    const auto outcome = parseArguments(app, {"--speed", "10", "--mode=thesis", "--tls"});
    ASSERT_EQ(outcome.kind, Kind::Parsed) << outcome.error;
    EXPECT_EQ(speed, 10.0);
    EXPECT_EQ(mode, "thesis");
    EXPECT_TRUE(tls);
}

TEST_F(ParseArguments, UnknownOptionNamesTheNearest) {
    auto outcome = parseArguments(app, {"--sped", "10"});
    ASSERT_EQ(outcome.kind, Kind::Error);
    EXPECT_EQ(outcome.error, "unknown option '--sped': did you mean --speed? (see --help)");
    outcome = parseArguments(app, {"--bogus"});
    EXPECT_EQ(outcome.error, "unknown option '--bogus' (see --help)");
    outcome = parseArguments(app, {"stray"});
    EXPECT_EQ(outcome.error, "unexpected argument 'stray' (options start with --; see --help)");
}

TEST(ParseArgumentsWithPositionals, OneTooManyIsUnexpected) {
    CLI::App app{"test", "test-app"};
    std::string log;
    app.add_option("LOG", log)->required();
    auto outcome = parseArguments(app, {"a.kbb"});
    ASSERT_EQ(outcome.kind, Kind::Parsed) << outcome.error;
    EXPECT_EQ(log, "a.kbb");
    outcome = parseArguments(app, {"a.kbb", "b.kbb"});
    EXPECT_EQ(outcome.error, "unexpected argument 'b.kbb' (see --help)");
    EXPECT_EQ(parseArguments(app, {}).error, "LOG is required");
    app.add_option("--csv", log)->required();
    EXPECT_EQ(parseArguments(app, {"a.kbb"}).error, "--csv is required");
    // The typo, not what it leaves missing.
    EXPECT_EQ(parseArguments(app, {"a.kbb", "--cvs", "d"}).error,
              "unknown option '--cvs': did you mean --csv? (see --help)");
}

TEST_F(ParseArguments, HelpUnlessATypoIsBesideIt) {
    EXPECT_EQ(parseArguments(app, {"--help"}).kind, Kind::Help);
    EXPECT_EQ(parseArguments(app, {"-h"}).kind, Kind::Help);
    const auto outcome = parseArguments(app, {"--help", "--tsl"});
    ASSERT_EQ(outcome.kind, Kind::Error);
    EXPECT_EQ(outcome.error, "unknown option '--tsl': did you mean --tls? (see --help)");
}

TEST_F(ParseArguments, InlineValuesFollowTheOptionsKind) {
    EXPECT_EQ(parseArguments(app, {"--tls=false"}).error, "--tls takes no value");
    EXPECT_EQ(parseArguments(app, {"--help=yes"}).error, "--help takes no value");
    EXPECT_EQ(parseArguments(app, {"--mode=", "--tls"}).error,
              "--mode= has no value (give it after '=' or as the next argument)");
}

TEST_F(ParseArguments, CheckFailuresNameTheOption) {
    EXPECT_EQ(parseArguments(app, {"--speed", "2000"}).error,
              "--speed: Value 2000 not in range 0 to 1000");
    EXPECT_EQ(parseArguments(app, {"--mode", "pid"}).error, "--mode: pid not in {kestrel,thesis}");
    EXPECT_EQ(parseArguments(app, {"--speed"}).error, "--speed: 1 required X missing");
}

}  // namespace
}  // namespace kestrel::cli
