#include "kestrel/slam/submap_grid.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <stdexcept>

namespace kestrel::slam {

namespace {

// Sliding-window maximum over `w` cells starting at each index: out[i] = max(in[i .. i+w)),
// reading zeros beyond `in`; out has in.size() + w − 1 entries, index i − (w − 1) ↦ window from
// i − (w − 1). Monotone deque, O(n).
std::vector<std::uint8_t> windowMax(const std::vector<std::uint8_t>& in, int w) {
    const int n = static_cast<int>(in.size());
    std::vector<std::uint8_t> out(static_cast<std::size_t>(n + w - 1), 0);
    std::deque<int> q;                           // indices into in, values descending
    for (int end = 0; end < n + w - 1; ++end) {  // window [end − w + 1, end]
        if (end < n) {
            while (!q.empty() && in[q.back()] <= in[end])
                q.pop_back();
            q.push_back(end);
        }
        while (!q.empty() && q.front() < end - w + 1)
            q.pop_front();
        out[end] = q.empty() ? 0 : in[q.front()];
    }
    return out;
}

}  // namespace

SubmapGrid::SubmapGrid(const std::vector<Eigen::Vector2d>& points, double resolution, double blur)
    : resolution_(resolution) {
    if (!(resolution > 0) || !(blur >= 0))
        throw std::invalid_argument("submap grid: resolution must be > 0 and blur >= 0");
    const int reach = static_cast<int>(std::ceil(3 * blur));
    Eigen::Vector2d lo = Eigen::Vector2d::Zero(), hi = Eigen::Vector2d::Zero();
    if (!points.empty()) {
        lo = hi = points.front();
        for (const auto& p : points) {
            lo = lo.cwiseMin(p);
            hi = hi.cwiseMax(p);
        }
    }
    min_ = lo - Eigen::Vector2d::Constant((reach + 1) * resolution);
    GridLevel g;
    g.width = static_cast<int>(std::ceil((hi.x() - min_.x()) / resolution)) + reach + 2;
    g.height = static_cast<int>(std::ceil((hi.y() - min_.y()) / resolution)) + reach + 2;
    g.cells.assign(static_cast<std::size_t>(g.width) * g.height, 0);
    std::vector<std::uint8_t> kernel;
    for (int dy = -reach; dy <= reach; ++dy)
        for (int dx = -reach; dx <= reach; ++dx) {
            const double d2 = dx * dx + dy * dy;
            const double v = blur > 0 ? std::exp(-d2 / (2 * blur * blur)) : (d2 == 0 ? 1.0 : 0.0);
            kernel.push_back(
                d2 <= 9 * blur * blur + 1e-9 ? static_cast<std::uint8_t>(std::lround(255 * v)) : 0);
        }
    for (const auto& p : points) {
        const Eigen::Vector2i c = cellOf(p);
        for (int dy = -reach; dy <= reach; ++dy)
            for (int dx = -reach; dx <= reach; ++dx) {
                const int x = c.x() + dx, y = c.y() + dy;
                if (x < 0 || y < 0 || x >= g.width || y >= g.height) continue;
                auto& cell = g.cells[static_cast<std::size_t>(y) * g.width + x];
                cell = std::max(
                    cell,
                    kernel[static_cast<std::size_t>(dy + reach) * (2 * reach + 1) + dx + reach]);
            }
    }
    levels_.push_back(std::move(g));
}

Eigen::Vector2i SubmapGrid::cellOf(const Eigen::Vector2d& p) const {
    return {static_cast<int>(std::floor((p.x() - min_.x()) / resolution_)),
            static_cast<int>(std::floor((p.y() - min_.y()) / resolution_))};
}

std::vector<GridLevel> SubmapGrid::maxGrids(int depth) const {
    if (depth < 0) throw std::invalid_argument("submap grid: depth must be >= 0");
    std::vector<GridLevel> out{levels_.front()};
    const GridLevel& b = levels_.front();
    for (int h = 1; h <= depth; ++h) {
        const int w = 1 << h;
        GridLevel g;
        // Cell (x, y) of level h, base index x0 = x + origin: max over base [x0, x0 + w).
        // windowMax's output index i covers input [i − w + 1, i], so origin = −(w − 1).
        g.origin_x = g.origin_y = -(w - 1);
        g.width = b.width + w - 1;
        g.height = b.height + w - 1;
        std::vector<std::uint8_t> rows(static_cast<std::size_t>(g.width) * b.height);
        std::vector<std::uint8_t> line(b.width);
        for (int y = 0; y < b.height; ++y) {
            std::copy_n(b.cells.begin() + static_cast<std::ptrdiff_t>(y) * b.width, b.width,
                        line.begin());
            const auto m = windowMax(line, w);
            std::copy(m.begin(), m.end(), rows.begin() + static_cast<std::ptrdiff_t>(y) * g.width);
        }
        g.cells.assign(static_cast<std::size_t>(g.width) * g.height, 0);
        std::vector<std::uint8_t> col(b.height);
        for (int x = 0; x < g.width; ++x) {
            for (int y = 0; y < b.height; ++y)
                col[y] = rows[static_cast<std::size_t>(y) * g.width + x];
            const auto m = windowMax(col, w);
            for (int y = 0; y < g.height; ++y)
                g.cells[static_cast<std::size_t>(y) * g.width + x] = m[y];
        }
        out.push_back(std::move(g));
    }
    return out;
}

double SubmapGrid::score(const std::vector<Eigen::Vector2d>& points) const {
    if (points.empty()) return 0;
    double sum = 0;
    for (const auto& p : points) {
        const Eigen::Vector2i c = cellOf(p);
        sum += base().at(c.x(), c.y());
    }
    return sum / (255.0 * points.size());
}

}  // namespace kestrel::slam
