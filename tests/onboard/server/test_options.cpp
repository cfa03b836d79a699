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
    EXPECT_NE(cl.error.find("--blackbox needs a directory"), std::string::npos) << cl.error;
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
        Bad{{"--listen"}, "--listen needs"}, Bad{{"--listen", "1300"}, "expected ADDR:PORT"},
        Bad{{"--listen", "localhost:1300"}, "not a numeric IP address"},
        Bad{{"--listen", "127.0.0.1:70000"}, "0 to 65535"},
        Bad{{"--listen", "127.0.0.1:"}, "0 to 65535"},
        Bad{{"--listen", "127.0.0.1:12x"}, "0 to 65535"},
        Bad{{"--listen", "::1:1300"}, "[ADDR]:PORT"},
        Bad{{"--key-file"}, "--key-file needs a path"},
        Bad{{"--key-file="}, "--key-file needs a path"}, Bad{{"--duration", "abc"}, "not a number"},
        Bad{{"--duration", "0"}, "more than 0 s"}, Bad{{"--duration", "-3"}, "more than 0 s"},
        Bad{{"--duration"}, "needs a value"}, Bad{{"--telemetry-hz", "10"}, "20 to 200 Hz"},
        Bad{{"--telemetry-hz", "500"}, "20 to 200 Hz"},
        Bad{{"--log-level", "loud"}, "expected debug|info|warning|error"},
        Bad{{"--help=yes"}, "takes no value"}, Bad{{"--sim="}, "needs a scenario"},
        Bad{{"--max-clients", "0"}, "1 to 1024"}, Bad{{"--max-clients", "2.5"}, "1 to 1024"},
        Bad{{"--max-clients", "5000"}, "1 to 1024"},
        Bad{{"--idle-timeout", "2"}, "0 (off) or from 5 to 86400 s"},
        Bad{{"--idle-timeout", "-1"}, "0 (off) or from 5 to 86400 s"},
        Bad{{"--idle-timeout"}, "needs a value"}));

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

TEST(Options, NoHomeNeedsAKeyFile) {
    auto cl = parse({}, std::nullopt);
    EXPECT_EQ(cl.action, Action::Error);
    EXPECT_NE(cl.error.find("--key-file"), std::string::npos);
    cl = parse({"--key-file", "/tmp/k"}, std::nullopt);
    EXPECT_EQ(cl.action, Action::Run);
}

}  // namespace
}  // namespace kestrel::daemon
