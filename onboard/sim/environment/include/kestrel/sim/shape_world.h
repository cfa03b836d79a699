// ShapeWorld: the World made of Shapes (shapes.h), with a bounding-volume hierarchy over them so
// that a ray or sphere query visits only the shapes near it. Meshes enter as one Triangle per
// face, so a 10 000-triangle model costs a few dozen box tests per ray, not 10 000 triangle tests.
// Beyond the World interface it answers how far a point is from the nearest surface (for
// measuring a cloud against the true scene: kestrel-tool cloud-accuracy).
//
// Immutable after construction; all queries are const and thread-safe.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "kestrel/sim/shapes.h"
#include "kestrel/sim/world.h"

namespace kestrel::sim {

struct Scenario;

class ShapeWorld final : public World {
  public:
    // `reflectivity`: per shape, the RayHit::reflectivity its hits report (< 0: not given);
    // empty, or shorter than `shapes`: the missing ones are not given.
    explicit ShapeWorld(std::vector<std::unique_ptr<Shape>> shapes,
                        std::vector<double> reflectivity = {});

    std::optional<RayHit> cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                               double max_range) const override;
    bool intersectsSphere(const Eigen::Vector3d& center, double radius) const override;
    // Distance in m from `p` to the nearest surface of any shape (Shape::distanceToSurface: a
    // solid's boundary, so a point inside a wall is as far as the wall's nearest face); +inf
    // without shapes. Exact. It is the nearest of the shapes' own surfaces: where two solids
    // overlap, a face buried inside the other still counts (only points inside solids can get a
    // smaller figure than the union's surface would give). Branch and bound over the hierarchy,
    // nearer boxes first, so a point costs the few shapes near it.
    double distanceToSurface(const Eigen::Vector3d& p) const;
    Eigen::AlignedBox3d bounds() const override;

    std::size_t shapeCount() const { return shapes_.size(); }
    std::size_t nodeCount() const { return nodes_.size(); }

  private:
    struct Node {
        Eigen::AlignedBox3d box;
        std::uint32_t first = 0;  // leaf: first index into order_; inner: left child's index
        std::uint32_t count = 0;  // leaf: number of shapes; inner: 0
        std::uint32_t right = 0;  // inner: right child's index
    };
    std::uint32_t build(std::uint32_t begin, std::uint32_t end, std::vector<Eigen::Vector3d>& c);

    std::vector<std::unique_ptr<Shape>> shapes_;
    std::vector<Eigen::AlignedBox3d> boxes_;  // per shape
    std::vector<double> reflectivity_;        // per shape
    std::vector<std::uint32_t> order_;        // shape indices, grouped by leaf
    std::vector<Node> nodes_;                 // nodes_[0] is the root (when not empty)
};

// The scenario's shapes in a ShapeWorld (scenario.h's buildWorld() is this, as a World).
std::unique_ptr<ShapeWorld> buildShapeWorld(const Scenario& scenario);

}  // namespace kestrel::sim
