// MapTransform: the top-down map's view transform, world metres ↔ widget pixels. Pure value
// class (no QWidget, no painting), so it is unit-tested without a display.
//
// World frame: the vehicle's (RLLC TEL x, y): right-handed, z up, x forward at start, y left,
// yaw anticlockwise from +x seen from above, metres / radians.
// Screen frame: Qt widget pixels, origin top-left, x right, y down.
//
// Rotation: `viewRotation()` is the world direction (anticlockwise from +x, rad) that points
// straight UP on screen.
//   - North up (the seed's "Rotate North Up"): viewRotation = 0, so world +x is up and world +y is
//     LEFT on screen — the map reads like a plan seen from above, and a vehicle at yaw 0 points up.
//   - Heading up: the owner sets viewRotation = vehicle yaw, so the heading points up.
// Zoom: pixels per metre (> 0, clamped to [kMinZoom, kMaxZoom]).
// Pan: `center()` is the world point shown at the centre of the viewport.
//
// worldToScreen and screenToWorld are exact inverses (up to floating-point rounding) for any
// zoom, pan, rotation and viewport size.
#pragma once

#include <QPointF>
#include <QSizeF>

namespace kestrel::widgets {

class MapTransform {
  public:
    static constexpr double kMinZoom = 1.0;     // px/m: a 1 km wide area fits in a window
    static constexpr double kMaxZoom = 2000.0;  // px/m: 0.5 mm per pixel

    MapTransform() = default;

    void setViewport(QSizeF size) { viewport_ = size; }
    QSizeF viewport() const { return viewport_; }

    void setZoom(double px_per_m);  // clamped into [kMinZoom, kMaxZoom]
    double zoom() const { return zoom_; }

    void setCenter(QPointF world) { center_ = world; }
    QPointF center() const { return center_; }

    void setViewRotation(double rad);  // wrapped into (-pi, pi]
    double viewRotation() const { return rotation_; }

    QPointF worldToScreen(QPointF world) const;
    QPointF screenToWorld(QPointF screen) const;

    // Zooms by `factor` (> 0) so that the world point under `screen` stays under `screen`.
    // Returns false (and changes nothing) for a non-positive or non-finite factor. When the
    // zoom clamps, the point still stays fixed at the clamped zoom.
    bool zoomAt(QPointF screen, double factor);

    // Moves the view so the content follows a drag by `screen_delta` pixels (a grab-and-pull pan).
    void panByPixels(QPointF screen_delta);

    // Screen angle (rad, Qt's painter convention: clockwise positive since y points down) at which
    // a world direction `world_angle` (anticlockwise from +x) is drawn, measured from screen-up.
    // E.g. for drawing the vehicle's heading arrow with QPainter::rotate(degrees(...)).
    double screenAngleFromUp(double world_angle) const;

    // Distance in metres covered by `px` pixels at the current zoom.
    double metresFromPixels(double px) const { return px / zoom_; }

  private:
    QSizeF viewport_{640, 480};
    double zoom_ = 50.0;  // px/m
    QPointF center_{0, 0};
    double rotation_ = 0.0;
};

}  // namespace kestrel::widgets
