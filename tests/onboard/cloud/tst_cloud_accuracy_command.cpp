// `kestrel-tool cloud-accuracy` on files: a cloud cast exactly onto the arena's surfaces measures
// ~0; points put at known distances from a box give exactly those figures (mean, nearest-rank
// median and p95, share beyond 5 cm), in the table and in the JSON; a missing or unreadable cloud
// and an unknown scenario give exit 1 with the reason, bad usage exit 2.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "cloud_accuracy_command.h"
#include "kestrel/cloud/cloud_io.h"
#include "kestrel/sim/scenario.h"

using namespace kestrel;

namespace {

namespace fs = std::filesystem;

class CloudAccuracyCommand : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("kestrel-cloud-accuracy-" + std::to_string(::getpid()));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    void write(const std::string& file, const cloud::Points& points) const {
        std::string error;
        ASSERT_TRUE(cloud::saveLabelledCloud(file, points,
                                             std::vector<std::uint32_t>(points.size(), 0), &error))
            << error;
    }
    fs::path dir_;
};

// Every LiDAR-like ray from a few places inside the arena, to its first surface: points on the
// true surfaces (to float precision), whatever shape they hit.
cloud::Points castOntoArena() {
    std::string error;
    const auto scenario = sim::loadScenario("arena", &error);
    EXPECT_TRUE(scenario) << error;
    if (!scenario) return {};
    const auto world = sim::buildWorld(*scenario);
    cloud::Points points;
    for (const Eigen::Vector3d& origin :
         {Eigen::Vector3d(0, 0, 1.5), Eigen::Vector3d(8, 2, 3), Eigen::Vector3d(12, -3, 0.8)}) {
        for (int i = 0; i < 72; ++i) {
            for (int j = -8; j <= 8; ++j) {
                const double az = i * 5 * std::numbers::pi / 180,
                             el = j * 10 * std::numbers::pi / 180;
                const Eigen::Vector3d d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                                        std::sin(el));
                if (const auto hit = world->cast(origin, d, 40))
                    points.push_back(
                        {float(hit->point.x()), float(hit->point.y()), float(hit->point.z())});
            }
        }
    }
    return points;
}

TEST_F(CloudAccuracyCommand, PointsOnTheArenaSurfacesMeasureZero) {
    const cloud::Points points = castOntoArena();
    ASSERT_GT(points.size(), 3000u);
    write(path("on.ply"), points);
    std::ostringstream out, err;
    ASSERT_EQ(tool::runCloudAccuracy({path("on.ply"), "--scenario", "arena", "--json"}, out, err),
              0)
        << err.str();
    const auto j = nlohmann::json::parse(out.str());
    EXPECT_EQ(j.at("points"), points.size());
    // Float coordinates of points up to 20 m away: a few micrometres.
    EXPECT_LT(j.at("mean_m").get<double>(), 1e-5);
    EXPECT_LT(j.at("p95_m").get<double>(), 1e-5);
    EXPECT_EQ(j.at("beyond_share").get<double>(), 0.0);
}

// A 4 x 4 x 2 m box on the origin; 100 points on the middle of its +x, -y and top faces and
// inside it, at known distances from its surface: 20 each at 0, 1, 2, 4 and 8 cm.
TEST_F(CloudAccuracyCommand, KnownOffsetsGiveTheirFigures) {
    {
        std::ofstream scn(path("probe.scn"));
        scn << "name probe\ndescription one box\ntakeoff position=0,0,0 yaw=0\n"
               "box center=0,0,1 size=4,4,2\n";
    }
    const double offsets[5] = {0, 0.01, 0.02, 0.04, 0.08};
    cloud::Points points;
    for (int k = 0; k < 100; ++k) {
        const double d = offsets[k % 5];
        const float s = 0.01f * static_cast<float>(k % 7);  // spread along the face
        switch (k % 4) {
            case 0:
                points.push_back({float(2 + d), s, 1});
                break;  // off +x
            case 1:
                points.push_back({s, float(-2 - d), 1.2f});
                break;  // off -y
            case 2:
                points.push_back({s, -s, float(2 + d)});
                break;  // above the top
            default:
                points.push_back({float(2 - d), s, 1});
                break;  // inside, under +x
        }
    }
    write(path("offsets.ply"), points);

    std::ostringstream out, err;
    ASSERT_EQ(tool::runCloudAccuracy(
                  {path("offsets.ply"), "--scenario", path("probe.scn"), "--json"}, out, err),
              0)
        << err.str();
    const std::string line = out.str();
    EXPECT_EQ(std::count(line.begin(), line.end(), '\n'), 1) << line;
    const auto j = nlohmann::ordered_json::parse(line);
    EXPECT_EQ(j.at("points"), 100);
    EXPECT_NEAR(j.at("mean_m").get<double>(), 0.03, 1e-5);
    EXPECT_NEAR(j.at("median_m").get<double>(), 0.02, 1e-5);  // rank 50 of 100
    EXPECT_NEAR(j.at("p95_m").get<double>(), 0.08, 1e-5);     // rank 95
    EXPECT_NEAR(j.at("max_m").get<double>(), 0.08, 1e-5);
    EXPECT_EQ(j.at("beyond_m").get<double>(), 0.05);
    EXPECT_EQ(j.at("beyond_share").get<double>(), 0.2);

    // The table says the same; --beyond moves the threshold.
    std::ostringstream table, err2;
    ASSERT_EQ(tool::runCloudAccuracy(
                  {path("offsets.ply"), "--scenario", path("probe.scn"), "--beyond", "0.015"},
                  table, err2),
              0)
        << err2.str();
    EXPECT_NE(table.str().find("mean:    3.00 cm"), std::string::npos) << table.str();
    EXPECT_NE(table.str().find("median:  2.00 cm"), std::string::npos) << table.str();
    EXPECT_NE(table.str().find("p95:     8.00 cm"), std::string::npos) << table.str();
    EXPECT_NE(table.str().find("beyond 1.50 cm: 60.0 %"), std::string::npos) << table.str();

    // --distances: the same points, each labelled with its distance in mm.
    std::ostringstream out3, err3;
    ASSERT_EQ(tool::runCloudAccuracy({path("offsets.ply"), "--scenario", path("probe.scn"),
                                      "--distances", path("d.ply")},
                                     out3, err3),
              0)
        << err3.str();
    std::string error;
    const auto back = cloud::loadCloud(path("d.ply"), &error);
    ASSERT_TRUE(back) << error;
    EXPECT_EQ(back->size(), 100u);
}

TEST_F(CloudAccuracyCommand, MissingOrGarbageCloudAndUnknownScenarioFailWithTheReason) {
    std::ostringstream out, err;
    EXPECT_EQ(tool::runCloudAccuracy({path("none.ply"), "--scenario", "arena"}, out, err), 1);
    EXPECT_NE(err.str().find("none.ply"), std::string::npos) << err.str();

    {
        std::ofstream garbage(path("garbage.ply"));
        garbage << "this is not a cloud\n";
    }
    std::ostringstream out2, err2;
    EXPECT_EQ(tool::runCloudAccuracy({path("garbage.ply"), "--scenario", "arena"}, out2, err2), 1);
    EXPECT_NE(err2.str().find("garbage.ply"), std::string::npos) << err2.str();

    write(path("one.ply"), {{0, 0, 0}});
    std::ostringstream out3, err3;
    EXPECT_EQ(tool::runCloudAccuracy({path("one.ply"), "--scenario", "no-such-hall"}, out3, err3),
              1);
    EXPECT_NE(err3.str().find("no-such-hall"), std::string::npos) << err3.str();
    EXPECT_TRUE(out3.str().empty());
}

TEST_F(CloudAccuracyCommand, BadUsageIsExitTwo) {
    for (const std::vector<std::string>& args : {std::vector<std::string>{},
                                                 {"c.ply"},
                                                 {"--scenario", "arena"},
                                                 {"c.ply", "--scenario", "arena", "--beyond", "-1"},
                                                 {"c.ply", "--scenario", "arena", "--beyond", "x"},
                                                 {"c.ply", "--scenario", "arena", "--jsn"}}) {
        std::ostringstream out, err;
        EXPECT_EQ(tool::runCloudAccuracy(args, out, err), 2) << err.str();
        EXPECT_NE(err.str().find("cloud-accuracy"), std::string::npos) << err.str();
    }
}

}  // namespace
