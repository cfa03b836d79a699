// Visibility-aware change detection (issue 23 §3): the voxel map of where a flight's beams passed
// through free space (visibility_map.h) on synthetic rays, and diffFlights on two simulated
// "flights" over the store room pair — sweeps of the simulator's LiDAR from a set of poses — where
// the crates' changes are found as changes and what one flight's crates hid from it is "not
// observed", where the cloud-only diff calls it a change.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>

#include "kestrel/cloud/cloud_diff.h"
#include "kestrel/cloud/visibility_map.h"
#include "kestrel/sensors/frames.h"
#include "kestrel/sim/lidar.h"
#include "kestrel/sim/scenario.h"

using namespace kestrel;
using cloud::Visibility;

namespace {

// A fan of beams in the plane z = 1.05 (mid-voxel) from (0, 0, 1.05) to a wall at x = 5.05, y
// from -2 to 2 (every 1 cm at the wall: 401 beams, several through each 10 cm voxel on the way).
cloud::Sweep fanToWall() {
    cloud::Sweep s;
    s.origin = Eigen::Vector3f(0, 0, 1.05f);
    for (int i = -200; i <= 200; ++i)
        s.returns.push_back({5.05f, 0.01f * static_cast<float>(i), 1.05f});
    return s;
}

Visibility at(const cloud::VisibilityMap& m, float x, float y, float z) {
    return m.classify(Eigen::Vector3f(x, y, z));
}

}  // namespace

TEST(VisibilityMap, FreeWhereTheBeamsPassedUnknownBehindTheWallAndOutsideTheFan) {
    cloud::VisibilityMap map;
    map.insert(fanToWall());
    EXPECT_EQ(map.beamsCast(), 401u);
    // Crossed by the fan: a surface of the other flight here would be a change.
    EXPECT_EQ(at(map, 2.5f, 0.02f, 1.05f), Visibility::Free);
    EXPECT_GE(map.freePasses(Eigen::Vector3f(2.5f, 0.02f, 1.05f)), 3);
    EXPECT_EQ(at(map, 1.0f, -0.15f, 1.05f), Visibility::Free);
    // Behind the wall the beams never went: not observed, however near the fan.
    EXPECT_EQ(at(map, 5.5f, 0.0f, 1.05f), Visibility::Unknown);
    EXPECT_EQ(at(map, 7.0f, 1.0f, 1.05f), Visibility::Unknown);
    // Above and beside the fan: never looked at.
    EXPECT_EQ(at(map, 2.5f, 0.0f, 2.0f), Visibility::Unknown);
    EXPECT_EQ(at(map, 2.5f, 3.0f, 1.05f), Visibility::Unknown);
    // On the wall: the flight's own surface.
    EXPECT_EQ(at(map, 5.07f, 0.0f, 1.05f), Visibility::Occupied);
    EXPECT_GT(map.returns(Eigen::Vector3f(5.07f, 0.0f, 1.05f)), 0);
    // Just in front of the wall, inside the margin the beams do not count as free; a voxel next
    // to the wall's is the wall's surface too (a point there is near the flight's surface).
    EXPECT_EQ(map.freePasses(Eigen::Vector3f(4.95f, 0.0f, 1.05f)), 0);
    EXPECT_EQ(at(map, 4.95f, 0.0f, 1.05f), Visibility::Occupied);
    EXPECT_EQ(map.returns(Eigen::Vector3f(4.95f, 0.0f, 1.05f)), 0);
    EXPECT_GT(map.returnsNear(Eigen::Vector3f(4.95f, 0.0f, 1.05f)), 0);
    // Two voxels in front of it: free space again.
    EXPECT_EQ(at(map, 4.75f, 0.0f, 1.05f), Visibility::Free);
}

TEST(VisibilityMap, AVoxelIsFreeOnlyAfterSeveralPasses) {
    cloud::Sweep one;
    one.origin = Eigen::Vector3f(0.05f, 0.05f, 0.05f);
    one.returns = {{4.02f, 0.05f, 0.05f}};
    const Eigen::Vector3f mid(2.05f, 0.05f, 0.05f);
    cloud::VisibilityMap map;  // min_free_passes 3
    map.insert(one);
    EXPECT_EQ(map.freePasses(mid), 1);
    EXPECT_EQ(map.classify(mid), Visibility::Unknown);
    map.insert(one);
    map.insert(one);
    EXPECT_EQ(map.freePasses(mid), 3);
    EXPECT_EQ(map.classify(mid), Visibility::Free);
    // Every voxel the beam wholly left 0.15 m before its return (x = 4.02 - 0.15 = 3.87), none
    // after: 0.1 m voxels, the last free one ends at x = 3.8.
    EXPECT_EQ(map.freePasses(Eigen::Vector3f(3.75f, 0.05f, 0.05f)), 3);
    EXPECT_EQ(map.freePasses(Eigen::Vector3f(3.85f, 0.05f, 0.05f)), 0);
    EXPECT_EQ(map.classify(Eigen::Vector3f(4.02f, 0.05f, 0.05f)), Visibility::Occupied);

    cloud::VisibilityConfig eager;
    eager.min_free_passes = 1;
    cloud::VisibilityMap once(eager);
    once.insert(one);
    EXPECT_EQ(once.classify(mid), Visibility::Free);
}

TEST(VisibilityMap, SweepsAreMovedIntoTheMapsFrame) {
    // B's sweep, in B's frame, placed with B→A = a shift of 10 m along x and a quarter turn.
    const Eigen::Matrix4d b_to_a = cloud::manualAlignment(10, 0, 0, std::numbers::pi / 2);
    cloud::VisibilityMap map;
    map.insert(fanToWall(), b_to_a);
    // The fan now runs from (10, 0, 1) along +y to a wall at y = 5.
    EXPECT_EQ(at(map, 10.02f, 2.5f, 1.05f), Visibility::Free);
    EXPECT_EQ(at(map, 2.5f, 0.02f, 1.05f), Visibility::Unknown);
    EXPECT_EQ(at(map, 10.02f, 5.07f, 1.05f), Visibility::Occupied);
}

TEST(VisibilityMap, BeamsWithoutAReturnOrTooLongAreNotCast) {
    cloud::Sweep s;
    s.origin = Eigen::Vector3f(0, 0, 1);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    s.returns = {{nan, 0, 1}, {40.0f, 0, 1}};  // no return; beyond max_range_m (30 m)
    cloud::VisibilityMap map;
    map.insert(s);
    EXPECT_EQ(map.beamsCast(), 0u);
    EXPECT_EQ(map.voxelsTouched(), 0u);
}

namespace {

// A simulated inspection flight of a scenario: sweeps of the simulator's LiDAR (1080 beams, noise
// on, seeded) from poses on a ring around the room's middle, at two heights, facing inwards, the
// nose pitched down from 0° to 50° in steps of 5° so that the tilted scan plane sweeps the floor
// and the crates as densely as a flight's thousands of sweeps do (with fewer, each flight sees the
// floor in strips the other's grazing beams cross: free space beside a surface the other never
// sampled there). Returns the sweeps; the cloud is every return.
cloud::Sweeps fly(const sim::Scenario& scenario, unsigned seed, double ring_phase) {
    const auto world = sim::buildWorld(scenario);
    const sim::LidarModel lidar;
    std::mt19937_64 rng(seed);
    cloud::Sweeps sweeps;
    for (int k = 0; k < 12; ++k) {
        const double a = ring_phase + k * 2 * std::numbers::pi / 12;
        for (const double z : {1.2, 2.0}) {
            const Eigen::Vector3d pos(3.0 * std::cos(a), 2.5 * std::sin(a), z);
            const double yaw = std::atan2(-pos.y(), -pos.x());
            for (double pitch_deg = 0; pitch_deg <= 50; pitch_deg += 5) {
                const Eigen::Matrix3d R =
                    frames::bodyToWorld(0, pitch_deg * std::numbers::pi / 180, yaw);
                const sensors::LidarScan scan = lidar.scan(*world, pos, R, 0, rng);
                cloud::Sweep s;
                s.origin = pos.cast<float>();
                for (std::size_t i = 0; i < scan.range.size(); ++i) {
                    const double r = scan.range[i];
                    if (!std::isfinite(r)) continue;
                    const double b =
                        scan.first_bearing + static_cast<double>(i) * scan.bearing_step;
                    const Eigen::Vector3d p =
                        pos + R * Eigen::Vector3d(r * std::cos(b), r * std::sin(b), 0);
                    s.returns.push_back({float(p.x()), float(p.y()), float(p.z())});
                }
                sweeps.push_back(std::move(s));
            }
        }
    }
    return sweeps;
}

cloud::Points cloudOf(const cloud::Sweeps& sweeps) {
    cloud::Points out;
    for (const auto& s : sweeps)
        out.insert(out.end(), s.returns.begin(), s.returns.end());
    return out;
}

sim::Scenario load(const std::string& name) {
    std::string error;
    auto s = sim::loadScenario(std::string(KESTREL_CLOUD_TEST_DATA) + "/" + name, &error);
    EXPECT_TRUE(s) << error;
    return s ? *s : sim::Scenario{};
}

std::size_t count(const cloud::DiffResult& r, cloud::ChangeKind k) {
    std::size_t n = 0;
    for (const auto& c : r.clusters)
        n += c.kind == k ? 1 : 0;
    return n;
}

bool near(const cloud::ChangeCluster& c, double x, double y) {
    return std::hypot(c.centroid.x() - x, c.centroid.y() - y) < 0.35;
}

}  // namespace

TEST(CloudDiffVisibility, SimulatedFlightsFindTheCratesAndCallTheirShadowsNotObserved) {
    const cloud::Sweeps a = fly(load("storeroom_before.scn"), 1, 0.0);
    const cloud::Sweeps b = fly(load("storeroom_after.scn"), 2, 0.13);  // other poses, other noise
    const cloud::Points ca = cloudOf(a), cb = cloudOf(b);
    cloud::DiffConfig cfg;
    cfg.align = false;  // one simulated frame: the alignment is CloudDiff's tests' business
    std::string error;
    const auto seen = cloud::diffFlights(ca, a, cb, b, cfg, &error);
    ASSERT_TRUE(seen) << error;
    ASSERT_TRUE(seen->visibility_checked);
    for (const auto& c : seen->clusters)
        std::printf("%-12s %6zu points at (%.2f, %.2f, %.2f) size (%.2f, %.2f, %.2f)\n",
                    cloud::toString(c.kind), c.points, c.centroid.x(), c.centroid.y(),
                    c.centroid.z(), c.size().x(), c.size().y(), c.size().z());

    // Exactly the true changes: crate A gone from (2, 2) and now at (2, -0.5) — one move — and
    // crate B gone from (-2, -2).
    ASSERT_EQ(count(*seen, cloud::ChangeKind::Disappeared), 2u);
    ASSERT_EQ(count(*seen, cloud::ChangeKind::Appeared), 1u);
    ASSERT_EQ(seen->moves.size(), 1u);
    const auto& from = seen->clusters[seen->moves[0].from];
    const auto& to = seen->clusters[seen->moves[0].to];
    EXPECT_TRUE(near(from, 2, 2)) << from.centroid.transpose();
    EXPECT_TRUE(near(to, 2, -0.5)) << to.centroid.transpose();
    EXPECT_NEAR(seen->moves[0].shift.y(), -2.5, 0.3);
    bool b_gone = false;
    for (const auto& c : seen->clusters)
        b_gone |= c.kind == cloud::ChangeKind::Disappeared && near(c, -2, -2);
    EXPECT_TRUE(b_gone);
    // What the crates hid (the floor under crate B, revealed in B; the floor and crate C's faces
    // in the crates' shadows) is not observed: present, and not a change.
    EXPECT_GT(seen->not_observed.size(), 0u);

    // The cloud-only diff of the same clouds cannot tell: it reports more change clusters.
    const auto blind = cloud::diffClouds(ca, cb, cfg, &error);
    ASSERT_TRUE(blind) << error;
    EXPECT_FALSE(blind->visibility_checked);
    EXPECT_TRUE(blind->not_observed.empty());
    EXPECT_GT(
        count(*blind, cloud::ChangeKind::Appeared) + count(*blind, cloud::ChangeKind::Disappeared),
        3u);
    EXPECT_GT(blind->appeared.size(), seen->appeared.size());
}

TEST(CloudDiffVisibility, RefusesFlightsWithoutSweeps) {
    const cloud::Points p = {{0, 0, 0}, {1, 0, 0}};
    std::string error;
    EXPECT_FALSE(cloud::diffFlights(p, {}, p, {}, {}, &error));
    EXPECT_NE(error.find("sweeps"), std::string::npos);
}
