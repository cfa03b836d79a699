#include "kestrel/station/logs/label_placement.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace kestrel::station {
namespace {

bool free(const QRectF& r, const std::vector<QRectF>& placed, const std::vector<QRectF>& markers,
          const QRectF& area) {
    if (!area.contains(r)) return false;
    const auto hits = [&](const QRectF& o) { return o.intersects(r); };
    return std::none_of(placed.begin(), placed.end(), hits) &&
           std::none_of(markers.begin(), markers.end(), hits);
}

}  // namespace

std::vector<QRectF> placeLabels(const std::vector<LabelRequest>& requests,
                                const std::vector<QRectF>& markers, const QRectF& area) {
    // Unit directions: right, above, left, below, then the diagonals (screen y grows down).
    constexpr double k = 0.70710678118654752;
    static constexpr std::array<std::array<double, 2>, 8> kDirections{
        {{1, 0}, {0, -1}, {-1, 0}, {0, 1}, {k, -k}, {-k, -k}, {-k, k}, {k, k}}};
    constexpr std::array<double, 6> kRings{10, 22, 36, 54, 78, 110};  // px from the marker's edge
    std::vector<QRectF> placed;
    placed.reserve(requests.size());
    double column_y = area.top() + 2;
    for (const LabelRequest& q : requests) {
        const double w = q.size.width(), h = q.size.height();
        bool done = false;
        for (const double ring : kRings) {
            for (const auto& d : kDirections) {
                // The rect's nearest point to the anchor sits `ring` away along d.
                const QPointF c(q.anchor.x() + d[0] * (ring + w / 2),
                                q.anchor.y() + d[1] * (ring + h / 2));
                const QRectF r(c.x() - w / 2, c.y() - h / 2, w, h);
                if (free(r, placed, markers, area)) {
                    placed.push_back(r);
                    done = true;
                    break;
                }
            }
            if (done) break;
        }
        if (done) continue;
        // The column: free of the other column labels by construction; it may cover the plot's
        // points there but never another label.
        QRectF r(area.right() - w - 2, column_y, w, h);
        while (std::any_of(placed.begin(), placed.end(),
                           [&](const QRectF& o) { return o.intersects(r); }))
            r.moveTop(r.top() + h + 2);
        column_y = r.bottom() + 2;
        placed.push_back(r);
    }
    return placed;
}

}  // namespace kestrel::station
