// kestrel-tool slam-eval: runs a SLAM mode over a CARMEN log and scores it against a relations
// file (kestrel/slam/carmen_eval.h).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace kestrel::tool {

int runSlamEval(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
std::string slamEvalUsage();  // generated from its options (command_line.h)

}  // namespace kestrel::tool
