// FlightRecorder / FlightReport: the minimum true clearance — the smallest measurement kept, and
// said as null (JSON) and "not measured" (table) when there was none — and every other figure
// without its samples null, never 0 (a flight with no accepted SLAM fix has no SLAM ATE); the
// JSON always parses, with the documented keys in their order.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>

#include "flight_report.h"

namespace kestrel::daemon {
namespace {

nlohmann::ordered_json parsed(const FlightReport& report) {
    return nlohmann::ordered_json::parse(report.toJson());  // throws on invalid JSON
}

TEST(FlightReport, MinClearanceIsTheSmallestMeasured) {
    FlightRecorder recorder;
    EXPECT_TRUE(std::isinf(recorder.minClearance()));
    recorder.clearance(0.8, {1, 0, 1});
    recorder.clearance(0.31, {2.5, -1.25, 1});
    recorder.clearance(0.5, {3, 0, 1});
    recorder.clearance(0.31, {4, 0, 1});  // as near again: the first place stands
    EXPECT_DOUBLE_EQ(recorder.minClearance(), 0.31);
    FlightReport report;
    recorder.fill(report);
    EXPECT_DOUBLE_EQ(report.min_clearance_m, 0.31);
    const auto j = parsed(report);
    EXPECT_DOUBLE_EQ(j.at("min_clearance_m").get<double>(), 0.31) << report.toJson();
    EXPECT_EQ(j.at("min_clearance_at"), nlohmann::ordered_json::array({2.5, -1.25, 1.0}))
        << report.toJson();
    EXPECT_NE(report.tableText().find("min clearance: 0.31 m at (2.50, -1.25, 1.00)"),
              std::string::npos)
        << report.tableText();
}

TEST(FlightReport, MinClearanceNeverMeasuredIsNull) {
    FlightRecorder recorder;
    FlightReport report;
    recorder.fill(report);
    EXPECT_TRUE(std::isnan(report.min_clearance_m));
    const auto j = parsed(report);
    EXPECT_TRUE(j.at("min_clearance_m").is_null()) << report.toJson();
    EXPECT_TRUE(j.at("min_clearance_at").is_null()) << report.toJson();
    EXPECT_NE(report.tableText().find("min clearance: not measured"), std::string::npos);
}

TEST(FlightReport, NoAcceptedSlamFixGivesNullSlamFiguresNotZero) {
    FlightRecorder recorder;
    for (int i = 0; i < 10; ++i)  // airborne, 10 cm from the setpoint; SLAM never fixed
        recorder.sample(0.1 * i, true, true, {0, 0, 1}, {0.1, 0, 1}, 0.1);
    FlightReport report;
    recorder.fill(report);
    report.sim_time_s = 1;
    report.wall_time_s = 0.5;
    const auto j = parsed(report);
    EXPECT_TRUE(j.at("slam_ate_rmse_m").is_null()) << report.toJson();
    EXPECT_TRUE(j.at("slam_heading_error_deg").is_null()) << report.toJson();
    EXPECT_TRUE(j.at("slam_update_ms_median").is_null()) << report.toJson();
    EXPECT_TRUE(j.at("slam_update_ms_p99").is_null()) << report.toJson();
    EXPECT_NE(report.toJson().find("\"slam_ate_rmse_m\": null"), std::string::npos);
    // What was measured is a number, at the figure's precision.
    EXPECT_DOUBLE_EQ(j.at("rmse_target_m").get<double>(), 0.1) << report.toJson();
    EXPECT_DOUBLE_EQ(j.at("max_drift_m").get<double>(), 0.1);
    EXPECT_DOUBLE_EQ(j.at("flight_time_s").get<double>(), 1.0);
    EXPECT_DOUBLE_EQ(j.at("realtime_factor").get<double>(), 2.0);
    EXPECT_NE(report.tableText().find("ATE RMSE n/a, heading error n/a"), std::string::npos)
        << report.tableText();

    // One accepted fix 3 cm off: now measured.
    recorder.fix({0.03, 0}, 0, {0, 0}, 0);
    recorder.fill(report);
    EXPECT_NEAR(parsed(report).at("slam_ate_rmse_m").get<double>(), 0.03, 1e-12);
}

TEST(FlightReport, ThePositionErrorIsSampledAtImuFramesAndTheTimeAtEveryStep) {
    FlightRecorder recorder;
    recorder.sample(0.00, true, true, {0, 0, 1}, {0.1, 0, 1}, 0.25);
    recorder.sample(0.25, true, false, {0, 0, 1}, {0.5, 0, 1}, 0.25);  // between IMU frames
    recorder.sample(0.50, true, true, {0, 0, 1}, {0.3, 0, 1}, 0.25);
    FlightReport report;
    recorder.fill(report);
    EXPECT_DOUBLE_EQ(report.flight_time_s, 0.75);
    EXPECT_DOUBLE_EQ(report.max_drift_m, 0.3);
    EXPECT_NEAR(report.rmse_target_m, std::sqrt((0.01 + 0.09) / 2), 1e-12);
}

TEST(FlightReport, FailsafesAreTheEpisodesInFlightWithTheirTimes) {
    FlightRecorder recorder;
    recorder.inFlight(100.0, false);
    recorder.failsafeFlag(100.0, "height_lost", true);  // before take-off: the checklist's
    recorder.failsafeFlag(100.1, "height_lost", false);
    recorder.inFlight(102.0, true);
    recorder.failsafeFlag(110.0, "imu_lost", true);
    recorder.inFlight(111.0, true);
    recorder.failsafe(112.0, "sonar_timeout");
    recorder.failsafeFlag(113.0, "imu_lost", false);
    recorder.inFlight(120.0, false);
    FlightReport report;
    recorder.fill(report);
    EXPECT_EQ(report.failsafes, (std::vector<std::string>{"imu_lost", "sonar_timeout"}));
    ASSERT_EQ(report.failsafe_episodes.size(), 2u);
    EXPECT_DOUBLE_EQ(report.failsafe_episodes[0].start_s, 10.0);  // since the first frame
    EXPECT_DOUBLE_EQ(report.failsafe_episodes[0].duration(), 3.0);
    EXPECT_TRUE(report.failsafe_episodes[1].one_shot);
    const auto j = parsed(report);
    EXPECT_EQ(j.at("failsafe_events").size(), 2u);
    EXPECT_EQ(j.at("failsafe_events").at(0).at("t_s"), 10.0);
    EXPECT_EQ(j.at("failsafe_events").at(0).at("duration_s"), 3.0);
    EXPECT_NE(report.tableText().find("failsafes: imu_lost at 10.0 s for 3.0 s, sonar_timeout at "
                                      "12.0 s"),
              std::string::npos)
        << report.tableText();
}

TEST(FlightReport, NeverAirborneGivesNullTargetFigures) {
    FlightRecorder recorder;
    recorder.sample(0, false, true, {0, 0, 0}, {0, 0, 1}, 0.1);  // not armed: not a sample
    FlightReport report;
    recorder.fill(report);
    const auto j = parsed(report);
    EXPECT_EQ(j.at("flight_time_s").get<double>(), 0.0);  // measured: no time in the air
    EXPECT_TRUE(j.at("rmse_target_m").is_null()) << report.toJson();
    EXPECT_TRUE(j.at("max_drift_m").is_null()) << report.toJson();
    EXPECT_TRUE(j.at("realtime_factor").is_null()) << report.toJson();  // no wall time
    EXPECT_TRUE(j.at("battery_end_percent").is_null()) << report.toJson();
}

TEST(FlightReport, NonFiniteFiguresStillParseAsNull) {
    FlightReport report;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    report.scenario = "arena \"quoted\"\n";          // escaped, not raw
    report.failure = std::string("bad \xff utf-8");  // replaced, not thrown
    report.rmse_target_m = nan;
    report.max_drift_m = inf;
    report.slam_update_ms_p99 = -inf;
    report.min_clearance_m = 0.4;
    report.min_clearance_at = {nan, 1, 2};
    report.failsafes = {"link lost", "battery low"};
    const std::string text = report.toJson();
    EXPECT_EQ(text.find("nan"), std::string::npos) << text;
    EXPECT_EQ(text.find("inf"), std::string::npos) << text;
    const auto j = nlohmann::ordered_json::parse(text);
    EXPECT_EQ(j.at("scenario"), "arena \"quoted\"\n");
    EXPECT_TRUE(j.at("rmse_target_m").is_null());
    EXPECT_TRUE(j.at("max_drift_m").is_null());
    EXPECT_TRUE(j.at("slam_update_ms_p99").is_null());
    EXPECT_TRUE(j.at("min_clearance_at").at(0).is_null());
    EXPECT_EQ(j.at("failsafes"), nlohmann::ordered_json::array({"link lost", "battery low"}));
}

TEST(FlightReport, KeysAreTheDocumentedOnesInTheirOrder) {
    const std::string expected =
        "scenario mission seed controller slam_mode sensors completed failure flight_time_s "
        "sim_time_s "
        "wall_time_s realtime_factor rmse_target_m max_drift_m rmse_calculated_m "
        "max_drift_calculated_m slam_ate_rmse_m slam_heading_error_deg slam_update_ms_median "
        "slam_update_ms_p99 slam_scans slam_degenerate map_points collisions min_clearance_m "
        "min_clearance_at battery_end_percent failsafes failsafe_events";
    const auto j = parsed(FlightReport{});  // named: items() refers to it
    std::string keys;
    for (const auto& [key, value] : j.items())
        keys += (keys.empty() ? "" : " ") + key;
    EXPECT_EQ(keys, expected);
}

}  // namespace
}  // namespace kestrel::daemon
