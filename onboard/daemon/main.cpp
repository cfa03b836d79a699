// kestrel-onboard: the Kestrel onboard daemon. See options.h for the command line and daemon.h
// for what it does.
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "daemon.h"
#include "idle_vehicle.h"
#include "options.h"
#include "sim_backend.h"

#ifndef KESTREL_VERSION
#error "KESTREL_VERSION must be defined by the build"
#endif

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
    // The vehicle backend: the simulator with --sim; otherwise there are no vehicle drivers in
    // this build and the vehicle is reported truthfully as landed and idle.
    kestrel::daemon::BackendFactory factory = kestrel::daemon::makeIdleVehicle;
    std::optional<kestrel::sim::Scenario> scenario;
    if (cl.options.sim_scenario) {
        std::string error;
        scenario = kestrel::daemon::loadSimScenario(*cl.options.sim_scenario, &error);
        if (!scenario) {
            std::fprintf(stderr, "kestrel-onboard: --sim %s: %s\n",
                         cl.options.sim_scenario->c_str(), error.c_str());
            return kestrel::daemon::kExitUsage;
        }
        std::optional<kestrel::mission::MissionScript> mission;
        if (cl.options.mission) {
            mission = kestrel::mission::loadMission(*cl.options.mission, &error);
            if (!mission) {
                std::fprintf(stderr, "kestrel-onboard: --mission: %s\n", error.c_str());
                return kestrel::daemon::kExitUsage;
            }
        }
        // Build once here so a scenario the simulator refuses fails before we listen.
        auto backend = std::make_shared<std::unique_ptr<kestrel::daemon::VehicleBackend>>();
        try {
            *backend =
                std::make_unique<kestrel::daemon::SimBackend>(*scenario, cl.options, mission);
        } catch (const std::exception& e) {
            std::fprintf(stderr, "kestrel-onboard: --sim %s: %s\n",
                         cl.options.sim_scenario->c_str(), e.what());
            return kestrel::daemon::kExitUsage;
        }
        factory = [backend](const kestrel::daemon::Options&, const kestrel::onboard::Clock&) {
            return std::move(*backend);
        };
    }
    kestrel::daemon::Daemon daemon(cl.options, factory, KESTREL_VERSION);
    return daemon.run();
}
