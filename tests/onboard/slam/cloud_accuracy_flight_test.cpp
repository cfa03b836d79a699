// The inspection cloud of the seed's mission in `arena` (seed 2, honest sensor models) flown by
// kestrel-onboard, post-processed, and measured with cloud-accuracy against the scenario's true
// surfaces: issue 23 §4's target, mean <= 1.5 cm and p95 <= 4 cm (measured 1.35 / 3.85 cm;
// 1.66 / 4.28 cm before SLAM's voxel-plane choice was corrected, the rest being the re-estimated
// poses' yaw error). And what postprocess's smoothing must do on a real flight: bring mean and
// p95 well below the unsmoothed cloud's, and keep the share beyond 5 cm small.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cloud_accuracy_command.h"
#include "postprocess.h"

namespace {

namespace fs = std::filesystem;

TEST(CloudAccuracyFlight,
     ArenaHonestSeed2MeetsTheTargetAndSmoothingBringsThePointsOntoTheSurfaces) {
    const fs::path dir =
        fs::temp_directory_path() / ("kestrel-cloud-accuracy-flight-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir / "logs");
    const std::string cmd =
        std::string(KESTREL_ONBOARD) + " --sim arena --mission " + KESTREL_MISSIONS_DIR +
        "/thesis-full.rllc" + " --headless --speed max --seed 2 --sensors honest --blackbox " +
        (dir / "logs").string() + " > " + (dir / "daemon.txt").string() + " 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    std::string log;
    for (const auto& e : fs::directory_iterator(dir / "logs"))
        if (e.path().extension() == ".kbb") log = e.path().string();
    ASSERT_FALSE(log.empty());

    // Default options (smoothing on), then the same without the smoothing.
    nlohmann::json figures[2];
    for (int k = 0; k < 2; ++k) {
        const std::string cloud = (dir / (k == 0 ? "smoothed.ply" : "raw.ply")).string();
        std::vector<std::string> args = {log, "-o", cloud};
        if (k == 1) args.insert(args.end(), {"--smooth", "0"});
        std::ostringstream pp_out, pp_err;
        ASSERT_EQ(kestrel::tool::runPostprocess(args, pp_out, pp_err), 0) << pp_err.str();
        std::ostringstream out, err;
        ASSERT_EQ(
            kestrel::tool::runCloudAccuracy({cloud, "--scenario", "arena", "--json"}, out, err), 0)
            << err.str();
        std::printf("%s%s", pp_out.str().c_str(), out.str().c_str());
        figures[k] = nlohmann::json::parse(out.str());
        EXPECT_GT(figures[k].at("points").get<std::size_t>(), 100000u);
    }
    const double mean = figures[0].at("mean_m"), p95 = figures[0].at("p95_m");
    const double raw_mean = figures[1].at("mean_m"), raw_p95 = figures[1].at("p95_m");
    EXPECT_LE(mean, 0.015);
    EXPECT_LE(p95, 0.04);
    EXPECT_LT(mean, 0.8 * raw_mean);
    EXPECT_LT(p95, 0.8 * raw_p95);
    EXPECT_LT(figures[0].at("beyond_share").get<double>(), 0.05);
    fs::remove_all(dir);
}

}  // namespace
