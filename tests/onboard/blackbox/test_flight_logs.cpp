// One log per flight: FlightSegmenter's rule (take-off, landing + tail, touch-and-go, ground
// limit) and the Recorder cutting between logs on its writer thread — two flights give two logs,
// each with its own header, t from 0, end marker and flight events, no record lost or put in the
// wrong log (RLLC lines from another thread during the cut included); an idle vehicle keeps only
// the newest ground log.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <thread>

#include "blackbox_test_support.h"
#include "kestrel/blackbox/flight_segmenter.h"
#include "kestrel/blackbox/recorder.h"
#include "kestrel/protocol/blackbox/log_format.h"
#include "kestrel/protocol/blackbox/log_reader.h"

namespace bb = kestrel::protocol::blackbox;
namespace fs = std::filesystem;
using kestrel::blackbox::FlightSegmenter;
using kestrel::blackbox::Recorder;
using kestrel::blackbox::RecorderConfig;
using kestrel::protocol::blackbox::test::TempDir;
using Cut = FlightSegmenter::Cut;
using Phase = FlightSegmenter::Phase;

namespace {

std::unique_ptr<bb::LogReader> openLog(const std::string& path) {
    std::string error;
    auto r = bb::LogReader::open(path, &error);
    EXPECT_TRUE(r) << error;
    return r;
}

// Every log in `dir`, opened, in log_index order (names made in the same second differ by a
// "-N" suffix, which does not sort by time).
std::vector<std::unique_ptr<bb::LogReader>> logsIn(const std::string& dir) {
    std::vector<std::unique_ptr<bb::LogReader>> out;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec))
        if (e.path().extension() == ".kbb")
            if (auto r = openLog(e.path().string())) out.push_back(std::move(r));
    std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) {
        return a->header().log_index < b->header().log_index;
    });
    return out;
}

// The `flight` events of a log, "name@t" joined.
std::vector<bb::EventRecord> flightEvents(bb::LogReader& r) {
    std::vector<bb::EventRecord> out;
    for (const auto& e : r.read<bb::EventRecord>())
        if (e.kind == "flight") out.push_back(e);
    return out;
}

bool waitFor(const std::function<bool()>& done, double timeout_s) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (std::chrono::steady_clock::now() < end) {
        if (done()) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return done();
}

}  // namespace

TEST(BlackboxFlightSegmenter, ALandingClosesTheLogAfterItsTailAndTouchAndGoStaysOneFlight) {
    FlightSegmenter s({/*post_landing_s=*/10, /*max_ground_s=*/600}, 0);
    EXPECT_EQ(s.observe(0, false), Cut::None);
    EXPECT_EQ(s.observe(120, false), Cut::None);  // pre-flight: the same log
    EXPECT_EQ(s.observe(121, true), Cut::None);   // take-off never opens a log
    EXPECT_EQ(s.phase(), Phase::InFlight);
    EXPECT_DOUBLE_EQ(s.tookOff(), 121);
    EXPECT_EQ(s.observe(300, true), Cut::None);
    EXPECT_EQ(s.observe(301, false), Cut::None);  // landed: the tail begins
    EXPECT_EQ(s.phase(), Phase::Landed);
    EXPECT_EQ(s.observe(305, false), Cut::None);
    EXPECT_EQ(s.observe(306, true), Cut::None);  // touch-and-go: the same flight
    EXPECT_EQ(s.phase(), Phase::InFlight);
    EXPECT_EQ(s.observe(400, false), Cut::None);
    EXPECT_EQ(s.observe(409.9, false), Cut::None);
    EXPECT_EQ(s.observe(410, false), Cut::AfterFlight);  // 10 s after the last landing
    EXPECT_EQ(s.phase(), Phase::Ground);
    EXPECT_DOUBLE_EQ(s.opened(), 410);
    EXPECT_FALSE(s.flown());
}

TEST(BlackboxFlightSegmenter, AnIdleVehicleCutsGroundLogsAtTheLimit) {
    FlightSegmenter s({10, 60}, 5);
    EXPECT_EQ(s.observe(64.9, false), Cut::None);
    EXPECT_EQ(s.observe(65, false), Cut::GroundLimit);
    EXPECT_EQ(s.observe(124.9, false), Cut::None);
    EXPECT_EQ(s.observe(125, false), Cut::GroundLimit);
    EXPECT_EQ(s.observe(126, true), Cut::None);
    EXPECT_EQ(s.observe(1000, true), Cut::None);  // no limit in flight
    EXPECT_TRUE(s.flown());
}

TEST(BlackboxFlightLogs, TwoFlightsGiveTwoLogsEachFromTZeroWithNothingLost) {
    TempDir dir;
    kestrel::onboard::SimClock clock(50.0);  // the daemon has run 50 s
    std::vector<std::string> errors;
    RecorderConfig config;
    config.directory = dir.file("logs");
    config.segmenter.post_landing_s = 1.995;  // (clear of the 0.01 s steps' rounding)
    Recorder rec(config, {"", 0, "test", "arena", 1, "", 0}, clock,
                 [&](const std::string& e) { errors.push_back(e); });
    ASSERT_TRUE(rec.recording());
    const std::string first = rec.path();
    ASSERT_FALSE(first.empty());

    // RLLC lines from another thread all along, numbered.
    std::atomic<bool> stop{false};
    std::atomic<int> lines{0};
    std::thread io([&] {
        while (!stop) {
            rec.rllc(1, true, "TEL " + std::to_string(lines++));
            std::this_thread::sleep_for(std::chrono::microseconds(200));
        }
    });
    // 100 Hz: 3 s on the ground, flight 1 for 5 s, 3.5 s on the ground (the 2 s tail, then the
    // second log's pre-flight), flight 2 for 4 s, landed 1 s, stop.
    auto airborne = [](int k) { return (k >= 300 && k < 800) || (k >= 1150 && k < 1550); };
    int cuts = 0, imu_sent = 0;
    const int steps = 1650;
    for (int k = 0; k < steps; ++k) {
        const double t = 50.0 + 0.01 * k;
        clock.set(t);
        if (rec.observe(t, airborne(k))) ++cuts;
        rec.record(kestrel::sensors::ImuSample{t, 0, 0, 0, 0, 0, 9.81, 0, 0, 0});
        rec.record(bb::ControlRecord{rec.flightTime(t), "height", 0, 0, 0, 0});
        ++imu_sent;
        if (k % 50 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    stop = true;
    io.join();
    EXPECT_EQ(cuts, 1);
    EXPECT_EQ(rec.stats().logs, 2);
    ASSERT_TRUE(waitFor([&] { return rec.path() != first; }, 2.0));
    rec.stop();
    EXPECT_TRUE(errors.empty()) << errors.front();

    const auto logs = logsIn(config.directory);
    ASSERT_EQ(logs.size(), 2u);
    bb::LogReader* a = logs[0].get();
    bb::LogReader* b = logs[1].get();
    EXPECT_EQ(a->header().log_index, 1);
    EXPECT_EQ(b->header().log_index, 2);
    EXPECT_GE(b->header().start_unix, a->header().start_unix);
    for (auto* r : {a, b}) {
        EXPECT_TRUE(r->endedCleanly()) << r->damageReport();
        EXPECT_EQ(r->header().scenario, "arena");
        // Each log starts at its own t = 0 and ends at its end marker.
        EXPECT_NEAR(r->summary(bb::Stream::Imu).t_first, 0.0, 1e-9);
        EXPECT_LE(r->lastTime(), *r->endTime() + 1e-9);
        for (const auto& l : r->read<bb::RllcRecord>()) {
            EXPECT_GE(l.t, 0.0);
            EXPECT_LE(l.t, *r->endTime() + 1e-9);
        }
    }
    // Log 1: 3 s pre-flight, flight 1, the 2 s tail = k in [0, 1000). Log 2: k in [1000, 1650).
    EXPECT_EQ(a->summary(bb::Stream::Imu).count, 1000u);
    EXPECT_EQ(b->summary(bb::Stream::Imu).count, 650u);
    EXPECT_NEAR(*a->endTime(), 10.0, 1e-6);
    EXPECT_NEAR(b->summary(bb::Stream::Imu).t_last, 6.49, 1e-6);
    EXPECT_EQ(a->summary(bb::Stream::Control).count + b->summary(bb::Stream::Control).count,
              static_cast<std::uint64_t>(imu_sent));
    // Every RLLC line is in exactly one log, in order.
    std::vector<int> seen;
    for (auto* r : {a, b})
        for (const auto& l : r->read<bb::RllcRecord>())
            seen.push_back(std::stoi(l.line.substr(4)));
    ASSERT_EQ(seen.size(), static_cast<std::size_t>(lines.load()));
    for (std::size_t i = 0; i < seen.size(); ++i)
        ASSERT_EQ(seen[i], static_cast<int>(i));

    // The flight events: take-off after the pre-flight, landing, the log's end.
    const auto ea = flightEvents(*a), eb = flightEvents(*b);
    ASSERT_EQ(ea.size(), 3u);
    EXPECT_EQ(ea[0].name, "takeoff");
    EXPECT_NEAR(ea[0].t, 3.0, 1e-6);
    EXPECT_EQ(ea[0].detail, "after 3.0 s on the ground");
    EXPECT_EQ(ea[1].name, "landing");
    EXPECT_NEAR(ea[1].t, 8.0, 1e-6);
    EXPECT_EQ(ea[2].name, "log_end");
    EXPECT_NEAR(ea[2].t, 10.0, 1e-6);
    // The recorder's note at the start of the second log: the cut's cost.
    bool noted = false;
    for (const auto& e : b->read<bb::EventRecord>())
        if (e.kind == "blackbox" && e.name == "log_start") {
            noted = true;
            EXPECT_EQ(e.t, 0.0);
            EXPECT_EQ(e.detail.rfind("log 2 of this run; closing the previous log and creating "
                                     "this one took ",
                                     0),
                      0u)
                << e.detail;
            std::printf("cut: %s\n", e.detail.c_str());
        }
    EXPECT_TRUE(noted);
    ASSERT_EQ(eb.size(), 2u);  // the second flight's log ended with the recorder
    EXPECT_EQ(eb[0].name, "takeoff");
    EXPECT_NEAR(eb[0].t, 1.5, 1e-6);  // 1.5 s of pre-flight after the first log closed
    EXPECT_EQ(eb[1].name, "landing");
}

TEST(BlackboxFlightLogs, TheClosedLogIsDoneAndTheNewOneIsTheActiveDownload) {
    TempDir dir;
    kestrel::onboard::SimClock clock(0.0);
    RecorderConfig config;
    config.directory = dir.file("logs");
    config.segmenter.post_landing_s = 0.495;
    Recorder rec(config, {}, clock, nullptr);
    const auto before = rec.active();
    ASSERT_TRUE(before);
    for (int k = 0; k < 200; ++k) {
        const double t = 0.01 * k;
        clock.set(t);
        rec.observe(t, k >= 20 && k < 100);
        rec.record(kestrel::sensors::ImuSample{t, 0, 0, 0, 0, 0, 9.81, 0, 0, 0});
    }
    ASSERT_TRUE(waitFor([&] { return rec.path() != before->path; }, 2.0));
    const auto now = rec.active();
    ASSERT_TRUE(now);
    EXPECT_NE(now->path, before->path);
    // The new log's committed prefix is its own (its header at least, never the old log's).
    EXPECT_GT(now->committed_wal_bytes, 0u);
    EXPECT_LE(now->committed_wal_bytes, fs::file_size(bb::walPath(now->path)));
    // The old one is closed: it opens complete while the recorder goes on.
    auto old = openLog(before->path);
    ASSERT_TRUE(old);
    EXPECT_TRUE(old->endedCleanly()) << old->damageReport();
    EXPECT_EQ(old->summary(bb::Stream::Imu).count, 150u);  // k < 100 + 0.5 s of tail
}

TEST(BlackboxFlightLogs, AnIdleVehicleKeepsOnlyTheNewestGroundLog) {
    TempDir dir;
    kestrel::onboard::SimClock clock(0.0);
    std::vector<std::string> errors;
    RecorderConfig config;
    config.directory = dir.file("logs");
    config.segmenter.max_ground_s = 0.995;
    config.keep_ground_logs = 1;
    Recorder rec(config, {}, clock, [&](const std::string& e) { errors.push_back(e); });
    // 3.5 s idle: ground logs cut at 1, 2 and 3 s; then a take-off in log 4 and a landing.
    for (int k = 0; k <= 450; ++k) {
        const double t = 0.01 * k;
        clock.set(t);
        rec.observe(t, k >= 350 && k < 420);
        rec.record(kestrel::sensors::ImuSample{t, 0, 0, 0, 0, 0, 9.81, 0, 0, 0});
        if (k % 20 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(3));
    }
    rec.stop();
    EXPECT_TRUE(errors.empty());
    EXPECT_EQ(rec.stats().logs, 4);
    const auto logs = logsIn(config.directory);
    ASSERT_EQ(logs.size(), 2u);  // logs 1 and 2 deleted; log 3 (ground) and 4 (the flight) kept
    bb::LogReader* ground = logs[0].get();
    bb::LogReader* flight = logs[1].get();
    EXPECT_EQ(ground->header().log_index, 3);
    EXPECT_EQ(flight->header().log_index, 4);
    EXPECT_EQ(ground->summary(bb::Stream::Imu).count, 100u);
    const auto eg = flightEvents(*ground);
    ASSERT_EQ(eg.size(), 1u);
    EXPECT_EQ(eg[0].name, "log_end");
    EXPECT_NE(eg[0].detail.find("a ground log"), std::string::npos) << eg[0].detail;
    const auto ef = flightEvents(*flight);
    ASSERT_GE(ef.size(), 1u);
    EXPECT_EQ(ef[0].name, "takeoff");
    EXPECT_NEAR(ef[0].t, 0.5, 1e-6);
}
