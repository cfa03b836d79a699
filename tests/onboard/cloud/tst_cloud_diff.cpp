// Comparing inspections: two scenario variants (tests/onboard/cloud/data: crate A moved, crate B
// removed, crate C unchanged) sampled into clouds, the second one also displaced and turned as a
// second flight's map would be; the diff aligns them and finds exactly the three changes —
// nothing at the unchanged crate, the walls or the floor. Plus: no changes between two samplings
// of one scenario, bad input, and the labelled output read back with PCL.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include <Eigen/Geometry>

#include "box_sampler.h"
#include "kestrel/cloud/cloud_diff.h"

using namespace kestrel;

namespace {

constexpr double kSpacing = 0.06;  // m between samples
const std::string kData = KESTREL_CLOUD_TEST_DATA;

sim::Scenario load(const std::string& name) {
    std::string error;
    auto s = sim::loadScenario(kData + "/" + name, &error);
    EXPECT_TRUE(s) << error;
    return s ? *s : sim::Scenario{};
}

const cloud::ChangeCluster* find(const std::vector<cloud::ChangeCluster>& cs, cloud::ChangeKind k,
                                 double x, double y) {
    for (const auto& c : cs)
        if (c.kind == k && std::hypot(c.centroid.x() - x, c.centroid.y() - y) < 0.2) return &c;
    return nullptr;
}

}  // namespace

TEST(CloudDiff, ScenarioPairFindsTheMovedAndTheRemovedCrate) {
    const cloud::Points a = test::sampleBoxes(load("storeroom_before.scn"), kSpacing, 1);
    // The second flight's map: another sampling, in a frame 0.4 m / -0.3 m off and turned 4°.
    const double yaw = 4 * std::numbers::pi / 180;
    const Eigen::Vector3d shift(0.4, -0.3, 0.02);
    const cloud::Points b =
        test::moved(test::sampleBoxes(load("storeroom_after.scn"), kSpacing, 2), yaw, shift);
    std::string error;
    const auto r = cloud::diffClouds(a, b, {}, &error);
    ASSERT_TRUE(r) << error;
    EXPECT_TRUE(r->converged);

    // The alignment undoes the displacement: B→A maps B's frame back onto A's.
    const Eigen::Matrix3d R = r->b_to_a.topLeftCorner<3, 3>();
    EXPECT_NEAR(std::atan2(R(1, 0), R(0, 0)), -yaw, 0.2 * std::numbers::pi / 180);
    const Eigen::Vector3d back = R * shift + r->b_to_a.topRightCorner<3, 1>();
    EXPECT_LT(back.norm(), 0.02) << back.transpose();

    ASSERT_EQ(r->clusters.size(), 3u);
    const auto* gone_a = find(r->clusters, cloud::ChangeKind::Disappeared, 2, 2);
    const auto* new_a = find(r->clusters, cloud::ChangeKind::Appeared, 2, -0.5);
    const auto* gone_b = find(r->clusters, cloud::ChangeKind::Disappeared, -2, -2);
    ASSERT_TRUE(gone_a);
    ASSERT_TRUE(new_a);
    ASSERT_TRUE(gone_b);
    // Sizes: the crates' footprints (1 × 1 m, 0.8 × 1.2 m) and heights.
    EXPECT_NEAR(new_a->size().x(), 1.0, 0.1);
    EXPECT_NEAR(new_a->size().y(), 1.0, 0.1);
    EXPECT_NEAR(new_a->max.z(), 1.0, 0.05);
    EXPECT_NEAR(gone_b->size().x(), 0.8, 0.1);
    EXPECT_NEAR(gone_b->size().y(), 1.2, 0.1);
    EXPECT_NEAR(gone_b->max.z(), 0.8, 0.05);
    // Crate A moved (its two clusters pair up, 2.5 m towards -y); crate B has no partner: removed.
    ASSERT_EQ(r->moves.size(), 1u);
    EXPECT_EQ(&r->clusters[r->moves[0].from], gone_a);
    EXPECT_EQ(&r->clusters[r->moves[0].to], new_a);
    EXPECT_NEAR(r->moves[0].shift.x(), 0.0, 0.05);
    EXPECT_NEAR(r->moves[0].shift.y(), -2.5, 0.05);
    EXPECT_NEAR(r->moves[0].shift.z(), 0.0, 0.05);
    // Every change point belongs to one of the crates (nothing at crate C, walls or floor).
    for (const auto& p : r->appeared)
        EXPECT_LT(std::hypot(p[0] - 2.0, p[1] + 0.5), 0.8) << p[0] << " " << p[1];
    for (const auto& p : r->disappeared)
        EXPECT_TRUE(std::hypot(p[0] - 2.0, p[1] - 2.0) < 0.8 ||
                    std::hypot(p[0] + 2.0, p[1] + 2.0) < 0.9)
            << p[0] << " " << p[1];
}

TEST(CloudDiff, ManualInitialAlignmentFromARoughGuess) {
    // B's frame 45° and (3, -2) m off — between the automatic quarter-turn starts and beyond the
    // coarse ICP's 1 m reach from identity; the operator's rough guess (0.2 m, 4° off) suffices.
    const cloud::Points a = test::sampleBoxes(load("storeroom_before.scn"), kSpacing, 6);
    const double yaw = 45 * std::numbers::pi / 180;
    const Eigen::Vector3d shift(3, -2, 0);
    const cloud::Points b =
        test::moved(test::sampleBoxes(load("storeroom_after.scn"), kSpacing, 7), yaw, shift);
    // test::moved turns about the origin, then shifts: B→A turns by −yaw after taking the shift
    // back, i.e. the guess is manualAlignment of (−R(−yaw)·shift, −yaw), perturbed.
    const Eigen::Matrix3d back_turn =
        Eigen::AngleAxisd(-yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Vector3d t = -(back_turn * shift) + Eigen::Vector3d(0.15, -0.12, 0.0);
    cloud::DiffConfig cfg;
    cfg.initial = cloud::manualAlignment(t.x(), t.y(), t.z(), -yaw + 4 * std::numbers::pi / 180);
    std::string error;
    const auto r = cloud::diffClouds(a, b, cfg, &error);
    ASSERT_TRUE(r) << error;
    const Eigen::Matrix3d R = r->b_to_a.topLeftCorner<3, 3>();
    EXPECT_NEAR(std::atan2(R(1, 0), R(0, 0)), -yaw, 0.2 * std::numbers::pi / 180);
    const Eigen::Vector3d residual = R * shift + r->b_to_a.topRightCorner<3, 1>();
    EXPECT_LT(residual.norm(), 0.02) << residual.transpose();
    ASSERT_EQ(r->clusters.size(), 3u);
    EXPECT_TRUE(find(r->clusters, cloud::ChangeKind::Disappeared, 2, 2));
    EXPECT_TRUE(find(r->clusters, cloud::ChangeKind::Appeared, 2, -0.5));
    EXPECT_TRUE(find(r->clusters, cloud::ChangeKind::Disappeared, -2, -2));
}

// Pairing by shape: alike bounds (also turned 90°) and counts pair, the most alike first;
// another height, footprint or count does not.
TEST(CloudDiff, MovesPairAlikeClustersOnly) {
    auto make = [](cloud::ChangeKind kind, std::size_t points, Eigen::Vector3d centre,
                   Eigen::Vector3d size) {
        cloud::ChangeCluster c;
        c.kind = kind;
        c.points = points;
        c.centroid = centre;
        c.min = centre - size / 2;
        c.max = centre + size / 2;
        return c;
    };
    using K = cloud::ChangeKind;
    const std::vector<cloud::ChangeCluster> clusters = {
        make(K::Disappeared, 1000, {0, 0, 0.5}, {1.0, 2.0, 1.0}),  // 0: moved and turned 90°
        make(K::Disappeared, 500, {5, 0, 0.4}, {0.8, 0.8, 0.8}),   // 1: removed
        make(K::Appeared, 1100, {3, 3, 0.5}, {2.05, 0.98, 1.02}),  // 2: 0's new place
        make(K::Appeared, 980, {0.5, 0, 0.5}, {1.0, 2.0, 1.6}),    // 3: too tall
        make(K::Appeared, 100, {5, 1, 0.4}, {0.8, 0.8, 0.8}),      // 4: too few points for 1
        make(K::Appeared, 520, {9, 9, 0.4}, {0.8, 1.4, 0.8}),      // 5: other footprint than 1
    };
    const auto moves = cloud::findMoves(clusters, 0.1);
    ASSERT_EQ(moves.size(), 1u);
    EXPECT_EQ(moves[0].from, 0u);
    EXPECT_EQ(moves[0].to, 2u);
    EXPECT_TRUE(moves[0].shift.isApprox(Eigen::Vector3d(3, 3, 0)));

    // Two alike candidates: the more alike wins, the other is left unpaired.
    const std::vector<cloud::ChangeCluster> two = {
        make(K::Disappeared, 1000, {0, 0, 0.5}, {1.0, 1.0, 1.0}),
        make(K::Appeared, 1000, {1, 0, 0.5}, {1.1, 1.1, 1.0}),
        make(K::Appeared, 1000, {4, 0, 0.5}, {1.0, 1.0, 1.0}),
    };
    const auto best = cloud::findMoves(two, 0.1);
    ASSERT_EQ(best.size(), 1u);
    EXPECT_EQ(best[0].to, 2u);
    EXPECT_TRUE(cloud::findMoves({}, 0.1).empty());
}

TEST(CloudDiff, ManualAlignmentMathsAndPointPairs) {
    // Turn, then shift: (1, 0, 0) turned 90° is (0, 1, 0), shifted by (2, 3, 4).
    const Eigen::Matrix4d m = cloud::manualAlignment(2, 3, 4, std::numbers::pi / 2);
    const Eigen::Vector4d p = m * Eigen::Vector4d(1, 0, 0, 1);
    EXPECT_NEAR((p.head<3>() - Eigen::Vector3d(2, 4, 4)).norm(), 0, 1e-12);
    // Three picked pairs of a known transform give it back.
    const Eigen::Matrix4d truth = cloud::manualAlignment(-1.5, 0.25, 0.1, 0.7);
    std::vector<cloud::PointPair> pairs;
    for (const Eigen::Vector3d& q :
         {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(4, 1, 0.5), Eigen::Vector3d(-2, 3, 2)})
        pairs.push_back({(truth * q.homogeneous()).head<3>(), q});
    std::string error;
    const auto got = cloud::alignmentFromPointPairs(pairs, &error);
    ASSERT_TRUE(got) << error;
    EXPECT_LT((*got - truth).norm(), 1e-9);
    // Too few, collinear, or not finite: refused with the reason.
    EXPECT_FALSE(cloud::alignmentFromPointPairs({pairs[0], pairs[1]}, &error));
    EXPECT_NE(error.find("3 point pairs"), std::string::npos);
    std::vector<cloud::PointPair> line;
    for (double k : {0.0, 1.0, 2.5})
        line.push_back({Eigen::Vector3d(k, k, 0), Eigen::Vector3d(k, 0, 0)});
    EXPECT_FALSE(cloud::alignmentFromPointPairs(line, &error));
    EXPECT_NE(error.find("one line"), std::string::npos);
    pairs[2].b.x() = NAN;
    EXPECT_FALSE(cloud::alignmentFromPointPairs(pairs, &error));
}

TEST(CloudDiff, TwoSamplingsOfOnePlaceHaveNoChanges) {
    const sim::Scenario s = load("storeroom_before.scn");
    const cloud::Points a = test::sampleBoxes(s, kSpacing, 3);
    const cloud::Points b = test::moved(test::sampleBoxes(s, kSpacing, 4), -0.03, {-0.2, 0.1, 0});
    std::string error;
    const auto r = cloud::diffClouds(a, b, {}, &error);
    ASSERT_TRUE(r) << error;
    EXPECT_TRUE(r->clusters.empty());
    EXPECT_LT(r->appeared.size() + r->disappeared.size(), a.size() / 1000);
}

TEST(CloudDiff, WithoutAlignmentADisplacedCloudIsAllChange) {
    const sim::Scenario s = load("storeroom_before.scn");
    const cloud::Points a = test::sampleBoxes(s, kSpacing, 5);
    const cloud::Points b = test::moved(a, 0, {0.5, 0, 0});
    cloud::DiffConfig cfg;
    cfg.align = false;
    std::string error;
    const auto r = cloud::diffClouds(a, b, cfg, &error);
    ASSERT_TRUE(r) << error;
    EXPECT_TRUE(r->b_to_a.isIdentity());
    EXPECT_GT(r->appeared.size(), a.size() / 10);  // the walls, seen 0.5 m off
}

TEST(CloudDiff, RejectsEmptyCloudsAndBadThresholds) {
    const cloud::Points one = {{0, 0, 0}};
    std::string error;
    EXPECT_FALSE(cloud::diffClouds({}, one, {}, &error));
    EXPECT_NE(error.find("points"), std::string::npos);
    cloud::DiffConfig cfg;
    cfg.threshold_m = 0;
    EXPECT_FALSE(cloud::diffClouds(one, one, cfg, &error));
    EXPECT_NE(error.find("threshold"), std::string::npos);
}

TEST(CloudIo, LabelledCloudRoundTripsThroughPcl) {
    const auto dir = std::filesystem::temp_directory_path() / "kestrel_cloud_io_test";
    std::filesystem::create_directories(dir);
    const cloud::Points pts = {{1.5f, -2.25f, 0.125f}, {100.0f, 0.001f, -3.0f}};
    const std::vector<std::uint32_t> labels = {1, 2};
    for (const char* name : {"d.ply", "d.pcd"}) {
        const std::string path = (dir / name).string();
        std::string error;
        ASSERT_TRUE(cloud::saveLabelledCloud(path, pts, labels, &error)) << error;
        const auto back = cloud::loadCloud(path, &error);
        ASSERT_TRUE(back) << error;
        EXPECT_EQ(*back, pts) << name;
    }
    std::string error;
    EXPECT_FALSE(cloud::loadCloud((dir / "missing.ply").string(), &error));
    EXPECT_NE(error.find("no such file"), std::string::npos);
    EXPECT_FALSE(cloud::loadCloud((dir / "d.las").string(), &error));
    EXPECT_FALSE(cloud::saveLabelledCloud((dir / "d.ply").string(), pts, {1}, &error));
    std::filesystem::remove_all(dir);
}
