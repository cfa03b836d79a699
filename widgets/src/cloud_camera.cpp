#include "kestrel/widgets/cloud_camera.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace kestrel::widgets {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kMargin = 1.1;          // frame the bounds with 10 % to spare
constexpr double kMaxElevationDeg = 89;  // orbit stops short of the poles
}  // namespace

void CloudBounds::add(const Eigen::Vector3d& p) {
    if (empty) {
        min = max = p;
        empty = false;
        return;
    }
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
}

double CloudBounds::radius() const {
    if (empty) return 1.0;
    return std::max(1.0, (max - min).norm() / 2);
}

Eigen::Vector3d CameraPose::forward() const {
    return (focal - position).normalized();
}

Eigen::Vector3d CameraPose::right() const {
    return forward().cross(up).normalized();
}

Eigen::Vector3d CameraPose::upOrtho() const {
    return right().cross(forward()).normalized();
}

CameraPose presetPose(CameraPreset preset, const CloudBounds& bounds, double aspect) {
    aspect = aspect > 0 ? aspect : 1.0;
    const Eigen::Vector3d c = bounds.center();
    const Eigen::Vector3d ext =
        bounds.empty ? Eigen::Vector3d(2, 2, 2) : Eigen::Vector3d(bounds.max - bounds.min);
    const double r = bounds.radius();
    CameraPose pose;
    pose.focal = c;
    switch (preset) {
        case CameraPreset::Plan: {
            // Screen up = +x, screen right = -y (x forward, y left seen from above).
            pose.parallel = true;
            pose.up = {1, 0, 0};
            pose.position = c + Eigen::Vector3d(0, 0, 2 * r + ext.z());
            const double half_h = std::max(ext.x() / 2, ext.y() / 2 / aspect);
            pose.parallel_scale = std::max(0.5, half_h) * kMargin;
            break;
        }
        case CameraPreset::Side: {
            // Looking along +y: screen right = +x, screen up = +z.
            pose.parallel = true;
            pose.up = {0, 0, 1};
            pose.position = c - Eigen::Vector3d(0, 2 * r + ext.y(), 0);
            const double half_h = std::max(ext.z() / 2, ext.x() / 2 / aspect);
            pose.parallel_scale = std::max(0.5, half_h) * kMargin;
            break;
        }
        case CameraPreset::Perspective: {
            pose.parallel = false;
            pose.view_angle_deg = 30;
            const double az = -135 * kDeg, el = 35 * kDeg;
            const Eigen::Vector3d dir(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                                      std::sin(el));
            // Distance at which the bounding sphere fits the narrower field of view.
            const double half_v = pose.view_angle_deg / 2 * kDeg;
            const double half_fov = std::min(half_v, std::atan(std::tan(half_v) * aspect));
            const double dist = r * kMargin / std::sin(half_fov);
            pose.position = c + dir * dist;
            pose.up = {0, 0, 1};
            pose.up = pose.upOrtho();
            break;
        }
    }
    return pose;
}

Ray pixelRay(const CameraPose& pose, double px, double py, int width, int height) {
    const double w = std::max(1, width), h = std::max(1, height);
    const double nx = 2 * px / w - 1;  // -1 left edge … +1 right edge
    const double ny = 1 - 2 * py / h;  // +1 top edge … -1 bottom edge
    const double aspect = w / h;
    const Eigen::Vector3d f = pose.forward(), r = pose.right(), u = pose.upOrtho();
    if (pose.parallel) {
        const double s = pose.parallel_scale;
        return {pose.position + r * (nx * s * aspect) + u * (ny * s), f};
    }
    const double t = std::tan(pose.view_angle_deg / 2 * kDeg);
    return {pose.position, (f + r * (nx * t * aspect) + u * (ny * t)).normalized()};
}

std::optional<Eigen::Vector2d> projectToPixel(const CameraPose& pose, const Eigen::Vector3d& p,
                                              int width, int height) {
    const double w = std::max(1, width), h = std::max(1, height);
    const double aspect = w / h;
    const Eigen::Vector3d f = pose.forward(), r = pose.right(), u = pose.upOrtho();
    if (!f.allFinite() || !r.allFinite()) return std::nullopt;
    const Eigen::Vector3d d = p - pose.position;
    double nx, ny;
    if (pose.parallel) {
        const double s = pose.parallel_scale;
        if (s <= 0) return std::nullopt;
        nx = d.dot(r) / (s * aspect);
        ny = d.dot(u) / s;
    } else {
        const double depth = d.dot(f);
        if (depth <= 0) return std::nullopt;
        const double t = std::tan(pose.view_angle_deg / 2 * kDeg);
        nx = d.dot(r) / (depth * t * aspect);
        ny = d.dot(u) / (depth * t);
    }
    return Eigen::Vector2d((nx + 1) * w / 2, (1 - ny) * h / 2);
}

double pixelSizeAt(const CameraPose& pose, double depth, int height) {
    const double h = std::max(1, height);
    if (pose.parallel) return 2 * pose.parallel_scale / h;
    return 2 * std::max(0.0, depth) * std::tan(pose.view_angle_deg / 2 * kDeg) / h;
}

CameraPose orbit(const CameraPose& pose, double azimuth_deg, double elevation_deg) {
    CameraPose out = pose;
    Eigen::Vector3d v = pose.position - pose.focal;
    const double dist = v.norm();
    if (dist <= 0) return out;
    double az = std::atan2(v.y(), v.x()) + azimuth_deg * kDeg;
    double el = std::asin(std::clamp(v.z() / dist, -1.0, 1.0)) + elevation_deg * kDeg;
    el = std::clamp(el, -kMaxElevationDeg * kDeg, kMaxElevationDeg * kDeg);
    v = dist *
        Eigen::Vector3d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
    out.position = pose.focal + v;
    // Keep z up on screen (turntable orbit): the view-up is z, orthogonalised.
    out.up = {0, 0, 1};
    out.up = out.upOrtho();
    return out;
}

CameraPose dolly(const CameraPose& pose, double factor) {
    if (!(factor > 0)) return pose;
    CameraPose out = pose;
    if (pose.parallel) {
        out.parallel_scale = pose.parallel_scale / factor;
    } else {
        out.position = pose.focal + (pose.position - pose.focal) / factor;
    }
    return out;
}

CameraPose pan(const CameraPose& pose, double dx_px, double dy_px, int width, int height) {
    const double depth = (pose.focal - pose.position).norm();
    const double m = pixelSizeAt(pose, depth, height);
    (void)width;
    // Drag right → the scene moves right → the camera moves left.
    const Eigen::Vector3d shift = -pose.right() * (dx_px * m) + pose.upOrtho() * (dy_px * m);
    CameraPose out = pose;
    out.position += shift;
    out.focal += shift;
    return out;
}

}  // namespace kestrel::widgets
