#include "options.h"

#include <boost/asio/ip/address.hpp>
#include <charconv>
#include <cmath>

#include "kestrel/protocol/message.h"

namespace kestrel::daemon {
namespace {

CommandLine failure(std::string error) {
    CommandLine cl;
    cl.action = CommandLine::Action::Error;
    cl.error = std::move(error);
    return cl;
}

}  // namespace

std::optional<ListenAddress> parseListenAddress(std::string_view text, std::string* error) {
    auto fail = [&](std::string why) -> std::optional<ListenAddress> {
        if (error) *error = "--listen '" + std::string(text) + "': " + why;
        return std::nullopt;
    };
    std::string_view host;
    std::string_view port;
    if (!text.empty() && text.front() == '[') {
        const auto close = text.find(']');
        if (close == std::string_view::npos || close + 1 >= text.size() || text[close + 1] != ':') {
            return fail("expected [IPV6]:PORT");
        }
        host = text.substr(1, close - 1);
        port = text.substr(close + 2);
    } else {
        const auto colon = text.rfind(':');
        if (colon == std::string_view::npos) return fail("expected ADDR:PORT");
        host = text.substr(0, colon);
        port = text.substr(colon + 1);
        if (host.find(':') != std::string_view::npos) return fail("write IPv6 as [ADDR]:PORT");
    }
    if (host.empty()) return fail("missing address");
    boost::system::error_code ec;
    const auto address = boost::asio::ip::make_address(std::string(host), ec);
    if (ec) return fail("'" + std::string(host) + "' is not a numeric IP address");
    unsigned value = 0;
    const auto [end, err] = std::from_chars(port.data(), port.data() + port.size(), value);
    if (port.empty() || err != std::errc() || end != port.data() + port.size() || value > 65535) {
        return fail("port must be a number from 0 to 65535");
    }
    ListenAddress out;
    out.host = address.to_string();
    out.port = static_cast<std::uint16_t>(value);
    return out;
}

CommandLine parseCommandLine(const std::vector<std::string>& args,
                             const std::optional<std::string>& home) {
    CommandLine cl;
    Options& o = cl.options;
    for (std::size_t i = 0; i < args.size(); ++i) {
        std::string name = args[i];
        std::optional<std::string> inline_value;
        if (name.rfind("--", 0) == 0) {
            const auto eq = name.find('=');
            if (eq != std::string::npos) {
                inline_value = name.substr(eq + 1);
                name.resize(eq);
            }
        } else {
            return failure("unexpected argument '" + name +
                           "' (options start with --; see --help)");
        }
        // The option's value: after '=' or the next argument.
        auto value = [&]() -> std::optional<std::string> {
            if (inline_value) return inline_value;
            if (i + 1 < args.size()) return args[++i];
            return std::nullopt;
        };
        auto number = [&](std::string_view option, const std::optional<std::string>& v,
                          std::string* error) -> std::optional<double> {
            if (!v) {
                *error = std::string(option) + " needs a value";
                return std::nullopt;
            }
            const auto parsed = rllc::parseNumber(*v);
            if (!parsed) *error = std::string(option) + " '" + *v + "' is not a number";
            return parsed;
        };

        if (name == "--help" || name == "-h") {
            if (inline_value) return failure("--help takes no value");
            cl.action = CommandLine::Action::Help;
        } else if (name == "--version") {
            if (inline_value) return failure("--version takes no value");
            if (cl.action == CommandLine::Action::Run) cl.action = CommandLine::Action::Version;
        } else if (name == "--listen") {
            const auto v = value();
            if (!v) return failure("--listen needs ADDR:PORT");
            std::string error;
            const auto address = parseListenAddress(*v, &error);
            if (!address) return failure(error);
            o.listen = *address;
        } else if (name == "--key-file") {
            const auto v = value();
            if (!v || v->empty()) return failure("--key-file needs a path");
            o.key_file = *v;
        } else if (name == "--sim") {
            // The scenario is optional: take the next argument unless it is another option.
            if (inline_value) {
                if (inline_value->empty()) return failure("--sim= needs a scenario name");
                o.sim_scenario = *inline_value;
            } else if (i + 1 < args.size() && args[i + 1].rfind("-", 0) != 0) {
                o.sim_scenario = args[++i];
            } else {
                o.sim_scenario = std::string(kDefaultScenario);
            }
        } else if (name == "--duration") {
            std::string error;
            const auto d = number("--duration", value(), &error);
            if (!d) return failure(error);
            if (!(*d > 0) || *d > 1e7) {
                return failure("--duration must be more than 0 s (and at most 1e7 s)");
            }
            o.duration_s = *d;
        } else if (name == "--telemetry-hz") {
            std::string error;
            const auto hz = number("--telemetry-hz", value(), &error);
            if (!hz) return failure(error);
            if (*hz < kMinTelemetryHz || *hz > kMaxTelemetryHz) {
                return failure("--telemetry-hz must be from 20 to 200 Hz (RLLC requires >= 20 Hz)");
            }
            o.telemetry_hz = *hz;
        } else if (name == "--log-level") {
            const auto v = value();
            if (!v) return failure("--log-level needs debug|info|warning|error");
            const auto level = server::logLevelFromString(*v);
            if (!level) {
                return failure("--log-level '" + *v + "': expected debug|info|warning|error");
            }
            o.log_level = *level;
        } else {
            return failure("unknown option '" + name + "' (see --help)");
        }
    }
    if (cl.action != CommandLine::Action::Run) return cl;
    if (o.key_file.empty()) {
        if (!home || home->empty()) {
            return failure("$HOME is not set; name the key with --key-file PATH");
        }
        o.key_file = *home + "/.config/kestrel/rllc.key";
    }
    return cl;
}

std::string usageText() {
    return R"(Usage: kestrel-onboard [OPTIONS]

The Kestrel onboard daemon: serves RLLC (protocol/RLLC.md) to the ground station.

Options:
  --listen ADDR:PORT    listen on this numeric address and TCP port
                        (default 127.0.0.1:1300; port 0 = any free port; IPv6 as [::1]:1300).
                        Once listening, prints exactly one line `listening ADDR:PORT` on stdout.
  --key-file PATH       the shared RLLC key (default $HOME/.config/kestrel/rllc.key). A missing
                        file is created with a random key, mode 0600 (its directory with 0700);
                        a key file readable or writable by group or others is refused (exit 2).
  --sim [SCENARIO]      run with the built-in simulator (scenario default: "default").
                        The simulator is not built into this daemon yet: the vehicle is then
                        reported landed and idle (TEL source=none) and a warning says so.
  --duration SECONDS    run this long, then shut down cleanly and print a summary on stderr
                        (default: until SIGINT or SIGTERM).
  --telemetry-hz HZ     TEL broadcast rate, 20 to 200 Hz (default 25).
  --log-level LEVEL     stderr log threshold: debug, info, warning or error (default info).
  --help                print this help and exit.
  --version             print the version and exit.

Values may also be given as --option=value. Exit status: 0 after a clean shutdown, 1 when the
daemon cannot run (e.g. the address is in use), 2 for bad options or a refused key file.
)";
}

}  // namespace kestrel::daemon
