// kestrel-onboard: the Kestrel onboard daemon. See options.h for the command line and daemon.h
// for what it does.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "daemon.h"
#include "idle_vehicle.h"
#include "options.h"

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
    // The vehicle backend: the simulator plugs in here once it exists (--sim); until then the
    // vehicle is reported truthfully as landed and idle.
    kestrel::daemon::Daemon daemon(cl.options, kestrel::daemon::makeIdleVehicle, KESTREL_VERSION);
    return daemon.run();
}
