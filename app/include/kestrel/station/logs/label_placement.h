// Label placement for the report's figures: text labels beside point markers that never overlap
// each other, never cover a marker, and stay inside the plot (the radiation plot's hot spots are
// often a few pixels apart). Greedy, in the given order (the most important first): each label
// takes the first free candidate position on rings around its anchor (right, above, left, below,
// then the diagonals, at growing distance); a label with no free candidate goes into a column
// at the plot's top-right corner, below the previous such label. A placed label away from its
// anchor gets a leader line (drawn by the caller).
// Units: device pixels of the painter. Pure; not thread-safe.
#pragma once

#include <QPointF>
#include <QRectF>
#include <QSizeF>
#include <vector>

namespace kestrel::station {

struct LabelRequest {
    QPointF anchor;  // the marker's centre
    QSizeF size;     // the text's bounding box
};

// One rect per request, in the same order. `markers` are rects labels must not cover (every
// marker of the plot, the anchors' included); `area` the plot area.
std::vector<QRectF> placeLabels(const std::vector<LabelRequest>& requests,
                                const std::vector<QRectF>& markers, const QRectF& area);

}  // namespace kestrel::station
