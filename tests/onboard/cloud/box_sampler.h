// Test helper: a point cloud "scanned" from a scenario by sampling the surfaces of its boxes on a
// jittered grid (spacing in metres, a random grid offset and ±25 % jitter per point, so two
// samplings of the same surface never coincide but every point of one lies within ~0.75 spacing
// of the other). Downward faces are left out: no scanner sees a floor's underside or a crate's
// bottom. Only boxes are sampled; the test scenarios hold nothing else.
#pragma once

#include <Eigen/Geometry>
#include <random>
#include <variant>

#include "kestrel/cloud/cloud_io.h"
#include "kestrel/sim/scenario.h"

namespace kestrel::test {

inline cloud::Points sampleBoxes(const sim::Scenario& scenario, double spacing, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> jitter(-0.25 * spacing, 0.25 * spacing);
    std::uniform_real_distribution<double> offset(0, spacing);
    cloud::Points out;
    for (const auto& shape : scenario.shapes) {
        const auto* box = std::get_if<sim::BoxSpec>(&shape);
        if (!box) continue;
        const Eigen::Vector3d h = box->size / 2;
        const Eigen::Matrix3d R =
            Eigen::AngleAxisd(box->yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        // Each face: its axis (0, 1, 2), its sign; skip the downward face (axis 2, sign -1).
        for (int axis = 0; axis < 3; ++axis) {
            for (int sign : {-1, 1}) {
                if (axis == 2 && sign < 0) continue;
                const int u = (axis + 1) % 3, v = (axis + 2) % 3;
                const double ou = offset(rng), ov = offset(rng);
                for (double a = -h[u] + ou; a < h[u]; a += spacing) {
                    for (double b = -h[v] + ov; b < h[v]; b += spacing) {
                        Eigen::Vector3d local;
                        local[axis] = sign * h[axis];
                        local[u] = std::clamp(a + jitter(rng), -h[u], h[u]);
                        local[v] = std::clamp(b + jitter(rng), -h[v], h[v]);
                        const Eigen::Vector3d p = box->center + R * local;
                        out.push_back({float(p.x()), float(p.y()), float(p.z())});
                    }
                }
            }
        }
    }
    return out;
}

// The points moved by a rigid motion (yaw about z, then a translation).
inline cloud::Points moved(const cloud::Points& pts, double yaw_rad, const Eigen::Vector3d& t) {
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    cloud::Points out;
    out.reserve(pts.size());
    for (const auto& p : pts) {
        const Eigen::Vector3d q = R * Eigen::Vector3d(p[0], p[1], p[2]) + t;
        out.push_back({float(q.x()), float(q.y()), float(q.z())});
    }
    return out;
}

}  // namespace kestrel::test
