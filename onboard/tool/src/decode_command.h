// kestrel-tool decode FORMAT FILE [--json]: a raw byte capture of a device (what
// `cat /dev/ttyUSB0 > FILE` records) or a MAVLink telemetry log (.tlog) decoded by the same codecs
// the drivers use (onboard/drivers/), one line per message or sample, and a summary of what could
// not be decoded.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace kestrel::tool {

int runDecode(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
std::string decodeUsage();  // generated from its options (command_line.h)

}  // namespace kestrel::tool
