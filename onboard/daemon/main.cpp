// kestrel-onboard: the Kestrel onboard daemon. See options.h for the command line and daemon.h
// for what it does.
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "daemon.h"
#include "device_backend.h"
#include "idle_vehicle.h"
#include "options.h"
#if KESTREL_ONBOARD_SIM
#include "sim_backend.h"
#endif

#ifndef KESTREL_VERSION
#error "KESTREL_VERSION must be defined by the build"
#endif

namespace {

#if KESTREL_ONBOARD_SIM
// The simulator's backend for --sim, built before the daemon listens so that a scenario, a
// mission or a configuration the simulator refuses fails at once. nullopt after printing why.
std::optional<kestrel::daemon::BackendFactory> simulatorFactory(
    const kestrel::daemon::Options& options) {
    std::string error;
    const auto scenario = kestrel::daemon::loadSimScenario(*options.sim_scenario, &error);
    if (!scenario) {
        std::fprintf(stderr, "kestrel-onboard: --sim %s: %s\n", options.sim_scenario->c_str(),
                     error.c_str());
        return std::nullopt;
    }
    std::optional<kestrel::mission::MissionScript> mission;
    if (options.mission) {
        mission = kestrel::mission::loadMission(*options.mission, &error);
        if (!mission) {
            std::fprintf(stderr, "kestrel-onboard: --mission: %s\n", error.c_str());
            return std::nullopt;
        }
    }
    auto backend = std::make_shared<std::unique_ptr<kestrel::daemon::VehicleBackend>>();
    try {
        *backend = std::make_unique<kestrel::daemon::SimBackend>(*scenario, options, mission);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "kestrel-onboard: --sim %s: %s\n", options.sim_scenario->c_str(),
                     e.what());
        return std::nullopt;
    }
    return [backend](const kestrel::daemon::Options&, const kestrel::onboard::Clock&) {
        return std::move(*backend);
    };
}
#endif

}  // namespace

int main(int argc, char** argv) {
    using kestrel::daemon::CommandLine;
    const std::vector<std::string> args(argv + 1, argv + argc);
    const char* home = std::getenv("HOME");
    const CommandLine cl = kestrel::daemon::parseCommandLine(
        args, home ? std::optional<std::string>(home) : std::nullopt);
    switch (cl.action) {
        case CommandLine::Action::Help:
            std::fputs(kestrel::daemon::usageText().c_str(), stdout);
            return kestrel::daemon::kExitOk;
        case CommandLine::Action::Version:
            std::printf("kestrel-onboard %s\n", KESTREL_VERSION);
            return kestrel::daemon::kExitOk;
        case CommandLine::Action::Error:
            std::fprintf(stderr, "kestrel-onboard: %s\n", cl.error.c_str());
            return kestrel::daemon::kExitUsage;
        case CommandLine::Action::Run:
            break;
    }
    // Before any backend is built (some start threads): every thread blocks the signals that
    // the daemon's main loop waits for (daemon.h).
    kestrel::daemon::blockStopSignals();

    // The vehicle backend: the simulator with --sim; the real devices with --lidar, --imu,
    // --sonar or --vehicle; otherwise the vehicle is reported truthfully as landed and idle.
    kestrel::daemon::BackendFactory factory = kestrel::daemon::makeIdleVehicle;
    if (cl.options.devices.any()) {
        std::string error;
        auto devices = kestrel::daemon::deviceBackendFactory(cl.options, &error);
        if (!devices) {
            std::fprintf(stderr, "kestrel-onboard: %s\n", error.c_str());
            return kestrel::daemon::kExitUsage;
        }
        factory = std::move(*devices);
    } else if (cl.options.sim_scenario) {
#if KESTREL_ONBOARD_SIM
        auto sim = simulatorFactory(cl.options);
        if (!sim) return kestrel::daemon::kExitUsage;
        factory = std::move(*sim);
#else
        std::fprintf(stderr,
                     "kestrel-onboard: --sim: this kestrel-onboard is a flight build without the "
                     "simulator (built with KESTREL_ONBOARD_SIM=OFF)\n");
        return kestrel::daemon::kExitUsage;
#endif
    }
    kestrel::daemon::Daemon daemon(cl.options, factory, KESTREL_VERSION);
    return daemon.run();
}
