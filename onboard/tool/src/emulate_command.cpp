// kestrel-tool emulate: sim::Simulator stepped at 400 Hz against the wall clock, each step's
// SensorFrame published to sim::devices::EmulatedDevices, whose service() answers the drivers on
// the same thread. The emulated flight controller (DIR/fc, FcModel) gives each step's
// VehicleCommand: the vehicle stands disarmed on its take-off mark until a companion computer
// arms it over MAVLink, and then flies on its attitude targets. With --no-fc the vehicle stands
// with its motors off throughout.
#include "emulate_command.h"

#include <signal.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <ostream>
#include <thread>

#include "arguments.h"
#include "command_line.h"
#include "kestrel/sim/devices/emulated_devices.h"
#include "kestrel/sim/scenario.h"
#include "kestrel/sim/scenario_config.h"
#include "kestrel/sim/simulator.h"

namespace kestrel::tool {
namespace devices = sim::devices;

namespace {

volatile std::sig_atomic_t g_stop = 0;

void onSignal(int) {
    g_stop = 1;
}

// SIGINT/SIGTERM set g_stop while the object lives; the previous handlers come back after.
class SignalGuard {
  public:
    SignalGuard() {
        struct sigaction sa {};
        sa.sa_handler = onSignal;
        sigemptyset(&sa.sa_mask);
        ::sigaction(SIGINT, &sa, &old_int_);
        ::sigaction(SIGTERM, &sa, &old_term_);
    }
    ~SignalGuard() {
        ::sigaction(SIGINT, &old_int_, nullptr);
        ::sigaction(SIGTERM, &old_term_, nullptr);
    }
    SignalGuard(const SignalGuard&) = delete;
    SignalGuard& operator=(const SignalGuard&) = delete;

  private:
    struct sigaction old_int_ {};
    struct sigaction old_term_ {};
};

struct ScheduledFault {
    devices::Device device;
    std::optional<devices::FaultKind> kind;   // a byte fault, or
    std::optional<devices::FcFault> fc_kind;  // a flight-controller behaviour fault
    double at = 0;
    double duration = 0;
};

ScheduledFault parseFault(const std::string& spec) {
    std::vector<std::string> parts;
    std::size_t start = 0;
    for (std::size_t colon; (colon = spec.find(':', start)) != std::string::npos; start = colon + 1)
        parts.push_back(spec.substr(start, colon - start));
    parts.push_back(spec.substr(start));
    if (parts.size() != 4)
        throw UsageError("--fault takes DEVICE:KIND:AT:DURATION, got '" + spec + "'");
    std::string error;
    const auto device = devices::parseDevice(parts[0], &error);
    if (!device) throw UsageError("--fault " + spec + ": " + error);
    const auto kind = devices::parseFaultKind(parts[1], &error);
    std::optional<devices::FcFault> fc_kind;
    if (!kind && *device == devices::Device::Fc) {
        std::string fc_error;
        fc_kind = devices::parseFcFault(parts[1], &fc_error);
        if (!fc_kind)
            throw UsageError("--fault " + spec + ": unknown fault '" + parts[1] +
                             "' (corrupt, split, merge, stop, garbage, wrong-baud, unplug, "
                             "heartbeat-stop, refuse-arm, refuse-mode)");
    } else if (!kind) {
        throw UsageError("--fault " + spec + ": " + error);
    }
    ScheduledFault f{*device, kind, fc_kind, parseDouble(parts[2], "the fault's AT"),
                     parseDouble(parts[3], "the fault's DURATION")};
    if (f.at < 0 || !(f.duration > 0))
        throw UsageError("--fault " + spec + ": AT must be >= 0 and DURATION > 0 s");
    return f;
}

void printCounters(std::ostream& out, const devices::EmulatedDevices& emu) {
    for (const auto d : {devices::Device::Lidar, devices::Device::LidarTcp, devices::Device::Imu,
                         devices::Device::Sonar, devices::Device::Fc}) {
        if (!emu.enabled(d)) continue;
        const auto c = emu.counters(d);
        out << devices::deviceName(d) << ": " << c.bytes_in << " bytes in, " << c.bytes_out
            << " bytes out, " << c.commands << " commands, " << c.frames << " frames, " << c.dropped
            << " bytes dropped, " << c.unplugs << " unplugs\n";
    }
}

struct EmulateArguments {
    std::string scenario_name, dir;
    unsigned long long seed = 1;
    std::optional<std::uint16_t> tcp_port;
    std::optional<double> duration;
    unsigned mti_baud = 115200;
    unsigned sonar_address = 0;
    unsigned fc_baud = 921600;
    bool fc = true, fc_refuse_arm = false, fc_refuse_mode = false, fc_sonar = false;
    devices::Autopilot autopilot = devices::Autopilot::Px4;
    std::vector<ScheduledFault> faults;
};

// A check function: a whole number (arguments.h) that `ok` accepts, else `why`.
CLI::Validator wholeNumberWhere(bool (*ok)(unsigned long long), std::string why) {
    return CLI::Validator(
        [ok, why](std::string& text) -> std::string {
            try {
                return ok(parseUnsigned(text, "")) ? std::string() : why;
            } catch (const UsageError&) {
                return "'" + text + "' is not a whole number";
            }
        },
        "", "whole number");
}

std::unique_ptr<CLI::App> emulateApp(EmulateArguments& e) {
    auto app = commandApp(
        "emulate",
        "Runs the simulator in real time (400 Hz steps) behind emulated devices that speak the "
        "real\nbyte protocols:\n"
        "  DIR/lidar   Hokuyo UTM-30LX, SCIP 2.0 (USB: any baud)\n"
        "  DIR/imu     XSens MTi-G-710, Xbus, at --mti-baud (default 115200)\n"
        "  DIR/sonar   Devantech SRF02, serial mode 9600 8N2\n"
        "  DIR/fc      a PX4-like flight controller, MAVLink 2, at --fc-baud (default 921600): it\n"
        "              flies the vehicle on the SET_ATTITUDE_TARGETs of a companion computer in\n"
        "              OFFBOARD, and lands it when they stop (without --no-fc)\n"
        "  127.0.0.1:P the UTM-30LX over Ethernet, with --tcp-port (0: any free port)\n"
        "Each is a symlink to a pseudo-terminal; open it as the device. The vehicle stands "
        "disarmed\non its take-off mark until the flight controller is armed. Ground truth (t, x, "
        "y, z, roll,\npitch, yaw; s, m, rad) is written to DIR/truth.csv. Stops after --duration "
        "seconds, or at\nSIGINT/SIGTERM, and prints a line per device.\n");
    app->add_option("--scenario", e.scenario_name,
                    "a built-in name (see `kestrel-tool scenarios`) or a .scn file path")
        ->type_name("SCENARIO")
        ->required();
    app->add_option("--dir", e.dir, "where the links and truth.csv go (created if missing)")
        ->type_name("DIR")
        ->required();
    app->add_option("--seed", e.seed, "simulator seed (default 1)")
        ->type_name("N")
        ->check(wholeNumber());
    app->add_option_function<std::string>(
           "--tcp-port",
           [&e](const std::string& v) {
               e.tcp_port = static_cast<std::uint16_t>(parseUnsigned(v, "--tcp-port"));
           },
           "the UTM-30LX over Ethernet too, on 127.0.0.1:P (0: any free port)")
        ->type_name("P")
        ->check(
            wholeNumberWhere([](unsigned long long p) { return p <= 65535; }, "must be 0..65535"));
    app->add_option_function<std::string>(
           "--duration", [&e](const std::string& v) { e.duration = parseDouble(v, "--duration"); },
           "stop after this many seconds (default: at SIGINT/SIGTERM)")
        ->type_name("SECONDS")
        ->check(number([](double s) { return s > 0; }, "must be > 0 s"));
    app->add_option("--mti-baud", e.mti_baud, "the MTi's baud rate (default 115200)")
        ->type_name("B")
        ->check(wholeNumberWhere(
            [](unsigned long long b) {
                return b == 115200 || b == 230400 || b == 460800 || b == 921600;
            },
            "takes 115200, 230400, 460800 or 921600"));
    app->add_option("--sonar-address", e.sonar_address, "the SRF02's serial address (default 0)")
        ->type_name("A")
        ->check(wholeNumberWhere([](unsigned long long a) { return a <= 15; }, "must be 0..15"));
    app->add_option("--fc-baud", e.fc_baud, "the flight controller's baud rate (default 921600)")
        ->type_name("B")
        ->check(wholeNumberWhere(
            [](unsigned long long b) {
                return b == 57600 || b == 115200 || b == 230400 || b == 460800 || b == 921600;
            },
            "takes 57600, 115200, 230400, 460800 or 921600"));
    app->add_flag_callback(
        "--no-fc", [&e] { e.fc = false; }, "no DIR/fc: the motors stay off");
    app->add_option_function<std::string>(
           "--fc-autopilot",
           [&e](const std::string& v) {
               e.autopilot =
                   v == "ardupilot" ? devices::Autopilot::ArduPilot : devices::Autopilot::Px4;
           },
           "px4 (default: OFFBOARD, PX4 custom modes) or ardupilot (ArduCopter:\n"
           "GUIDED_NOGPS, SET_ATTITUDE_TARGET thrust as a climb rate)")
        ->type_name("px4|ardupilot")
        ->check(CLI::IsMember({"px4", "ardupilot"}).description(""));
    app->add_flag("--fc-sonar", e.fc_sonar,
                  "the sim's sonar is also wired to the flight controller: DISTANCE_SENSOR\n"
                  "on DIR/fc (DIR/sonar stays)");
    app->add_flag("--fc-refuse-arm", e.fc_refuse_arm,
                  "the flight controller denies every arm request (a failed preflight check)");
    app->add_flag("--fc-refuse-mode", e.fc_refuse_mode,
                  "the flight controller denies every mode switch");
    app->add_option_function<std::string>(
           "--fault",
           [&e](const std::string& v) {
               try {
                   e.faults.push_back(parseFault(v));
               } catch (const UsageError& error) {
                   throw CLI::ValidationError(error.what());
               }
           },
           "DEVICE lidar, lidar-tcp, imu, sonar or fc; KIND corrupt, split, merge,\n"
           "stop, garbage, wrong-baud or unplug (fc: the cable only, the flight\n"
           "controller flies on), and for fc also heartbeat-stop, refuse-arm or\n"
           "refuse-mode; AT and DURATION in seconds of simulated time\n"
           "(onboard/sim/devices/README.md). Repeatable.")
        ->type_name("DEVICE:KIND:AT:DURATION")
        ->trigger_on_parse();
    return app;
}

}  // namespace

std::string emulateUsage() {
    EmulateArguments unused;
    return emulateApp(unused)->help();
}

int runEmulate(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    EmulateArguments e;
    const auto app = emulateApp(e);
    if (const auto status = parseCommandLine(*app, args, out, err)) return *status;
    // The rules between the options, after the parse.
    for (const auto& f : e.faults) {
        const char* why = nullptr;
        if (f.device == devices::Device::LidarTcp && !e.tcp_port)
            why = "a lidar-tcp fault needs --tcp-port";
        else if (f.device == devices::Device::Fc && !e.fc)
            why = "an fc fault needs the flight controller (no --no-fc)";
        if (why) {
            err << "kestrel-tool emulate: " << why << "\n" << app->help();
            return 2;
        }
    }
    const std::string &scenario_name = e.scenario_name, &dir = e.dir;
    const unsigned long long seed = e.seed;
    const std::optional<std::uint16_t> tcp_port = e.tcp_port;
    const std::optional<double> duration = e.duration;
    const unsigned mti_baud = e.mti_baud, sonar_address = e.sonar_address, fc_baud = e.fc_baud;
    const bool fc = e.fc, fc_refuse_arm = e.fc_refuse_arm, fc_refuse_mode = e.fc_refuse_mode,
               fc_sonar = e.fc_sonar;
    const devices::Autopilot autopilot = e.autopilot;
    std::vector<ScheduledFault>& faults = e.faults;  // sorted by time below

    std::string error;
    const auto scenario = sim::loadScenario(scenario_name, &error);
    if (!scenario) {
        err << "kestrel-tool emulate: " << error << "\n";
        return 1;
    }
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) {
        err << "kestrel-tool emulate: cannot create " << dir << ": " << ec.message() << "\n";
        return 1;
    }
    const std::string truth_path = dir + "/truth.csv";
    std::ofstream truth(truth_path);
    if (!truth) {
        err << "kestrel-tool emulate: cannot write " << truth_path << "\n";
        return 1;
    }

    std::shared_ptr<const sim::World> world = sim::buildWorld(*scenario);
    const sim::SimulatorConfig sim_config = sim::simulatorConfigFor(*scenario, seed);
    std::optional<sim::Simulator> simulator;
    std::optional<devices::EmulatedDevices> emu;
    try {
        simulator.emplace(world, sim_config);
        devices::EmulatorConfig c;
        c.dir = dir;
        c.tcp_port = tcp_port;
        c.lidar_config = sim_config.lidar;
        c.lidar = sim_config.lidar_enabled;
        c.mti_baud = mti_baud;
        c.sonar_address = static_cast<std::uint8_t>(sonar_address);
        c.seed = seed;
        c.fc = fc;
        c.fc_baud = fc_baud;
        c.fc_config.hover_throttle = sim_config.vehicle.hover_throttle;
        c.fc_config.refuse_arm = fc_refuse_arm;
        c.fc_config.refuse_mode = fc_refuse_mode;
        c.fc_config.autopilot = autopilot;
        c.fc_config.distance_sensor = fc_sonar;
        c.fc_config.sonar_min = sim_config.sonar.min_range;
        c.fc_config.sonar_max = sim_config.sonar.max_range;
        emu.emplace(c);
    } catch (const std::exception& e) {
        err << "kestrel-tool emulate: " << e.what() << "\n";
        return 1;
    }

    const auto paths = emu->paths();
    if (!paths.lidar.empty()) out << "lidar: " << paths.lidar << " (UTM-30LX, SCIP 2.0)\n";
    if (paths.tcp_port)
        out << "lidar-tcp: 127.0.0.1:" << *paths.tcp_port << " (UTM-30LX-EW, SCIP 2.0)\n";
    out << "imu: " << paths.imu << " (MTi-G-710, Xbus, " << mti_baud << " baud)\n";
    char address[8];
    std::snprintf(address, sizeof address, "0x%02X", sonar_address);
    out << "sonar: " << paths.sonar << " (SRF02, serial mode 9600 8N2, address " << address
        << ")\n";
    if (!paths.fc.empty())
        out << "fc: " << paths.fc << " ("
            << (autopilot == devices::Autopilot::Px4 ? "PX4" : "ArduPilot")
            << "-like flight controller, MAVLink 2, " << fc_baud
            << " baud, system 1 component 1)\n";
    out << "truth: " << truth_path << "\n" << std::flush;

    truth << "t,x,y,z,roll,pitch,yaw\n";
    std::sort(faults.begin(), faults.end(),
              [](const ScheduledFault& a, const ScheduledFault& b) { return a.at < b.at; });
    std::size_t next_fault = 0;
    const SignalGuard signals;
    g_stop = 0;
    const auto wall_start = std::chrono::steady_clock::now();
    std::uint64_t steps = 0;
    std::size_t fc_texts = 0;
    while (!g_stop && !(duration && simulator->time() >= *duration - 1e-9)) {
        // The flight controller's command of the last service() (disarmed before the first, and
        // always without one: motors off).
        sensors::VehicleCommand command = emu->fcCommand().value_or(sensors::VehicleCommand{});
        command.t = simulator->time();
        const auto frame = simulator->step(command);
        const double t = simulator->time();
        for (; next_fault < faults.size() && faults[next_fault].at <= t; ++next_fault) {
            const auto& f = faults[next_fault];
            if (f.kind)
                emu->fault(f.device, *f.kind, f.duration, t);
            else
                emu->fcFault(*f.fc_kind, f.duration, t);
        }
        emu->publish(frame);
        emu->service(t);
        // The flight controller's STATUSTEXTs, as a ground station would show them.
        if (const auto* model = emu->fc())
            for (; fc_texts < model->statusLog().size(); ++fc_texts) {
                char stamp[32];
                std::snprintf(stamp, sizeof stamp, "[%.3f] ", t);
                out << stamp << "fc: " << model->statusLog()[fc_texts] << "\n" << std::flush;
            }
        const auto g = simulator->groundTruth();
        char row[160];
        std::snprintf(row, sizeof row, "%.4f,%.4f,%.4f,%.4f,%.5f,%.5f,%.5f\n", g.t, g.position.x(),
                      g.position.y(), g.position.z(), g.roll, g.pitch, g.yaw);
        truth << row;
        if (++steps % 40 == 0) truth.flush();  // readable while it runs, every 0.1 s
        // Real time: step k ends at k·dt of wall time; a late step is not made up by skipping.
        std::this_thread::sleep_until(wall_start + std::chrono::duration<double>(t));
    }
    truth.flush();
    out << (g_stop ? "stopped by signal" : "done") << " at t = " << simulator->time() << " s\n";
    printCounters(out, *emu);
    return 0;
}

}  // namespace kestrel::tool
