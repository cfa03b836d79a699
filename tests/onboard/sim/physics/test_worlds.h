// Small World test doubles for the physics tests: an optional infinite floor (solid below
// floor_z) and solid axis-aligned boxes. Rays report every surface they meet, entering and
// leaving a box, like a closed-surface ray caster.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <limits>
#include <optional>
#include <vector>

#include "kestrel/sim/world.h"

namespace kestrel::sim::test {

class BoxesWorld final : public World {
  public:
    explicit BoxesWorld(std::optional<double> floor_z = 0.0) : floor_z_(floor_z) {}

    BoxesWorld& addBox(const Eigen::Vector3d& min, const Eigen::Vector3d& max) {
        boxes_.emplace_back(min, max);
        return *this;
    }

    std::optional<RayHit> cast(const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                               double max_range) const override {
        std::optional<RayHit> best;
        const auto consider = [&](double s, const Eigen::Vector3d& n) {
            if (s > 0 && s <= max_range && (!best || s < best->distance)) {
                best = RayHit{s, o + s * d, n.dot(d) > 0 ? Eigen::Vector3d(-n) : n};
            }
        };
        if (floor_z_ && d.z() < 0 && o.z() > *floor_z_)
            consider((*floor_z_ - o.z()) / d.z(), {0, 0, 1});
        for (const auto& b : boxes_) {
            double t0 = -std::numeric_limits<double>::infinity();
            double t1 = std::numeric_limits<double>::infinity();
            int a0 = 0, a1 = 0;
            bool miss = false;
            for (int a = 0; a < 3; ++a) {
                if (d[a] == 0) {
                    if (o[a] < b.min()[a] || o[a] > b.max()[a]) miss = true;
                    continue;
                }
                double lo = (b.min()[a] - o[a]) / d[a];
                double hi = (b.max()[a] - o[a]) / d[a];
                if (lo > hi) std::swap(lo, hi);
                if (lo > t0) {
                    t0 = lo;
                    a0 = a;
                }
                if (hi < t1) {
                    t1 = hi;
                    a1 = a;
                }
            }
            if (miss || t0 > t1) continue;
            Eigen::Vector3d n0 = Eigen::Vector3d::Zero(), n1 = Eigen::Vector3d::Zero();
            n0[a0] = 1;
            n1[a1] = 1;
            if (t0 > 0)
                consider(t0, n0);
            else
                consider(t1, n1);  // origin inside: the exit face
        }
        return best;
    }

    bool intersectsSphere(const Eigen::Vector3d& c, double r) const override {
        if (floor_z_ && c.z() - r <= *floor_z_) return true;
        for (const auto& b : boxes_)
            if (b.exteriorDistance(c) <= r) return true;
        return false;
    }

    Eigen::AlignedBox3d bounds() const override {
        Eigen::AlignedBox3d all;
        for (const auto& b : boxes_)
            all.extend(b);
        if (floor_z_) all.extend(Eigen::Vector3d(0, 0, *floor_z_));
        return all;
    }

  private:
    std::optional<double> floor_z_;
    std::vector<Eigen::AlignedBox3d> boxes_;
};

}  // namespace kestrel::sim::test
