// `kestrel-tool diff A B -o OUT [-o OUT2] [--threshold m] [--no-align | --init X,Y,Z,YAW]
// [--appeared FILE] [--disappeared FILE] [--json] [--progress]`: compares two inspection clouds
// (kestrel/cloud/cloud_diff.h) and writes the differences to each OUT (.ply or .pcd, PCL's
// PointXYZL: label 1 = appeared, 2 = disappeared, in A's frame) — and each kind alone where asked
// — then prints the cluster list, or, with --json, one JSON object. --progress first prints
// ToolJob's protocol (app/include/kestrel/station/inspector/tool_job.h): `stage NAME`, `progress
// DONE TOTAL`. Exit 0 when compared (with or without changes), 1 when a cloud cannot be read or OUT
// written, 2 on bad usage.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace kestrel::tool {

int runDiff(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
std::string diffUsage();  // generated from its options (command_line.h)

}  // namespace kestrel::tool
