#include "kestrel/widgets/map_transform.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace kestrel::widgets {

void MapTransform::setZoom(double px_per_m) {
    if (!std::isfinite(px_per_m)) return;
    zoom_ = std::clamp(px_per_m, kMinZoom, kMaxZoom);
}

void MapTransform::setViewRotation(double rad) {
    if (!std::isfinite(rad)) return;
    double a = std::remainder(rad, 2.0 * std::numbers::pi);
    if (a <= -std::numbers::pi) a += 2.0 * std::numbers::pi;
    rotation_ = a;
}

// World → view: d = world - center; e = R(-rotation) d gives (up, left) components in metres;
// screen = viewport centre + (-left, -up) * zoom.
QPointF MapTransform::worldToScreen(QPointF world) const {
    const double dx = world.x() - center_.x();
    const double dy = world.y() - center_.y();
    const double c = std::cos(rotation_), s = std::sin(rotation_);
    const double up = c * dx + s * dy;
    const double left = -s * dx + c * dy;
    return {viewport_.width() / 2.0 - left * zoom_, viewport_.height() / 2.0 - up * zoom_};
}

QPointF MapTransform::screenToWorld(QPointF screen) const {
    const double left = (viewport_.width() / 2.0 - screen.x()) / zoom_;
    const double up = (viewport_.height() / 2.0 - screen.y()) / zoom_;
    const double c = std::cos(rotation_), s = std::sin(rotation_);
    return {center_.x() + c * up - s * left, center_.y() + s * up + c * left};
}

bool MapTransform::zoomAt(QPointF screen, double factor) {
    if (!std::isfinite(factor) || factor <= 0.0) return false;
    const QPointF anchor = screenToWorld(screen);
    setZoom(zoom_ * factor);
    // Shift the centre so `anchor` maps back to `screen` at the new zoom.
    const QPointF now = screenToWorld(screen);
    center_ += anchor - now;
    return true;
}

void MapTransform::panByPixels(QPointF screen_delta) {
    const QPointF mid(viewport_.width() / 2.0, viewport_.height() / 2.0);
    // The world point that was at (mid - delta) comes to the middle.
    center_ = screenToWorld(mid - screen_delta);
}

double MapTransform::screenAngleFromUp(double world_angle) const {
    // A world direction rotated anticlockwise from the view's up by (angle - rotation) appears
    // rotated anticlockwise on screen too (x up / y left keeps handedness), i.e. negative in
    // Qt's clockwise painter angles.
    return -(world_angle - rotation_);
}

}  // namespace kestrel::widgets
