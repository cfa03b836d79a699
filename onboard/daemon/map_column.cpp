#include "map_column.h"

#include <cmath>

namespace kestrel::daemon {

std::vector<Eigen::Vector3d> columnPoints(const slam::PointCloud& map,
                                          const slam::Pose2D& map_to_world,
                                          const Eigen::Vector3d& at, double radius) {
    std::vector<Eigen::Vector3d> out;
    const double r2 = radius * radius;
    const double c = std::cos(map_to_world.yaw), s = std::sin(map_to_world.yaw);
    for (const auto& p : map) {
        const Eigen::Vector3d w(map_to_world.x + c * p.x() - s * p.y(),
                                map_to_world.y + s * p.x() + c * p.y(), p.z());
        if ((w - at).head<2>().squaredNorm() <= r2) out.push_back(w);
    }
    return out;
}

}  // namespace kestrel::daemon
