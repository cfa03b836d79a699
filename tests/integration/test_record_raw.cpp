// `kestrel-onboard --sim arena --through-devices --record-raw`: the simulator behind emulated
// devices, read back through the real drivers, with every chunk the drivers read and wrote in the
// black box's `raw` stream (BLACKBOX.md §4.3). ONE hop flight (≈ 25 s of real time) is flown,
// in one TEST, and checked several ways: the log's
// header and raw stream (every device, both directions, the SCIP handshake from its QT, the data
// rates printed for BLACKBOX.md), the scans and IMU samples decoded again from the raw bytes
// through the drivers' codecs equal the recorded ones (ranges bit for bit, times within 1 µs),
// `kestrel-tool export` writes each device's byte stream and `kestrel-tool decode` reads it (and
// the log itself), and `slam-eval --log` scores the same ATE from the raw bytes as from the
// recorded streams.
#include <sys/wait.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "daemon_process.h"
#include "kestrel/blackbox/raw_replay.h"
#include "kestrel/protocol/blackbox/log_reader.h"
#include "kestrel/protocol/key_file.h"
#include "report_number.h"
#include "temp_dir.h"
#include "test_time_scale.h"

namespace kestrel::testing {
namespace {

namespace bb = protocol::blackbox;

struct Flight {
    int rc = -1;
    std::string stderr_text;
    std::string log;  // the flight's .kbb (the first log of the run)
};

// The one flight of the suite, flown on first use; its folder lives until the process ends.
const Flight& flight() {
    static TempDir* dir = new TempDir("kestrel-record-raw");
    static const Flight f = [] {
        Flight r;
        const auto written = rllc::writeKeyFile(dir->file("rllc.key"), rllc::makeRandomKey());
        EXPECT_TRUE(written.ok) << written.error;
        const std::vector<std::string> args = {"--key-file",
                                               dir->file("rllc.key"),
                                               "--sim",
                                               "arena",
                                               "--seed",
                                               "1",
                                               "--through-devices",
                                               "--headless",
                                               "--mission",
                                               std::string(KESTREL_TEST_MISSION_DIR "/hop.rllc"),
                                               "--record-raw",
                                               "--blackbox",
                                               dir->file("bb")};
        DaemonProcess daemon;
        EXPECT_TRUE(daemon.start(KESTREL_ONBOARD_BINARY, args, dir->file("stderr.txt")));
        const auto rc = daemon.waitForExit(scaledSeconds(90.0));
        r.stderr_text = daemon.stderrText();
        EXPECT_TRUE(rc) << "the mission did not end; stderr: " << r.stderr_text;
        if (rc) r.rc = *rc;
        std::vector<std::string> logs;
        std::error_code ec;
        for (const auto& e : std::filesystem::directory_iterator(dir->file("bb"), ec))
            if (e.path().extension() == ".kbb") logs.push_back(e.path().string());
        std::sort(logs.begin(), logs.end());  // named by start time: the flight's comes first
        if (!logs.empty()) r.log = logs.front();
        return r;
    }();
    return f;
}

std::unique_ptr<bb::LogReader> openFlightLog() {
    const Flight& f = flight();
    EXPECT_EQ(f.rc, 0) << f.stderr_text;
    std::string error;
    auto r = bb::LogReader::open(f.log, &error);
    EXPECT_TRUE(r) << f.log << ": " << error;
    return r;
}

struct ToolRun {
    int status = -1;
    std::string out;
};

// kestrel-tool with stderr folded into out.
ToolRun tool(const std::string& args) {
    const std::string cmd = std::string(KESTREL_TOOL) + " " + args + " 2>&1";
    ToolRun r;
    FILE* p = ::popen(cmd.c_str(), "r");
    if (!p) return r;
    char buf[4096];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, p)) > 0)
        r.out.append(buf, n);
    const int st = ::pclose(p);
    r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    return r;
}

std::vector<std::uint8_t> slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void checkTheLogHoldsEveryDevicesBytesBothWaysFromTheHandshakeOn() {
    auto r = openFlightLog();
    ASSERT_TRUE(r);
    EXPECT_EQ(r->formatVersion(), 3);
    EXPECT_TRUE(r->endedCleanly()) << r->damageReport();
    EXPECT_EQ(r->header().raw_devices,
              "lidar=scip2 imu=xbus sonar=srf02 lidar.upside_down=0 lidar.yaw=0 "
              "lidar.extra_latency_s=0");
    std::map<std::string, std::uint64_t> chunks, bytes;
    double last_t = 0;
    r->forEach<bb::RawRecord>([&](const bb::RawRecord& c) {
        const std::string key = c.device + " " + c.direction;
        ++chunks[key];
        bytes[key] += c.bytes.size();
        last_t = std::max(last_t, c.t);
    });
    for (const char* key : {"lidar rx", "lidar tx", "imu rx", "imu tx", "sonar rx", "sonar tx"}) {
        EXPECT_GT(chunks[key], 0u) << key;
    }
    EXPECT_EQ(chunks.size(), 6u);
    // The SCIP stream from the start: the QT reply, then VV and PP, before any scan.
    const auto lidar = blackbox::receivedBytes(*r, "lidar");
    const std::string text(lidar.begin(), lidar.end());
    EXPECT_TRUE(text.starts_with("QT\n")) << text.substr(0, 40);
    const auto pp = text.find("PP\n00P\n"), md = text.find("\n99b\n");
    EXPECT_NE(pp, std::string::npos);
    EXPECT_LT(pp, md);
    // Nothing dropped by the recorder's queue (a `blackbox dropped` event would say so).
    bool dropped = false;
    r->forEach<bb::EventRecord>([&](const bb::EventRecord& e) {
        dropped = dropped || (e.kind == "blackbox" && e.name == "dropped");
    });
    EXPECT_FALSE(dropped);
    // The rates for BLACKBOX.md §4.3: records and bytes per second of log, per device.
    const double span = r->summary(bb::Stream::Raw).t_last - r->summary(bb::Stream::Raw).t_first;
    ASSERT_GT(span, 10.0);
    std::uint64_t all_chunks = 0, all_bytes = 0;
    for (const auto& [key, n] : chunks) {
        std::printf("[ raw      ] %-9s %7llu chunks %6.1f /s %10llu bytes %8.1f kB/s\n",
                    key.c_str(), static_cast<unsigned long long>(n), n / span,
                    static_cast<unsigned long long>(bytes[key]), bytes[key] / span / 1e3);
        all_chunks += n;
        all_bytes += bytes[key];
    }
    std::printf(
        "[ raw      ] all       %7llu chunks %6.1f /s %10llu bytes %8.1f kB/s over %.1f s;"
        " log %.1f MB, %llu records\n",
        static_cast<unsigned long long>(all_chunks), all_chunks / span,
        static_cast<unsigned long long>(all_bytes), all_bytes / span / 1e3, span,
        std::filesystem::file_size(flight().log) / 1e6,
        static_cast<unsigned long long>(r->totalRecords()));
}

void checkScansAndImuSamplesDecodedFromTheRawBytesEqualTheRecordedOnes() {
    auto r = openFlightLog();
    ASSERT_TRUE(r);
    blackbox::RawReplay replay;
    std::string error;
    ASSERT_TRUE(blackbox::replayRaw(*r, replay, &error)) << error;
    const auto scans = r->read<bb::LidarRecord>();
    const auto imu = r->read<bb::ImuRecord>();
    ASSERT_GT(scans.size(), 400u);  // 40 Hz for the ≈ 20 s flight
    ASSERT_GT(imu.size(), 1000u);
    EXPECT_EQ(replay.lidar_stats.streams, 1u);
    EXPECT_EQ(replay.lidar_stats.bad_scans, 0u);
    // Every recorded scan is a decoded one; the decoder may have more at the end (scans the
    // drivers delivered after the loop's last frame).
    ASSERT_GE(replay.scans.size(), scans.size());
    ASSERT_LE(replay.scans.size(), scans.size() + 5);
    double worst_t = 0;
    std::size_t same_ranges = 0;
    for (std::size_t i = 0; i < scans.size(); ++i) {
        const auto& a = scans[i];
        const auto& b = replay.scans[i];
        worst_t = std::max(worst_t, std::abs(a.t - b.t));
        same_ranges +=
            a.ranges.size() == b.ranges.size() && a.first_bearing == b.first_bearing &&
            a.bearing_step == b.bearing_step &&
            std::memcmp(a.ranges.data(), b.ranges.data(), a.ranges.size() * sizeof(float)) == 0;
    }
    EXPECT_EQ(same_ranges, scans.size());
    EXPECT_LT(worst_t, 1e-6);
    std::printf(
        "[ raw      ] %zu scans recorded, %zu decoded from the raw bytes; worst time "
        "difference %.3g s\n",
        scans.size(), replay.scans.size(), worst_t);
    // IMU: the same samples, stamped with their chunk's arrival.
    ASSERT_GE(replay.imu.size(), imu.size());
    ASSERT_LE(replay.imu.size(), imu.size() + 5);
    double worst_imu_t = 0;
    std::size_t same_imu = 0;
    for (std::size_t i = 0; i < imu.size(); ++i) {
        const auto& a = imu[i];
        const auto& b = replay.imu[i];
        worst_imu_t = std::max(worst_imu_t, std::abs(a.t - b.t));
        same_imu += a.roll == b.roll && a.pitch == b.pitch && a.yaw == b.yaw && a.ax == b.ax &&
                    a.ay == b.ay && a.az == b.az && a.gx == b.gx && a.gy == b.gy && a.gz == b.gz;
    }
    EXPECT_EQ(same_imu, imu.size());
    EXPECT_LT(worst_imu_t, 1e-6);
}

#ifdef KESTREL_TOOL
void checkExportWritesEachDevicesByteStreamAndDecodeReadsItAndTheLog() {
    auto r = openFlightLog();
    ASSERT_TRUE(r);
    TempDir out("kestrel-record-raw-export");
    const auto e = tool("export " + flight().log + " --csv " + out.file("csv"));
    ASSERT_EQ(e.status, 0) << e.out;
    for (const char* device : {"lidar", "imu", "sonar"}) {
        const auto bin = slurp(out.file(std::string("csv/raw-") + device + ".bin"));
        EXPECT_EQ(bin, blackbox::receivedBytes(*r, device)) << device;
        EXPECT_FALSE(bin.empty()) << device;
    }
    const auto scans = r->summary(bb::Stream::Lidar).count;
    // The capture decodes from its start: VV and PP replies, then every scan with bearings.
    const auto d = tool("decode scip2 " + out.file("csv/raw-lidar.bin"));
    ASSERT_EQ(d.status, 0) << d.out.substr(0, 2000);
    const auto pp = d.out.find("command=PP status=00 model=");
    ASSERT_NE(pp, std::string::npos) << d.out.substr(0, 2000);
    EXPECT_NE(d.out.substr(pp, 80).find("UTM-30LX"), std::string::npos) << d.out.substr(pp, 80);
    EXPECT_EQ(d.out.find("unknown: no PP reply"), std::string::npos);
    const auto summary = d.out.substr(d.out.rfind("scip2: "));
    const auto n = std::strtoull(summary.c_str() + summary.find('(') + 1, nullptr, 10);
    EXPECT_GE(n, scans) << summary;
    EXPECT_NE(summary.find(" 0 rejected"), std::string::npos) << summary;
    // Straight from the log: the same decode.
    const auto from_log = tool("decode scip2 " + flight().log);
    ASSERT_EQ(from_log.status, 0) << from_log.out.substr(0, 2000);
    EXPECT_EQ(from_log.out, d.out);
    const auto x = tool("decode xbus " + flight().log + " --device imu");
    ASSERT_EQ(x.status, 0) << x.out.substr(0, 2000);
    EXPECT_NE(x.out.find("message=MTData2"), std::string::npos);
    EXPECT_NE(x.out.find(" 0 checksum failures"), std::string::npos);
    const auto s = tool("decode srf02 " + flight().log);
    ASSERT_EQ(s.status, 0) << s.out.substr(0, 2000);
    EXPECT_NE(s.out.find("lock=true"), std::string::npos);
    // A device the log has no bytes of is said, not decoded as nothing.
    const auto wrong = tool("decode scip2 " + out.file("csv/raw-lidar.bin") + " --device imu");
    EXPECT_EQ(wrong.status, 2) << wrong.out;
}

void checkSlamEvalScoresTheSameAteFromTheRawBytes() {
    const Flight& f = flight();
    ASSERT_EQ(f.rc, 0) << f.stderr_text;
    const auto recorded = tool("slam-eval --log " + f.log + " --json");
    ASSERT_EQ(recorded.status, 0) << recorded.out;
    const auto raw = tool("slam-eval --log " + f.log + " --from-raw --json");
    ASSERT_EQ(raw.status, 0) << raw.out;
    const double ate = number(recorded.out, "ate_rmse_m");
    ASSERT_TRUE(std::isfinite(ate)) << recorded.out;
    EXPECT_DOUBLE_EQ(number(raw.out, "ate_rmse_m"), ate) << raw.out << "\n" << recorded.out;
    EXPECT_EQ(number(raw.out, "scans"), number(recorded.out, "scans"));
    std::printf(
        "[ raw      ] slam-eval ATE %.4f m from the recorded streams, %.4f m from the raw "
        "bytes\n",
        ate, number(raw.out, "ate_rmse_m"));
}
#endif

// One flight for all the checks: ctest runs every TEST in its own process, so four TESTs would
// fly the 25 s hop four times.
TEST(RecordRaw, AThroughDevicesHopRecordsEveryDevicesBytesAndReplaysThemExactly) {
    {
        SCOPED_TRACE("the log holds every device's bytes both ways from the handshake on");
        checkTheLogHoldsEveryDevicesBytesBothWaysFromTheHandshakeOn();
    }
    {
        SCOPED_TRACE("scans and IMU samples decoded from the raw bytes equal the recorded ones");
        checkScansAndImuSamplesDecodedFromTheRawBytesEqualTheRecordedOnes();
    }
#ifdef KESTREL_TOOL
    {
        SCOPED_TRACE("export writes each device's byte stream; decode reads it and the log");
        checkExportWritesEachDevicesByteStreamAndDecodeReadsItAndTheLog();
    }
    {
        SCOPED_TRACE("slam-eval scores the same ATE from the raw bytes");
        checkSlamEvalScoresTheSameAteFromTheRawBytes();
    }
#endif
}

}  // namespace
}  // namespace kestrel::testing
