#include "options_app.h"

#include <cmath>
#include <string>

#include "kestrel/protocol/message.h"

namespace kestrel::daemon {
namespace {

// A check function for a number: RLLC's grammar, then `in_range`; `why` says the range.
CLI::Validator number(bool (*in_range)(double), std::string why) {
    return CLI::Validator(
        [in_range, why](std::string& value) -> std::string {
            const auto x = rllc::parseNumber(value);
            if (!x) return "'" + value + "' is not a number";
            if (!in_range(*x)) return why;
            return {};
        },
        "", "number");
}

// A check function for a path or spec given as an empty string (`--mission ""`).
CLI::Validator nonEmpty(std::string what) {
    return CLI::Validator(
        [what](std::string& value) -> std::string {
            return value.empty() ? "needs " + what : std::string();
        },
        "", "non-empty");
}

// An enumeration; its names are the value name in the help, so the check adds no description.
CLI::Validator oneOf(std::vector<std::string> names) {
    return CLI::IsMember(std::move(names)).description("");
}

// A number option stored as a double (or converted by `store`).
template <typename Store>
CLI::Option* addNumber(CLI::App& app, const std::string& name, const std::string& value_name,
                       CLI::Validator check, Store store, const std::string& help) {
    return app
        .add_option_function<std::string>(
            name, [store](const std::string& v) { store(*rllc::parseNumber(v)); }, help)
        ->type_name(value_name)
        ->check(std::move(check));
}

CLI::Option* addPath(CLI::App& app, const std::string& name, const std::string& value_name,
                     std::string& out, const std::string& what, const std::string& help) {
    return app.add_option(name, out, help)->type_name(value_name)->check(nonEmpty(what));
}

CLI::Option* addPath(CLI::App& app, const std::string& name, const std::string& value_name,
                     std::optional<std::string>& out, const std::string& what,
                     const std::string& help) {
    return app
        .add_option_function<std::string>(
            name, [&out](const std::string& v) { out = v; }, help)
        ->type_name(value_name)
        ->check(nonEmpty(what));
}

void addServerOptions(CLI::App& app, Options& o) {
    app.add_option_function<std::string>(
           "--listen",
           [&o](const std::string& v) {
               std::string error;
               const auto address = parseListenAddress(v, &error);
               if (!address) throw CLI::ValidationError(error);
               o.listen = *address;
           },
           "listen on this numeric address and TCP port\n"
           "(default 127.0.0.1:1300; port 0 = any free port; IPv6 as [::1]:1300).\n"
           "Once listening, prints exactly one line `listening ADDR:PORT` on stdout.")
        ->type_name("ADDR:PORT");
    addPath(app, "--key-file", "PATH", o.key_file, "a path",
            "the shared RLLC key (default $HOME/.config/kestrel/rllc.key). A missing\n"
            "file is created with a random key, mode 0600 (its directory with 0700);\n"
            "a key file readable or writable by group or others is refused (exit 2).\n"
            "SIGHUP re-reads it (key rotation): new logins need the new key,\n"
            "sessions logged in stay; an unreadable file keeps the old key.");
    app.add_flag("--tls", o.tls,
                 "serve RLLC over TLS 1.3 (the RLLC login still runs inside it). The\n"
                 "station pins the certificate's SHA-256 fingerprint, which the daemon\n"
                 "logs at start (\"TLS certificate SHA-256 fingerprint ...\").");
    addPath(app, "--tls-cert", "PATH", o.tls_cert, "a path",
            "the TLS certificate (PEM; default tls-cert.pem beside the key file).");
    addPath(app, "--tls-key", "PATH", o.tls_key, "a path",
            "its private key (PEM, mode 0600 like the key file; default\n"
            "tls-key.pem beside the key file). When both files are missing, a\n"
            "self-signed P-256 certificate and key are generated.");
    app.add_flag("--allow-plain-remote", o.allow_plain_remote,
                 "accept a non-loopback --listen address without --tls. Without it,\n"
                 "plain TCP is refused there (exit 2): anyone on the path could read\n"
                 "and inject RLLC lines.");
}

void addVehicleOptions(CLI::App& app, Options& o) {
    // The scenario is optional: CLI11 takes the next argument unless it is an option.
    app.add_option_function<std::string>(
           "--sim",
           [&o](const std::string& v) {
               o.sim_scenario = v.empty() ? std::string(kDefaultScenario) : v;
           },
           "run the built-in simulator in SCENARIO: a built-in name (arena, pit,\n"
           "hall, auditorium, workshop, chimney, sellafield, doorway) or a scenario file\n"
           "(resources/scenarios/FORMAT.md). Default scenario: arena.\n"
           "Without --sim and without devices (below) the vehicle is reported\n"
           "landed and idle (TEL source=none) and a warning says so.")
        ->expected(0, 1)
        ->type_name("[SCENARIO]");
    app.add_flag("--through-devices", o.through_devices,
                 "with --sim: the simulated LiDAR, IMU and sonar speak SCIP 2.0, Xbus and\n"
                 "SRF02 on pseudo-terminals and are read back through the real drivers;\n"
                 "real time only (the drivers' timeouts are wall-clock).");
    app.add_option("--device-fault", o.device_faults,
                   "with --through-devices: a byte-level fault on an emulated device from\n"
                   "simulation time AT for DURATION s. DEVICE lidar|imu|sonar, KIND\n"
                   "corrupt|split|merge|stop|garbage|wrong-baud|unplug. Repeatable.")
        ->type_name("DEVICE:KIND:AT:DURATION")
        ->expected(1)
        ->allow_extra_args(false)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
        ->check(nonEmpty("DEVICE:KIND:AT:DURATION (e.g. imu:unplug:20:2)"));
    // The specs themselves are read by device_options.h when the devices are opened.
    addPath(app, "--lidar", "scip2:PATH|scip2:tcp:HOST[:PORT]", o.devices.lidar,
            "a device, e.g. scip2:/dev/ttyACM0",
            "a Hokuyo SCIP 2.0 LiDAR (UTM-30LX) on USB (/dev/ttyACM0) or Ethernet\n"
            "(port 10940 by default).");
    addPath(app, "--imu", "xbus:PATH[:BAUD]", o.devices.imu, "a device, e.g. xbus:/dev/ttyUSB0",
            "an XSens MTi on a serial adapter, 115200 (default) to 921600 baud.");
    addPath(app, "--sonar", "srf02:PATH[:ADDRESS]", o.devices.sonar,
            "a device, e.g. srf02:/dev/ttyUSB1",
            "a Devantech SRF02 in serial mode (9600 8N2), address 0 to 15 (default 0).");
    addPath(app, "--fc", "mavlink:PATH[:BAUD]|mavlink:udp:ADDR:PORT", o.devices.fc,
            "a device, e.g. mavlink:/dev/ttyAMA0:921600",
            "a PX4 or ArduPilot flight controller over MAVLink 2: a serial port\n"
            "(921600 baud by default) or UDP (listen on ADDR:PORT, reply to the\n"
            "sender). It flies Kestrel's attitude targets in OFFBOARD (PX4) or\n"
            "GUIDED_NOGPS (ArduPilot) and gives the barometer and the battery.");
    addPath(app, "--fc-key", "FILE", o.devices.fc_key, "the signing key file",
            "MAVLink 2 message signing on the --fc link: the 32-byte secret key, raw\n"
            "or as 64 hex digits, in a file only its owner may read.");
    addPath(app, "--vehicle", "FILE", o.devices.vehicle_file, "a vehicle file",
            "the devices and the LiDAR's mount as JSON (README: wiring real\n"
            "sensors); --lidar/--imu/--sonar/--fc replace the file's ports. With\n"
            "devices the sensors, SLAM, map and checklist run; without --fc there is\n"
            "no flight controller, so TAKEOFF is refused.");
}

void addSimulatorOptions(CLI::App& app, Options& o) {
    app.add_option_function<std::string>(
           "--seed", [&o](const std::string& v) { o.sim_seed = *parseSeed(v); },
           "simulator seed, a whole number (default 1): the same seed gives the\n"
           "same sensor noise, gusts and frames.")
        ->type_name("N")
        ->check(CLI::Validator(
            [](std::string& v) -> std::string {
                return parseSeed(v) ? std::string()
                                    : "expected a whole number >= 0, got '" + v + "'";
            },
            "", "seed"));
    app.add_option("--sensors", o.sim_sensors,
                   "every simulated sensor's error model, overriding the scenario's\n"
                   "`sensors` directive: simple (white noise) or honest (the datasheet\n"
                   "biases, vibration, cone and dropouts: onboard/sim/physics/README.md).")
        ->type_name("simple|honest")
        ->check(oneOf({"simple", "honest"}));
    app.add_option_function<std::string>(
           "--speed",
           [&o](const std::string& v) {
               o.sim_speed =
                   v == "max" ? std::nullopt : std::optional<double>(*rllc::parseNumber(v));
           },
           "simulation speed: X times real time (default 1), or max = as fast as\n"
           "the machine allows.")
        ->type_name("X|max")
        ->check(CLI::Validator(
            [](std::string& v) -> std::string {
                if (v == "max") return {};
                const auto x = rllc::parseNumber(v);
                if (x && *x > 0 && *x <= 1000) return {};
                return "expected a factor from 0 to 1000, or max, got '" + v + "'";
            },
            "", "speed"));
    app.add_option_function<std::vector<std::string>>(
           "--fault",
           [&o](const std::vector<std::string>& values) {
               for (const std::string& v : values) {
                   std::string error;
                   const auto fault = parseFaultOption(v, &error);
                   if (!fault) throw CLI::ValidationError("--fault '" + v + "': " + error);
                   o.sim_faults.push_back(*fault);
               }
           },
           "inject a simulated sensor fault at simulation time AT (s); SENSOR is\n"
           "lidar|imu|sonar|baro|dosimeter|battery, KIND timeout|freeze|garbage. Repeatable.\n"
           "At run time: RLLC `FAULT <sensor> <kind> [at]`.")
        ->type_name("SENSOR:KIND:AT")
        ->expected(1)
        ->allow_extra_args(false)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

void addRunOptions(CLI::App& app, Options& o) {
    addNumber(
        app, "--duration", "SECONDS",
        number([](double s) { return s > 0 && s <= 1e7; },
               "must be more than 0 s (and at most 1e7 s)"),
        [&o](double s) { o.duration_s = s; },
        "run this long, then shut down cleanly and print a summary on stderr\n"
        "(default: until SIGINT or SIGTERM).");
    addNumber(
        app, "--telemetry-hz", "HZ",
        number([](double hz) { return hz >= kMinTelemetryHz && hz <= kMaxTelemetryHz; },
               "must be from 20 to 200 Hz (RLLC requires >= 20 Hz)"),
        [&o](double hz) { o.telemetry_hz = hz; }, "TEL broadcast rate, 20 to 200 Hz (default 25).");
    addNumber(
        app, "--max-clients", "N",
        number([](double n) { return n >= 1 && n <= 1024 && std::floor(n) == n; },
               "must be a whole number from 1 to 1024"),
        [&o](double n) { o.max_clients = static_cast<std::size_t>(n); },
        "RLLC connections served at once, 1 to 1024 (default 72); more get\n"
        "ERR busy. Logins in progress are limited too (16, 4 per address).");
    // Below 5 s a client that follows RLLC.md §6 (PING after 5 s of silence) is cut off.
    addNumber(
        app, "--idle-timeout", "S",
        number([](double s) { return s == 0 || (s >= 5 && s <= 86400); },
               "must be 0 (off) or from 5 to 86400 s"),
        [&o](double s) { o.idle_timeout_s = s; },
        "close a session that sent no line for S seconds (ERR busy), 5 to\n"
        "86400; 0 = off (default). Clients keep alive with PING (RLLC.md §6).");
    app.add_option("--controller", o.controller,
                   "flight controller: kestrel (default) or thesis (the seed's PID\n"
                   "structure, for comparison).")
        ->type_name("MODE")
        ->check(oneOf({"kestrel", "thesis"}));
    app.add_option("--slam", o.slam_mode,
                   "SLAM: kestrel (default) or thesis (the seed's algorithm).")
        ->type_name("MODE")
        ->check(oneOf({"kestrel", "thesis"}));
    app.add_option("--slam-timing", o.slam_timing,
                   "SLAM's own thread: auto (default: realtime when paced with the\n"
                   "server, deterministic at --speed max and with --headless), realtime\n"
                   "(never waits; the newest scan wins), deterministic (waits for a fix\n"
                   "that is due: the same seed gives the same flight) or lockstep (no SLAM\n"
                   "thread, the reference).")
        ->type_name("T")
        ->check(oneOf({"auto", "realtime", "deterministic", "lockstep"}));
    addNumber(
        app, "--slam-delay", "MS",
        number([](double ms) { return ms >= 0 && ms <= 1000; }, "must be from 0 to 1000 ms"),
        [&o](double ms) { o.slam_delay_ms = ms; },
        "SLAM starved on purpose: every scan match takes this much longer\n"
        "(default 0), as on a slow or loaded companion computer; with\n"
        "--slam-timing realtime the fixes come late and scans are dropped.");
    addPath(app, "--mission", "FILE", o.mission, "a mission file",
            "fly a mission script (RLLC commands plus WAIT; see\n"
            "resources/missions/) through the same dispatcher as the link, as the\n"
            "pilot; the daemon stops once it is done and the vehicle has landed\n"
            "(needs --sim, or devices with a flight controller: --fc). The first\n"
            "command waits until the vehicle is ready.");
    app.add_flag("--headless", o.headless,
                 "with --mission: run without the RLLC server and print the flight's\n"
                 "summary (the seed's Table 7.1) on stdout.");
    addPath(app, "--report", "FILE", o.report, "a file path",
            "write the flight's figures as JSON (needs --sim).");
}

void addSafetyAndLogOptions(CLI::App& app, Options& o) {
    addNumber(
        app, "--link-loss-land", "S",
        number([](double s) { return s >= 0 && s <= 3600; }, "must be from 0 to 3600 s"),
        [&o](double s) { o.link_loss_land_s = s; },
        "link loss (no pilot connected while airborne, no mission running): hold\n"
        "at once, land after S seconds unless a pilot sends a command (default 30).");
    addNumber(
        app, "--low-battery", "PERCENT",
        number([](double p) { return p > 8 && p < 100; },
               "must be more than 8 % (the critical level) and below 100 %"),
        [&o](double p) { o.low_battery_percent = p; },
        "at this state of charge the vehicle returns to the take-off point and\n"
        "lands; TAKEOFF is refused at or below it (default 20; critical: 8 %,\n"
        "land at once).");
    addNumber(
        app, "--battery", "PERCENT",
        number([](double p) { return p > 0 && p <= 100; }, "must be from 0 to 100 %"),
        [&o](double p) { o.battery_start_percent = p; },
        "the simulated battery's charge at start (default 100; needs --sim).");
    addPath(app, "--blackbox", "DIR", o.blackbox_dir, "a directory",
            "where the black box writes one crash-safe log per flight\n"
            "(protocol/BLACKBOX.md; default $HOME/.local/share/kestrel/blackbox).\n"
            "Simulation only for now.");
    app.add_flag_callback(
        "--no-blackbox", [&o] { o.blackbox = false; }, "record nothing.");
    app.add_flag("--record-raw", o.record_raw,
                 "also record every device's raw bytes in the black box (stream raw:\n"
                 "each chunk read or written, with its arrival time; BLACKBOX.md §4.3),\n"
                 "so kestrel-tool decode/export and slam-eval --log --from-raw can\n"
                 "replay the flight's sensors exactly. Needs devices (--lidar, ...) or --sim\n"
                 "with --through-devices; about 140 kB/s more log with all three.");
    app.add_option_function<std::string>(
           "--log-level",
           [&o](const std::string& v) { o.log_level = *server::logLevelFromString(v); },
           "stderr log threshold: debug, info, warning or error (default info).")
        ->type_name("LEVEL")
        ->check(oneOf({"debug", "info", "warning", "error"}));
}

}  // namespace

std::unique_ptr<CLI::App> makeOptionsApp(Options& o) {
    auto app = std::make_unique<CLI::App>(
        "The Kestrel onboard daemon: serves RLLC (protocol/RLLC.md) to the ground station.",
        "kestrel-onboard");
    // As the hand-written parser: a repeated option's last value wins (--fault and
    // --device-fault collect every one).
    app->option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
    app->get_formatter()->column_width(24);
    app->set_help_flag();  // declared last, to stay at the end of the help
    addServerOptions(*app, o);
    addVehicleOptions(*app, o);
    addSimulatorOptions(*app, o);
    addRunOptions(*app, o);
    addSafetyAndLogOptions(*app, o);
    app->set_help_flag("-h,--help", "print this help and exit.");
    app->add_flag("--version")->description("print the version and exit.");
    app->footer(
        "Values may also be given as --option=value. Exit status: 0 after a clean shutdown (or a "
        "completed\nmission), 1 when the daemon cannot run (e.g. the address is in use) or a "
        "mission failed, 2 for\nbad options, a refused key file, or a scenario or mission file "
        "that does not load.");
    return app;
}

}  // namespace kestrel::daemon
