// kestrel-tool scenarios: lists the built-in scenarios with their descriptions.
#include <ostream>

#include "command.h"
#include "kestrel/sim/scenario.h"

namespace kestrel::tool {

const char* const kScenariosUsage =
    "usage: kestrel-tool scenarios\n"
    "\n"
    "Lists the built-in scenarios (name and description) and the folder they are read from.\n";

int runScenarios(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    if (!args.empty()) {
        err << "kestrel-tool scenarios: unexpected argument '" << args.front() << "'\n"
            << kScenariosUsage;
        return 2;
    }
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
