// The recorder: everything recorded reaches the log with flight times, one log per flight named by
// its start time, the full-queue drop policy, and stop().
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

#include "blackbox_test_support.h"
#include "kestrel/blackbox/recorder.h"
#include "kestrel/protocol/blackbox/log_reader.h"

namespace bb = kestrel::protocol::blackbox;
using kestrel::blackbox::Recorder;
using kestrel::blackbox::RecorderConfig;
using kestrel::protocol::blackbox::test::TempDir;

namespace {

struct Errors {
    std::vector<std::string> messages;
    Recorder::ErrorCallback callback() {
        return [this](const std::string& m) { messages.push_back(m); };
    }
};

}  // namespace

TEST(BlackboxRecorder, RecordsEveryKindWithFlightTimesAndEndsCleanly) {
    TempDir dir;
    kestrel::onboard::SimClock clock(100.0);  // the flight starts 100 s after the daemon
    Errors errors;
    RecorderConfig config;
    config.directory = dir.file("logs");
    Recorder rec(config, {"", 0, "kestrel-onboard test", "arena", 7, "a = 1\n", 0}, clock,
                 errors.callback());
    ASSERT_TRUE(rec.recording());
    EXPECT_TRUE(std::regex_match(std::filesystem::path(rec.path()).filename().string(),
                                 std::regex(R"(kestrel-\d{8}-\d{6}\.kbb)")))
        << rec.path();
    for (int k = 0; k < 50; ++k) {
        clock.set(100.0 + 0.01 * k);
        kestrel::sensors::SensorFrame f;
        f.t = clock.now();
        f.imu = kestrel::sensors::ImuSample{f.t, 0.1, 0.2, 0.3, 0, 0, 9.81, 0, 0, 0};
        if (k % 4 == 0)
            f.lidar = kestrel::sensors::LidarScan{f.t, -1.0, 0.01, std::vector<float>(1080, 3.0f)};
        f.sonar = kestrel::sensors::SonarSample{f.t, 1.25};
        f.baro = kestrel::sensors::BaroSample{f.t, 1.3};
        f.dose = kestrel::sensors::DoseSample{f.t, 0.2};
        rec.record(f);
        rec.record(kestrel::sensors::VehicleCommand{f.t, 0.01, 0.02, 0.03, 0.5, true});
        rec.record(bb::ControlRecord{0.01 * k, "height", 0.1, 0.01, 0.001, 0.111});
    }
    rec.rllc(3, false, "GOTO 1 2 1.5");
    rec.rllc(3, true, "OK GOTO");
    rec.message(kestrel::rllc::Level::Warning, "Safety", "battery low, 20 %");
    rec.event("state", "flight_state", "HOVER -> LANDING");
    rec.record(bb::TruthRecord{0.5, 1, 2, 3, 0, 0, 0, 0, 0, 0, 80, 11.8, false});
    rec.stop();
    rec.stop();  // idempotent
    EXPECT_FALSE(rec.recording());
    rec.record(kestrel::sensors::BaroSample{101, 1});  // after stop: ignored, no crash
    EXPECT_TRUE(errors.messages.empty());
    const auto st = rec.stats();
    EXPECT_EQ(st.written, st.recorded);
    EXPECT_EQ(st.ignored, 1u);
    EXPECT_EQ(st.dropped_sensor + st.dropped_other, 0u);

    std::string error;
    auto r = bb::LogReader::open(rec.path(), &error);
    ASSERT_TRUE(r) << error;
    EXPECT_TRUE(r->endedCleanly()) << r->damageReport();
    EXPECT_EQ(r->header().scenario, "arena");
    EXPECT_EQ(r->header().seed, 7);
    EXPECT_FALSE(r->header().start_wall_time.empty());
    EXPECT_GT(r->header().start_unix, 1.7e9);
    EXPECT_EQ(r->summary(bb::Stream::Imu).count, 50u);
    EXPECT_EQ(r->summary(bb::Stream::Lidar).count, 13u);
    EXPECT_EQ(r->summary(bb::Stream::Command).count, 50u);
    const auto imu = r->read<bb::ImuRecord>();
    ASSERT_EQ(imu.size(), 50u);
    EXPECT_NEAR(imu.front().t, 0.0, 1e-9);
    EXPECT_NEAR(imu.back().t, 0.49, 1e-9);
    const auto rllc = r->read<bb::RllcRecord>();
    ASSERT_EQ(rllc.size(), 2u);
    EXPECT_EQ(rllc[0].direction, "in");
    EXPECT_EQ(rllc[1].direction, "out");
    EXPECT_EQ(rllc[1].session, 3);
    EXPECT_NEAR(rllc[1].t, 0.49, 1e-9);
    const auto msg = r->read<bb::MessageRecord>();
    ASSERT_EQ(msg.size(), 1u);
    EXPECT_EQ(msg[0].level, "warning");
    EXPECT_EQ(msg[0].text, "battery low, 20 %");
    EXPECT_EQ(r->read<bb::LidarRecord>()[3].ranges.size(), 1080u);
    EXPECT_EQ(r->summary(bb::Stream::Truth).count, 1u);
}

TEST(BlackboxRecorder, OneLogPerFlightWithDistinctNames) {
    TempDir dir;
    kestrel::onboard::SimClock clock;
    RecorderConfig config;
    config.directory = dir.path();
    const bb::FlightHeader h{"", 1797267912.0, "v", "", 0, "", 0, ""};
    Recorder a(config, h, clock, nullptr);
    Recorder b(config, h, clock, nullptr);
    a.stop();
    b.stop();
    EXPECT_EQ(std::filesystem::path(a.path()).filename(), "kestrel-20261214-170512.kbb");
    EXPECT_EQ(std::filesystem::path(b.path()).filename(), "kestrel-20261214-170512-2.kbb");
}

TEST(BlackboxRecorder, FullQueueDropsOldestSensorRecordsFirstAndNotesIt) {
    TempDir dir;
    kestrel::onboard::SimClock clock;
    RecorderConfig config;
    config.directory = dir.path();
    config.queue_bytes = 64 * 1024;  // ≈ 14 scans
    Recorder rec(config, {}, clock, nullptr);
    // A burst far faster than one commit period: 400 scans (≈ 1.7 MB) and 400 messages.
    for (int k = 0; k < 400; ++k) {
        rec.record(bb::LidarRecord{0.001 * k, 0, 0.01, std::vector<float>(1080, 1.0f)});
        rec.record(bb::MessageRecord{0.001 * k, "info", "test", "m" + std::to_string(k)});
    }
    rec.stop();
    const auto st = rec.stats();
    EXPECT_GT(st.dropped_sensor, 0u);
    EXPECT_EQ(st.dropped_other, 0u);
    std::string error;
    auto r = bb::LogReader::open(rec.path(), &error);
    ASSERT_TRUE(r) << error;
    EXPECT_EQ(r->summary(bb::Stream::Message).count, 400u);  // every message kept
    EXPECT_EQ(r->summary(bb::Stream::Lidar).count + st.dropped_sensor, 400u);
    // The newest scans survive: dropping starts with the oldest.
    EXPECT_NEAR(r->read<bb::LidarRecord>().back().t, 0.399, 1e-9);
    const auto events = r->read<bb::EventRecord>();
    ASSERT_FALSE(events.empty());
    EXPECT_EQ(events[0].kind, "blackbox");
    EXPECT_NE(events[0].detail.find("dropped"), std::string::npos);
}

TEST(BlackboxRecorder, NonSensorRecordsAreDroppedOnlyWhenNoSensorRecordIsLeft) {
    TempDir dir;
    kestrel::onboard::SimClock clock;
    RecorderConfig config;
    config.directory = dir.path();
    config.queue_bytes = 4 * 1024;
    Recorder rec(config, {}, clock, nullptr);
    for (int k = 0; k < 2000; ++k)
        rec.record(bb::RllcRecord{0.001 * k, 1, "in", std::string(200, 'x')});
    rec.stop();
    const auto st = rec.stats();
    EXPECT_EQ(st.dropped_sensor, 0u);
    std::string error;
    auto r = bb::LogReader::open(rec.path(), &error);
    ASSERT_TRUE(r) << error;
    EXPECT_EQ(r->summary(bb::Stream::Rllc).count + st.dropped_other, 2000u);
}

TEST(BlackboxRecorder, EmptyFolderMeansTheDefaultUnderHome) {
    TempDir dir;
    const char* old = std::getenv("HOME");
    const std::string saved = old ? old : "";
    ::setenv("HOME", dir.path().c_str(), 1);
    kestrel::onboard::SimClock clock;
    Recorder rec(RecorderConfig{}, {}, clock, nullptr);
    rec.stop();
    if (old)
        ::setenv("HOME", saved.c_str(), 1);
    else
        ::unsetenv("HOME");
    EXPECT_EQ(std::filesystem::path(rec.path()).parent_path().string(),
              dir.path() + "/.local/share/kestrel/blackbox");
}
