// FlightRecorder / FlightReport: the minimum true clearance — the smallest measurement kept, and
// said as null (JSON) and "not measured" (table) when there was none.
#include <gtest/gtest.h>

#include <cmath>

#include "flight_report.h"

namespace kestrel::daemon {
namespace {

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
    EXPECT_NE(report.toJson().find("\"min_clearance_m\": 0.310,"), std::string::npos)
        << report.toJson();
    EXPECT_NE(report.toJson().find("\"min_clearance_at\": [2.50, -1.25, 1.00],"), std::string::npos)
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
    EXPECT_NE(report.toJson().find("\"min_clearance_m\": null,"), std::string::npos)
        << report.toJson();
    EXPECT_NE(report.toJson().find("\"min_clearance_at\": null,"), std::string::npos);
    EXPECT_NE(report.tableText().find("min clearance: not measured"), std::string::npos);
}

}  // namespace
}  // namespace kestrel::daemon
