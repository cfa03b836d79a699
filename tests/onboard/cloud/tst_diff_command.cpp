// `kestrel-tool diff` end to end on files: the scenario pair written as PLY and PCD, compared; the
// JSON lists the three changes, the output file holds the labelled difference points; usage and
// input errors give exit codes 2 and 1 with a message.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "box_sampler.h"
#include "diff_command.h"
#include "kestrel/cloud/cloud_io.h"

using namespace kestrel;

namespace {

const std::string kData = KESTREL_CLOUD_TEST_DATA;

cloud::Points sample(const std::string& name, unsigned seed) {
    std::string error;
    const auto s = sim::loadScenario(kData + "/" + name, &error);
    EXPECT_TRUE(s) << error;
    return s ? test::sampleBoxes(*s, 0.06, seed) : cloud::Points{};
}

// The keys of a JSON object, space-separated, in their order.
std::string keys(const nlohmann::ordered_json& object) {
    std::string k;
    for (const auto& [key, value] : object.items())
        k += (k.empty() ? "" : " ") + key;
    return k;
}

// The clusters of that kind in diff --json's output.
std::size_t kinds(const std::string& json, const std::string& kind) {
    const auto j = nlohmann::ordered_json::parse(json);
    std::size_t n = 0;
    for (const auto& c : j.at("clusters"))
        n += c.at("kind") == kind;
    return n;
}

std::size_t count(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1))
        ++n;
    return n;
}

class DiffCommand : public ::testing::Test {
  protected:
    void SetUp() override {
        // One folder per test and process: ctest runs these tests in parallel, and a shared
        // folder was removed by one test's TearDown while another wrote into it.
        dir_ = std::filesystem::temp_directory_path() /
               ("kestrel_diff_cmd_" +
                std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
                std::to_string(::getpid()));
        std::filesystem::create_directories(dir_);
    }
    void TearDown() override { std::filesystem::remove_all(dir_); }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    std::filesystem::path dir_;
};

}  // namespace

TEST_F(DiffCommand, ComparesTwoFilesAndWritesLabelledDifferences) {
    std::string error;
    const cloud::Points a = sample("storeroom_before.scn", 11);
    const cloud::Points b = test::moved(sample("storeroom_after.scn", 12), 0.05, {0.3, 0.2, 0});
    ASSERT_TRUE(
        cloud::saveLabelledCloud(path("a.ply"), a, std::vector<std::uint32_t>(a.size()), &error));
    ASSERT_TRUE(
        cloud::saveLabelledCloud(path("b.pcd"), b, std::vector<std::uint32_t>(b.size()), &error));
    std::ostringstream out, err;
    const int rc = tool::runDiff(
        {path("a.ply"), path("b.pcd"), "-o", path("d.ply"), "--json", "--threshold", "0.1"}, out,
        err);
    ASSERT_EQ(rc, 0) << err.str();
    const std::string json = out.str();
    EXPECT_EQ(json.front(), '{');
    EXPECT_EQ(std::count(json.begin(), json.end(), '\n'), 1) << "one line: " << json;
    const auto j = nlohmann::ordered_json::parse(json);  // throws on invalid JSON
    EXPECT_EQ(keys(j),
              "transform fitness_m2 converged appeared_points disappeared_points "
              "visibility_checked not_observed_points same_surface_points clusters moves");
    // Clouds alone: visibility not checked, its counts not measured (null, not 0).
    EXPECT_EQ(j.at("visibility_checked"), false);
    EXPECT_TRUE(j.at("not_observed_points").is_null()) << json;
    EXPECT_TRUE(j.at("same_surface_points").is_null()) << json;
    EXPECT_EQ(j.at("transform").size(), 16u);
    EXPECT_TRUE(j.at("fitness_m2").is_number()) << json;
    EXPECT_EQ(kinds(json, "appeared"), 1u) << json;
    EXPECT_EQ(kinds(json, "disappeared"), 2u) << json;
    EXPECT_EQ(j.at("converged"), true);
    EXPECT_EQ(keys(j.at("clusters").at(0)), "kind points centroid size min max");
    // Crate A's two clusters are one move (2.5 m towards -y), listed by cluster index.
    ASSERT_EQ(j.at("moves").size(), 1u) << json;
    EXPECT_EQ(keys(j.at("moves").at(0)), "from to shift");
    const auto d = cloud::loadCloud(path("d.ply"), &error);
    ASSERT_TRUE(d) << error;
    EXPECT_GT(d->size(), 100u);

    // The table form names the same clusters.
    std::ostringstream table;
    ASSERT_EQ(tool::runDiff({path("a.ply"), path("b.pcd"), "-o", path("d.pcd")}, table, err), 0);
    EXPECT_EQ(count(table.str(), "  appeared "), 1u) << table.str();  // table rows
    EXPECT_EQ(count(table.str(), "  disappeared "), 2u) << table.str();
    EXPECT_EQ(count(table.str(), "moved: #"), 1u) << table.str();
    EXPECT_EQ(count(table.str(), "visibility: not checked (clouds only)"), 1u) << table.str();

    // A quick manual initial alignment (B turned 0.05 rad ≈ 2.9°, shifted (0.3, 0.2)): roughly
    // undone by the operator, refined by ICP to the same three clusters.
    std::ostringstream manual;
    ASSERT_EQ(tool::runDiff({path("a.ply"), path("b.pcd"), "-o", path("m.ply"), "--json", "--init",
                             "-0.3,-0.15,0,-3"},
                            manual, err),
              0)
        << err.str();
    EXPECT_EQ(kinds(manual.str(), "appeared"), 1u) << manual.str();
    EXPECT_EQ(kinds(manual.str(), "disappeared"), 2u) << manual.str();
}

// What the station's Compare inspections window runs: two outputs, each kind alone, progress lines
// before the JSON.
TEST_F(DiffCommand, ProgressAndSeveralOutputs) {
    std::string error;
    const cloud::Points a = sample("storeroom_before.scn", 21);
    const cloud::Points b = test::moved(sample("storeroom_after.scn", 22), -0.03, {0.1, 0.2, 0});
    ASSERT_TRUE(
        cloud::saveLabelledCloud(path("a.pcd"), a, std::vector<std::uint32_t>(a.size()), &error));
    ASSERT_TRUE(
        cloud::saveLabelledCloud(path("b.ply"), b, std::vector<std::uint32_t>(b.size()), &error));
    std::ostringstream out, err;
    ASSERT_EQ(tool::runDiff({path("a.pcd"), path("b.ply"), "-o", path("d.ply"), "-o", path("d.pcd"),
                             "--appeared", path("app.ply"), "--disappeared", path("dis.pcd"),
                             "--json", "--progress"},
                            out, err),
              0)
        << err.str();
    const std::string text = out.str();
    const char* expected[] = {"stage load\nprogress 0 6\n",
                              "stage align\nprogress 1 6\n",
                              "stage refine\nprogress 2 6\n",
                              "stage detect\nprogress 3 6\n",
                              "stage cluster\nprogress 4 6\n",
                              "stage write\nprogress 5 6\n",
                              "progress 6 6\n{"};
    std::size_t at = 0;
    for (const char* e : expected) {
        const std::size_t found = text.find(e, at);
        ASSERT_NE(found, std::string::npos) << e << " in\n" << text;
        at = found + 1;
    }
    const auto d_ply = cloud::loadCloud(path("d.ply"), &error);
    ASSERT_TRUE(d_ply) << error;
    const auto d_pcd = cloud::loadCloud(path("d.pcd"), &error);
    ASSERT_TRUE(d_pcd) << error;
    EXPECT_EQ(*d_ply, *d_pcd);
    const auto app = cloud::loadCloud(path("app.ply"), &error);
    ASSERT_TRUE(app) << error;
    const auto dis = cloud::loadCloud(path("dis.pcd"), &error);
    ASSERT_TRUE(dis) << error;
    // The differences are the appeared points, then the disappeared ones.
    ASSERT_EQ(app->size() + dis->size(), d_ply->size());
    EXPECT_TRUE(std::equal(app->begin(), app->end(), d_ply->begin()));
    EXPECT_TRUE(std::equal(dis->begin(), dis->end(), d_ply->begin() + std::ptrdiff_t(app->size())));
    const auto j = nlohmann::ordered_json::parse(text.substr(text.rfind("\n{") + 1));
    EXPECT_EQ(j.at("appeared_points").get<std::size_t>(), app->size()) << text;

    // Without alignment the two ICP stages are skipped, and the count still ends at the total.
    std::ostringstream plain;
    ASSERT_EQ(tool::runDiff(
                  {path("a.pcd"), path("a.pcd"), "-o", path("s.ply"), "--no-align", "--progress"},
                  plain, err),
              0);
    EXPECT_EQ(plain.str().find("stage align"), std::string::npos) << plain.str();
    EXPECT_NE(plain.str().find("stage detect\nprogress 3 6\n"), std::string::npos) << plain.str();
    EXPECT_NE(plain.str().find("progress 6 6\n"), std::string::npos) << plain.str();
    EXPECT_NE(plain.str().find("fitness n/a (not aligned)"), std::string::npos) << plain.str();

    // Not aligned, no ICP fitness was measured: null in the JSON (which still parses), never 0.
    std::ostringstream unaligned;
    ASSERT_EQ(
        tool::runDiff({path("a.pcd"), path("a.pcd"), "-o", path("s.ply"), "--no-align", "--json"},
                      unaligned, err),
        0);
    const auto u = nlohmann::ordered_json::parse(unaligned.str());
    EXPECT_TRUE(u.at("fitness_m2").is_null()) << unaligned.str();
    EXPECT_EQ(u.at("appeared_points"), 0) << unaligned.str();
}

TEST_F(DiffCommand, UsageAndInputErrors) {
    std::ostringstream out, err;
    EXPECT_EQ(tool::runDiff({"a.ply"}, out, err), 2);
    EXPECT_EQ(err.str().substr(0, err.str().find('\n')), "kestrel-tool diff: B is required");
    EXPECT_EQ(tool::runDiff({"a.ply", "b.ply"}, out, err), 2);  // no -o
    EXPECT_EQ(tool::runDiff({"a.ply", "b.ply", "-o", "d.ply", "--threshold", "-1"}, out, err), 2);
    EXPECT_EQ(tool::runDiff({"a.ply", "b.ply", "-o", "d.ply", "--frobnicate"}, out, err), 2);
    err.str("");
    EXPECT_EQ(tool::runDiff({"a.ply", "b.ply", "-o", "d.ply", "--init", "1,2,3"}, out, err), 2);
    EXPECT_NE(err.str().find("4 numbers"), std::string::npos) << err.str();
    EXPECT_EQ(tool::runDiff({"a.ply", "b.ply", "-o", "d.ply", "--init", "1,2,x,4"}, out, err), 2);
    EXPECT_EQ(tool::runDiff({"a.ply", "b.ply", "-o", "d.ply", "--init", "1,2,3,4", "--no-align"},
                            out, err),
              2);
    err.str("");
    EXPECT_EQ(tool::runDiff({path("none.ply"), path("none2.ply"), "-o", path("d.ply")}, out, err),
              1);
    EXPECT_NE(err.str().find("none.ply: no such file"), std::string::npos) << err.str();
    // Visibility needs both flights' logs: a cloud and a log, or --not-observed with clouds, is
    // bad usage; a log that cannot be read fails naming it.
    err.str("");
    EXPECT_EQ(tool::runDiff({"a.ply", "b.kbb", "-o", "d.ply"}, out, err), 2);
    EXPECT_NE(err.str().find("both be clouds or both be logs"), std::string::npos) << err.str();
    err.str("");
    EXPECT_EQ(tool::runDiff({"a.ply", "b.ply", "-o", "d.ply", "--not-observed", "n.ply"}, out, err),
              2);
    EXPECT_NE(err.str().find("--not-observed needs the flights' logs"), std::string::npos)
        << err.str();
    EXPECT_EQ(tool::runDiff({"a.kbb", "b.kbb", "-o", "d.ply", "--free-passes", "0"}, out, err), 2);
    err.str("");
    EXPECT_EQ(tool::runDiff({path("none.kbb"), path("none2.kbb"), "-o", path("d.ply")}, out, err),
              1);
    EXPECT_NE(err.str().find("none.kbb"), std::string::npos) << err.str();
}

// The command line is CLI11's (command_line.h): the first line names the option.
TEST_F(DiffCommand, UsageErrorsNameTheOption) {
    auto first_line = [](const std::vector<std::string>& args) {
        std::ostringstream out, err;
        EXPECT_EQ(tool::runDiff(args, out, err), 2);
        return err.str().substr(0, err.str().find('\n'));
    };
    EXPECT_EQ(first_line({"a.ply", "b.ply"}), "kestrel-tool diff: --output is required");
    EXPECT_EQ(first_line({"a.ply", "b.ply", "c.ply", "-o", "d.ply"}),
              "kestrel-tool diff: unexpected argument 'c.ply' (see --help)");
    EXPECT_EQ(first_line({"a.ply", "b.ply", "-o", "d.ply", "--threshold", "-1"}),
              "kestrel-tool diff: --threshold: must be positive");
    EXPECT_EQ(first_line({"a.ply", "b.ply", "-o", "d.ply", "--treshold", "1"}),
              "kestrel-tool diff: unknown option '--treshold': did you mean --threshold? (see "
              "--help)");
    EXPECT_EQ(first_line({"a.ply", "b.ply", "-o", "d.ply", "--init", "1,2,x,4"}),
              "kestrel-tool diff: bad number 'x' for --init");
    const std::string help = tool::diffUsage();
    for (const char* part : {"Usage: kestrel-tool diff [OPTIONS] A B", "-o,--output OUT",
                             "--threshold M", "--init X,Y,Z,YAW", "metres (default 0.10)"})
        EXPECT_NE(help.find(part), std::string::npos) << part << "\n" << help;
}
