// Attitude convention of the simulator: Z-Y-X (yaw, pitch, roll) Euler angles, radians.
// R = Rz(yaw) * Ry(pitch) * Rx(roll) maps body-frame vectors to the world frame (body x forward,
// y left, z up). Positive roll lowers the right (-y) side, positive pitch lowers the nose (+x),
// positive yaw turns anticlockwise seen from above.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace kestrel::sim {

inline Eigen::Matrix3d bodyToWorld(double roll, double pitch, double yaw) {
    return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
            Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
            Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
        .toRotationMatrix();
}

}  // namespace kestrel::sim
