// Point-cloud files the inspector exports and the diff tool's tests read: PLY (binary little
// endian, float x y z — CloudCompare, MeshLab, PCL's PLYReader), PCD v0.7 (binary, float x y z —
// PCL's tools), XYZ CSV (.csv: header row `x,y,z`, one point a line — CloudCompare's ASCII
// import) and plain XYZ (.xyz: `x y z` a line, no header — CloudCompare, and PCL's ASCIIReader,
// which would take a header row for a point).
// Pure C++ (no Qt, no PCL: the station must not link PCL, which drags in Qt 5 — TOOLCHAIN.md),
// any thread. Units: metres, world frame. Floats are written with full precision (binary formats
// bit for bit; CSV and XYZ with 9 significant digits, enough to read back the same float).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace kestrel::widgets {

enum class CloudFormat { Ply, Pcd, Csv, Xyz };

// By extension (.ply, .pcd, .csv or .xyz, case-insensitive); nullopt for anything else.
std::optional<CloudFormat> cloudFormatForPath(const std::string& path);

// Writes the points; false with *error set ("cannot write FILE: reason") on failure. An existing
// file is replaced only when the whole cloud was written (written to FILE.part, then renamed).
bool writeCloud(const std::string& path, CloudFormat format,
                const std::vector<std::array<float, 3>>& points, std::string* error);

// Reads what writeCloud writes (and ASCII PLY / PCD with x y z as the first three float
// properties / fields). nullopt with *error ("FILE: reason") on anything else.
std::optional<std::vector<std::array<float, 3>>> readCloud(const std::string& path,
                                                           std::string* error);

}  // namespace kestrel::widgets
