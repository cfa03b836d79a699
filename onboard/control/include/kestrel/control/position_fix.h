// A position fix from a localisation source (SLAM, or a test's stand-in), as the estimator takes
// it. Deliberately the control library's own small type: the daemon converts the SLAM library's
// fix into this, so control does not depend on slam/.
//
// Frames: world (samples.h). t is the time the fix is VALID at (the scan's time), not the time it
// arrived: the estimator compensates the delay. covariance: rows/cols x, y, z in m² (the z row
// and column are ignored when z is absent). degenerate: the geometry leaves a direction
// unconstrained (corridor, featureless hall): the estimator uses only the directions the
// covariance constrains (estimator.h). heading_free: the degenerate direction is the heading (a
// round shaft constrains x and y, its centre, not the rotation about it): x and y are used along
// every direction the covariance keeps tight, even when none is loose. matched = false: the source
// could not localise this scan at all (its pose is only its own prediction): not used.
#pragma once

#include <Eigen/Core>
#include <optional>

namespace kestrel::control {

struct PositionFix {
    double t = 0;                                                     // s, validity time
    double x = 0, y = 0;                                              // m, world
    std::optional<double> z;                                          // m, world (SLAM 3D only)
    std::optional<double> yaw;                                        // rad, world heading
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity() * 0.01;  // m²
    double yaw_variance = 0.001;                                      // rad²
    bool degenerate = false;
    bool heading_free = false;  // degenerate in the heading only (see above)
    bool matched = true;
};

}  // namespace kestrel::control
