// kestrel-tool's subcommands. Each is a function from its arguments (after the subcommand's
// name) to an exit status: 0 success, 1 the work failed (e.g. a scenario did not load), 2 bad
// usage. Output goes to `out`, diagnostics to `err`.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace kestrel::tool {

struct Command {
    const char* name;
    const char* summary;     // one line, for `kestrel-tool --help`
    std::string (*usage)();  // full help text, for `kestrel-tool NAME --help`
    int (*run)(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
};

int runScan(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
std::string scanUsage();  // generated from its options (command_line.h)
int runScenarios(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
std::string scenariosUsage();

}  // namespace kestrel::tool
