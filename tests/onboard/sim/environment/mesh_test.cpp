// Meshes from STL, OBJ and PLY files: a cube mesh must cast exactly like the box primitive.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>

#include "kestrel/sim/mesh_loader.h"
#include "kestrel/sim/shape_world.h"
#include "temp_dir.h"

namespace kestrel::sim {
namespace {

using Eigen::Vector3d;

// Unit cube [-1,1]^3: 8 corners, 6 quads (outward winding).
const double kCorners[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                               {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
const int kQuads[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                          {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};

std::string cubeObj() {
    std::ostringstream s;
    s << "# cube\n";
    for (const auto& c : kCorners)
        s << "v " << c[0] << " " << c[1] << " " << c[2] << "\n";
    for (const auto& q : kQuads)
        s << "f " << q[0] + 1 << " " << q[1] + 1 << " " << q[2] + 1 << " " << q[3] + 1 << "\n";
    return s.str();
}

std::string cubePly() {
    std::ostringstream s;
    s << "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\n"
         "property float z\nelement face 6\nproperty list uchar int vertex_indices\nend_header\n";
    for (const auto& c : kCorners)
        s << c[0] << " " << c[1] << " " << c[2] << "\n";
    for (const auto& q : kQuads)
        s << "4 " << q[0] << " " << q[1] << " " << q[2] << " " << q[3] << "\n";
    return s.str();
}

std::string cubeStl() {
    std::ostringstream s;
    s << "solid cube\n";
    for (const auto& q : kQuads) {
        for (const auto& tri :
             {std::array<int, 3>{q[0], q[1], q[2]}, std::array<int, 3>{q[0], q[2], q[3]}}) {
            s << " facet normal 0 0 0\n  outer loop\n";
            for (int k : tri)
                s << "   vertex " << kCorners[k][0] << " " << kCorners[k][1] << " "
                  << kCorners[k][2] << "\n";
            s << "  endloop\n endfacet\n";
        }
    }
    s << "endsolid cube\n";
    return s.str();
}

ShapeWorld meshWorld(const TriangleSoup& soup, const Vector3d& offset) {
    std::vector<std::unique_ptr<Shape>> shapes;
    for (std::size_t i = 0; i < soup.vertices.size(); i += 3)
        shapes.push_back(std::make_unique<Triangle>(soup.vertices[i] + offset,
                                                    soup.vertices[i + 1] + offset,
                                                    soup.vertices[i + 2] + offset));
    return ShapeWorld(std::move(shapes));
}

void expectSameAsBox(const std::string& path) {
    std::string error;
    const auto soup = loadTriangleMesh(path, &error);
    ASSERT_TRUE(soup) << error;
    EXPECT_EQ(soup->triangleCount(), 12u);
    const Vector3d centre(5, 0, 1);
    const ShapeWorld mesh = meshWorld(*soup, centre);
    std::vector<std::unique_ptr<Shape>> one;
    one.push_back(std::make_unique<Box>(centre, Vector3d(2, 2, 2)));
    const ShapeWorld box(std::move(one));
    int hits = 0;
    // A fan of rays from two viewpoints; every result must agree with the primitive.
    for (const Vector3d& origin : {Vector3d(0, 0.3, 1.2), Vector3d(8, -3, 2.5)}) {
        for (int i = 0; i < 360; ++i) {
            const double a = i * std::numbers::pi / 180.0;
            const Vector3d dir =
                Vector3d(std::cos(a), std::sin(a), 0.1 * std::sin(3 * a)).normalized();
            const auto m = mesh.cast(origin, dir, 30);
            const auto b = box.cast(origin, dir, 30);
            ASSERT_EQ(m.has_value(), b.has_value()) << path << " ray " << i;
            if (!m) continue;
            ++hits;
            EXPECT_NEAR(m->distance, b->distance, 1e-9) << path << " ray " << i;
            EXPECT_NEAR(m->normal.dot(b->normal), 1, 1e-9) << path << " ray " << i;
        }
    }
    EXPECT_GT(hits, 20);
    EXPECT_EQ(mesh.bounds().min(), box.bounds().min());
    EXPECT_EQ(mesh.bounds().max(), box.bounds().max());
}

TEST(MeshLoader, ObjCubeMatchesBox) {
    const test::TempDir dir;
    expectSameAsBox(dir.write("cube.obj", cubeObj()));
}

TEST(MeshLoader, PlyCubeMatchesBox) {
    const test::TempDir dir;
    expectSameAsBox(dir.write("cube.ply", cubePly()));
}

TEST(MeshLoader, StlCubeMatchesBox) {
    const test::TempDir dir;
    expectSameAsBox(dir.write("CUBE.STL", cubeStl()));
}

TEST(MeshLoader, Errors) {
    const test::TempDir dir;
    std::string error;
    EXPECT_FALSE(loadTriangleMesh((dir.path() / "missing.stl").string(), &error));
    EXPECT_NE(error.find("not found"), std::string::npos) << error;
    EXPECT_FALSE(loadTriangleMesh(dir.write("model.dae", "<xml/>"), &error));
    EXPECT_NE(error.find("unsupported mesh format '.dae'"), std::string::npos) << error;
    error.clear();
    EXPECT_FALSE(loadTriangleMesh(dir.write("junk.ply", "this is not a ply file\n"), &error));
    EXPECT_FALSE(error.empty());
    error.clear();
    EXPECT_FALSE(loadTriangleMesh(dir.write("empty.obj", "# nothing\n"), &error));
    EXPECT_NE(error.find("no triangles"), std::string::npos) << error;
}

}  // namespace
}  // namespace kestrel::sim
