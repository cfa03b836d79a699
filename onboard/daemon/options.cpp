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
    bool seen_sim_only = false;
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
        } else if (name == "--tls") {
            if (inline_value) return failure("--tls takes no value");
            o.tls = true;
        } else if (name == "--tls-cert" || name == "--tls-key") {
            const auto v = value();
            if (!v || v->empty()) return failure(name + " needs a path");
            (name == "--tls-cert" ? o.tls_cert : o.tls_key) = *v;
        } else if (name == "--allow-plain-remote") {
            if (inline_value) return failure("--allow-plain-remote takes no value");
            o.allow_plain_remote = true;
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
        } else if (name == "--max-clients") {
            std::string error;
            const auto n = number("--max-clients", value(), &error);
            if (!n) return failure(error);
            if (!(*n >= 1 && *n <= 1024) || std::floor(*n) != *n) {
                return failure("--max-clients must be a whole number from 1 to 1024");
            }
            o.max_clients = static_cast<std::size_t>(*n);
        } else if (name == "--idle-timeout") {
            std::string error;
            const auto s = number("--idle-timeout", value(), &error);
            if (!s) return failure(error);
            // Below 5 s a client that follows RLLC.md §6 (PING after 5 s of silence) is cut off.
            if (!(*s == 0 || (*s >= 5 && *s <= 86400))) {
                return failure("--idle-timeout must be 0 (off) or from 5 to 86400 s");
            }
            o.idle_timeout_s = *s;
        } else if (name == "--telemetry-hz") {
            std::string error;
            const auto hz = number("--telemetry-hz", value(), &error);
            if (!hz) return failure(error);
            if (*hz < kMinTelemetryHz || *hz > kMaxTelemetryHz) {
                return failure("--telemetry-hz must be from 20 to 200 Hz (RLLC requires >= 20 Hz)");
            }
            o.telemetry_hz = *hz;
        } else if (name == "--seed") {
            seen_sim_only = true;
            const auto v = value();
            if (!v) return failure("--seed needs a whole number");
            const auto seed = parseSeed(*v);
            if (!seed) return failure("--seed '" + *v + "': expected a whole number >= 0");
            o.sim_seed = *seed;
        } else if (name == "--sensors") {
            seen_sim_only = true;
            const auto v = value();
            if (!v || (*v != "simple" && *v != "honest"))
                return failure("--sensors needs simple or honest" +
                               (v ? ", got '" + *v + "'" : std::string()));
            o.sim_sensors = *v;
        } else if (name == "--speed") {
            seen_sim_only = true;
            const auto v = value();
            if (!v) return failure("--speed needs a factor (e.g. 1, 10) or max");
            if (*v == "max") {
                o.sim_speed = std::nullopt;
            } else {
                const auto x = rllc::parseNumber(*v);
                if (!x || !(*x > 0) || *x > 1000) {
                    return failure("--speed '" + *v +
                                   "': expected a factor from 0 to 1000, or max");
                }
                o.sim_speed = *x;
            }
        } else if (name == "--fault") {
            const auto v = value();
            if (!v) return failure("--fault needs SENSOR:KIND:AT (e.g. sonar:timeout:30)");
            std::string error;
            const auto fault = parseFaultOption(*v, &error);
            if (!fault) return failure("--fault '" + *v + "': " + error);
            o.sim_faults.push_back(*fault);
        } else if (name == "--record-raw") {
            if (inline_value) return failure("--record-raw takes no value");
            o.record_raw = true;
        } else if (name == "--through-devices") {
            if (inline_value) return failure("--through-devices takes no value");
            o.through_devices = true;
        } else if (name == "--device-fault") {
            const auto v = value();
            if (!v || v->empty()) {
                return failure(
                    "--device-fault needs DEVICE:KIND:AT:DURATION (e.g. imu:unplug:20:2)");
            }
            o.device_faults.push_back(*v);
        } else if (name == "--lidar" || name == "--imu" || name == "--sonar" || name == "--fc" ||
                   name == "--vehicle") {
            const auto v = value();
            if (!v || v->empty()) {
                return failure(
                    name + (name == "--vehicle"
                                ? " needs a vehicle file"
                                : " needs a device, e.g. " +
                                      std::string(name == "--lidar" ? "scip2:/dev/ttyACM0"
                                                  : name == "--imu" ? "xbus:/dev/ttyUSB0"
                                                  : name == "--fc"  ? "mavlink:/dev/ttyAMA0:921600"
                                                                    : "srf02:/dev/ttyUSB1")));
            }
            auto& slot = name == "--lidar"   ? o.devices.lidar
                         : name == "--imu"   ? o.devices.imu
                         : name == "--sonar" ? o.devices.sonar
                         : name == "--fc"    ? o.devices.fc
                                             : o.devices.vehicle_file;
            slot = *v;
        } else if (name == "--fc-key") {
            const auto v = value();
            if (!v || v->empty()) return failure("--fc-key needs the signing key file");
            o.devices.fc_key = *v;
        } else if (name == "--controller" || name == "--slam") {
            const auto v = value();
            if (!v || (*v != "kestrel" && *v != "thesis")) {
                return failure(name + " needs kestrel or thesis");
            }
            (name == "--controller" ? o.controller : o.slam_mode) = *v;
        } else if (name == "--slam-timing") {
            const auto v = value();
            if (!v ||
                (*v != "auto" && *v != "realtime" && *v != "deterministic" && *v != "lockstep")) {
                return failure("--slam-timing needs auto, realtime, deterministic or lockstep");
            }
            o.slam_timing = *v;
        } else if (name == "--slam-delay") {
            std::string error;
            const auto v = number("--slam-delay", value(), &error);
            if (!v) return failure(error);
            if (!(*v >= 0) || *v > 1000) return failure("--slam-delay must be from 0 to 1000 ms");
            o.slam_delay_ms = *v;
        } else if (name == "--link-loss-land") {
            std::string error;
            const auto v = number("--link-loss-land", value(), &error);
            if (!v) return failure(error);
            if (!(*v >= 0) || *v > 3600) {
                return failure("--link-loss-land must be from 0 to 3600 s");
            }
            o.link_loss_land_s = *v;
        } else if (name == "--low-battery") {
            std::string error;
            const auto v = number("--low-battery", value(), &error);
            if (!v) return failure(error);
            if (!(*v > 8) || *v >= 100) {
                return failure(
                    "--low-battery must be more than 8 % (the critical level) and "
                    "below 100 %");
            }
            o.low_battery_percent = *v;
        } else if (name == "--battery") {
            seen_sim_only = true;
            std::string error;
            const auto v = number("--battery", value(), &error);
            if (!v) return failure(error);
            if (!(*v > 0) || *v > 100) return failure("--battery must be from 0 to 100 %");
            o.battery_start_percent = *v;
        } else if (name == "--mission") {
            const auto v = value();
            if (!v || v->empty()) return failure("--mission needs a mission file");
            o.mission = *v;
        } else if (name == "--report") {
            const auto v = value();
            if (!v || v->empty()) return failure("--report needs a file path");
            o.report = *v;
        } else if (name == "--blackbox") {
            const auto v = value();
            if (!v || v->empty()) return failure("--blackbox needs a directory");
            o.blackbox_dir = *v;
        } else if (name == "--no-blackbox") {
            if (inline_value) return failure("--no-blackbox takes no value");
            o.blackbox = false;
        } else if (name == "--headless") {
            if (inline_value) return failure("--headless takes no value");
            o.headless = true;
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
    return R"(Usage: kestrel-onboard [OPTIONS]

The Kestrel onboard daemon: serves RLLC (protocol/RLLC.md) to the ground station.

Options:
  --listen ADDR:PORT    listen on this numeric address and TCP port
                        (default 127.0.0.1:1300; port 0 = any free port; IPv6 as [::1]:1300).
                        Once listening, prints exactly one line `listening ADDR:PORT` on stdout.
  --key-file PATH       the shared RLLC key (default $HOME/.config/kestrel/rllc.key). A missing
                        file is created with a random key, mode 0600 (its directory with 0700);
                        a key file readable or writable by group or others is refused (exit 2).
                        SIGHUP re-reads it (key rotation): new logins need the new key,
                        sessions logged in stay; an unreadable file keeps the old key.
  --tls                 serve RLLC over TLS 1.3 (the RLLC login still runs inside it). The
                        station pins the certificate's SHA-256 fingerprint, which the daemon
                        logs at start ("TLS certificate SHA-256 fingerprint ...").
  --tls-cert PATH       the TLS certificate (PEM; default tls-cert.pem beside the key file).
  --tls-key PATH        its private key (PEM, mode 0600 like the key file; default
                        tls-key.pem beside the key file). When both files are missing, a
                        self-signed P-256 certificate and key are generated.
  --allow-plain-remote  accept a non-loopback --listen address without --tls. Without it,
                        plain TCP is refused there (exit 2): anyone on the path could read
                        and inject RLLC lines.
  --sim [SCENARIO]      run the built-in simulator in SCENARIO: a built-in name (arena, pit,
                        hall, auditorium, workshop, chimney, sellafield, doorway) or a scenario file
                        (resources/scenarios/FORMAT.md). Default scenario: arena.
                        Without --sim and without devices (below) the vehicle is reported
                        landed and idle (TEL source=none) and a warning says so.
  --through-devices     with --sim: the simulated LiDAR, IMU and sonar speak SCIP 2.0, Xbus and
                        SRF02 on pseudo-terminals and are read back through the real drivers;
                        real time only (the drivers' timeouts are wall-clock).
  --device-fault DEVICE:KIND:AT:DURATION
                        with --through-devices: a byte-level fault on an emulated device from
                        simulation time AT for DURATION s. DEVICE lidar|imu|sonar, KIND
                        corrupt|split|merge|stop|garbage|wrong-baud|unplug. Repeatable.
  --lidar scip2:PATH|scip2:tcp:HOST[:PORT]
                        a Hokuyo SCIP 2.0 LiDAR (UTM-30LX) on USB (/dev/ttyACM0) or Ethernet
                        (port 10940 by default).
  --imu xbus:PATH[:BAUD]
                        an XSens MTi on a serial adapter, 115200 (default) to 921600 baud.
  --sonar srf02:PATH[:ADDRESS]
                        a Devantech SRF02 in serial mode (9600 8N2), address 0 to 15 (default 0).
  --fc mavlink:PATH[:BAUD]|mavlink:udp:ADDR:PORT
                        a PX4 or ArduPilot flight controller over MAVLink 2: a serial port
                        (921600 baud by default) or UDP (listen on ADDR:PORT, reply to the
                        sender). It flies Kestrel's attitude targets in OFFBOARD (PX4) or
                        GUIDED_NOGPS (ArduPilot) and gives the barometer and the battery.
  --fc-key FILE         MAVLink 2 message signing on the --fc link: the 32-byte secret key, raw
                        or as 64 hex digits, in a file only its owner may read.
  --vehicle FILE        the devices and the LiDAR's mount as JSON (README: wiring real
                        sensors); --lidar/--imu/--sonar/--fc replace the file's ports. With
                        devices the sensors, SLAM, map and checklist run; without --fc there is
                        no flight controller, so TAKEOFF is refused.
  --seed N              simulator seed, a whole number (default 1): the same seed gives the
                        same sensor noise, gusts and frames.
  --sensors simple|honest  every simulated sensor's error model, overriding the scenario's
                        `sensors` directive: simple (white noise) or honest (the datasheet
                        biases, vibration, cone and dropouts: onboard/sim/physics/README.md).
  --speed X|max         simulation speed: X times real time (default 1), or max = as fast as
                        the machine allows.
  --fault SENSOR:KIND:AT  inject a simulated sensor fault at simulation time AT (s); SENSOR is
                        lidar|imu|sonar|baro|dosimeter|battery, KIND timeout|freeze|garbage. Repeatable.
                        At run time: RLLC `FAULT <sensor> <kind> [at]`.
  --duration SECONDS    run this long, then shut down cleanly and print a summary on stderr
                        (default: until SIGINT or SIGTERM).
  --telemetry-hz HZ     TEL broadcast rate, 20 to 200 Hz (default 25).
  --max-clients N       RLLC connections served at once, 1 to 1024 (default 72); more get
                        ERR busy. Logins in progress are limited too (16, 4 per address).
  --idle-timeout S      close a session that sent no line for S seconds (ERR busy), 5 to
                        86400; 0 = off (default). Clients keep alive with PING (RLLC.md §6).
  --controller MODE     flight controller: kestrel (default) or thesis (the seed's PID
                        structure, for comparison).
  --slam MODE           SLAM: kestrel (default) or thesis (the seed's algorithm).
  --slam-timing T       SLAM's own thread: auto (default: realtime when paced with the
                        server, deterministic at --speed max and with --headless), realtime
                        (never waits; the newest scan wins), deterministic (waits for a fix
                        that is due: the same seed gives the same flight) or lockstep (no SLAM
                        thread, the reference).
  --slam-delay MS       SLAM starved on purpose: every scan match takes this much longer
                        (default 0), as on a slow or loaded companion computer; with
                        --slam-timing realtime the fixes come late and scans are dropped.
  --mission FILE        fly a mission script (RLLC commands plus WAIT; see
                        resources/missions/) through the same dispatcher as the link, as the
                        pilot; the daemon stops once it is done and the vehicle has landed
                        (needs --sim, or devices with a flight controller: --fc). The first
                        command waits until the vehicle is ready.
  --headless            with --mission: run without the RLLC server and print the flight's
                        summary (the seed's Table 7.1) on stdout.
  --report FILE         write the flight's figures as JSON (needs --sim).
  --link-loss-land S    link loss (no pilot connected while airborne, no mission running): hold
                        at once, land after S seconds unless a pilot sends a command (default 30).
  --low-battery PERCENT at this state of charge the vehicle returns to the take-off point and
                        lands; TAKEOFF is refused at or below it (default 20; critical: 8 %,
                        land at once).
  --battery PERCENT     the simulated battery's charge at start (default 100; needs --sim).
  --blackbox DIR        where the black box writes one crash-safe log per flight
                        (protocol/BLACKBOX.md; default $HOME/.local/share/kestrel/blackbox).
                        Simulation only for now.
  --no-blackbox         record nothing.
  --record-raw          also record every device's raw bytes in the black box (stream raw:
                        each chunk read or written, with its arrival time; BLACKBOX.md §4.3),
                        so kestrel-tool decode/export and slam-eval --log --from-raw can
                        replay the flight's sensors exactly. Needs devices (--lidar, ...) or --sim
                        with --through-devices; about 140 kB/s more log with all three.
  --log-level LEVEL     stderr log threshold: debug, info, warning or error (default info).
  --help                print this help and exit.
  --version             print the version and exit.

Values may also be given as --option=value. Exit status: 0 after a clean shutdown (or a completed
mission), 1 when the daemon cannot run (e.g. the address is in use) or a mission failed, 2 for
bad options, a refused key file, or a scenario or mission file that does not load.
)";
}

}  // namespace kestrel::daemon
