// kestrel-tool diff on two flights' black-box logs (issue 23 §3): a short mission in sight of the
// crate and the cabinet (data/arena_short.rllc) flown by the daemon in `arena` and in
// data/arena_after.scn (the crate moved 0.78 m by (-0.6, 0.5), the cabinet removed). The
// visibility-aware diff must find exactly the true changes — the crate as one move, the cabinet as
// one disappeared cluster — and no other change cluster; the wall the cabinet hid and the crate's
// shadows are "not observed".
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "diff_command.h"
#include "kestrel/cloud/cloud_io.h"

namespace {

namespace fs = std::filesystem;

// Flies `mission` in `scenario` headless at full speed; the log's path, or "" (with a failure).
std::string fly(const std::string& scenario, const fs::path& dir) {
    fs::create_directories(dir);
    const std::string cmd = std::string(KESTREL_ONBOARD) + " --sim " + scenario + " --mission " +
                            KESTREL_DIFF_MISSION + " --headless --speed max --seed 1 --blackbox " +
                            dir.string() + " > " + (dir / "daemon.txt").string() + " 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().extension() == ".kbb") return e.path().string();
    ADD_FAILURE() << "no log in " << dir;
    return {};
}

// The object's true centre (x, y) lies within the cluster's bounds. Not the centroid: a cluster
// holds the faces a flight saw (the cabinet's front, the crate's sides towards the vehicle), so its
// centroid sits off the object's centre by up to half its size.
bool holds(const nlohmann::json& c, double x, double y) {
    const auto& lo = c.at("min");
    const auto& hi = c.at("max");
    return lo[0].get<double>() <= x && x <= hi[0].get<double>() && lo[1].get<double>() <= y &&
           y <= hi[1].get<double>();
}

}  // namespace

TEST(DiffFlights, ArenaPairGivesExactlyTheTrueChanges) {
    const fs::path dir =
        fs::temp_directory_path() / ("kestrel-diff-flights-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    const std::string a = fly("arena", dir / "a");
    const std::string b = fly(std::string(KESTREL_CLOUD_TEST_DATA) + "/arena_after.scn", dir / "b");
    ASSERT_FALSE(a.empty());
    ASSERT_FALSE(b.empty());

    std::ostringstream out, err;
    const std::string labels = (dir / "diff.ply").string();
    ASSERT_EQ(kestrel::tool::runDiff({a, b, "-o", labels, "--json"}, out, err), 0) << err.str();
    const auto j = nlohmann::json::parse(out.str());
    std::printf("%s\n", out.str().c_str());
    EXPECT_TRUE(j.at("visibility_checked").get<bool>());
    EXPECT_GT(j.at("not_observed_points").get<std::size_t>(), 0u);

    // Exactly three change clusters: the crate where it was and where it is, the cabinet.
    std::vector<nlohmann::json> changes;
    for (const auto& c : j.at("clusters"))
        if (c.at("kind") != "not_observed") changes.push_back(c);
    ASSERT_EQ(changes.size(), 3u) << out.str();
    ASSERT_EQ(j.at("moves").size(), 1u) << out.str();
    const auto& move = j.at("moves")[0];
    const auto& from = j.at("clusters")[move.at("from").get<std::size_t>()];
    const auto& to = j.at("clusters")[move.at("to").get<std::size_t>()];
    EXPECT_TRUE(holds(from, 14, 0)) << from;
    EXPECT_TRUE(holds(to, 13.4, 0.5)) << to;
    // Centroid to centroid of what each flight saw of the crate and the other did not hide: the
    // part of the old crate behind the new one is not observed, so the shift is only near the
    // true (-0.6, 0.5).
    const auto& shift = move.at("shift");
    EXPECT_NEAR(shift[0].get<double>(), -0.6, 0.25) << move;
    EXPECT_NEAR(shift[1].get<double>(), 0.5, 0.25) << move;
    std::size_t cabinet = 0;
    for (const auto& c : changes)
        if (c.at("kind") == "disappeared" && holds(c, -3.2, 3.5)) ++cabinet;
    EXPECT_EQ(cabinet, 1u) << out.str();

    // The labelled output holds the points of the three kinds.
    std::string error;
    const auto written = kestrel::cloud::loadCloud(labels, &error);
    ASSERT_TRUE(written) << error;
    EXPECT_EQ(written->size(), j.at("appeared_points").get<std::size_t>() +
                                   j.at("disappeared_points").get<std::size_t>() +
                                   j.at("not_observed_points").get<std::size_t>());
    fs::remove_all(dir);
}
