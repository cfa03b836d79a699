#include "kestrel/slam/correlative_matcher.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace kestrel::slam {

namespace {

struct Candidate {
    int angle = 0;     // index into the rotated scans
    int x = 0, y = 0;  // cell offset from the centre
    double score = 0;
};

// One rotation of the scan, discretised: the cells of its points with the window's centre
// translation applied.
using DiscreteScan = std::vector<Eigen::Vector2i>;

double scoreAt(const GridLevel& level, const DiscreteScan& scan, int dx, int dy) {
    long sum = 0;
    for (const auto& c : scan)
        sum += level.at(c.x() + dx, c.y() + dy);
    return static_cast<double>(sum) / (255.0 * static_cast<double>(scan.size()));
}

struct Search {
    const std::vector<GridLevel>& levels;
    const std::vector<DiscreteScan>& scans;
    int wx;  // cells each way
    long scored = 0;
    // Leaves within `exclude_r` cells of (exclude_x, exclude_y) are skipped (the runner-up search).
    int exclude_x = 0, exclude_y = 0, exclude_r = -1;

    bool excluded(const Candidate& c) const {
        const long dx = c.x - exclude_x, dy = c.y - exclude_y;
        return exclude_r >= 0 && dx * dx + dy * dy <= static_cast<long>(exclude_r) * exclude_r;
    }

    void scoreAll(std::vector<Candidate>& cs, int h) {
        for (auto& c : cs)
            c.score = scoreAt(levels[h], scans[c.angle], c.x, c.y);
        scored += static_cast<long>(cs.size());
        std::sort(cs.begin(), cs.end(),
                  [](const Candidate& a, const Candidate& b) { return a.score > b.score; });
    }

    // Best candidate at level 0 scoring > min_score among the descendants of cs (level h).
    Candidate branch(const std::vector<Candidate>& cs, int h, double min_score) {
        Candidate best;
        best.score = min_score;
        for (const Candidate& c : cs) {
            if (c.score <= best.score) break;
            if (h == 0) {
                if (excluded(c)) continue;
                return c;  // sorted: the first above the bound is the best
            }
            const int step = 1 << (h - 1);
            std::vector<Candidate> children;
            for (int ix : {0, step})
                for (int iy : {0, step}) {
                    const int x = c.x + ix, y = c.y + iy;
                    if (x > wx || y > wx) continue;
                    children.push_back({c.angle, x, y, 0});
                }
            scoreAll(children, h - 1);
            const Candidate b = branch(children, h - 1, best.score);
            if (b.score > best.score) best = b;
        }
        return best;
    }
};

}  // namespace

std::optional<CorrelativeMatch> matchCorrelative(const std::vector<Eigen::Vector2d>& points,
                                                 const SubmapGrid& grid,
                                                 const std::vector<GridLevel>& levels,
                                                 const Pose2D& centre,
                                                 const CorrelativeConfig& config) {
    if (static_cast<int>(levels.size()) != config.depth + 1)
        throw std::invalid_argument("correlative matcher: levels must be maxGrids(depth)");
    if (points.empty()) return std::nullopt;
    const double r = grid.resolution();
    double d_max = r;
    for (const auto& p : points)
        d_max = std::max(d_max, p.norm());
    const double step = std::acos(1 - r * r / (2 * d_max * d_max));
    const int n_angles = static_cast<int>(std::ceil(config.angular_window / step));
    const int wx = static_cast<int>(std::ceil(config.linear_window / r));
    std::vector<DiscreteScan> scans;
    std::vector<double> angles;
    for (int a = -n_angles; a <= n_angles; ++a) {
        const double yaw = centre.yaw + a * step;
        const double c = std::cos(yaw), s = std::sin(yaw);
        DiscreteScan d;
        d.reserve(points.size());
        for (const auto& p : points)
            d.push_back(
                grid.cellOf({centre.x + c * p.x() - s * p.y(), centre.y + s * p.x() + c * p.y()}));
        scans.push_back(std::move(d));
        angles.push_back(yaw);
    }
    Search search{levels, scans, wx};
    const int top = config.depth;
    const int top_step = 1 << top;
    std::vector<Candidate> cs;
    for (int a = 0; a < static_cast<int>(scans.size()); ++a)
        for (int x = -wx; x <= wx; x += top_step)
            for (int y = -wx; y <= wx; y += top_step)
                cs.push_back({a, x, y, 0});
    search.scoreAll(cs, top);
    const Candidate best = search.branch(cs, top, config.min_score);
    if (!(best.score > config.min_score)) return std::nullopt;
    const auto poseOf = [&](const Candidate& c) {
        return Pose2D{centre.x + c.x * r, centre.y + c.y * r, wrapAngle(angles[c.angle])};
    };
    CorrelativeMatch m;
    if (config.ambiguity_ratio > 0) {
        search.exclude_x = best.x;
        search.exclude_y = best.y;
        search.exclude_r = static_cast<int>(std::ceil(config.ambiguity_radius / r));
        const Candidate second = search.branch(cs, top, config.ambiguity_ratio * best.score);
        if (second.score > config.ambiguity_ratio * best.score) {
            m.runner_up = second.score;
            m.runner_up_pose = poseOf(second);
        }
    }
    m.pose = poseOf(best);
    m.score = best.score;
    m.candidates = search.scored;
    return m;
}

}  // namespace kestrel::slam
