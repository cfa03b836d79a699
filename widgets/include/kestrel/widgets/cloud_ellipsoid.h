// An uncertainty ellipsoid over the inspector's cloud (issue 23 §2: a located radiation source's
// 95 % region): its centre, principal axes and semi-axes, and the wireframe CloudView draws of
// it — the three principal sections (the ellipses through each pair of axes), as line segments.
// Units: metres, world frame (x forward, y left, z up). Pure, any thread.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

namespace kestrel::widgets {

struct CloudEllipsoid {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();          // m
    Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();        // column j: unit axis j
    Eigen::Vector3d semi_axes = Eigen::Vector3d::Constant(1);  // m along each axis, >= 0
};

using Segment3 = std::array<Eigen::Vector3d, 2>;

// The three principal ellipses, `segments` chords each (3 · segments in all, vertices on the
// ellipsoid); none for an ellipsoid with a non-finite number, a negative semi-axis or
// segments < 3.
std::vector<Segment3> ellipsoidOutline(const CloudEllipsoid& e, int segments = 48);

}  // namespace kestrel::widgets
