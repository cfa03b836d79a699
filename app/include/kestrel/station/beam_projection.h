// BeamProjection: one LiDAR return → world point, for the station's views of scans (the 2D map,
// the 3D inspector, the mission report's cloud). The beam lies in the body's x-y plane: range r
// at bearing b (rad, 0 = body +x, anticlockwise from above) is the body point (r cos b, r sin b,
// 0); body → world is R = Rz(yaw)·Ry(pitch)·Rx(roll) plus the vehicle's position (the frames of
// onboard/sensors/samples.h; mounting offsets are not known to the station and taken as zero).
// Pure, header-only.
#pragma once

#include <array>
#include <cmath>

namespace kestrel::station {

class BeamProjection {
  public:
    // m and rad.
    BeamProjection(double x, double y, double z, double roll, double pitch, double yaw)
        : x_(x),
          y_(y),
          z_(z),
          cr_(std::cos(roll)),
          sr_(std::sin(roll)),
          cp_(std::cos(pitch)),
          sp_(std::sin(pitch)),
          cy_(std::cos(yaw)),
          sy_(std::sin(yaw)) {}

    // World point (x, y, z) of range r (m) at bearing b (rad).
    std::array<double, 3> operator()(double r, double b) const {
        const double bx = r * std::cos(b), by = r * std::sin(b);
        // Ry·Rx·(bx, by, 0), then Rz.
        const double lx = cp_ * bx + sp_ * sr_ * by;
        const double ly = cr_ * by;
        const double lz = -sp_ * bx + cp_ * sr_ * by;
        return {x_ + cy_ * lx - sy_ * ly, y_ + sy_ * lx + cy_ * ly, z_ + lz};
    }

  private:
    double x_, y_, z_;
    double cr_, sr_, cp_, sp_, cy_, sy_;
};

}  // namespace kestrel::station
