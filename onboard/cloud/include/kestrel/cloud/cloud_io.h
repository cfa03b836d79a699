// Reading and writing inspection clouds with PCL's readers and writers: PLY (any PCL reads: ascii
// or binary, extra properties ignored), PCD (ascii, binary or compressed) and plain XYZ text
// (`x y z` a line, no header: PCL's ASCIIReader — what the station exports as .xyz). Pure I/O,
// any thread.
// Units: metres, the file's own frame.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace kestrel::cloud {

using Point = std::array<float, 3>;
using Points = std::vector<Point>;

// By extension, .ply, .pcd or .xyz (case-insensitive). nullopt with *error ("FILE: reason") for
// another extension, a file PCL cannot read, or a cloud without points. Non-finite points are
// dropped.
std::optional<Points> loadCloud(const std::string& path, std::string* error);

// Points with a label each (same length), written as PCL's PointXYZL: fields x y z label (PLY:
// property uint label; PCD: field label U 4) — CloudCompare shows `label` as a scalar field.
// Binary; .ply or .pcd by extension. false with *error on failure.
bool saveLabelledCloud(const std::string& path, const Points& points,
                       const std::vector<std::uint32_t>& labels, std::string* error);

}  // namespace kestrel::cloud
