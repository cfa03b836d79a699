// BatteryMonitor: the stack's view of the battery from the frames' samples — fresh readings pass,
// implausible ones are ignored and said, a silent monitor goes stale (no voltage, no charge, a
// Warning), comes back with an Info, and a vehicle without one has nothing to check.
#include <gtest/gtest.h>

#include <cmath>

#include "kestrel/safety/battery_monitor.h"

namespace kestrel::safety {
namespace {

sensors::BatterySample sample(double t, double v, double a, double pct) {
    return sensors::BatterySample{t, v, a, pct};
}

TEST(BatteryMonitor, NoMonitorNothingToCheck) {
    BatteryMonitor m;
    for (int i = 0; i < 100; ++i)
        m.update(0.1 * i, std::nullopt);
    EXPECT_FALSE(m.present());
    EXPECT_FALSE(m.problem(10.0));
    EXPECT_FALSE(m.percent());
    EXPECT_TRUE(m.takeEvents().empty());
    EXPECT_STREQ(m.state(), "none");
}

TEST(BatteryMonitor, FreshReadingsThenStaleThenBack) {
    BatteryMonitor m;
    m.update(0.1, sample(0.1, 16.5, 1.2, 97.0));
    ASSERT_TRUE(m.percent());
    EXPECT_DOUBLE_EQ(*m.percent(), 97.0);
    EXPECT_DOUBLE_EQ(*m.voltage(), 16.5);
    EXPECT_FALSE(m.problem(0.1));
    m.update(2.0, std::nullopt);
    EXPECT_TRUE(m.fresh()) << "2 s is the limit, not past it";
    m.update(2.2, std::nullopt);
    EXPECT_FALSE(m.fresh());
    EXPECT_FALSE(m.percent()) << "the low-battery failsafe never acts on an old number";
    EXPECT_FALSE(m.voltage());
    ASSERT_TRUE(m.problem(2.2));
    EXPECT_EQ(*m.problem(2.2), "no reading for 2.1 s");
    auto events = m.takeEvents();
    ASSERT_EQ(events.size(), 1u);
    EXPECT_EQ(events[0].level, control::EventLevel::Warning);
    EXPECT_NE(events[0].text.find("battery monitor silent for 2.1 s"), std::string::npos);
    m.update(3.0, sample(3.0, 16.4, 1.2, 96.9));
    EXPECT_TRUE(m.fresh());
    events = m.takeEvents();
    ASSERT_EQ(events.size(), 1u);
    EXPECT_EQ(events[0].text, "battery monitor back");
}

TEST(BatteryMonitor, ImplausibleSamplesAreIgnoredAndSaidOncePerInterval) {
    BatteryMonitor m;
    m.update(0.1, sample(0.1, 16.5, 1.0, 90.0));
    m.update(0.2, sample(0.2, std::nan(""), 1.0, 90.0));
    m.update(0.3, sample(0.3, 16.5, 1e9, 90.0));
    m.update(0.4, sample(0.4, 16.5, 1.0, 250.0));
    m.update(0.5, sample(0.5, -3.0, 1.0, 50.0));
    EXPECT_EQ(m.rejected(), 4u);
    EXPECT_DOUBLE_EQ(*m.percent(), 90.0) << "the last plausible reading stands";
    const auto events = m.takeEvents();
    ASSERT_EQ(events.size(), 1u) << "one notice per 5 s, not one per sample";
    EXPECT_NE(events[0].text.find("implausible sample ignored"), std::string::npos);
    m.update(6.0, sample(6.0, 16.0, 1.0, 300.0));
    EXPECT_EQ(m.takeEvents().size(), 2u) << "a new notice after the interval, and stale";
}

TEST(BatteryMonitor, AnUnknownChargeIsAProblemForTheChecklist) {
    BatteryMonitor m;
    m.update(0.1, sample(0.1, 16.5, 1.0, std::nan("")));
    EXPECT_TRUE(m.fresh());
    EXPECT_TRUE(m.voltage());
    EXPECT_FALSE(m.percent());
    ASSERT_TRUE(m.problem(0.1));
    EXPECT_EQ(*m.problem(0.1), "state of charge unknown");
    EXPECT_STREQ(m.state(), "unknown");
    m.update(2.5, std::nullopt);
    EXPECT_STREQ(m.state(), "stale");
}

}  // namespace
}  // namespace kestrel::safety
