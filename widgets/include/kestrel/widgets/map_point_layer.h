// MapPointLayer: the navigation map's points (world x, y, z in metres, the frame of
// map_transform.h) kept in a spatial grid, and drawn through a cache of rendered tiles.
//
// Why: redrawing 10^6 points every frame is too slow for a fluid map (bench/map_view_bench). The
// layer renders square tiles of kTilePx pixels, world-aligned (north up), at quantised zoom levels
// (2^(k/2) px/m) into QImages and draws them through the view's affine transform, so panning,
// rotating (heading-up) and small zoom changes reuse them. New points are painted into the
// cached tiles they touch (incrementally) instead of invalidating the cache; a tile with very many
// pending points is re-rendered from the grid instead. The cache is bounded (LRU eviction).
// With the cache disabled, every draw() transforms and paints every visible point (the baseline).
//
// Colour: by height through a HeightColourRamp (changing its range re-renders the tiles).
// GUI thread only (QImage painting); not copyable.
#pragma once

#include <QImage>
#include <QPainter>
#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "kestrel/widgets/height_colour_ramp.h"
#include "kestrel/widgets/map_transform.h"

namespace kestrel::widgets {

struct MapPoint {
    float x = 0, y = 0, z = 0;  // metres, world frame
};

class MapPointLayer {
  public:
    static constexpr int kTilePx = 256;       // tile edge, pixels
    static constexpr double kCellM = 2.0;     // spatial grid cell edge, metres
    static constexpr size_t kMaxTiles = 256;  // ~64 MiB of ARGB tiles at most
    // A cached tile with more pending points than this is re-rendered rather than patched.
    static constexpr size_t kRepaintLimit = 20000;

    MapPointLayer() = default;
    MapPointLayer(const MapPointLayer&) = delete;
    MapPointLayer& operator=(const MapPointLayer&) = delete;

    // Appends points; non-finite ones are skipped. Returns how many were added.
    size_t addPoints(const std::vector<MapPoint>& points);
    void clear();
    size_t size() const { return size_; }

    // Height range of the colour ramp (metres, low < high); false and unchanged otherwise.
    bool setHeightRange(double low, double high);
    const HeightColourRamp& ramp() const { return ramp_; }

    // Edge of the square drawn per point, pixels (clamped to 1..4).
    void setPointSizePx(int px);
    int pointSizePx() const { return point_px_; }

    void setCacheEnabled(bool on);
    bool cacheEnabled() const { return cache_enabled_; }

    // Draws the points visible in `view` (its viewport) with `painter` (device pixels = view
    // pixels). Leaves the painter's state as it found it.
    void draw(QPainter& painter, const MapTransform& view);

    // Statistics, for tests and the benchmark.
    size_t cachedTiles() const { return tiles_.size(); }
    size_t tilesRendered() const { return tiles_rendered_; }  // full tile renders so far
    size_t pointsPatched() const { return points_patched_; }  // incremental tile paints

  private:
    struct Tile {
        int level = 0;
        int32_t i = 0, j = 0;
        QImage image;                   // null when the tile holds no points
        std::vector<MapPoint> pending;  // added since the image was rendered
        bool full_repaint = false;      // too many pending: re-render from the grid
        uint64_t last_used = 0;
    };
    static int64_t cellKey(int32_t a, int32_t b) {
        return static_cast<int64_t>((static_cast<uint64_t>(static_cast<uint32_t>(a)) << 32) |
                                    static_cast<uint32_t>(b));
    }
    static int64_t tileKey(int level, int32_t i, int32_t j);
    static double levelZoom(int level);

    void renderTile(Tile& tile);
    void paintInto(Tile& tile, const MapPoint* begin, const MapPoint* end) const;
    void drawDirect(QPainter& painter, const MapTransform& view) const;
    void evict();

    std::unordered_map<int64_t, std::vector<MapPoint>> grid_;
    std::unordered_map<int64_t, Tile> tiles_;
    HeightColourRamp ramp_;
    int point_px_ = 2;
    bool cache_enabled_ = true;
    size_t size_ = 0;
    uint64_t frame_ = 0;
    size_t tiles_rendered_ = 0;
    size_t points_patched_ = 0;
};

}  // namespace kestrel::widgets
