// BeamProjection: one LiDAR return → world point, for the station's views of scans (the 2D map,
// the 3D inspector, the mission report's cloud), with the frames of kestrel/sensors/frames.h:
// the return at range r and bearing b lies at the body point mount.offset + r·(cos b', sin b', 0),
// b' = b + mount.yaw, and body → world is R = Rz(yaw)·Ry(pitch)·Rx(roll) plus the position.
// A SCAN line already carries the sensor's origin and bearings from the body's forward axis
// (RLLC.md §5.6), so live scans take the zero mount; a black box's scans take the mount its
// header recorded (BLACKBOX.md, lidar_mount). Pure, header-only.
#pragma once

#include <Eigen/Core>
#include <array>

#include "kestrel/sensors/frames.h"

namespace kestrel::station {

class BeamProjection {
  public:
    // Position (m) and attitude (rad) of the body; where the LiDAR sits on it.
    BeamProjection(double x, double y, double z, double roll, double pitch, double yaw,
                   const frames::LidarMount& mount = {})
        : position_(x, y, z), rotation_(frames::bodyToWorld(roll, pitch, yaw)), mount_(mount) {}

    // World point (x, y, z) of range r (m) at bearing b (rad, the sensor's).
    std::array<double, 3> operator()(double r, double b) const {
        const Eigen::Vector3d w = position_ + rotation_ * frames::beamInBody(mount_, r, b);
        return {w.x(), w.y(), w.z()};
    }

  private:
    Eigen::Vector3d position_;
    Eigen::Matrix3d rotation_;
    frames::LidarMount mount_;
};

}  // namespace kestrel::station
