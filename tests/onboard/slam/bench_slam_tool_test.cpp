// kestrel-tool bench-slam --json on a very short simulated flight: the object's shape and sane
// values (not speed: no timing is asserted beyond being measured at all).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "bench_slam.h"
#include "slam_eval.h"

namespace {

using Json = nlohmann::ordered_json;

// The value of "key" inside the object "section" (or at the top level when section is empty);
// null when absent. Parsing throws (the test fails) unless the output is valid JSON.
Json value(const std::string& json, const std::string& section, const std::string& key) {
    const Json j = Json::parse(json);
    const Json& scope = section.empty() ? j : j.at(section);
    return scope.contains(key) ? scope.at(key) : Json(nullptr);
}

// The number there; NaN when absent or null (so that every bound on it fails).
double number(const std::string& json, const std::string& section, const std::string& key) {
    const Json v = value(json, section, key);
    return v.is_number() ? v.get<double>() : std::nan("");
}

bool isNull(const std::string& json, const std::string& section, const std::string& key) {
    const Json j = Json::parse(json);
    const Json& scope = section.empty() ? j : j.at(section);
    return scope.contains(key) && scope.at(key).is_null();
}

// The keys of an object, space-separated, in their order.
std::string keys(const Json& object) {
    std::string k;
    for (const auto& [key, v] : object.items())
        k += (k.empty() ? "" : " ") + key;
    return k;
}

const char* const kModeKeys =
    "median_ms p99_ms cpu_median_ms cpu_p99_ms mean_ms cpu_mean_ms large_map_scans "
    "large_map_median_ms large_map_p99_ms large_map_cpu_median_ms large_map_cpu_p99_ms "
    "insert_median_ms peak_mb ate_rmse_m heading_err_deg accepted degenerate inserted map_points";

TEST(BenchSlamTool, JsonHoldsEveryModeWithSaneFigures) {
    std::ostringstream out, err;
    const int rc =
        kestrel::tool::runBenchSlam({"--json", "--seconds", "2", "--seed", "3"}, out, err);
    ASSERT_EQ(rc, 0) << err.str();
    const std::string json = out.str();
    EXPECT_EQ(json.front(), '{');
    const Json j = Json::parse(json);
    EXPECT_EQ(keys(j),
              "scenario seed flight_s collided map_points scans kestrel thesis pcl_icp "
              "speedup_vs_thesis speedup_vs_pcl_icp cpu_speedup_vs_thesis cpu_speedup_vs_pcl_icp "
              "mean_speedup_vs_thesis large_map_speedup_vs_thesis thesis_map_points");
    for (const char* mode : {"kestrel", "thesis", "pcl_icp"})
        EXPECT_EQ(keys(j.at(mode)), kModeKeys) << mode;
    EXPECT_GT(number(json, "", "scans"), 40);  // ≥ 2 s at 40 Hz after take-off
    EXPECT_GT(number(json, "", "map_points"), 1000);
    EXPECT_GT(number(json, "", "speedup_vs_thesis"), 0);
    EXPECT_GT(number(json, "", "speedup_vs_pcl_icp"), 0);
    for (const char* mode : {"kestrel", "thesis", "pcl_icp"}) {
        SCOPED_TRACE(mode);
        const double median = number(json, mode, "median_ms");
        const double p99 = number(json, mode, "p99_ms");
        EXPECT_GT(median, 0);
        EXPECT_GE(p99, median);
        EXPECT_GE(number(json, mode, "insert_median_ms"), 0);
        EXPECT_GT(number(json, mode, "peak_mb"), 0);
        const double ate = number(json, mode, "ate_rmse_m");
        EXPECT_GE(ate, 0);
        EXPECT_LT(ate, 0.5);  // a 2 s hover-and-climb: every mode stays near the truth
    }
    EXPECT_LT(number(json, "kestrel", "ate_rmse_m"), 0.1);
}

TEST(BenchSlamTool, DenseMapStoresMorePointsAndNoPclSkipsIt) {
    std::ostringstream out, err, dense_out, dense_err;
    ASSERT_EQ(kestrel::tool::runBenchSlam({"--json", "--seconds", "2", "--no-pcl"}, out, err), 0)
        << err.str();
    ASSERT_EQ(kestrel::tool::runBenchSlam({"--json", "--seconds", "2", "--no-pcl", "--dense-map"},
                                          dense_out, dense_err),
              0)
        << dense_err.str();
    const std::string plain = out.str(), dense = dense_out.str();
    // The same flight; kestrel keeps more points per voxel, thesis's map is its own rule.
    EXPECT_EQ(number(plain, "", "scans"), number(dense, "", "scans"));
    EXPECT_GT(number(dense, "kestrel", "map_points"), 1.3 * number(plain, "kestrel", "map_points"));
    EXPECT_EQ(number(dense, "thesis", "map_points"), number(plain, "thesis", "map_points"));
    EXPECT_EQ(number(dense, "", "thesis_map_points"), number(dense, "thesis", "map_points"));
    // PCL ICP not run: its keys stay, every figure and its ratios null (not 0: not measured);
    // the means are measured.
    const Json skipped = Json::parse(dense).at("pcl_icp");
    EXPECT_EQ(keys(skipped), kModeKeys);
    for (const auto& [key, v] : skipped.items())
        EXPECT_TRUE(v.is_null()) << key << " in " << dense;
    EXPECT_TRUE(isNull(dense, "", "speedup_vs_pcl_icp")) << dense;
    EXPECT_TRUE(isNull(dense, "", "cpu_speedup_vs_pcl_icp")) << dense;
    EXPECT_GT(number(dense, "kestrel", "mean_ms"), 0);
    EXPECT_GT(number(dense, "", "mean_speedup_vs_thesis"), 0);
    // A 2 s flight never holds 10^5 points: no large-map scans (a count: 0), so no large-map
    // latency and no ratio (null).
    EXPECT_EQ(number(dense, "kestrel", "large_map_scans"), 0);
    EXPECT_TRUE(isNull(dense, "kestrel", "large_map_median_ms")) << dense;
    EXPECT_TRUE(isNull(dense, "", "large_map_speedup_vs_thesis")) << dense;
}

TEST(BenchSlamTool, BadArgumentsAreRefusedWithTheReason) {
    std::ostringstream out, err;
    EXPECT_EQ(kestrel::tool::runBenchSlam({"--seconds", "-1"}, out, err), 2);
    EXPECT_EQ(err.str().substr(0, err.str().find('\n')),
              "kestrel-tool bench-slam: --seconds: must be > 0");
    std::ostringstream out2, err2;
    EXPECT_EQ(kestrel::tool::runBenchSlam({"--set", "kestrel.nope=1"}, out2, err2), 2);
    EXPECT_NE(err2.str().find("unknown SLAM config key"), std::string::npos) << err2.str();
    std::ostringstream out3, err3;
    EXPECT_EQ(
        kestrel::tool::runBenchSlam({"--scenario", "no-such-place", "--seconds", "1"}, out3, err3),
        1);
    EXPECT_FALSE(err3.str().empty());
}

TEST(SlamEvalSim, ScoresASimulatedFlightAgainstGroundTruth) {
    std::ostringstream out, err;
    ASSERT_EQ(kestrel::tool::runSlamEval(
                  {"--sim", "arena", "--seconds", "2", "--heading-drift", "3", "--json"}, out, err),
              0)
        << err.str();
    const std::string json = out.str();
    EXPECT_EQ(keys(Json::parse(json)),
              "mode scenario heading_drift_deg_per_min flight_s collided min_clearance_m "
              "clipped_legs scans accepted degenerate ate_rmse_m heading_err_deg "
              "max_heading_err_deg frame_yaw_deg heading_err_aligned_deg "
              "max_heading_err_aligned_deg map_points seconds slam_ms_median loop_closure "
              "loop_ate_rmse_m loops");
    EXPECT_EQ(value(json, "", "mode"), "kestrel") << json;
    EXPECT_GT(number(json, "", "min_clearance_m"), 0) << json;  // measured: a number
    EXPECT_GT(number(json, "", "scans"), 40);
    EXPECT_EQ(number(json, "", "heading_drift_deg_per_min"), 3);
    const double ate = number(json, "", "ate_rmse_m");
    EXPECT_GE(ate, 0);
    EXPECT_LT(ate, 0.1);
    EXPECT_GE(number(json, "", "heading_err_deg"), 0);
    EXPECT_LT(number(json, "", "heading_err_deg"), 1);
    // The engine's frame starts at the first heading input: its error (the orientation sensor's
    // noise, σ 0.2°, + 1 s of drift) is reported, and the aligned heading error differs from the
    // absolute one by at most that much (same units: degrees).
    const double frame_yaw = number(json, "", "frame_yaw_deg");
    EXPECT_NE(frame_yaw, 0);
    EXPECT_LT(std::abs(frame_yaw), 1.0);
    const double aligned = number(json, "", "heading_err_aligned_deg");
    EXPECT_GE(aligned, 0);
    EXPECT_LE(std::abs(aligned - number(json, "", "heading_err_deg")), std::abs(frame_yaw) + 1e-9);
    EXPECT_GE(number(json, "", "max_heading_err_aligned_deg"), aligned);
    std::ostringstream out2, err2;
    EXPECT_EQ(kestrel::tool::runSlamEval({"--sim", "arena", "--carmen", "x.clf"}, out2, err2), 2);
    EXPECT_NE(err2.str().find("exclude each other"), std::string::npos) << err2.str();
}

// Lines of a text file, without its '#' header lines (kept in *header when given).
std::vector<std::vector<double>> poseRows(const std::string& path, std::string* header) {
    std::ifstream in(path);
    std::vector<std::vector<double>> rows;
    std::string line;
    while (std::getline(in, line)) {
        if (line.rfind("# ", 0) == 0) {
            if (header) *header = line;
            continue;
        }
        std::istringstream ss(line);
        std::vector<double> row;
        for (double v; ss >> v;)
            row.push_back(v);
        rows.push_back(row);
    }
    return rows;
}

// --poses: the estimated trajectory, one pose a line, for an independent scorer; the same poses
// as the trace's (t, x, y, yaw), z, roll and pitch beside them; a CARMEN log's at its scans' times.
TEST(SlamEval, PosesAreWrittenForAnyScorer) {
    const auto dir =
        std::filesystem::temp_directory_path() / ("kestrel-poses-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const std::string poses = (dir / "sim.poses").string(), trace = (dir / "sim.csv").string();
    std::ostringstream out, err;
    ASSERT_EQ(kestrel::tool::runSlamEval({"--sim", "arena", "--seconds", "2", "--json", "--poses",
                                          poses, "--trace", trace},
                                         out, err),
              0)
        << err.str();
    std::string header;
    const auto rows = poseRows(poses, &header);
    EXPECT_EQ(header,
              "# timestamp x y z roll pitch yaw (s; m, the simulator's world frame; rad, "
              "Z-Y-X)");
    ASSERT_EQ(rows.size(), static_cast<std::size_t>(number(out.str(), "", "scans")));
    std::ifstream t(trace);
    std::string line;
    std::getline(t, line);  // the trace's header
    for (std::size_t i = 0; i < rows.size(); ++i) {
        ASSERT_EQ(rows[i].size(), 7u) << i;
        ASSERT_TRUE(std::getline(t, line)) << i;
        std::vector<double> tr;
        std::istringstream ss(line);
        for (std::string field; std::getline(ss, field, ',') && tr.size() < 4;)
            tr.push_back(std::stod(field));
        // The trace prints 9 digits; the poses read back exactly.
        for (const auto& [k, col] :
             {std::pair{0, 0}, std::pair{1, 1}, std::pair{2, 2}, std::pair{3, 6}})
            EXPECT_NEAR(rows[i][static_cast<std::size_t>(col)], tr[static_cast<std::size_t>(k)],
                        1e-6 * std::max(1.0, std::abs(tr[static_cast<std::size_t>(k)])))
                << i;
        EXPECT_GT(rows[i][3], 0) << "z, the height input, above the floor";
        if (i > 0) {
            EXPECT_GT(rows[i][0], rows[i - 1][0]);
        }
    }
    std::ostringstream out2, err2;
    EXPECT_EQ(kestrel::tool::runSlamEval(
                  {"--sim", "arena", "--seconds", "1", "--poses", (dir / "no/such/x").string()},
                  out2, err2),
              1);
    EXPECT_NE(err2.str().find("cannot write"), std::string::npos) << err2.str();

    const std::string clf = std::string(KESTREL_SHARED_DIR) + "/data/slam-benchmark/intel.clf";
    if (!std::filesystem::exists(clf)) {
        std::filesystem::remove_all(dir);
        GTEST_SKIP() << clf << " is not here";
    }
    const std::string cposes = (dir / "intel.poses").string();
    std::ostringstream out3, err3;
    ASSERT_EQ(kestrel::tool::runSlamEval(
                  {"--carmen", clf, "--relations",
                   std::string(KESTREL_SHARED_DIR) + "/data/slam-benchmark/intel.relations",
                   "--scans", "50", "--poses", cposes},
                  out3, err3),
              0)
        << err3.str();
    const auto crows = poseRows(cposes, &header);
    EXPECT_EQ(header, "# timestamp x y theta (s; m, rad: the SLAM's frame)");
    ASSERT_EQ(crows.size(), 50u);
    for (const auto& r : crows)
        EXPECT_EQ(r.size(), 4u);
    EXPECT_GT(crows[0][0], 9e8) << "the log's own timestamps (2000-12)";
    std::filesystem::remove_all(dir);
}

// A minute of the arena revisits its rooms: loop closure finds loops, each within centimetres of
// the true relative pose (none false), and its corrected poses score no worse than the front end.
TEST(SlamEvalSim, LoopClosureBehindTheFrontEndIsScoredAgainstTheTruth) {
    std::ostringstream out, err;
    ASSERT_EQ(kestrel::tool::runSlamEval({"--sim", "arena", "--json"}, out, err), 0) << err.str();
    const Json j = Json::parse(out.str());
    EXPECT_TRUE(j.at("loop_closure").get<bool>());
    const Json& loops = j.at("loops");
    EXPECT_GT(loops.at("accepted").get<double>(), 0) << out.str();
    EXPECT_EQ(loops.at("false").get<double>(), 0) << out.str();
    EXPECT_LT(loops.at("max_loop_error_m").get<double>(), 0.05) << out.str();
    EXPECT_LE(j.at("loop_ate_rmse_m").get<double>(), j.at("ate_rmse_m").get<double>()) << out.str();
    std::ostringstream out2, err2;
    ASSERT_EQ(
        kestrel::tool::runSlamEval(
            {"--sim", "arena", "--seconds", "2", "--set", "loop.enabled=0", "--json"}, out2, err2),
        0);
    const Json off = Json::parse(out2.str());
    EXPECT_FALSE(off.at("loop_closure").get<bool>());
    EXPECT_FALSE(off.contains("loops"));
}

// The command lines are CLI11's (command_line.h): the first line names the option.
TEST(SlamEvalSim, UsageErrorsNameTheOption) {
    auto first_line = [](const std::ostringstream& s) {
        return s.str().substr(0, s.str().find('\n'));
    };
    std::ostringstream out, err;
    EXPECT_EQ(kestrel::tool::runSlamEval({"--sim", "arena", "--seconds", "0"}, out, err), 2);
    EXPECT_EQ(first_line(err), "kestrel-tool slam-eval: --seconds: must be > 0");
    std::ostringstream out2, err2;
    EXPECT_EQ(kestrel::tool::runSlamEval({"--sim", "arena", "--sed", "3"}, out2, err2), 2);
    EXPECT_EQ(first_line(err2),
              "kestrel-tool slam-eval: unknown option '--sed': did you mean --seed? (see --help)");
    std::ostringstream out3, err3;
    EXPECT_EQ(kestrel::tool::runBenchSlam({"--json", "--heading-drift", "x"}, out3, err3), 2);
    EXPECT_EQ(first_line(err3), "kestrel-tool bench-slam: --heading-drift: 'x' is not a number");
    const std::string help = kestrel::tool::slamEvalUsage();
    for (const char* part :
         {"--sim: a simulated flight:", "--log: a black-box log:", "--carmen: a CARMEN log:",
          "--relations FILE.relations", "--set K=V", "--seconds N", "--from-raw"})
        EXPECT_NE(help.find(part), std::string::npos) << part << "\n" << help;
    EXPECT_NE(kestrel::tool::benchSlamUsage().find("--dense-map"), std::string::npos);
}

}  // namespace
