#include "options.h"

#include <boost/asio/ip/address.hpp>
#include <charconv>
#include <cmath>

#include "kestrel/cli/parse_arguments.h"
#include "kestrel/protocol/message.h"
#include "options_app.h"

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

std::optional<std::uint64_t> parseSeed(std::string_view text) {
    if (text.empty() || text.size() > 19) return std::nullopt;
    std::uint64_t v = 0;
    for (const char c : text) {
        if (c < '0' || c > '9') return std::nullopt;
        v = v * 10 + static_cast<std::uint64_t>(c - '0');
    }
    return v;
}

std::optional<FaultOption> parseFaultOption(std::string_view text, std::string* error) {
    const auto c1 = text.find(':');
    const auto c2 = c1 == std::string_view::npos ? c1 : text.find(':', c1 + 1);
    if (c2 == std::string_view::npos || text.find(':', c2 + 1) != std::string_view::npos) {
        *error = "expected SENSOR:KIND:AT, e.g. sonar:timeout:30";
        return std::nullopt;
    }
    FaultOption f;
    const auto sensor = sim::parseSensor(text.substr(0, c1));
    if (!sensor) {
        *error = "unknown sensor (lidar|imu|sonar|baro|dosimeter|battery)";
        return std::nullopt;
    }
    const auto kind = sim::parseFault(text.substr(c1 + 1, c2 - c1 - 1));
    if (!kind) {
        *error = "unknown fault kind (timeout|freeze|garbage)";
        return std::nullopt;
    }
    const auto at = rllc::parseNumber(text.substr(c2 + 1));
    if (!at || *at < 0) {
        *error = "AT must be a simulation time >= 0 s";
        return std::nullopt;
    }
    f.sensor = *sensor;
    f.kind = *kind;
    f.at = *at;
    return f;
}

CommandLine parseCommandLine(const std::vector<std::string>& args,
                             const std::optional<std::string>& home) {
    CommandLine cl;
    Options& o = cl.options;
    const auto app = makeOptionsApp(o);
    const auto outcome = cli::parseArguments(*app, args);
    if (outcome.kind == cli::ParseOutcome::Kind::Error) return failure(outcome.error);
    if (outcome.kind == cli::ParseOutcome::Kind::Help) cl.action = CommandLine::Action::Help;
    if (cl.action == CommandLine::Action::Run && app->count("--version") > 0)
        cl.action = CommandLine::Action::Version;
    const bool seen_sim_only = app->count("--seed") + app->count("--speed") +
                                   app->count("--sensors") + app->count("--battery") >
                               0;
    if (cl.action != CommandLine::Action::Run) return cl;
    if (!o.sim_scenario && (seen_sim_only || !o.sim_faults.empty() || o.report)) {
        return failure("--seed, --speed, --sensors, --battery, --fault and --report need --sim");
    }
    if (!o.sim_scenario && o.mission && !o.devices.any()) {
        return failure(
            "--mission needs --sim, or devices with a flight controller (--fc, or \"fc\" in "
            "--vehicle)");
    }
    if (o.through_devices && !o.sim_scenario) return failure("--through-devices needs --sim");
    if (!o.device_faults.empty() && !o.through_devices)
        return failure("--device-fault needs --through-devices");
    if (o.through_devices && o.sim_speed != 1.0) {
        return failure(
            "--through-devices runs in real time (the drivers' timeouts are wall-clock): "
            "leave --speed out or give 1");
    }
    if (o.sim_scenario && o.devices.any()) {
        return failure(
            "--lidar, --imu, --sonar, --fc and --vehicle name real devices: not with --sim (use "
            "--through-devices to fly the simulator through the drivers)");
    }
    if (o.record_raw && !o.through_devices && !o.devices.any()) {
        return failure(
            "--record-raw records the devices' bytes: it needs devices (--lidar, --imu, --sonar "
            "or --vehicle) or --sim with --through-devices");
    }
    if (o.record_raw && !o.blackbox)
        return failure("--record-raw records into the black box: not with --no-blackbox");
    if (o.devices.fc_key && !o.devices.fc && !o.devices.vehicle_file) {
        return failure(
            "--fc-key signs the flight controller's link: it needs --fc (or \"fc\" in --vehicle)");
    }
    if (o.devices.any() && o.mission && !o.devices.fc && !o.devices.vehicle_file) {
        return failure(
            "--mission on devices needs a flight controller (--fc mavlink:PATH, or \"fc\" in "
            "--vehicle), or --sim");
    }
    if (o.headless && !o.mission) {
        return failure(
            "--headless needs --mission (with no server and no mission there is "
            "nothing to do)");
    }
    if (o.key_file.empty()) {
        if (!home || home->empty()) {
            return failure("$HOME is not set; name the key with --key-file PATH");
        }
        o.key_file = *home + "/.config/kestrel/rllc.key";
    }
    if (!o.tls && (!o.tls_cert.empty() || !o.tls_key.empty())) {
        return failure("--tls-cert and --tls-key need --tls");
    }
    if (o.tls) {
        // Beside the RLLC key: one private directory holds the daemon's secrets.
        const auto slash = o.key_file.rfind('/');
        const std::string dir = slash == std::string::npos ? "" : o.key_file.substr(0, slash + 1);
        if (o.tls_cert.empty()) o.tls_cert = dir + "tls-cert.pem";
        if (o.tls_key.empty()) o.tls_key = dir + "tls-key.pem";
    }
    if (!o.headless && !o.tls && !o.allow_plain_remote) {
        boost::system::error_code ec;
        const auto address = boost::asio::ip::make_address(o.listen.host, ec);
        if (ec || !address.is_loopback()) {
            return failure("--listen " + o.listen.host +
                           " is not a loopback address: plain RLLC there lets anyone on the "
                           "network read the telemetry and inject lines into a logged-in "
                           "session; use --tls (stations pin the certificate), or "
                           "--allow-plain-remote on a link you trust (SECURITY.md)");
        }
    }
    return cl;
}

std::string usageText() {
    Options unused;
    return makeOptionsApp(unused)->help();
}

}  // namespace kestrel::daemon
