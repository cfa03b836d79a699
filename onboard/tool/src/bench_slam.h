// kestrel-tool bench-slam: thesis, kestrel and PCL's IterativeClosestPoint on the same simulated
// flight (slam_eval_flight.h), in one run: per-scan latency, map-insertion cost, the map's own
// memory, ATE, and the ratios. A benchmark to run on demand; tests check its shape, not speed.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace kestrel::tool {

int runBenchSlam(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
std::string benchSlamUsage();  // generated from its options (command_line.h)

}  // namespace kestrel::tool
