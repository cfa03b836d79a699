// kestrel-tool postprocess on a short simulated flight's black-box log: the dense cloud holds more
// points than the live SLAM map of the same flight, PCL reads the PCD and PLY back, and bad input
// is refused with the reason.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>
#include <string>

#include "kestrel/cloud/cloud_io.h"
#include "postprocess.h"
#include "postprocess_pcl.h"

namespace {

namespace fs = std::filesystem;

TEST(PostprocessTool, DenseCloudHasMorePointsThanTheLiveMap) {
    const fs::path dir =
        fs::temp_directory_path() / ("kestrel-postprocess-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir / "logs");
    {
        std::ofstream mission(dir / "short.rllc");
        mission << "TAKEOFF 1.0\nWAIT reached\nGOTO 1.5 0.5 1.3\nWAIT reached\nLAND\n";
    }
    const std::string cmd =
        std::string(KESTREL_ONBOARD) + " --sim arena --mission " + (dir / "short.rllc").string() +
        " --headless --speed max --seed 2 --blackbox " + (dir / "logs").string() + " --report " +
        (dir / "report.json").string() + " > " + (dir / "daemon.txt").string() + " 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;

    std::ifstream report_file(dir / "report.json");
    const std::string report((std::istreambuf_iterator<char>(report_file)), {});
    std::smatch m;
    ASSERT_TRUE(std::regex_search(report, m, std::regex("\"map_points\": ([0-9]+)"))) << report;
    const std::size_t live = std::stoul(m[1]);
    ASSERT_GT(live, 0u);

    std::string log;
    for (const auto& e : fs::directory_iterator(dir / "logs"))
        if (e.path().extension() == ".kbb") log = e.path().string();
    ASSERT_FALSE(log.empty());

    for (const char* name : {"dense.pcd", "dense.ply"}) {
        SCOPED_TRACE(name);
        const std::string out_path = (dir / name).string();
        std::ostringstream out, err;
        ASSERT_EQ(kestrel::tool::runPostprocess({log, "-o", out_path}, out, err), 0) << err.str();
        std::string error;
        const auto cloud = kestrel::cloud::loadCloud(out_path, &error);
        ASSERT_TRUE(cloud) << error;
        EXPECT_GT(cloud->size(), live) << out.str();
        std::printf("live map %zu points; %s", live, out.str().c_str());
    }
    fs::remove_all(dir);
}

// A 2 x 2 m plane seen with the honest LiDAR's range noise (sigma 2.5 cm, along its normal):
// the voxel grid alone leaves the points as far off as the noise put them; the smoothing moves
// them onto the plane.
TEST(PostprocessTool, SmoothingMovesNoisyPointsOntoTheirSurface) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> along(-1, 1);
    std::normal_distribution<double> noise(0, 0.025);
    kestrel::slam::PointCloud plane;
    for (int i = 0; i < 100000; ++i)
        plane.emplace_back(along(rng), along(rng), 1 + noise(rng));
    const std::string path =
        (fs::temp_directory_path() / ("kestrel-smooth-" + std::to_string(::getpid()) + ".ply"))
            .string();
    double mean_off[2];
    for (int k = 0; k < 2; ++k) {
        kestrel::tool::DenseFilter filter;
        if (k == 1) filter.smooth = 0;
        kestrel::tool::DenseResult result;
        std::string error;
        ASSERT_TRUE(kestrel::tool::filterAndWrite(plane, filter, path, result, &error)) << error;
        const auto cloud = kestrel::cloud::loadCloud(path, &error);
        ASSERT_TRUE(cloud) << error;
        double sum = 0;
        for (const auto& p : *cloud)
            sum += std::abs(p[2] - 1.0);
        mean_off[k] = sum / static_cast<double>(cloud->size());
    }
    fs::remove(path);
    EXPECT_GT(mean_off[1], 0.015);  // |N(0, 2.5 cm)| averages 2 cm
    EXPECT_LT(mean_off[0], 0.005);
}

TEST(PostprocessTool, RefusesBadInputWithTheReason) {
    std::ostringstream out, err;
    EXPECT_EQ(kestrel::tool::runPostprocess({"x.kbb"}, out, err), 2);
    EXPECT_NE(err.str().find("-o FILE"), std::string::npos);
    std::ostringstream out2, err2;
    EXPECT_EQ(kestrel::tool::runPostprocess({"/nonexistent/x.kbb", "-o", "/tmp/x.ply"}, out2, err2),
              1);
    EXPECT_FALSE(err2.str().empty());
}

}  // namespace
