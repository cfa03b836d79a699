#include "options.h"

#include <gtest/gtest.h>

namespace kestrel::daemon {
namespace {

using Action = CommandLine::Action;

CommandLine parse(std::vector<std::string> args,
                  std::optional<std::string> home = std::string("/home/op")) {
    return parseCommandLine(args, home);
}

TEST(Options, Defaults) {
    const auto cl = parse({});
    ASSERT_EQ(cl.action, Action::Run) << cl.error;
    EXPECT_EQ(cl.options.listen.host, "127.0.0.1");
    EXPECT_EQ(cl.options.listen.port, 1300);
    EXPECT_EQ(cl.options.key_file, "/home/op/.config/kestrel/rllc.key");
    EXPECT_FALSE(cl.options.sim_scenario);
    EXPECT_FALSE(cl.options.duration_s);
    EXPECT_EQ(cl.options.telemetry_hz, 25.0);
    EXPECT_EQ(cl.options.log_level, server::LogLevel::Info);
}

TEST(Options, EveryOptionWithSeparateAndInlineValues) {
    const auto cl =
        parse({"--listen", "0.0.0.0:0", "--key-file=/tmp/k", "--sim", "office", "--duration", "2.5",
               "--telemetry-hz=50", "--log-level", "debug", "--allow-plain-remote"});
    ASSERT_EQ(cl.action, Action::Run) << cl.error;
    EXPECT_TRUE(cl.options.allow_plain_remote);
    EXPECT_EQ(cl.options.listen.host, "0.0.0.0");
    EXPECT_EQ(cl.options.listen.port, 0);
    EXPECT_EQ(cl.options.key_file, "/tmp/k");
    EXPECT_EQ(cl.options.sim_scenario, "office");
    EXPECT_EQ(cl.options.duration_s, 2.5);
    EXPECT_EQ(cl.options.telemetry_hz, 50.0);
    EXPECT_EQ(cl.options.log_level, server::LogLevel::Debug);
}

TEST(Options, PlainTcpOnANonLoopbackAddressIsRefusedUnlessTlsOrExplicitlyAllowed) {
    for (const char* address : {"0.0.0.0:1300", "192.168.1.20:1300", "[::]:1300"}) {
        const auto refused = parse({"--listen", address});
        ASSERT_EQ(refused.action, Action::Error) << address;
        EXPECT_NE(refused.error.find("is not a loopback address"), std::string::npos)
            << refused.error;
        EXPECT_NE(refused.error.find("--allow-plain-remote"), std::string::npos) << refused.error;
        EXPECT_EQ(parse({"--listen", address, "--tls"}).action, Action::Run) << address;
        EXPECT_EQ(parse({"--listen", address, "--allow-plain-remote"}).action, Action::Run);
    }
    for (const char* address : {"127.0.0.1:0", "127.0.0.2:1300", "[::1]:1300"}) {
        EXPECT_EQ(parse({"--listen", address}).action, Action::Run) << address;
    }
}

TEST(Options, TlsFilesDefaultBesideTheKeyFile) {
    auto cl = parse({"--tls", "--key-file", "/etc/kestrel/rllc.key"});
    ASSERT_EQ(cl.action, Action::Run) << cl.error;
    EXPECT_TRUE(cl.options.tls);
    EXPECT_EQ(cl.options.tls_cert, "/etc/kestrel/tls-cert.pem");
    EXPECT_EQ(cl.options.tls_key, "/etc/kestrel/tls-key.pem");
    cl = parse({"--tls"});
    EXPECT_EQ(cl.options.tls_cert, "/home/op/.config/kestrel/tls-cert.pem");
    cl = parse({"--tls", "--tls-cert=/a/c.pem", "--tls-key", "/b/k.pem"});
    EXPECT_EQ(cl.options.tls_cert, "/a/c.pem");
    EXPECT_EQ(cl.options.tls_key, "/b/k.pem");
    EXPECT_FALSE(parse({}).options.tls);
    cl = parse({"--tls-cert", "/a/c.pem"});
    ASSERT_EQ(cl.action, Action::Error);
    EXPECT_NE(cl.error.find("need --tls"), std::string::npos) << cl.error;
    EXPECT_EQ(parse({"--tls=yes"}).action, Action::Error);
    EXPECT_EQ(parse({"--tls-key"}).action, Action::Error);
}

TEST(Options, SimScenarioIsOptional) {
    auto cl = parse({"--sim", "--duration", "1"});
    ASSERT_EQ(cl.action, Action::Run) << cl.error;
    EXPECT_EQ(cl.options.sim_scenario, std::string(kDefaultScenario));
    EXPECT_EQ(cl.options.duration_s, 1.0);
    cl = parse({"--sim"});
    EXPECT_EQ(cl.options.sim_scenario, std::string(kDefaultScenario));
}

TEST(Options, SimulatorSeedSpeedAndFaults) {
    auto cl = parse({"--sim", "pit", "--seed", "42", "--speed=max", "--fault", "sonar:timeout:30",
                     "--fault=imu:garbage:2.5"});
    ASSERT_EQ(cl.action, Action::Run) << cl.error;
    EXPECT_EQ(cl.options.sim_scenario, "pit");
    EXPECT_EQ(cl.options.sim_seed, 42u);
    EXPECT_FALSE(cl.options.sim_speed);  // max
    ASSERT_EQ(cl.options.sim_faults.size(), 2u);
    EXPECT_EQ(cl.options.sim_faults[0].sensor, sim::SensorId::Sonar);
    EXPECT_EQ(cl.options.sim_faults[0].kind, sim::FaultKind::Timeout);
    EXPECT_EQ(cl.options.sim_faults[0].at, 30.0);
    EXPECT_EQ(cl.options.sim_faults[1].sensor, sim::SensorId::Imu);
    EXPECT_EQ(cl.options.sim_faults[1].kind, sim::FaultKind::Garbage);

    cl = parse({"--sim", "--speed", "10"});
    ASSERT_EQ(cl.action, Action::Run) << cl.error;
    EXPECT_EQ(cl.options.sim_speed, 10.0);
    EXPECT_EQ(cl.options.sim_seed, 1u);  // default
    EXPECT_EQ(cl.options.sim_scenario, "arena");
}

TEST(Options, BlackboxDirectoryOrOff) {
    auto cl = parse({"--sim", "--blackbox", "/var/log/kestrel"});
    ASSERT_EQ(cl.action, Action::Run) << cl.error;
    EXPECT_EQ(cl.options.blackbox_dir, "/var/log/kestrel");
    EXPECT_TRUE(cl.options.blackbox);
    cl = parse({"--sim", "--no-blackbox"});
    ASSERT_EQ(cl.action, Action::Run) << cl.error;
    EXPECT_FALSE(cl.options.blackbox);
    cl = parse({"--sim", "--blackbox"});
    EXPECT_EQ(cl.action, Action::Error);
    EXPECT_EQ(cl.error, "--blackbox: 1 required DIR missing");
}

TEST(Options, SimulatorOptionsAreCheckedPrecisely) {
    struct Bad {
        std::vector<std::string> args;
        std::string message;
    };
    for (const auto& b : {
             Bad{{"--sim", "--seed", "-1"}, "expected a whole number"},
             Bad{{"--sim", "--seed", "1.5"}, "expected a whole number"},
             Bad{{"--sim", "--speed", "0"}, "expected a factor"},
             Bad{{"--sim", "--speed", "fast"}, "expected a factor"},
             Bad{{"--sim", "--fault", "sonar:timeout"}, "expected SENSOR:KIND:AT"},
             Bad{{"--sim", "--fault", "radar:timeout:1"}, "unknown sensor"},
             Bad{{"--sim", "--fault", "sonar:melt:1"}, "unknown fault kind"},
             Bad{{"--sim", "--fault", "sonar:freeze:-3"}, "AT must be"},
             Bad{{"--seed", "3"}, "need --sim"},
             Bad{{"--fault", "imu:timeout:1"}, "need --sim"},
             Bad{{"--mission", "m.rllc"}, "--mission needs --sim, or devices with a flight"},
         }) {
        const auto cl = parse(b.args);
        EXPECT_EQ(cl.action, Action::Error) << b.args.back();
        EXPECT_NE(cl.error.find(b.message), std::string::npos) << cl.error;
    }
}

TEST(Options, Ipv6ListenAddress) {
    const auto cl = parse({"--listen", "[::1]:1400"});
    ASSERT_EQ(cl.action, Action::Run) << cl.error;
    EXPECT_EQ(cl.options.listen.host, "::1");
    EXPECT_EQ(cl.options.listen.port, 1400);
}

TEST(Options, HelpAndVersion) {
    EXPECT_EQ(parse({"--help"}).action, Action::Help);
    EXPECT_EQ(parse({"--version"}).action, Action::Version);
    EXPECT_EQ(parse({"--version", "--help"}).action, Action::Help);
    const std::string usage = usageText();
    for (const char* opt : {"--listen", "--key-file", "--sim", "--duration", "--telemetry-hz",
                            "--log-level", "--help", "--version"}) {
        EXPECT_NE(usage.find(opt), std::string::npos) << opt;
    }
}

struct Bad {
    std::vector<std::string> args;
    std::string expected;  // a part of the error message
};

class BadOptions : public ::testing::TestWithParam<Bad> {};

TEST_P(BadOptions, AreRefusedWithAPreciseMessage) {
    const auto cl = parse(GetParam().args);
    EXPECT_EQ(cl.action, Action::Error);
    EXPECT_NE(cl.error.find(GetParam().expected), std::string::npos) << cl.error;
}

INSTANTIATE_TEST_SUITE_P(
    Options, BadOptions,
    ::testing::Values(
        Bad{{"--bogus"}, "unknown option '--bogus'"}, Bad{{"stray"}, "unexpected argument 'stray'"},
        Bad{{"--listen"}, "--listen: 1 required ADDR:PORT missing"},
        Bad{{"--listen", "1300"}, "expected ADDR:PORT"},
        Bad{{"--listen", "localhost:1300"}, "not a numeric IP address"},
        Bad{{"--listen", "127.0.0.1:70000"}, "0 to 65535"},
        Bad{{"--listen", "127.0.0.1:"}, "0 to 65535"},
        Bad{{"--listen", "127.0.0.1:12x"}, "0 to 65535"},
        Bad{{"--listen", "::1:1300"}, "[ADDR]:PORT"},
        Bad{{"--key-file"}, "--key-file: 1 required PATH missing"},
        Bad{{"--key-file="},
            "--key-file= has no value (give it after '=' or as the next argument)"},
        Bad{{"--duration", "abc"}, "--duration: 'abc' is not a number"},
        Bad{{"--duration", "0"}, "more than 0 s"}, Bad{{"--duration", "-3"}, "more than 0 s"},
        Bad{{"--duration"}, "--duration: 1 required SECONDS missing"},
        Bad{{"--telemetry-hz", "10"}, "20 to 200 Hz"},
        Bad{{"--telemetry-hz", "500"}, "20 to 200 Hz"},
        Bad{{"--log-level", "loud"}, "--log-level: loud not in {debug,info,warning,error}"},
        Bad{{"--help=yes"}, "--help takes no value"},
        Bad{{"--sim="}, "--sim= has no value (give it after '=' or as the next argument)"},
        Bad{{"--max-clients", "0"}, "1 to 1024"}, Bad{{"--max-clients", "2.5"}, "1 to 1024"},
        Bad{{"--max-clients", "5000"}, "1 to 1024"},
        Bad{{"--idle-timeout", "2"}, "0 (off) or from 5 to 86400 s"},
        Bad{{"--idle-timeout", "-1"}, "0 (off) or from 5 to 86400 s"},
        Bad{{"--idle-timeout"}, "--idle-timeout: 1 required S missing"}));

TEST(Options, ServerLimits) {
    auto cl = parse({});
    ASSERT_EQ(cl.action, Action::Run) << cl.error;
    EXPECT_EQ(cl.options.max_clients, 72u);
    EXPECT_EQ(cl.options.idle_timeout_s, 0.0);  // off: kestrel-station does not ping yet
    cl = parse({"--max-clients", "100", "--idle-timeout=30"});
    ASSERT_EQ(cl.action, Action::Run) << cl.error;
    EXPECT_EQ(cl.options.max_clients, 100u);
    EXPECT_EQ(cl.options.idle_timeout_s, 30.0);
    const std::string usage = usageText();
    EXPECT_NE(usage.find("--max-clients"), std::string::npos);
    EXPECT_NE(usage.find("--idle-timeout"), std::string::npos);
}

// An unknown option names the nearest valid one (kestrel/cli/nearest_option.h).
TEST(Options, UnknownOptionSuggestsTheNearest) {
    auto cl = parse({"--sim", "--sped", "2"});
    ASSERT_EQ(cl.action, Action::Error);
    EXPECT_EQ(cl.error, "unknown option '--sped': did you mean --speed? (see --help)");
    cl = parse({"--telemtry-hz=30"});
    EXPECT_EQ(cl.error,
              "unknown option '--telemtry-hz=30': did you mean --telemetry-hz? (see --help)");
    cl = parse({"--tele", "30"});  // an abbreviation of one option only
    EXPECT_EQ(cl.error, "unknown option '--tele': did you mean --telemetry-hz? (see --help)");
    cl = parse({"--help", "--no-blackbx"});  // a typo beside --help is still refused
    ASSERT_EQ(cl.action, Action::Error);
    EXPECT_EQ(cl.error, "unknown option '--no-blackbx': did you mean --no-blackbox? (see --help)");
    cl = parse({"--bogus"});  // nothing near: no guess
    EXPECT_EQ(cl.error, "unknown option '--bogus' (see --help)");
}

// Every range the hand-written parser enforced, refused by the options' check functions.
TEST(Options, ValuesOutOfRangeAreRefused) {
    struct Case {
        std::vector<std::string> args;
        std::string error;
    };
    for (const auto& c : {
             Case{{"--telemetry-hz", "500"},
                  "--telemetry-hz: must be from 20 to 200 Hz (RLLC requires >= 20 Hz)"},
             Case{{"--telemetry-hz", "19.9"},
                  "--telemetry-hz: must be from 20 to 200 Hz (RLLC requires >= 20 Hz)"},
             Case{{"--sim", "--speed", "1001"},
                  "--speed: expected a factor from 0 to 1000, or max, got '1001'"},
             Case{{"--duration", "2e7"}, "--duration: must be more than 0 s (and at most 1e7 s)"},
             Case{{"--max-clients", "1025"},
                  "--max-clients: must be a whole number from 1 to 1024"},
             Case{{"--idle-timeout", "86401"},
                  "--idle-timeout: must be 0 (off) or from 5 to 86400 s"},
             Case{{"--slam-delay", "1000.5"}, "--slam-delay: must be from 0 to 1000 ms"},
             Case{{"--low-battery", "100"},
                  "--low-battery: must be more than 8 % (the critical level) and below 100 %"},
             Case{{"--sim", "--battery", "0"}, "--battery: must be from 0 to 100 %"},
             Case{{"--telemetry-hz", "inf"}, "--telemetry-hz: 'inf' is not a number"},
             Case{{"--controller", "pid"}, "--controller: pid not in {kestrel,thesis}"},
             Case{{"--slam-timing", "fast"},
                  "--slam-timing: fast not in {auto,realtime,deterministic,lockstep}"},
         }) {
        const auto cl = parse(c.args);
        EXPECT_EQ(cl.action, Action::Error) << c.args.back();
        EXPECT_EQ(cl.error, c.error);
    }
    // The limits themselves are accepted.
    const auto cl = parse({"--sim", "--telemetry-hz", "200", "--speed", "1000", "--max-clients",
                           "1024", "--idle-timeout", "5", "--slam-delay", "0", "--battery", "100",
                           "--duration", "1e7"});
    ASSERT_EQ(cl.action, Action::Run) << cl.error;
    EXPECT_EQ(cl.options.telemetry_hz, 200.0);
    EXPECT_EQ(cl.options.sim_speed, 1000.0);
    EXPECT_EQ(cl.options.max_clients, 1024u);
    EXPECT_EQ(cl.options.duration_s, 1e7);
}

TEST(Options, RepeatedOptionsAsBefore) {
    const auto cl = parse({"--sim", "pit", "--seed", "3", "--seed", "4", "--fault",
                           "sonar:timeout:30", "--fault=imu:freeze:2", "--log-level", "debug"});
    ASSERT_EQ(cl.action, Action::Run) << cl.error;
    EXPECT_EQ(cl.options.sim_scenario, "pit");
    EXPECT_EQ(cl.options.sim_seed, 4u);  // the last one wins
    ASSERT_EQ(cl.options.sim_faults.size(), 2u);
    EXPECT_EQ(cl.options.sim_faults[1].sensor, sim::SensorId::Imu);
    EXPECT_EQ(cl.options.sim_faults[1].at, 2.0);
    EXPECT_EQ(cl.options.log_level, server::LogLevel::Debug);
    // One value per --fault: a second word is an argument of its own.
    EXPECT_EQ(parse({"--sim", "--fault", "sonar:timeout:30", "imu:freeze:2"}).error,
              "unexpected argument 'imu:freeze:2' (options start with --; see --help)");
}

// The generated help lists every option with its value name, and keeps the units and defaults.
TEST(Options, HelpListsEveryOption) {
    const std::string usage = usageText();
    EXPECT_EQ(usage.rfind("The Kestrel onboard daemon", 0), 0u) << usage;
    EXPECT_NE(usage.find("Usage: kestrel-onboard [OPTIONS]"), std::string::npos) << usage;
    for (const char* opt : {"--listen ADDR:PORT",
                            "--key-file PATH",
                            "--tls",
                            "--tls-cert PATH",
                            "--tls-key PATH",
                            "--allow-plain-remote",
                            "--sim [SCENARIO]",
                            "--through-devices",
                            "--device-fault DEVICE:KIND:AT:DURATION",
                            "--lidar scip2:PATH|scip2:tcp:HOST[:PORT]",
                            "--imu xbus:PATH[:BAUD]",
                            "--sonar srf02:PATH[:ADDRESS]",
                            "--fc mavlink:PATH[:BAUD]|mavlink:udp:ADDR:PORT",
                            "--fc-key FILE",
                            "--vehicle FILE",
                            "--seed N",
                            "--sensors simple|honest",
                            "--speed X|max",
                            "--fault SENSOR:KIND:AT",
                            "--duration SECONDS",
                            "--telemetry-hz HZ",
                            "--max-clients N",
                            "--idle-timeout S",
                            "--controller MODE",
                            "--slam MODE",
                            "--slam-timing T",
                            "--slam-delay MS",
                            "--mission FILE",
                            "--headless",
                            "--report FILE",
                            "--link-loss-land S",
                            "--low-battery PERCENT",
                            "--battery PERCENT",
                            "--blackbox DIR",
                            "--no-blackbox",
                            "--record-raw",
                            "--log-level LEVEL",
                            "-h,--help",
                            "--version"}) {
        EXPECT_NE(usage.find(std::string("  ") + opt), std::string::npos) << opt;
    }
    for (const char* line :
         {"TEL broadcast rate, 20 to 200 Hz (default 25).",
          "(default 127.0.0.1:1300; port 0 = any free port; IPv6 as [::1]:1300).",
          "RLLC connections served at once, 1 to 1024 (default 72); more get",
          "lands; TAKEOFF is refused at or below it (default 20; critical: 8 %,",
          "Exit status: 0 after a clean shutdown"}) {
        EXPECT_NE(usage.find(line), std::string::npos) << line;
    }
}

TEST(Options, NoHomeNeedsAKeyFile) {
    auto cl = parse({}, std::nullopt);
    EXPECT_EQ(cl.action, Action::Error);
    EXPECT_NE(cl.error.find("--key-file"), std::string::npos);
    cl = parse({"--key-file", "/tmp/k"}, std::nullopt);
    EXPECT_EQ(cl.action, Action::Run);
}

}  // namespace
}  // namespace kestrel::daemon
