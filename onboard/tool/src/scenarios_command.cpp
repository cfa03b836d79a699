// kestrel-tool scenarios: lists the built-in scenarios with their descriptions.
#include <ostream>

#include "command.h"
#include "command_line.h"
#include "kestrel/sim/scenario.h"

namespace kestrel::tool {

namespace {

std::unique_ptr<CLI::App> scenariosApp() {
    return commandApp("scenarios",
                      "Lists the built-in scenarios (name and description) and the folder they "
                      "are read from.\n");
}

}  // namespace

std::string scenariosUsage() {
    return scenariosApp()->help();
}

int runScenarios(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    const auto app = scenariosApp();
    if (const auto status = parseCommandLine(*app, args, out, err)) return *status;
    const std::string dir = sim::builtinScenarioDirectory();
    if (dir.empty()) {
        err << "kestrel-tool scenarios: no built-in scenario folder found\n";
        return 1;
    }
    out << "# " << dir << "\n";
    int status = 0;
    for (const auto& name : sim::builtinScenarioNames()) {
        std::string error;
        const auto s = sim::loadScenario(name, &error);
        if (!s) {
            err << error << "\n";
            status = 1;
            continue;
        }
        out << name << "\t" << s->description << "\n";
    }
    return status;
}

}  // namespace kestrel::tool
