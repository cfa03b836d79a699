// The first 2000 scans of the Intel log (Freiburg SLAM benchmark, ../shared/data): mode `kestrel`
// must beat the log's raw odometry clearly on the relations inside that prefix, and loop closure
// its front end. Skipped when the data is absent.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "kestrel/slam/carmen_eval.h"

namespace {

using namespace kestrel::slam;

TEST(IntelPrefix, KestrelBeatsOdometry) {
    const std::string dir = std::string(KESTREL_SHARED_DIR) + "/data/slam-benchmark";
    if (!std::filesystem::exists(dir + "/intel.clf"))
        GTEST_SKIP() << "no " << dir << "/intel.clf (the shared data folder is absent)";
    std::ifstream clf(dir + "/intel.clf"), rel(dir + "/intel.relations");
    CarmenLog log;
    // Only the prefix is needed: parse the lines up to the 2000th scan.
    std::stringstream prefix;
    int scans = 0;
    for (std::string line; scans < 2000 && std::getline(clf, line);) {
        prefix << line << "\n";
        scans += line.rfind("FLASER", 0) == 0 ? 1 : 0;
    }
    log = parseCarmen(prefix, "intel.clf");
    ASSERT_EQ(log.scans.size(), 2000u);
    const auto relations = parseRelations(rel, "intel.relations");

    PoseTimeline odometry;
    for (const auto& s : log.scans)
        odometry.add(s.t, s.odometry);
    const RelationStats odo =
        evaluateRelations(relations, [&](double t) { return odometry.at(t); });
    SlamConfig config;
    config.projection.max_range = 80;
    const CarmenRun run = runCarmen(log, relations, "kestrel", config);
    ASSERT_GT(run.stats.relations, 200u);
    EXPECT_EQ(run.stats.relations, odo.relations);
    RecordProperty("kestrel_trans_mean_m", std::to_string(run.stats.trans_mean));
    RecordProperty("odometry_trans_mean_m", std::to_string(odo.trans_mean));
    EXPECT_LT(run.stats.trans_mean, 0.05);
    EXPECT_LT(run.stats.trans_mean, 0.5 * odo.trans_mean);
    EXPECT_LT(run.stats.rot_mean, odo.rot_mean);
    // The prefix revisits the lab's rooms: loop closure finds loops there and its poses score
    // better than the front end's own.
    EXPECT_GT(run.loops.accepted, 0u);
    EXPECT_LT(run.stats.trans_mean, run.frontend_stats.trans_mean);
    std::cout << "intel, first 2000 scans: kestrel " << run.stats.trans_mean << " m, odometry "
              << odo.trans_mean << " m over " << run.stats.relations << " relations\n";
}

}  // namespace
