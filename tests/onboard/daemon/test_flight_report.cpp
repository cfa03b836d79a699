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
    recorder.clearance(0.8);
    recorder.clearance(0.31);
    recorder.clearance(0.5);
    EXPECT_DOUBLE_EQ(recorder.minClearance(), 0.31);
    FlightReport report;
    recorder.fill(report);
    EXPECT_DOUBLE_EQ(report.min_clearance_m, 0.31);
    EXPECT_NE(report.toJson().find("\"min_clearance_m\": 0.310,"), std::string::npos)
        << report.toJson();
    EXPECT_NE(report.tableText().find("min clearance: 0.31 m"), std::string::npos);
}

TEST(FlightReport, MinClearanceNeverMeasuredIsNull) {
    FlightRecorder recorder;
    FlightReport report;
    recorder.fill(report);
    EXPECT_TRUE(std::isnan(report.min_clearance_m));
    EXPECT_NE(report.toJson().find("\"min_clearance_m\": null,"), std::string::npos)
        << report.toJson();
    EXPECT_NE(report.tableText().find("min clearance: not measured"), std::string::npos);
}

}  // namespace
}  // namespace kestrel::daemon
