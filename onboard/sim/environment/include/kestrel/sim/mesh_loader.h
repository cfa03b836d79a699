// Reading triangle meshes (a building's model) from PLY, OBJ or STL files, through VTK's readers.
// VTK stays inside kestrel_sim_env (linked PRIVATE): this header shows only Eigen types.
//
// The file's units are taken as metres (scale them in the scenario's `mesh` directive otherwise).
// Polygons with more than three corners are split into fans, triangle strips into triangles;
// degenerate (zero-area) triangles are dropped. Each call uses its own readers; VTK reader errors
// are captured into the returned message rather than printed.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace kestrel::sim {

// Triangle soup: vertices[3k], vertices[3k+1], vertices[3k+2] form triangle k.
struct TriangleSoup {
    std::vector<Eigen::Vector3d> vertices;
    std::size_t triangleCount() const { return vertices.size() / 3; }
};

// Reads `path` (format from its extension: .ply, .obj, .stl, any case). On failure returns
// nullopt and sets *error (when given) to a reason without the path's line context, e.g.
// "cannot open 'x.stl'", "unsupported mesh format '.dae' (use .ply, .obj or .stl)",
// "'x.ply' holds no triangles".
std::optional<TriangleSoup> loadTriangleMesh(const std::string& path, std::string* error);

}  // namespace kestrel::sim
