// kestrel-onboard's command line. Pure: parseCommandLine() gets the arguments (without argv[0])
// and $HOME, and returns what to do; nothing is printed or opened here.
//
//   --listen ADDR:PORT     address to listen on (default 127.0.0.1:1300; port 0 = ephemeral;
//                          IPv6 as [::1]:1300)
//   --key-file PATH        RLLC key (default $HOME/.config/kestrel/rllc.key; created if missing;
//                          SIGHUP re-reads it: key rotation, RLLC.md §3.2)
//   --tls                  RLLC over TLS 1.3 (SECURITY.md); --tls-cert PATH, --tls-key PATH
//                          (default tls-cert.pem / tls-key.pem beside the key file; both
//                          generated, self-signed, when both are missing)
//   --allow-plain-remote   allow plain TCP on a non-loopback --listen address (else refused)
//   --sim [SCENARIO]       run the built-in simulator (scenario name or file, default "arena")
//   --seed N               simulator seed (default 1)
//   --speed X|max          simulation speed: X times real time (default 1) or as fast as possible
//   --fault S:K:AT         scheduled simulator fault (sensor, kind, simulation time in s)
//   --through-devices      with --sim: the simulated LiDAR, IMU and sonar behind emulated devices
//                          on pseudo-terminals, read back through the real drivers (real time)
//   --device-fault D:K:AT:DURATION  with --through-devices: a byte-level fault on an emulated
//                          device (through_devices_source.h)
//   --lidar SPEC, --imu SPEC, --sonar SPEC, --fc SPEC, --vehicle FILE
//                          the vehicle's devices (device_options.h), e.g. scip2:/dev/ttyACM0,
//                          xbus:/dev/ttyUSB0:921600, srf02:/dev/ttyUSB1
//   --controller M         kestrel|thesis; --slam M: kestrel|thesis
//   --slam-timing T        auto|realtime|deterministic|lockstep (vehicle_stack.h)
//   --slam-delay MS        every scan match takes MS longer (a starved SLAM, for measurements)
//   --mission FILE         run a mission script; the daemon stops when it is done
//   --headless             no RLLC server (a mission run on its own); --report FILE (JSON)
//   --link-loss-land S     link loss: hold, then land after S seconds (default 30)
//   --low-battery PERCENT  return to the take-off point and land at this charge (default 20)
//   --battery PERCENT      simulated battery's charge at start (default 100)
//   --blackbox DIR         where flight logs go; --no-blackbox: record nothing
//   --record-raw           also every device's raw bytes (the black box's `raw` stream, both
//                          directions, BLACKBOX.md §4.3); needs devices or --through-devices
//   --duration SECONDS     run this long, then shut down cleanly and print a summary
//   --telemetry-hz HZ      TEL rate, 20..200 Hz (default 25; RLLC requires >= 20 Hz)
//   --max-clients N        RLLC connections at once, 1..1024 (default 72)
//   --idle-timeout S       close a session silent for S s, 0 = off (default), else >= 5
//   --log-level LEVEL      debug|info|warning|error (default info)
//   --help, --version
// Options take their value as the next argument or after '=' (--listen=127.0.0.1:0). Parsed with
// CLI11 (options_app.h declares every option, its help and its check; kestrel/cli/
// parse_arguments.h the conventions): the help is generated from those declarations, an unknown
// option is refused naming the nearest valid one, and an error names the option.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "kestrel/server/log.h"
#include "kestrel/sim/fault_names.h"

namespace kestrel::daemon {

struct ListenAddress {
    std::string host = "127.0.0.1";  // numeric IPv4 or IPv6 address
    std::uint16_t port = 1300;       // 0 = let the kernel choose
};

// A simulator fault scheduled on the command line (`--fault sonar:timeout:30`).
struct FaultOption {
    sim::SensorId sensor = sim::SensorId::Imu;
    sim::FaultKind kind = sim::FaultKind::Timeout;
    double at = 0;  // s, simulation time
};

// The vehicle's devices as given (device_options.h parses and checks them).
struct DeviceOptions {
    std::optional<std::string> vehicle_file;  // --vehicle FILE
    std::optional<std::string> lidar;         // --lidar scip2:...
    std::optional<std::string> imu;           // --imu xbus:...
    std::optional<std::string> sonar;         // --sonar srf02:...
    std::optional<std::string> fc;            // --fc mavlink:...
    std::optional<std::string> fc_key;        // --fc-key FILE
    bool any() const { return vehicle_file || lidar || imu || sonar || fc; }
};

struct Options {
    ListenAddress listen;
    std::string key_file;                     // never empty after a successful parse
    bool tls = false;                         // --tls
    std::string tls_cert;                     // --tls-cert; with --tls never empty after parse
    std::string tls_key;                      // --tls-key; with --tls never empty after parse
    bool allow_plain_remote = false;          // --allow-plain-remote
    std::optional<std::string> sim_scenario;  // set when --sim was given
    std::uint64_t sim_seed = 1;               // --seed
    std::string sim_sensors;  // --sensors simple|honest: every simulated sensor's model; "": the
                              // scenario's `sensors` directive
    std::optional<double> sim_speed = 1.0;   // × real time; nullopt = max
    std::vector<FaultOption> sim_faults;     // --fault
    bool through_devices = false;            // --through-devices (with --sim)
    std::vector<std::string> device_faults;  // --device-fault DEVICE:KIND:AT:DURATION
    DeviceOptions devices;                   // --vehicle, --lidar, --imu, --sonar, --fc
    std::string controller = "kestrel";      // --controller kestrel|thesis
    std::string slam_mode = "kestrel";       // --slam kestrel|thesis
    std::string slam_timing = "auto";        // --slam-timing auto|realtime|deterministic|lockstep
    double slam_delay_ms = 0;                // --slam-delay MS: added to every scan match
    std::optional<std::string> mission;      // --mission FILE (--sim, or devices with --fc)
    bool headless = false;                   // --headless: no RLLC server; summary on stdout
    std::optional<std::string> report;       // --report FILE: the flight's figures as JSON
    double link_loss_land_s = 30.0;          // --link-loss-land S: s of hold before landing
    double low_battery_percent = 20.0;       // --low-battery PERCENT: return home and land
    double battery_start_percent = 100.0;    // --battery PERCENT: simulated charge at start
    std::string blackbox_dir;                // --blackbox DIR; "" = the recorder's default
    bool blackbox = true;                    // --no-blackbox turns recording off
    bool record_raw = false;                 // --record-raw: the devices' bytes too
    std::optional<double> duration_s;        // s, > 0
    double telemetry_hz = 25.0;              // Hz, [kMinTelemetryHz, kMaxTelemetryHz]
    std::size_t max_clients = 72;            // --max-clients: RLLC connections at once
    double idle_timeout_s = 0;               // --idle-timeout: s, 0 = off (RLLC.md §6)
    server::LogLevel log_level = server::LogLevel::Info;
};

inline constexpr double kMinTelemetryHz = 20.0;
inline constexpr double kMaxTelemetryHz = 200.0;
inline constexpr std::string_view kDefaultScenario = "arena";

struct CommandLine {
    enum class Action { Run, Help, Version, Error };
    Action action = Action::Run;
    Options options;
    std::string error;  // for Error: one precise line, naming the option
};

// `home` is $HOME (nullopt when unset; then --key-file is required).
CommandLine parseCommandLine(const std::vector<std::string>& args,
                             const std::optional<std::string>& home);

// "ADDR:PORT" → address; nullopt and `error` set when malformed.
std::optional<ListenAddress> parseListenAddress(std::string_view text, std::string* error);

std::optional<std::uint64_t> parseSeed(std::string_view text);
std::optional<FaultOption> parseFaultOption(std::string_view text, std::string* error);

// The --help text, generated from the options' declarations (each with its default and units).
std::string usageText();

}  // namespace kestrel::daemon
