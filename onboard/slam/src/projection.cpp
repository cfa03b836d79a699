#include "kestrel/slam/projection.h"

#include <Eigen/Geometry>
#include <cmath>

namespace kestrel::slam {

PointCloud scanToBody(const sensors::LidarScan& scan, const ProjectionConfig& config, int step) {
    PointCloud out;
    if (step < 1) step = 1;
    out.reserve(scan.range.size() / static_cast<std::size_t>(step) + 1);
    const Eigen::Vector3d offset = config.mount_offset;
    for (std::size_t i = 0; i < scan.range.size(); i += static_cast<std::size_t>(step)) {
        const double r = scan.range[i];
        if (!std::isfinite(r) || r < config.min_range || r > config.max_range) continue;
        const double b =
            scan.first_bearing + static_cast<double>(i) * scan.bearing_step + config.mount_yaw;
        const Eigen::Vector3d p = offset + r * Eigen::Vector3d(std::cos(b), std::sin(b), 0.0);
        out.push_back(p.cast<float>());
    }
    return out;
}

Eigen::Matrix3d bodyToWorld(double roll, double pitch, double yaw) {
    return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
            Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
            Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
        .toRotationMatrix();
}

PointCloud levelPoints(const PointCloud& body, double roll, double pitch) {
    const Eigen::Matrix3f r = bodyToWorld(roll, pitch, 0.0).cast<float>();
    PointCloud out;
    out.reserve(body.size());
    for (const auto& p : body)
        out.push_back(r * p);
    return out;
}

PointCloud bodyToWorldPoints(const PointCloud& body, double roll, double pitch, double yaw,
                             const Eigen::Vector3d& position) {
    const Eigen::Matrix3d r = bodyToWorld(roll, pitch, yaw);
    PointCloud out;
    out.reserve(body.size());
    for (const auto& p : body)
        out.push_back((r * p.cast<double>() + position).cast<float>());
    return out;
}

PointCloud projectScan(const sensors::LidarScan& scan, const ProjectionConfig& config, double roll,
                       double pitch, double yaw, const Eigen::Vector3d& position) {
    return bodyToWorldPoints(scanToBody(scan, config), roll, pitch, yaw, position);
}

}  // namespace kestrel::slam
