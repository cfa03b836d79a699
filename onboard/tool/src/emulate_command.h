// kestrel-tool emulate: the simulator in real time behind emulated devices — the UTM-30LX,
// MTi-G-710 and SRF02 on pseudo-terminals (and optionally an Ethernet UTM on TCP), speaking their
// real byte protocols, so that the real drivers (or kestrel-tool decode on a capture) can be
// run against a scenario. Ground truth goes to DIR/truth.csv, apart from the devices.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace kestrel::tool {

int runEmulate(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
std::string emulateUsage();  // generated from its options (command_line.h)

}  // namespace kestrel::tool
