// SafetyMonitor: Table 5.2 watchdog responses, localisation → new map, link loss, low battery —
// driven with hand-made frames at the sensors' rates (IMU 100 Hz, LiDAR 40 Hz, sonar 10 Hz, baro
// 25 Hz on a 400 Hz frame clock), so each response is checked against its timeout.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "kestrel/safety/safety_monitor.h"

namespace kestrel::safety {
namespace {

using control::EventLevel;
using control::FlightState;

struct Silence {
    bool imu = false, lidar = false, sonar = false, baro = false;
};

sensors::SensorFrame frameAt(int k, const Silence& s = {}) {
    sensors::SensorFrame f;
    f.t = k * 0.0025;
    // A real sensor's noise: bit-identical samples in a row are a frozen sensor (ImuValidator).
    if (!s.imu && k % 4 == 0)
        f.imu = sensors::ImuSample{f.t, 0, 0, 0, 0, 0, 9.81 + 0.01 * std::sin(0.37 * k)};
    if (!s.lidar && k % 10 == 0) {
        f.lidar = sensors::LidarScan{};
        f.lidar->t = f.t;
        f.lidar->range.assign(10, 3.0f);
    }
    if (!s.sonar && k % 40 == 0) f.sonar = sensors::SonarSample{f.t, 1.0};
    if (!s.baro && k % 16 == 0) f.baro = sensors::BaroSample{f.t, 1.0};
    return f;
}

struct MonitorRun {
    SafetyMonitor monitor;
    SafetyInput in;
    int k = 0;
    std::vector<SafetyCommand> commands;
    std::vector<control::FlightEvent> events;
    std::vector<std::string> failsafes;

    explicit MonitorRun(SafetyConfig c = {}) : monitor(c) { in.state = FlightState::Hold; }
    // Steps frames for `seconds`; `fix` decides the fix of LiDAR frames (arrived, good).
    void step(double seconds, const Silence& s = {}, bool fix_good = true) {
        const int n = static_cast<int>(std::lround(seconds / 0.0025));
        for (int i = 0; i < n; ++i, ++k) {
            const auto f = frameAt(k, s);
            in.fix_arrived = f.lidar.has_value();
            in.fix_good = in.fix_arrived && fix_good;
            const SafetyOutput out = monitor.update(f, in);
            commands.insert(commands.end(), out.commands.begin(), out.commands.end());
            events.insert(events.end(), out.events.begin(), out.events.end());
            failsafes.insert(failsafes.end(), out.failsafes.begin(), out.failsafes.end());
        }
    }
    int count(SafetyAction a) const {
        return static_cast<int>(
            std::count_if(commands.begin(), commands.end(),
                          [a](const SafetyCommand& c) { return c.action == a; }));
    }
    const control::FlightEvent* find(const std::string& text) const {
        for (const auto& e : events)
            if (e.text.find(text) != std::string::npos) return &e;
        return nullptr;
    }
    void clear() {
        commands.clear();
        events.clear();
        failsafes.clear();
    }
};

TEST(SafetyMonitor, HealthySensorsGiveNoActions) {
    MonitorRun r;
    r.step(5.0);
    EXPECT_TRUE(r.commands.empty());
    EXPECT_TRUE(r.events.empty());
}

TEST(SafetyMonitor, SonarTimeoutLandsReinitialisesAndNotifies) {
    MonitorRun r;
    r.step(1.0025);  // the last frame (t = 1.0 s) carries a sonar sample
    Silence quiet;
    quiet.sonar = true;
    r.step(0.45, quiet);  // 0.45 s of silence is within the 0.5 s timeout
    EXPECT_EQ(r.count(SafetyAction::Land), 0);
    r.step(0.2, quiet);
    EXPECT_EQ(r.count(SafetyAction::Land), 1);
    ASSERT_EQ(r.failsafes, std::vector<std::string>{"sonar_timeout"});
    const auto* e = r.find("sonar timeout");
    ASSERT_TRUE(e);
    EXPECT_EQ(e->level, EventLevel::Error);
    EXPECT_NE(e->text.find("controlled descent"), std::string::npos) << e->text;
    r.in.state = FlightState::Land;  // the stack obeyed
    r.step(2.5, quiet);
    // Re-initialised once a second while it stays silent, each attempt notified.
    int reinit = 0;
    for (const auto& c : r.commands)
        if (c.action == SafetyAction::ReinitSensor && c.sensor == Sensor::Sonar) ++reinit;
    EXPECT_EQ(reinit, 3);
    EXPECT_TRUE(r.find("re-initialising the sonar (attempt 3)"));
    EXPECT_EQ(r.count(SafetyAction::Land), 1);  // not repeated
    r.step(0.5);
    EXPECT_TRUE(r.find("sonar re-initialised: data again after"));
}

TEST(SafetyMonitor, LidarTimeoutHoldsAMoveAndReinitialises) {
    MonitorRun r;
    r.in.state = FlightState::Goto;
    r.step(1.0);
    Silence quiet;
    quiet.lidar = true;
    r.step(0.5, quiet);
    EXPECT_EQ(r.count(SafetyAction::Hold), 1);
    EXPECT_EQ(r.count(SafetyAction::ReinitSensor), 1);
    EXPECT_EQ(r.count(SafetyAction::ResetSlam), 0);  // no scans is not a map problem
    const auto* e = r.find("LiDAR timeout");
    ASSERT_TRUE(e);
    EXPECT_EQ(e->level, EventLevel::Error);
    EXPECT_EQ(r.failsafes, std::vector<std::string>{"lidar_timeout"});
}

TEST(SafetyMonitor, ImuTimeoutIsNotifiedAndReinitialisedTheStackLevelsItself) {
    MonitorRun r;
    r.step(1.0);
    Silence quiet;
    quiet.imu = true;
    r.step(0.3, quiet);
    EXPECT_EQ(r.count(SafetyAction::Hold) + r.count(SafetyAction::Land), 0);
    EXPECT_EQ(r.count(SafetyAction::ReinitSensor), 1);
    ASSERT_TRUE(r.find("orientation sensor timeout"));
    EXPECT_EQ(r.find("orientation sensor timeout")->level, EventLevel::Error);
}

// Finite but impossible orientation samples (roll 2.5 rad, 15 g) keep arriving: they are no
// data, so the IMU timeout's response follows, with its own notice first.
TEST(SafetyMonitor, FiniteImuGarbageIsATimeoutWithItsOwnNotice) {
    MonitorRun r;
    r.step(1.0);
    for (int i = 0; i < 120; ++i, ++r.k) {
        auto f = frameAt(r.k);
        if (f.imu) {
            f.imu->roll = 2.5;
            f.imu->az = 150;
        }
        r.in.fix_arrived = f.lidar.has_value();
        r.in.fix_good = r.in.fix_arrived;
        const SafetyOutput out = r.monitor.update(f, r.in);
        r.events.insert(r.events.end(), out.events.begin(), out.events.end());
        r.failsafes.insert(r.failsafes.end(), out.failsafes.begin(), out.failsafes.end());
        r.commands.insert(r.commands.end(), out.commands.begin(), out.commands.end());
    }
    ASSERT_TRUE(r.find("orientation sensor implausible"));
    EXPECT_EQ(r.find("orientation sensor implausible")->level, EventLevel::Error);
    ASSERT_TRUE(r.find("orientation sensor timeout"));
    EXPECT_EQ(r.count(SafetyAction::ReinitSensor), 1);
    EXPECT_NE(std::find(r.failsafes.begin(), r.failsafes.end(), "imu_garbage"), r.failsafes.end());
    EXPECT_NE(std::find(r.failsafes.begin(), r.failsafes.end(), "imu_timeout"), r.failsafes.end());
    r.clear();
    r.step(0.2);
    EXPECT_TRUE(r.find("plausible again"));
}

TEST(SafetyMonitor, OnTheGroundATimeoutOnlyWarns) {
    MonitorRun r;
    r.in.state = FlightState::Landed;
    Silence quiet;
    quiet.sonar = true;
    r.step(1.0, quiet);  // silent from the start
    EXPECT_EQ(r.count(SafetyAction::Land), 0);
    ASSERT_TRUE(r.find("sonar timeout"));
    EXPECT_EQ(r.find("sonar timeout")->level, EventLevel::Warning);
}

TEST(SafetyMonitor, LocalisationErrorResetsSlamAfterTheGrace) {
    SafetyConfig c;
    c.relocalise_after_s = 3.0;
    MonitorRun r(c);
    r.step(1.0);
    r.step(2.9, {}, false);
    EXPECT_EQ(r.count(SafetyAction::ResetSlam), 0);
    r.step(0.2, {}, false);
    EXPECT_EQ(r.count(SafetyAction::ResetSlam), 1);
    EXPECT_EQ(r.failsafes, std::vector<std::string>{"slam_reset"});
    ASSERT_TRUE(r.find("new map"));
    // Restored within the next grace: no second reset.
    r.step(2.0, {}, false);
    r.step(5.0, {}, true);
    EXPECT_EQ(r.count(SafetyAction::ResetSlam), 1);
}

TEST(SafetyMonitor, SporadicGoodFixesDoNotEndALocalisationError) {
    MonitorRun r;
    r.step(1.0);
    // Every third scan matches (garbage scans): still an error, so the new map comes.
    for (int i = 0; i < 50; ++i) {  // 3.75 s: one new map after 3 s, not two
        r.step(0.05, {}, false);
        r.step(0.025, {}, true);
    }
    EXPECT_EQ(r.count(SafetyAction::ResetSlam), 1);
}

TEST(SafetyMonitor, LinkLossHoldsThenLandsAfterTheConfiguredTime) {
    SafetyConfig c;
    c.link_loss_land_s = 5.0;
    MonitorRun r(c);
    r.in.state = FlightState::Vel;
    r.in.pilot_present = true;
    r.step(1.0);
    r.in.pilot_present = false;
    r.step(0.01);
    EXPECT_EQ(r.count(SafetyAction::Hold), 1);  // at once: the last VEL is not replayed
    ASSERT_TRUE(r.find("link lost"));
    EXPECT_EQ(r.find("link lost")->level, EventLevel::Warning);
    r.in.state = FlightState::Hold;
    // A pilot reconnecting does not cancel the countdown; only a command does.
    r.step(2.0);
    r.in.pilot_present = true;
    r.step(1.0);
    EXPECT_TRUE(r.find("pilot connected: the link-loss landing goes ahead"));
    EXPECT_EQ(r.count(SafetyAction::Land), 0);
    r.step(2.1);
    EXPECT_EQ(r.count(SafetyAction::Land), 1);
    EXPECT_TRUE(r.find("link lost for 5 s: landing"));
    EXPECT_EQ(r.failsafes, std::vector<std::string>{"link_loss"});
}

TEST(SafetyMonitor, APilotCommandCancelsTheLandingCountdown) {
    SafetyConfig c;
    c.link_loss_land_s = 2.0;
    MonitorRun r(c);
    r.in.pilot_present = false;
    r.step(1.0);
    EXPECT_EQ(r.count(SafetyAction::Hold), 1);
    r.in.pilot_present = true;
    const auto events = r.monitor.onPilotCommand(1.0);
    ASSERT_EQ(events.size(), 1u);
    EXPECT_NE(events[0].text.find("cancelled"), std::string::npos);
    r.step(5.0);
    EXPECT_EQ(r.count(SafetyAction::Land), 0);
    EXPECT_FALSE(r.monitor.linkLost());
}

TEST(SafetyMonitor, UnmonitoredLinkOrLandedVehicleIgnoresThePilotSeat) {
    MonitorRun r;
    r.in.pilot_present = std::nullopt;  // a mission flies
    r.step(2.0);
    r.in.state = FlightState::Landed;
    r.in.pilot_present = false;
    r.step(2.0);
    EXPECT_TRUE(r.commands.empty());
}

TEST(SafetyMonitor, LowBatteryReturnsToTheTakeOffPointThenLands) {
    MonitorRun r;
    r.in.state = FlightState::Landed;
    r.in.position = {1.0, 2.0, 0.3};
    r.step(0.1);
    r.in.state = FlightState::TakeOff;  // the take-off point is where it left the ground
    r.step(0.1);
    r.in.state = FlightState::Goto;
    r.in.position = {5.0, -1.0, 2.5};
    r.in.battery_percent = 35;
    r.step(1.0);
    EXPECT_TRUE(r.commands.empty());
    r.in.battery_percent = 19.5;
    r.step(0.1);
    ASSERT_EQ(r.count(SafetyAction::ReturnHome), 1);
    const SafetyCommand& home = r.commands.back();
    EXPECT_NEAR(home.target.x(), 1.0, 1e-9);
    EXPECT_NEAR(home.target.y(), 2.0, 1e-9);
    EXPECT_NEAR(home.target.z(), 2.5, 1e-9);  // at the current height
    EXPECT_TRUE(r.monitor.returningHome());
    r.in.state = FlightState::Hold;
    r.in.target_reached = true;
    r.step(0.1);
    EXPECT_EQ(r.count(SafetyAction::Land), 1);
    EXPECT_FALSE(r.monitor.returningHome());
    EXPECT_EQ(r.failsafes, std::vector<std::string>{"battery_low"});
}

TEST(SafetyMonitor, LowBatteryReturnStoppedByCollisionAvoidanceLandsWhereItIsAndSaysSo) {
    MonitorRun r;
    r.in.state = FlightState::Landed;
    r.step(0.1);
    r.in.state = FlightState::Goto;
    r.in.position = {5.0, -1.0, 1.5};
    r.in.battery_percent = 19.5;
    r.step(0.1);
    ASSERT_EQ(r.count(SafetyAction::ReturnHome), 1);
    // PieEye stops the return short: the vehicle holds there, which is not the take-off point.
    r.in.state = FlightState::Hold;
    r.in.position = {3.0, -0.5, 1.5};
    r.in.target_reached = false;
    r.in.target_abandoned =
        "collision avoidance stopped the GOTO at (3.00, -0.50, 1.50), 3.04 m short of (0.00, "
        "0.00, 1.50)";
    r.step(0.1);
    EXPECT_EQ(r.count(SafetyAction::Land), 1);
    EXPECT_FALSE(r.monitor.returningHome());
    const auto* e = r.find("the return failed");
    ASSERT_TRUE(e);
    EXPECT_EQ(e->level, EventLevel::Error);
    EXPECT_NE(e->text.find("3.04 m short"), std::string::npos) << e->text;
    EXPECT_NE(e->text.find("landing here"), std::string::npos) << e->text;
    EXPECT_FALSE(r.find("over the take-off point"));
}

TEST(SafetyMonitor, CriticalBatteryLandsAtOnce) {
    MonitorRun r;
    r.in.battery_percent = 7.0;
    r.step(0.1);
    EXPECT_EQ(r.count(SafetyAction::Land), 1);
    EXPECT_EQ(r.count(SafetyAction::ReturnHome), 0);
    ASSERT_TRUE(r.find("battery critical"));
    EXPECT_EQ(r.find("battery critical")->level, EventLevel::Error);
}

TEST(SafetyMonitor, InvalidConfigIsRefused) {
    SafetyConfig c;
    c.low_battery_percent = 5;  // below the critical level
    EXPECT_THROW(SafetyMonitor{c}, std::invalid_argument);
    EXPECT_TRUE(validate(c));
    c = {};
    c.link_loss_land_s = -1;
    EXPECT_TRUE(validate(c));
}

}  // namespace
}  // namespace kestrel::safety
