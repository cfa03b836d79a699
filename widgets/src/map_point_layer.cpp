#include "kestrel/widgets/map_point_layer.h"

#include <QTransform>
#include <algorithm>
#include <array>
#include <cmath>

namespace kestrel::widgets {

namespace {
struct Box {
    double x0, x1, y0, y1;  // world metres
};

Box visibleBox(const MapTransform& view) {
    const QSizeF v = view.viewport();
    const std::array<QPointF, 4> corners{
        view.screenToWorld({0, 0}), view.screenToWorld({v.width(), 0}),
        view.screenToWorld({0, v.height()}), view.screenToWorld({v.width(), v.height()})};
    Box b{corners[0].x(), corners[0].x(), corners[0].y(), corners[0].y()};
    for (const QPointF& c : corners) {
        b.x0 = std::min(b.x0, c.x());
        b.x1 = std::max(b.x1, c.x());
        b.y0 = std::min(b.y0, c.y());
        b.y1 = std::max(b.y1, c.y());
    }
    return b;
}

int32_t cellOf(double v) {
    return static_cast<int32_t>(std::floor(v / MapPointLayer::kCellM));
}

// Screen transform of an affine world→screen map, from three mapped points.
QTransform affineFrom(QPointF origin, QPointF ex, QPointF ey) {
    return QTransform(ex.x() - origin.x(), ex.y() - origin.y(), ey.x() - origin.x(),
                      ey.y() - origin.y(), origin.x(), origin.y());
}
}  // namespace

int64_t MapPointLayer::tileKey(int level, int32_t i, int32_t j) {
    // 8 bits of level, 28 bits of each index (±134 million tiles: far beyond any arena).
    const uint64_t l = static_cast<uint8_t>(level);
    const uint64_t a = static_cast<uint32_t>(i) & 0x0FFFFFFFu;
    const uint64_t b = static_cast<uint32_t>(j) & 0x0FFFFFFFu;
    return static_cast<int64_t>((l << 56) | (a << 28) | b);
}

double MapPointLayer::levelZoom(int level) {
    return std::exp2(level / 2.0);
}

size_t MapPointLayer::addPoints(const std::vector<MapPoint>& points) {
    // Levels currently cached (usually one or two), to patch their tiles.
    std::vector<int> levels;
    for (const auto& [k, t] : tiles_) {
        if (std::find(levels.begin(), levels.end(), t.level) == levels.end()) {
            levels.push_back(t.level);
        }
    }
    size_t added = 0;
    for (const MapPoint& p : points) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
        grid_[cellKey(cellOf(p.x), cellOf(p.y))].push_back(p);
        ++added;
        for (int level : levels) {
            const double zq = levelZoom(level);
            const double s = kTilePx / zq;
            const double m = point_px_ / zq;  // a point's square may spill into a neighbour
            const auto i0 = static_cast<int32_t>(std::floor((p.x - m) / s));
            const auto i1 = static_cast<int32_t>(std::floor((p.x + m) / s));
            const auto j0 = static_cast<int32_t>(std::floor((p.y - m) / s));
            const auto j1 = static_cast<int32_t>(std::floor((p.y + m) / s));
            for (int32_t i = i0; i <= i1; ++i) {
                for (int32_t j = j0; j <= j1; ++j) {
                    auto it = tiles_.find(tileKey(level, i, j));
                    if (it == tiles_.end() || it->second.full_repaint) continue;
                    Tile& t = it->second;
                    t.pending.push_back(p);
                    if (t.pending.size() > kRepaintLimit) {
                        t.full_repaint = true;
                        t.pending.clear();
                        t.pending.shrink_to_fit();
                    }
                }
            }
        }
    }
    size_ += added;
    return added;
}

void MapPointLayer::clear() {
    grid_.clear();
    tiles_.clear();
    size_ = 0;
}

bool MapPointLayer::setHeightRange(double low, double high) {
    if (!ramp_.setRange(low, high)) return false;
    tiles_.clear();
    return true;
}

void MapPointLayer::setPointSizePx(int px) {
    const int clamped = std::clamp(px, 1, 4);
    if (clamped == point_px_) return;
    point_px_ = clamped;
    tiles_.clear();
}

void MapPointLayer::setCacheEnabled(bool on) {
    cache_enabled_ = on;
    if (!on) tiles_.clear();
}

void MapPointLayer::paintInto(Tile& tile, const MapPoint* begin, const MapPoint* end) const {
    const double zq = levelZoom(tile.level);
    const double s = kTilePx / zq;
    // Tile pixel (col, row) ↔ world: row grows as x falls, col grows as y falls (north up:
    // +x up, +y left), origin at the tile's (max x, max y) corner.
    const double top_x = (tile.i + 1) * s;
    const double left_y = (tile.j + 1) * s;
    const double half = point_px_ / 2.0;
    const int stride = static_cast<int>(tile.image.bytesPerLine() / 4);
    auto* bits = reinterpret_cast<QRgb*>(tile.image.bits());
    for (const MapPoint* p = begin; p != end; ++p) {
        const auto c0 = static_cast<int>(std::floor((left_y - p->y) * zq - half));
        const auto r0 = static_cast<int>(std::floor((top_x - p->x) * zq - half));
        if (c0 >= kTilePx || r0 >= kTilePx || c0 + point_px_ <= 0 || r0 + point_px_ <= 0) continue;
        const QRgb colour = ramp_.rgb(p->z);
        for (int r = std::max(r0, 0); r < std::min(r0 + point_px_, kTilePx); ++r) {
            QRgb* line = bits + r * stride;
            for (int c = std::max(c0, 0); c < std::min(c0 + point_px_, kTilePx); ++c) {
                line[c] = colour;
            }
        }
    }
}

void MapPointLayer::renderTile(Tile& tile) {
    ++tiles_rendered_;
    tile.pending.clear();
    tile.pending.shrink_to_fit();
    tile.full_repaint = false;
    const double zq = levelZoom(tile.level);
    const double s = kTilePx / zq;
    const double m = point_px_ / zq;
    const int32_t cx0 = cellOf(tile.i * s - m), cx1 = cellOf((tile.i + 1) * s + m);
    const int32_t cy0 = cellOf(tile.j * s - m), cy1 = cellOf((tile.j + 1) * s + m);
    bool any = false;
    for (int32_t cx = cx0; cx <= cx1; ++cx) {
        for (int32_t cy = cy0; cy <= cy1; ++cy) {
            auto it = grid_.find(cellKey(cx, cy));
            if (it == grid_.end() || it->second.empty()) continue;
            if (!any) {
                tile.image = QImage(kTilePx, kTilePx, QImage::Format_ARGB32_Premultiplied);
                tile.image.fill(Qt::transparent);
                any = true;
            }
            paintInto(tile, it->second.data(), it->second.data() + it->second.size());
        }
    }
    if (!any) tile.image = QImage();
}

void MapPointLayer::draw(QPainter& painter, const MapTransform& view) {
    ++frame_;
    if (size_ == 0) return;
    if (!cache_enabled_) {
        drawDirect(painter, view);
        return;
    }
    const int level = static_cast<int>(std::lround(2.0 * std::log2(view.zoom())));
    const double zq = levelZoom(level);
    const double s = kTilePx / zq;
    const Box box = visibleBox(view);
    const auto i0 = static_cast<int32_t>(std::floor(box.x0 / s));
    const auto i1 = static_cast<int32_t>(std::floor(box.x1 / s));
    const auto j0 = static_cast<int32_t>(std::floor(box.y0 / s));
    const auto j1 = static_cast<int32_t>(std::floor(box.y1 / s));

    painter.save();
    const QTransform base = painter.transform();
    for (int32_t i = i0; i <= i1; ++i) {
        for (int32_t j = j0; j <= j1; ++j) {
            const int64_t k = tileKey(level, i, j);
            auto it = tiles_.find(k);
            if (it == tiles_.end()) {
                Tile t;
                t.level = level;
                t.i = i;
                t.j = j;
                it = tiles_.emplace(k, std::move(t)).first;
                renderTile(it->second);
            } else if (it->second.full_repaint) {
                renderTile(it->second);
            } else if (!it->second.pending.empty()) {
                Tile& t = it->second;
                if (t.image.isNull()) {
                    t.image = QImage(kTilePx, kTilePx, QImage::Format_ARGB32_Premultiplied);
                    t.image.fill(Qt::transparent);
                }
                paintInto(t, t.pending.data(), t.pending.data() + t.pending.size());
                points_patched_ += t.pending.size();
                t.pending.clear();
            }
            Tile& t = it->second;
            t.last_used = frame_;
            if (t.image.isNull()) continue;
            // Tile pixel (c, r) is world (top_x - r / zq, left_y - c / zq).
            const double top_x = (i + 1) * s, left_y = (j + 1) * s;
            const QPointF o = view.worldToScreen({top_x, left_y});
            const QPointF ec = view.worldToScreen({top_x, left_y - 1.0 / zq});
            const QPointF er = view.worldToScreen({top_x - 1.0 / zq, left_y});
            painter.setTransform(affineFrom(o, ec, er) * base);
            painter.drawImage(QPointF(0, 0), t.image);
        }
    }
    painter.restore();
    evict();
}

void MapPointLayer::evict() {
    if (tiles_.size() <= kMaxTiles) return;
    std::vector<std::pair<uint64_t, int64_t>> by_age;
    by_age.reserve(tiles_.size());
    for (const auto& [k, t] : tiles_) {
        if (t.last_used != frame_) by_age.emplace_back(t.last_used, k);
    }
    std::sort(by_age.begin(), by_age.end());
    size_t excess = tiles_.size() - kMaxTiles;
    for (const auto& [age, k] : by_age) {
        if (excess == 0) break;
        tiles_.erase(k);
        --excess;
    }
}

void MapPointLayer::drawDirect(QPainter& painter, const MapTransform& view) const {
    // The baseline: every visible point transformed and drawn every frame, batched by colour.
    constexpr int kBuckets = 32;
    std::array<std::vector<QPointF>, kBuckets> buckets;
    const Box box = visibleBox(view);
    const double margin = point_px_ / view.zoom();
    const double span = ramp_.high() - ramp_.low();
    for (int32_t cx = cellOf(box.x0 - margin); cx <= cellOf(box.x1 + margin); ++cx) {
        for (int32_t cy = cellOf(box.y0 - margin); cy <= cellOf(box.y1 + margin); ++cy) {
            auto it = grid_.find(cellKey(cx, cy));
            if (it == grid_.end()) continue;
            for (const MapPoint& p : it->second) {
                const double t = std::clamp((p.z - ramp_.low()) / span, 0.0, 1.0);
                buckets[static_cast<size_t>(t * (kBuckets - 1) + 0.5)].push_back(
                    view.worldToScreen({p.x, p.y}));
            }
        }
    }
    painter.save();
    for (int b = 0; b < kBuckets; ++b) {
        if (buckets[static_cast<size_t>(b)].empty()) continue;
        QPen pen(QColor::fromRgb(HeightColourRamp::viridis(b / (kBuckets - 1.0))));
        pen.setWidthF(point_px_);
        pen.setCapStyle(Qt::SquareCap);
        painter.setPen(pen);
        const auto& v = buckets[static_cast<size_t>(b)];
        painter.drawPoints(v.data(), static_cast<int>(v.size()));
    }
    painter.restore();
}

}  // namespace kestrel::widgets
