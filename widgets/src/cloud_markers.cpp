#include "kestrel/widgets/cloud_markers.h"

#include <QFontMetricsF>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>

namespace kestrel::widgets {

namespace {

QFont labelFont(const QFont& base, bool highlighted) {
    QFont f = base;
    f.setBold(highlighted);
    return f;
}

// The label's text box (without padding) for `text`, lines as given.
QSizeF textSize(const QString& text, const QFont& font) {
    const QFontMetricsF fm(font);
    return fm.boundingRect(QRectF(0, 0, 10000, 10000), Qt::AlignLeft | Qt::AlignTop, text).size();
}

}  // namespace

std::vector<PlacedMarker> placeMarkers(const CameraPose& pose,
                                       const std::vector<CloudMarker>& markers, int width,
                                       int height, const QFont& font) {
    std::vector<PlacedMarker> out;
    if (width <= 0 || height <= 0) return out;
    const Eigen::Vector3d fwd = pose.forward();
    for (std::size_t i = 0; i < markers.size(); ++i) {
        const CloudMarker& m = markers[i];
        if (!m.position.allFinite()) continue;
        const auto px = projectToPixel(pose, m.position, width, height);
        if (!px || !std::isfinite(px->x()) || !std::isfinite(px->y())) continue;
        if (px->x() < 0 || px->y() < 0 || px->x() >= width || px->y() >= height) continue;
        PlacedMarker p;
        p.index = i;
        p.anchor = QPointF(px->x(), px->y());
        p.radius_px = m.highlighted ? MarkerStyle::kHighlightRadiusPx : MarkerStyle::kRadiusPx;
        p.depth = (m.position - pose.position).dot(fwd);
        if (!m.text.isEmpty()) {
            const QSizeF s = textSize(m.text, labelFont(font, m.highlighted));
            const double pad = MarkerStyle::kLabelPaddingPx;
            QRectF r(0, 0, s.width() + 2 * pad, s.height() + 2 * pad);
            // Right of and above the glyph; kept inside the viewport where there is room.
            r.moveBottomLeft(QPointF(p.anchor.x() + p.radius_px + MarkerStyle::kLabelGapPx,
                                     p.anchor.y() - p.radius_px));
            if (r.right() > width)
                r.moveRight(p.anchor.x() - p.radius_px - MarkerStyle::kLabelGapPx);
            if (r.top() < 0) r.moveTop(p.anchor.y() + p.radius_px);
            if (r.left() < 0) r.moveLeft(0);
            if (r.bottom() > height) r.moveBottom(height);
            p.label = r;
        }
        out.push_back(p);
    }
    std::stable_sort(out.begin(), out.end(), [&](const PlacedMarker& a, const PlacedMarker& b) {
        const bool ha = markers[a.index].highlighted, hb = markers[b.index].highlighted;
        if (ha != hb) return hb;   // highlighted last
        return a.depth > b.depth;  // far first
    });
    return out;
}

void paintMarkers(QPainter& painter, const std::vector<CloudMarker>& markers,
                  const std::vector<PlacedMarker>& placed, const QFont& font) {
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing, true);
    for (const PlacedMarker& p : placed) {
        if (p.index >= markers.size()) continue;
        const CloudMarker& m = markers[p.index];
        const double r = p.radius_px;
        QPainterPath diamond;
        diamond.moveTo(p.anchor + QPointF(0, -r));
        diamond.lineTo(p.anchor + QPointF(r, 0));
        diamond.lineTo(p.anchor + QPointF(0, r));
        diamond.lineTo(p.anchor + QPointF(-r, 0));
        diamond.closeSubpath();
        if (m.highlighted) {
            painter.setPen(QPen(Qt::white, 2));
            painter.setBrush(Qt::NoBrush);
            painter.drawEllipse(p.anchor, r + 4, r + 4);
        }
        painter.setPen(QPen(Qt::black, 1.5));
        painter.setBrush(m.colour);
        painter.drawPath(diamond);
        if (p.label.isEmpty()) continue;
        painter.setPen(QPen(m.colour, m.highlighted ? 2 : 1));
        painter.setBrush(QColor(0, 0, 0, 200));
        painter.drawRect(p.label);
        painter.setFont(labelFont(font, m.highlighted));
        painter.setPen(QColor(240, 240, 240));
        const double pad = MarkerStyle::kLabelPaddingPx;
        painter.drawText(p.label.adjusted(pad, pad, -pad, -pad), Qt::AlignLeft | Qt::AlignTop,
                         m.text);
    }
    painter.restore();
}

}  // namespace kestrel::widgets
