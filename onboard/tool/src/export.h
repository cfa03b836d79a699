// kestrel-tool's black-box commands: `export LOG --csv DIR` (one CSV per stream) and
// `log-info LOG` (header, record counts, time span, damage). See protocol/BLACKBOX.md.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace kestrel::tool {

int runExport(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
std::string exportUsage();  // generated from its options (command_line.h)
int runLogInfo(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
std::string logInfoUsage();

}  // namespace kestrel::tool
