// Labelled 3D markers over the inspector's cloud (issue 8 §4 "the hottest spots marked with their
// coordinates", §5 the change clusters): a world point, a short text and a colour, drawn by
// CloudView as a glyph with its label on top of the rendered cloud. They are painted with
// QPainter over VTK's frame after it is blitted (not VTK actors), so they are never hidden by the
// points, never decimated by the level of detail, use the station's own fonts, and need no VTK
// text module.
// This file holds the placement (where each marker lands on screen, which are left out) and the
// painting; CloudView (cloud_view.h) keeps the named marker sets and calls both every frame.
// Units: metres (world frame, x forward, y left, z up); pixels as cloud_camera.h (logical
// pixels, x right, y down, origin top-left). GUI thread only (QPainter, QFont).
#pragma once

#include <QColor>
#include <QFont>
#include <QPointF>
#include <QRectF>
#include <QString>
#include <vector>

#include <Eigen/Core>

#include "kestrel/widgets/cloud_camera.h"

class QPainter;

namespace kestrel::widgets {

struct CloudMarker {
    Eigen::Vector3d position = Eigen::Vector3d::Zero();  // m, world frame
    QString text;                                        // may hold '\n'; empty: glyph only
    QColor colour = QColor(255, 255, 255);               // the glyph's fill and label's frame
    bool highlighted = false;  // drawn larger, ringed, with a bold label, over the others
};

// One marker as it will be drawn.
struct PlacedMarker {
    std::size_t index = 0;  // into the list given to placeMarkers()
    QPointF anchor;         // the projected world point (the glyph's centre), pixels
    double radius_px = 0;   // the glyph's half size
    QRectF label;           // the label's box (empty without text)
    double depth = 0;       // distance from the eye along the view direction, m
};

struct MarkerStyle {
    static constexpr double kRadiusPx = 6;            // the glyph's half size
    static constexpr double kHighlightRadiusPx = 10;  // ... when highlighted
    static constexpr double kLabelGapPx = 4;          // glyph edge → label box
    static constexpr double kLabelPaddingPx = 3;      // label box → text
};

// Where each marker lands in a width × height viewport (> 0) seen from `pose`. Left out: markers
// with a non-finite position, behind the eye, or whose anchor lies outside the viewport. The
// label sits right of and above the glyph, moved left / down to stay inside the viewport where it
// would leave it. Order: far to near, highlighted ones last (painted in this order, so the
// nearest and the highlighted end on top).
std::vector<PlacedMarker> placeMarkers(const CameraPose& pose,
                                       const std::vector<CloudMarker>& markers, int width,
                                       int height, const QFont& font);

// Paints `placed` (from placeMarkers() over the same `markers`): a diamond filled with the
// marker's colour and outlined in black (a white ring around a highlighted one), then the label
// — light text on a dark, mostly opaque box framed in the marker's colour.
void paintMarkers(QPainter& painter, const std::vector<CloudMarker>& markers,
                  const std::vector<PlacedMarker>& placed, const QFont& font);

}  // namespace kestrel::widgets
