// Loop closure's parts on synthetic 2D worlds: the pose graph, the match grid's precomputation
// stack, branch-and-bound search (exact pose, ambiguity), ICP verification, and the whole
// LoopCloser on a drifting trajectory around a room.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "kestrel/slam/correlative_matcher.h"
#include "kestrel/slam/loop_closure.h"
#include "kestrel/slam/loop_refine.h"
#include "kestrel/slam/pose_graph.h"
#include "kestrel/slam/slam.h"
#include "kestrel/slam/submap_grid.h"

namespace kestrel::slam {
namespace {

struct Segment {
    Eigen::Vector2d a, b;
};

// A 2D world of wall segments and a 360-beam ray caster (body frame points).
std::vector<Eigen::Vector2d> castScan(const std::vector<Segment>& world, const Pose2D& pose,
                                      double max_range = 15, int beams = 360) {
    std::vector<Eigen::Vector2d> out;
    const Eigen::Vector2d o(pose.x, pose.y);
    for (int i = 0; i < beams; ++i) {
        const double bearing = -M_PI + 2 * M_PI * i / beams;
        const Eigen::Vector2d d(std::cos(pose.yaw + bearing), std::sin(pose.yaw + bearing));
        double best = max_range;
        for (const auto& s : world) {
            const Eigen::Vector2d e = s.b - s.a;
            const double den = d.x() * e.y() - d.y() * e.x();
            if (std::abs(den) < 1e-12) continue;
            const Eigen::Vector2d w = s.a - o;
            const double t = (w.x() * e.y() - w.y() * e.x()) / den;
            const double u = (w.x() * d.y() - w.y() * d.x()) / den;
            if (t > 0.1 && u >= 0 && u <= 1) best = std::min(best, t);
        }
        if (best < max_range) out.emplace_back(best * std::cos(bearing), best * std::sin(bearing));
    }
    return out;
}

// A 12 × 8 m room with an asymmetric inner wall and two pillars.
std::vector<Segment> room() {
    std::vector<Segment> w{{{0, 0}, {12, 0}}, {{12, 0}, {12, 8}}, {{12, 8}, {0, 8}},
                           {{0, 8}, {0, 0}},  {{4, 0}, {4, 3}},   {{8, 8}, {8, 5.5}}};
    for (const Eigen::Vector2d& c : {Eigen::Vector2d(6, 4), Eigen::Vector2d(2.5, 6)}) {
        const double h = 0.25;
        w.push_back({c + Eigen::Vector2d(-h, -h), c + Eigen::Vector2d(h, -h)});
        w.push_back({c + Eigen::Vector2d(h, -h), c + Eigen::Vector2d(h, h)});
        w.push_back({c + Eigen::Vector2d(h, h), c + Eigen::Vector2d(-h, h)});
        w.push_back({c + Eigen::Vector2d(-h, h), c + Eigen::Vector2d(-h, -h)});
    }
    return w;
}

std::vector<Eigen::Vector2d> transformed(const std::vector<Eigen::Vector2d>& pts, const Pose2D& p) {
    std::vector<Eigen::Vector2d> out;
    for (const auto& q : pts) {
        const Pose2D w = compose(p, Pose2D{q.x(), q.y(), 0});
        out.emplace_back(w.x, w.y);
    }
    return out;
}

Eigen::Matrix3d info(double sxy, double syaw) {
    return Eigen::Vector3d(1 / (sxy * sxy), 1 / (sxy * sxy), 1 / (syaw * syaw)).asDiagonal();
}

TEST(PoseGraph, ALoopEdgeClosesADriftedSquare) {
    // Four 5 m legs turning 90° left; the odometry says each turn was 92.9°.
    PoseGraph2D g;
    std::vector<Pose2D> truth{{0, 0, 0}, {5, 0, M_PI / 2}, {5, 5, M_PI}, {0, 5, -M_PI / 2}};
    const Pose2D odo{5, 0, M_PI / 2 + 0.05};
    g.addNode(truth[0]);
    for (int i = 1; i < 4; ++i) {
        g.addNode(compose(g.pose(i - 1), odo));
        g.addEdge({static_cast<std::size_t>(i - 1), static_cast<std::size_t>(i), odo,
                   info(0.1, 0.05), false});
    }
    const double before = std::hypot(g.pose(3).x - truth[3].x, g.pose(3).y - truth[3].y);
    g.addEdge({3, 0, between(truth[3], truth[0]), info(0.01, 0.002), true});
    const GraphSolveSummary s = g.optimise();
    ASSERT_TRUE(s.usable);
    EXPECT_LT(s.final_cost, s.initial_cost);
    const double after = std::hypot(g.pose(3).x - truth[3].x, g.pose(3).y - truth[3].y);
    EXPECT_GT(before, 0.4);
    EXPECT_LT(after, 0.2 * before);
    EXPECT_DOUBLE_EQ(g.pose(0).x, 0.0);  // held fixed
}

TEST(PoseGraph, AWrongLoopBendsTheGraphLessWithTheRobustLoss) {
    const auto run = [](bool robust) {
        PoseGraph2D g;
        g.addNode({0, 0, 0});
        const Pose2D step{1, 0, 0};
        for (int i = 1; i <= 10; ++i) {
            g.addNode(compose(g.pose(i - 1), step));
            g.addEdge({static_cast<std::size_t>(i - 1), static_cast<std::size_t>(i), step,
                       info(0.02, 0.01), false});
        }
        // Right loops: node 10 is 10 m from node 0 (three of them), and one claiming 7 m.
        for (int k = 0; k < 3; ++k)
            g.addEdge({0, 10, {10, 0, 0}, info(0.02, 0.01), robust});
        g.addEdge({0, 10, {7, 0, 0}, info(0.02, 0.01), robust});
        g.optimise();
        return g.pose(10).x;
    };
    const double squared = run(false), huber = run(true);
    EXPECT_LT(std::abs(huber - 10), std::abs(squared - 10));
    EXPECT_LT(std::abs(huber - 10), 0.3);
}

TEST(PoseGraph, RejectsAnEdgeToAMissingNodeAndAnInformationThatIsNotPositive) {
    PoseGraph2D g;
    g.addNode({});
    g.addNode({});
    EXPECT_THROW(g.addEdge({0, 2, {}, info(1, 1), false}), std::out_of_range);
    EXPECT_THROW(g.addEdge({0, 1, {}, Eigen::Matrix3d::Zero(), false}), std::invalid_argument);
    EXPECT_EQ(g.edges().size(), 0u);
}

TEST(SubmapGrid, EachLevelHoldsTheMaximumOfItsWindow) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-2, 2);
    std::vector<Eigen::Vector2d> pts;
    for (int i = 0; i < 40; ++i)
        pts.emplace_back(u(rng), u(rng));
    const SubmapGrid grid(pts, 0.1, 1.0);
    const auto levels = grid.maxGrids(3);
    ASSERT_EQ(levels.size(), 4u);
    const GridLevel& b = levels[0];
    for (int h = 1; h <= 3; ++h) {
        const int w = 1 << h;
        for (int y = -w; y < b.height + 1; y += 3)
            for (int x = -w; x < b.width + 1; x += 3) {
                std::uint8_t m = 0;
                for (int j = 0; j < w; ++j)
                    for (int i = 0; i < w; ++i)
                        m = std::max(m, b.at(x + i, y + j));
                ASSERT_EQ(levels[h].at(x, y), m) << "level " << h << " at " << x << ", " << y;
            }
    }
    EXPECT_GT(grid.score(pts), 0.99);  // every point on its own cell
}

TEST(CorrelativeMatcher, FindsTheScansPoseOverTheWholeWindow) {
    const auto world = room();
    const Pose2D origin{3, 4, 0.2};
    // A submap is many scans: walls seen densely (one 360-beam scan leaves gaps on far walls).
    const SubmapGrid grid(transformed(castScan(world, origin, 15, 4000), origin), 0.05, 1.0);
    CorrelativeConfig c;
    c.linear_window = 3;
    c.angular_window = 0.4;
    c.depth = 6;
    const auto levels = grid.maxGrids(c.depth);
    // The same place seen from 1.6 m and 17° away; the search starts at the wrong pose.
    const Pose2D truth{4.2, 3.0, -0.1};
    const auto scan = castScan(world, truth);
    const Pose2D guess{truth.x - 1.3, truth.y + 0.9, truth.yaw + 0.25};
    const auto m = matchCorrelative(scan, grid, levels, guess, c);
    ASSERT_TRUE(m.has_value());
    EXPECT_NEAR(m->pose.x, truth.x, 0.06);
    EXPECT_NEAR(m->pose.y, truth.y, 0.06);
    EXPECT_NEAR(m->pose.yaw, truth.yaw, 0.01);
    EXPECT_GT(m->score, 0.6);
    EXPECT_EQ(m->runner_up, 0);  // the room is not symmetric
    // Branch and bound scored far fewer candidates than the window holds.
    const double all = 121.0 * 121.0 * (2 * std::ceil(0.4 / 0.0033) + 1);
    EXPECT_LT(static_cast<double>(m->candidates), 0.02 * all);
    // Outside the window, or with a bar no match reaches: nothing.
    c.linear_window = 0.5;
    EXPECT_FALSE(matchCorrelative(scan, grid, levels, guess, c).has_value());
    c.linear_window = 3;
    c.min_score = 0.99;
    EXPECT_FALSE(matchCorrelative(scan, grid, levels, guess, c).has_value());
}

TEST(CorrelativeMatcher, ACorridorWithoutFeaturesIsAmbiguous) {
    // Two 30 m walls 2 m apart: every shift along the corridor scores the same.
    const std::vector<Segment> corridor{{{-15, -1}, {15, -1}}, {{-15, 1}, {15, 1}}};
    const SubmapGrid grid(castScan(corridor, Pose2D{}, 15, 4000), 0.05, 1.0);
    CorrelativeConfig c;
    c.linear_window = 2;
    c.angular_window = 0.1;
    c.depth = 5;
    const auto sc = castScan(corridor, Pose2D{1.0, 0, 0});
    const auto m = matchCorrelative(sc, grid, grid.maxGrids(5), Pose2D{0.8, 0, 0}, c);

    ASSERT_TRUE(m.has_value());
    EXPECT_GT(m->runner_up, 0.9 * m->score);
    EXPECT_GT(std::abs(m->runner_up_pose.x - m->pose.x), 0.45);
}

TEST(LoopRefine, ConvergesFromTheCoarseMatchWithATightCovariance) {
    const auto world = room();
    const Pose2D origin{6, 2, 0};
    SubmapPoints tree(decimate2d(transformed(castScan(world, origin, 15, 4000), origin), 0.02));
    const Pose2D truth{5.5, 2.5, 0.3};
    const auto scan = castScan(world, truth);
    const LoopRefinement r = refineLoop(scan, tree, Pose2D{5.53, 2.47, 0.31}, LoopRefineConfig{});
    ASSERT_TRUE(r.usable);
    EXPECT_NEAR(r.pose.x, truth.x, 0.01);
    EXPECT_NEAR(r.pose.y, truth.y, 0.01);
    EXPECT_NEAR(r.pose.yaw, truth.yaw, 0.002);
    EXPECT_GT(r.inlier_ratio, 0.9);
    EXPECT_LT(std::sqrt(r.covariance(0, 0)), 0.01);
    EXPECT_GT(r.constraint, 0.1);
}

TEST(LoopRefine, ACorridorLeavesItsAxisUnconstrained) {
    const std::vector<Segment> corridor{{{-15, -1}, {15, -1}}, {{-15, 1}, {15, 1}}};
    SubmapPoints tree(decimate2d(castScan(corridor, Pose2D{}, 15, 4000), 0.02));
    const LoopRefinement r = refineLoop(castScan(corridor, Pose2D{0.5, 0, 0}), tree,
                                        Pose2D{0.5, 0.03, 0}, LoopRefineConfig{});
    EXPECT_LT(r.constraint, 0.01);
}

TEST(LoopCloser, ARevisitedRoomPullsTheDriftedTrajectoryBack) {
    // Three laps of a 8 × 4 m rectangle inside the room; the front end's heading drifts 0.15° per
    // metre and its distance reads 1 % long.
    const auto world = room();
    std::vector<Pose2D> truth;
    const std::vector<Eigen::Vector2d> corners{{2, 1.5}, {10, 1.5}, {10, 6.5}, {2, 6.5}};
    for (int lap = 0; lap < 3; ++lap)
        for (int k = 0; k < 4; ++k) {
            const Eigen::Vector2d a = corners[k], b = corners[(k + 1) % 4];
            const double yaw = std::atan2(b.y() - a.y(), b.x() - a.x());
            const int n = static_cast<int>((b - a).norm() / 0.1);
            for (int i = 0; i < n; ++i) {
                const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(i) / n);
                truth.push_back({p.x(), p.y(), yaw});
            }
        }
    std::vector<Pose2D> frontend{truth.front()};
    for (std::size_t i = 1; i < truth.size(); ++i) {
        Pose2D d = between(truth[i - 1], truth[i]);
        const double dist = std::hypot(d.x, d.y);
        d.x *= 1.01;
        d.y *= 1.01;
        d.yaw += 0.0026 * dist;
        frontend.push_back(compose(frontend.back(), d));
    }
    LoopClosureConfig config;
    config.submap_keyframes = 20;
    LoopCloser closer(config);
    for (std::size_t i = 0; i < truth.size(); ++i)
        closer.addScan(frontend[i], castScan(world, truth[i]));
    closer.finish();
    ASSERT_EQ(closer.scans(), truth.size());
    double fe = 0, lc = 0;
    for (std::size_t i = 0; i < truth.size(); ++i) {
        const Pose2D c = closer.correctedPose(i);
        fe = std::max(fe, std::hypot(frontend[i].x - truth[i].x, frontend[i].y - truth[i].y));
        lc = std::max(lc, std::hypot(c.x - truth[i].x, c.y - truth[i].y));
    }
    const LoopClosureStats& s = closer.stats();
    EXPECT_GT(s.accepted, 5u);
    EXPECT_LT(s.outlying * 10, s.accepted);  // a submap's own drift puts a few beyond 3σ
    EXPECT_GT(fe, 0.5);
    EXPECT_LT(lc, 0.1) << "front end worst " << fe;
}

TEST(LoopCloser, DisabledItReturnsTheFrontEndsPoses) {
    LoopClosureConfig config;
    config.enabled = false;
    LoopCloser closer(config);
    closer.addScan({1, 2, 0.3}, {{1, 0}});
    closer.addScan({4, 2, 0.5}, {{1, 0}});
    closer.finish();
    EXPECT_NEAR(closer.correctedPose(1).x, 4, 1e-12);
    EXPECT_NEAR(closer.correctedPose(1).yaw, 0.5, 1e-12);
    EXPECT_EQ(closer.stats().searches, 0u);
    EXPECT_THROW(closer.correctedPose(2), std::out_of_range);
}

TEST(LoopClosureConfig, KeysAreSetByNameAndBadValuesRefused) {
    SlamConfig c;
    EXPECT_EQ(setConfigValue(c, "loop.min_score", "0.6"), "");
    EXPECT_DOUBLE_EQ(c.loop.search.min_score, 0.6);
    EXPECT_EQ(setConfigValue(c, "loop.enabled", "0"), "");
    EXPECT_FALSE(c.loop.enabled);
    EXPECT_NE(setConfigValue(c, "loop.enabled", "2"), "");
    EXPECT_NE(setConfigValue(c, "loop.submap_keyframes", "2.5"), "");
    EXPECT_EQ(setConfigValue(c, "loop.no_such_key", "1"),
              "unknown SLAM config key 'loop.no_such_key'");
    EXPECT_EQ(validate(c), "");
    c.loop.search.min_score = 1.5;
    EXPECT_NE(validate(c).find("loop.min_score"), std::string::npos);
    c.loop.search.min_score = 0.6;
    c.loop.grid_resolution = 0;
    EXPECT_NE(validate(c).find("loop.grid_resolution"), std::string::npos);
}

}  // namespace
}  // namespace kestrel::slam
