// Scenario -> ShapeWorld: one Shape per primitive, one Triangle per mesh face.
#include <type_traits>

#include "kestrel/sim/scenario.h"
#include "kestrel/sim/shape_world.h"

namespace kestrel::sim {

std::unique_ptr<ShapeWorld> buildShapeWorld(const Scenario& scenario) {
    std::vector<std::unique_ptr<Shape>> shapes;
    std::vector<double> reflectivity;
    for (const ShapeSpec& spec : scenario.shapes) {
        std::visit(
            [&](const auto& s) {
                using T = std::decay_t<decltype(s)>;
                if constexpr (std::is_same_v<T, BoxSpec>) {
                    shapes.push_back(std::make_unique<Box>(s.center, s.size, s.yaw));
                } else if constexpr (std::is_same_v<T, CylinderSpec>) {
                    shapes.push_back(
                        std::make_unique<Cylinder>(s.base, s.radius, s.height, s.inner));
                } else if constexpr (std::is_same_v<T, PlaneSpec>) {
                    shapes.push_back(std::make_unique<Rectangle>(
                        s.center, Eigen::Vector2d(s.length, s.width), s.yaw, s.tilt));
                } else if constexpr (std::is_same_v<T, RampSpec>) {
                    shapes.push_back(std::make_unique<Wedge>(s.base, s.size, s.yaw));
                } else if constexpr (std::is_same_v<T, CableSpec>) {
                    shapes.push_back(std::make_unique<Capsule>(s.from, s.to, s.radius));
                } else {
                    static_assert(std::is_same_v<T, MeshSpec>);
                    for (std::size_t i = 0; i + 2 < s.vertices.size(); i += 3)
                        shapes.push_back(std::make_unique<Triangle>(
                            s.vertices[i], s.vertices[i + 1], s.vertices[i + 2]));
                }
                reflectivity.resize(shapes.size(), s.reflectivity);
            },
            spec);
    }
    return std::make_unique<ShapeWorld>(std::move(shapes), std::move(reflectivity));
}

std::unique_ptr<World> buildWorld(const Scenario& scenario) {
    return buildShapeWorld(scenario);
}

}  // namespace kestrel::sim
