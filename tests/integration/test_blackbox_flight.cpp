// The black box in the real kestrel-onboard --sim: kill -9 mid-flight (the log opens and holds the
// records up to ≤ 200 ms before the kill), an unwritable --blackbox folder and a full disk (a
// Fatal MSG, the flight goes on), the log downloaded over RLLC (LOG list/get/sum) and opened, and
// a log that ends cleanly however many SIGTERMs come.
#include <grp.h>
#include <openssl/sha.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <thread>
#include <tuple>

#include "daemon_process.h"
#include "kestrel/protocol/blackbox/log_format.h"
#include "kestrel/protocol/blackbox/log_reader.h"
#include "kestrel/protocol/key_file.h"
#include "kestrel/protocol/message.h"
#include "kestrel/protocol/stream_codec.h"
#include "kestrel/protocol/telemetry.h"
#include "rllc_test_client.h"
#include "shell_command.h"
#include "temp_dir.h"
#include "test_time_scale.h"
// The station's reading of LOG list: a header of pure protocol-level code (no Qt), so this
// protocol-only client applies the station's own choice to the real daemon's list.
#include "../../app/include/kestrel/station/logs/log_catalog.h"

namespace kestrel::testing {
namespace {

namespace fs = std::filesystem;
namespace bb = protocol::blackbox;
using Wall = std::chrono::steady_clock;

constexpr const char* kBinary = KESTREL_ONBOARD_BINARY;
constexpr uid_t kNobody = 65534;

double seconds(Wall::time_point a, Wall::time_point b) {
    return std::chrono::duration<double>(b - a).count();
}

// The one log (*.kbb) in `dir`, or "" when there is none.
std::string findLog(const std::string& dir) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
        if (e.path().extension() == ".kbb") return e.path().string();
    }
    return {};
}

class BlackboxFlight : public ::testing::Test {
  protected:
    void SetUp() override {
        key = rllc::makeRandomKey();
        const auto written = rllc::writeKeyFile(dir.file("rllc.key"), key);
        ASSERT_TRUE(written.ok) << written.error;
    }
    void TearDown() override { daemon.reset(); }

    // Starts `program prefix...` with the key, the port, the simulator and --speed `speed`.
    void start(const std::string& program, std::vector<std::string> prefix,
               const std::string& key_file, const std::string& blackbox,
               const std::string& speed = "1") {
        std::vector<std::string> args = std::move(prefix);
        for (const std::string& a :
             {std::string("--listen"), std::string("127.0.0.1:0"), std::string("--key-file"),
              key_file, std::string("--blackbox"), blackbox, std::string("--sim"),
              std::string("arena"), std::string("--speed"), speed})
            args.push_back(a);
        daemon = std::make_unique<DaemonProcess>();
        ASSERT_TRUE(daemon->start(program, args, dir.file("stderr.txt")));
        const auto p = daemon->waitForListening(15.0);
        ASSERT_TRUE(p) << "no listening line; stderr: " << daemon->stderrText();
        port = *p;
    }

    std::unique_ptr<RllcTestClient> pilot() {
        auto c = std::make_unique<RllcTestClient>();
        EXPECT_TRUE(c->connect(port));
        const auto login = c->login(key);
        EXPECT_TRUE(login.ok) << login.error;
        return c;
    }

    // TAKEOFF, retried while the stack waits for its first sensor data / pre-flight checks.
    static void takeOff(RllcTestClient& c) {
        std::optional<std::string> reply;
        for (int i = 0; i < 100; ++i) {
            ASSERT_TRUE(c.sendLine("TAKEOFF 1.0"));
            reply = c.readReply();
            ASSERT_TRUE(reply);
            if (*reply == "OK TAKEOFF") return;
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
        }
        FAIL() << "TAKEOFF refused: " << *reply;
    }

    // The waits below are for the simulated flight, which a sanitizer build runs slower than
    // real time: each `timeout_s` is a normal build's and scales (test_time_scale.h).

    // Reads lines for up to `timeout_s` until the TEL ground-truth height reaches `z`.
    static double climbTo(RllcTestClient& c, double z, double timeout_s) {
        double gt_z = 0;
        const auto end = Wall::now() + std::chrono::duration<double>(scaledSeconds(timeout_s));
        while (Wall::now() < end && gt_z < z) {
            const auto line = c.readLine(1.0);
            if (!line || line->rfind("TEL ", 0) != 0) continue;
            const auto tel = rllc::telemetryFromMessage(*rllc::parseLine(*line).message, nullptr);
            if (tel) gt_z = tel->extra.number("gt_z").value_or(0);
        }
        return gt_z;
    }

    // Reads lines for up to `timeout_s` until TEL reports `mode`.
    static bool untilMode(RllcTestClient& c, const std::string& mode, double timeout_s) {
        const auto end = Wall::now() + std::chrono::duration<double>(scaledSeconds(timeout_s));
        while (Wall::now() < end) {
            const auto line = c.readLine(1.0);
            if (!line || line->rfind("TEL ", 0) != 0) continue;
            const auto tel = rllc::telemetryFromMessage(*rllc::parseLine(*line).message, nullptr);
            if (tel && tel->mode == mode) return true;
        }
        return false;
    }

    // Every MSG seen so far (skipped by readReply or read directly) with this prefix.
    static bool sawMsg(RllcTestClient& c, const std::string& prefix, double timeout_s) {
        for (const auto& m : c.skippedMsg())
            if (m.rfind(prefix, 0) == 0) return true;
        const auto end = Wall::now() + std::chrono::duration<double>(scaledSeconds(timeout_s));
        while (Wall::now() < end) {
            const auto line = c.readLine(0.5);
            if (line && line->rfind(prefix, 0) == 0) return true;
        }
        return false;
    }

    TempDir dir;
    std::string key;
    std::unique_ptr<DaemonProcess> daemon;
    std::uint16_t port = 0;
};

TEST_F(BlackboxFlight, KillNineMidFlightKeepsTheRecordsUpTo200msBeforeTheKill) {
    const std::string logs = dir.file("blackbox");
    start(kBinary, {}, dir.file("rllc.key"), logs);
    auto c = pilot();
    ASSERT_TRUE(c->sendLine("STREAM scan on"));
    ASSERT_EQ(c->readReply(), "OK STREAM scan on");
    ASSERT_TRUE(c->sendLine("STREAM map on"));
    ASSERT_EQ(c->readReply(), "OK STREAM map on");
    takeOff(*c);
    // Airborne for ≈ 3 s, then PING k back to back (each answered before the next): the daemon
    // records "in PING k" at its clock when it reads it. The kill comes right after a PONG.
    const auto fly_until = Wall::now() + std::chrono::seconds(3);
    while (Wall::now() < fly_until)
        c->readLine(0.2);
    std::map<int, Wall::time_point> sent, answered;
    for (int k = 0; k < 40; ++k) {
        sent[k] = Wall::now();
        ASSERT_TRUE(c->sendLine("PING " + std::to_string(k)));
        ASSERT_EQ(c->readReply(), "PONG " + std::to_string(k));
        answered[k] = Wall::now();
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    const int last = 39;
    daemon->signal(SIGKILL);
    const auto killed = Wall::now();
    ASSERT_EQ(daemon->waitForExit(5.0), -SIGKILL);

    const std::string path = findLog(logs);
    ASSERT_FALSE(path.empty()) << "no log in " << logs;
    std::string error;
    auto log = bb::LogReader::open(path, &error);
    ASSERT_TRUE(log) << error;
    EXPECT_FALSE(log->endedCleanly());  // no end marker: it was killed
    // The newest PING the log holds.
    int newest = -1;
    double newest_t = 0;
    std::uint64_t rllc_bytes = 0, tel_lines = 0, stream_lines = 0;
    const auto rllc = log->read<bb::RllcRecord>();
    for (const auto& r : rllc) {
        rllc_bytes += r.line.size() + 1;
        if (r.direction == "out" && r.line.rfind("TEL ", 0) == 0) ++tel_lines;
        if (r.direction == "out" && (r.line.rfind("SCAN ", 0) == 0 || r.line.rfind("MAP ", 0) == 0))
            ++stream_lines;
        if (r.direction != "in" || r.line.rfind("PING ", 0) != 0) continue;
        const int k = std::stoi(r.line.substr(5));
        if (k > newest) newest = k, newest_t = r.t;
    }
    ASSERT_GE(newest, 0) << "no PING in the log";
    // The daemon read PING `newest` between its sending and its PONG; the kill came `lost`
    // later at most (speed 1: the simulation clock the log uses follows the wall clock, or lags
    // it under load, which only makes the real loss smaller).
    const double lost_max = seconds(sent[newest], killed);
    const double lost_min = seconds(answered[newest], killed);
    std::printf(
        "kill -9: newest PING in the log %d of %d; loss in [%.0f, %.0f] ms; last record "
        "t = %.3f s, that PING t = %.3f s\n",
        newest, last, 1e3 * lost_min, 1e3 * lost_max, log->lastTime(), newest_t);
    EXPECT_LE(lost_max, 0.2);
    EXPECT_GE(log->lastTime(), newest_t);
    // The other streams too: sensors and the control law up to the same horizon.
    EXPECT_GE(log->summary(bb::Stream::Imu).t_last, newest_t - 0.2);
    EXPECT_GE(log->summary(bb::Stream::Lidar).t_last, newest_t - 0.2);
    EXPECT_GT(log->summary(bb::Stream::Control).count, 0u);
    EXPECT_GT(log->summary(bb::Stream::Event).count, 0u);

    // Figures for BLACKBOX.md: what the RLLC lines (TEL, SCAN, MAP included) cost.
    const double span = log->lastTime();
    std::error_code ec;
    const double wal = static_cast<double>(fs::file_size(bb::walPath(path), ec));
    std::printf(
        "flight %.1f s: %zu rllc records (%.0f/s; TEL %.0f/s, SCAN+MAP %.0f/s), "
        "%.0f B/s of line text; log %.0f B/s on disk; %llu records in all (%.0f/s)\n",
        span, rllc.size(), rllc.size() / span, tel_lines / span, stream_lines / span,
        rllc_bytes / span, wal / span, static_cast<unsigned long long>(log->totalRecords()),
        log->totalRecords() / span);
}

TEST_F(BlackboxFlight, UnwritableFolderGivesAFatalMessageAndTheVehicleStillFlies) {
    // The daemon runs as `nobody` (when the test is root, root ignores permissions) and the log
    // folder belongs to someone else, read-only.
    const std::string ro = dir.file("readonly");
    fs::create_directory(ro);
    std::vector<std::string> prefix;
    std::string program = kBinary, key_file = dir.file("rllc.key");
    if (::geteuid() == 0) {
        if (!fs::exists("/usr/bin/setpriv")) GTEST_SKIP() << "root without setpriv";
        const std::string home = dir.file("nobody");
        fs::create_directory(home);
        key_file = home + "/rllc.key";
        fs::copy_file(dir.file("rllc.key"), key_file);
        ASSERT_EQ(::chown(home.c_str(), kNobody, kNobody), 0);
        ASSERT_EQ(::chown(key_file.c_str(), kNobody, kNobody), 0);
        ASSERT_EQ(::chmod(dir.path().c_str(), 0711), 0);
        program = "/usr/bin/setpriv";
        prefix = {"--reuid=65534", "--regid=65534", "--clear-groups", kBinary};
    }
    ASSERT_EQ(::chmod(ro.c_str(), 0555), 0);
    start(program, prefix, key_file, ro + "/logs");
    auto c = pilot();
    EXPECT_TRUE(sawMsg(*c, "MSG fatal Blackbox recording stopped: black box: cannot create", 3.0));
    takeOff(*c);
    EXPECT_GE(climbTo(*c, 0.8, 20.0), 0.8);
    ASSERT_TRUE(c->sendLine("LOG list"));  // the folder cannot be read either: a precise ERR
    const auto reply = c->readReply();
    ASSERT_TRUE(reply);
    EXPECT_EQ(reply->rfind("ERR internal cannot read the black-box folder", 0), 0u) << *reply;
    EXPECT_TRUE(findLog(ro + "/logs").empty());
}

TEST_F(BlackboxFlight, FullDiskStopsRecordingWithAFatalMessageAndTheVehicleStillFlies) {
    // A file-size limit (RLIMIT_FSIZE, SIGXFSZ ignored) makes the log's writes fail with EFBIG
    // after 600 KiB, as a full disk does with ENOSPC: SQLite reports it, the recorder stops.
    const std::string logs = dir.file("blackbox");
    start("/bin/sh", {"-c", "trap '' XFSZ; ulimit -f 600; exec \"$0\" \"$@\"", kBinary},
          dir.file("rllc.key"), logs);
    auto c = pilot();
    takeOff(*c);
    EXPECT_TRUE(sawMsg(*c, "MSG fatal Blackbox recording stopped:", 20.0));
    EXPECT_GE(climbTo(*c, 0.8, 20.0), 0.8);  // flying on
    ASSERT_TRUE(c->sendLine("PING still"));
    EXPECT_EQ(c->readReply(), "PONG still");
    daemon->signal(SIGTERM);
    EXPECT_TRUE(daemon->waitForExit(10.0));
    // What was committed before the error is a readable log.
    const std::string path = findLog(logs);
    ASSERT_FALSE(path.empty());
    std::string error;
    auto log = bb::LogReader::open(path, &error);
    ASSERT_TRUE(log) << error;
    EXPECT_FALSE(log->endedCleanly());
    EXPECT_GT(log->summary(bb::Stream::Imu).count, 0u);
}

// One file of the log through LOG get (resuming from what is held) and LOG sum.
std::string fetch(RllcTestClient& c, const std::string& name, std::uint64_t size) {
    std::string bytes;
    while (bytes.size() < size) {
        // Up to the listed size: the file being recorded grows meanwhile.
        const std::uint64_t want = std::min<std::uint64_t>(131072, size - bytes.size());
        EXPECT_TRUE(c.sendLine("LOG get " + name + " " + std::to_string(bytes.size()) + " " +
                               std::to_string(want)));
        for (;;) {
            const auto line = c.readReply();
            EXPECT_TRUE(line);
            if (!line) return bytes;
            if (line->rfind("OK LOG get", 0) == 0) break;
            const auto m = rllc::parseLine(*line);
            EXPECT_TRUE(m.ok() && m.message->verb == "LOGDATA") << *line;
            if (!m.ok() || m.message->verb != "LOGDATA") return bytes;
            EXPECT_EQ(m.message->args[1], std::to_string(bytes.size()));
            bytes += rllc::base64Decode(m.message->args[2]).value_or("");
        }
    }
    return bytes;
}

// One LOGFILE line of `LOG list`.
struct ListedFile {
    std::string name, state, line;
    std::uint64_t size = 0;
};

// `LOG list`: every file, in the daemon's order.
std::vector<ListedFile> listLogs(RllcTestClient& c) {
    std::vector<ListedFile> files;
    EXPECT_TRUE(c.sendLine("LOG list"));
    for (;;) {
        const auto line = c.readReply();
        EXPECT_TRUE(line);
        if (!line || line->rfind("OK LOG list", 0) == 0) break;
        std::istringstream in(*line);
        ListedFile f;
        std::string verb;
        in >> verb >> f.name >> f.size >> f.state;
        f.line = *line;
        EXPECT_EQ(verb, "LOGFILE");
        files.push_back(f);
    }
    return files;
}

// What the station makes of that list (app/…/log_catalog.h: the same code as LogDownload).
std::vector<station::RemoteLog> stationCatalog(const std::vector<ListedFile>& files) {
    std::vector<station::RemoteLog> logs;
    for (const auto& f : files) {
        const auto m = rllc::parseLine(f.line);
        EXPECT_TRUE(m.ok()) << f.line << ": " << m.error.text;
        std::string error;
        if (m.ok()) {
            EXPECT_TRUE(station::addLogFile(logs, *m.message, &error)) << error;
        }
    }
    return logs;
}

// Downloads `name` up to `size` and checks the daemon's SHA-256 of it; writes it to `to`.
void fetchVerified(RllcTestClient& c, const std::string& name, std::uint64_t size,
                   const std::string& to) {
    const std::string bytes = fetch(c, name, size);
    ASSERT_EQ(bytes.size(), size);
    unsigned char md[SHA256_DIGEST_LENGTH];
    SHA256(reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(), md);
    std::string hex;
    for (unsigned char b : md) {
        const char* d = "0123456789abcdef";
        hex += d[b >> 4];
        hex += d[b & 15];
    }
    std::string reply;
    for (int i = 0; i < 100; ++i) {
        ASSERT_TRUE(c.sendLine("LOG sum " + name + " 0 " + std::to_string(size)));
        reply = c.readReply().value_or("");
        if (reply.find("pending=") == std::string::npos) break;
    }
    EXPECT_EQ(reply, "OK LOG sum " + name + " " + std::to_string(size) + " sha256=" + hex);
    std::ofstream(to, std::ios::binary) << bytes;
}

// Issue #7 §4: after a flight, its landing and the 10 s tail, the daemon has cut to the next
// flight's log (recording its pre-flight time); the station's choice (preselectLog on the LOGFILE
// facts) is the flight's log, not that newest one, and it downloads verified and opens as that
// flight: its take-off, its airborne time and its header agree with what LOG list said.
TEST_F(BlackboxFlight, AfterTheLandingAndItsTailTheStationChoosesAndDownloadsTheFlightsLog) {
    const std::string logs = dir.file("blackbox");
    start(kBinary, {}, dir.file("rllc.key"), logs, "4");
    auto c = pilot();
    takeOff(*c);
    EXPECT_GE(climbTo(*c, 0.8, 20.0), 0.8);
    ASSERT_TRUE(c->sendLine("LAND"));
    ASSERT_EQ(c->readReply(), "OK LAND");
    ASSERT_TRUE(untilMode(*c, "landed", 30.0));
    ASSERT_TRUE(sawMsg(*c, "MSG info Blackbox log 2 of this run starts", 15.0));
    // The old log turns done once its end marker is written (≤ 100 ms after the cut), and one
    // file once the recorder has finished it (BLACKBOX.md §1.3).
    std::vector<ListedFile> files;
    for (int i = 0; i < 100; ++i) {
        files = listLogs(*c);
        if (files.size() == 3 && files[0].state == "done") break;
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    ASSERT_EQ(files.size(), 3u);  // the flight's NAME.kbb; NAME.kbb and NAME.kbb-wal of the next
    const auto catalog = stationCatalog(files);
    ASSERT_EQ(catalog.size(), 2u);
    const station::RemoteLog& newest = catalog.back();
    EXPECT_TRUE(newest.recording);
    EXPECT_EQ(newest.flight, std::optional<bool>(false));  // the next flight's pre-flight log
    EXPECT_EQ(newest.index, 2);
    const auto chosen = station::preselectLog(catalog);
    ASSERT_TRUE(chosen);
    ASSERT_EQ(*chosen, 0u) << "the station chose " << catalog[*chosen].name;
    const station::RemoteLog& flight = catalog[*chosen];
    EXPECT_FALSE(flight.recording);
    EXPECT_EQ(flight.flight, std::optional<bool>(true));
    EXPECT_EQ(flight.index, 1);
    EXPECT_EQ(flight.takeoffs, 1);
    EXPECT_GT(flight.airborne_s, 1.0);
    EXPECT_GE(flight.duration_s, flight.takeoff_t + flight.airborne_s + 10.0 - 0.2);
    std::printf("LOG list after the landing:\n");
    for (const auto& f : files)
        std::printf("  %s\n", f.line.c_str());

    TempDir local;
    for (const auto& f : files)
        if (f.name.rfind(flight.name + ".", 0) == 0)
            fetchVerified(*c, f.name, f.size, local.file(f.name));
    std::string error;
    auto log = bb::LogReader::open(local.file(flight.name + ".kbb"), &error);
    ASSERT_TRUE(log) << error;
    EXPECT_TRUE(log->endedCleanly()) << log->damageReport();
    EXPECT_EQ(log->header().log_index, 1);
    EXPECT_NEAR(log->header().start_unix, flight.start_unix, 0.0006);
    ASSERT_TRUE(log->endTime());
    EXPECT_NEAR(*log->endTime(), flight.duration_s, 0.06);
    EXPECT_GT(log->summary(bb::Stream::Imu).count, 100u);
    EXPECT_GT(log->summary(bb::Stream::Rllc).count, 10u);
    double takeoff_t = -1, landing_t = -1;
    for (const auto& e : log->read<bb::EventRecord>()) {
        if (e.kind == "flight" && e.name == "takeoff") takeoff_t = e.t;
        if (e.kind == "flight" && e.name == "landing") landing_t = e.t;
    }
    ASSERT_GE(takeoff_t, 0);
    ASSERT_GT(landing_t, takeoff_t);
    EXPECT_NEAR(flight.takeoff_t, takeoff_t, 0.06);
    EXPECT_NEAR(flight.airborne_s, landing_t - takeoff_t, 0.06);
    // The state history: the take-off is an event of its own.
    std::string states;
    for (const auto& e : log->read<bb::EventRecord>())
        if (e.name == "flight_state") states += e.detail + "; ";
    EXPECT_NE(states.find("landed -> takeoff"), std::string::npos) << states;
}

// SIGTERM again and again while the daemon shuts down (a station killed with several threads
// sends its child one PR_SET_PDEATHSIG per thread; an impatient operator or service manager too):
// the later ones find every thread blocking them, so the first one's clean shutdown runs to its
// end: exit 0 and a log that ended cleanly. A thread that did not block them (one started before
// the daemon's main loop) used to die of the default action there, taking the daemon with it.
TEST_F(BlackboxFlight, RepeatedSigtermStillEndsTheLogCleanly) {
    const std::string logs = dir.file("blackbox");
    start(kBinary, {}, dir.file("rllc.key"), logs);
    auto c = pilot();
    ASSERT_TRUE(c->sendLine("PING up"));
    EXPECT_EQ(c->readReply(), "PONG up");
    std::optional<int> status;
    for (int i = 0; i < 200 && !status; ++i) {  // ≤ 2 s of SIGTERMs, 10 ms apart
        daemon->signal(SIGTERM);
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
        status = daemon->waitForExit(0.0);
    }
    if (!status) status = daemon->waitForExit(10.0);
    ASSERT_TRUE(status);
    EXPECT_EQ(*status, 0) << daemon->stderrText();
    EXPECT_NE(daemon->stderrText().find("(SIGTERM)"), std::string::npos) << daemon->stderrText();
    const std::string path = findLog(logs);
    ASSERT_FALSE(path.empty());
    std::string error;
    auto log = bb::LogReader::open(path, &error);
    ASSERT_TRUE(log) << error;
    EXPECT_TRUE(log->endedCleanly()) << log->damageReport();
}

// A failsafe in flight is an `event` row of its own (kind failsafe), besides its MSG.
TEST_F(BlackboxFlight, AFailsafeInFlightIsAnEventOfItsOwn) {
    const std::string logs = dir.file("blackbox");
    start(kBinary, {}, dir.file("rllc.key"), logs, "4");
    auto c = pilot();
    takeOff(*c);
    EXPECT_GE(climbTo(*c, 0.8, 20.0), 0.8);
    ASSERT_TRUE(c->sendLine("FAULT sonar timeout"));
    ASSERT_TRUE(sawMsg(*c, "MSG error Safety sonar timeout", 10.0));
    daemon->signal(SIGTERM);
    EXPECT_TRUE(daemon->waitForExit(10.0));
    const std::string path = findLog(logs);
    ASSERT_FALSE(path.empty());
    std::string error;
    auto log = bb::LogReader::open(path, &error);
    ASSERT_TRUE(log) << error;
    EXPECT_TRUE(log->endedCleanly()) << log->damageReport();
    bool timeout_event = false, message = false;
    for (const auto& e : log->read<bb::EventRecord>())
        timeout_event = timeout_event || (e.kind == "failsafe" && e.name == "sonar_timeout");
    for (const auto& m : log->read<bb::MessageRecord>())
        message = message || (m.level == "error" && m.text.rfind("sonar timeout", 0) == 0);
    EXPECT_TRUE(timeout_event);
    EXPECT_TRUE(message);
}

// Without --sim the daemon has no vehicle backend that records (IdleVehicle; there is no hardware
// backend): no log is created and LOG is answered as not implemented, precisely.
TEST_F(BlackboxFlight, WithoutTheSimulatorNothingIsRecordedAndLogIsNotImplemented) {
    const std::string logs = dir.file("blackbox");
    daemon = std::make_unique<DaemonProcess>();
    ASSERT_TRUE(daemon->start(
        kBinary,
        {"--listen", "127.0.0.1:0", "--key-file", dir.file("rllc.key"), "--blackbox", logs},
        dir.file("stderr.txt")));
    const auto p = daemon->waitForListening(15.0);
    ASSERT_TRUE(p) << "no listening line; stderr: " << daemon->stderrText();
    port = *p;
    auto c = pilot();
    ASSERT_TRUE(c->sendLine("LOG list"));
    EXPECT_EQ(c->readReply(),
              "ERR unsupported LOG is part of RLLC/1 but this daemon does not "
              "implement it yet");
    daemon->signal(SIGTERM);
    EXPECT_TRUE(daemon->waitForExit(10.0));
    EXPECT_FALSE(fs::exists(logs));
}

#ifdef KESTREL_TOOL
// kestrel-tool's output and exit status.
int tool(const std::string& args, std::string* out) {
    return runCommand(std::string(KESTREL_TOOL) + " " + args + " 2>&1", out);
}

// The first two lines of a CSV file.
std::pair<std::string, std::string> headAndFirstRow(const std::string& path) {
    std::ifstream in(path);
    std::string head, row;
    std::getline(in, head);
    std::getline(in, row);
    if (!head.empty() && head.back() == '\r') head.pop_back();
    if (!row.empty() && row.back() == '\r') row.pop_back();
    return {head, row};
}
#endif

// One log per flight (BLACKBOX.md §1.1): two flights in one daemon run give two logs; LOG list
// shows both (the first done, the second being recorded), each downloads verified, opens, starts
// at t = 0 with its own header, holds its own take-off, and exports.
TEST_F(BlackboxFlight, TwoFlightsInOneRunGiveTwoLogsThatEachDownloadOpenAndExport) {
    const std::string logs = dir.file("blackbox");
    start(kBinary, {}, dir.file("rllc.key"), logs, "4");
    auto c = pilot();
    for (int flight = 1; flight <= 2; ++flight) {
        takeOff(*c);
        EXPECT_GE(climbTo(*c, 0.8, 20.0), 0.8) << "flight " << flight;
        ASSERT_TRUE(c->sendLine("LAND"));
        ASSERT_EQ(c->readReply(), "OK LAND");
        ASSERT_TRUE(untilMode(*c, "landed", 30.0)) << "flight " << flight;
        if (flight == 1) {
            // The first log closes 10 s (simulated) after the landing, the next one opens.
            ASSERT_TRUE(sawMsg(*c, "MSG info Blackbox log 2 of this run starts", 15.0));
        }
    }
    std::vector<ListedFile> files;
    for (int i = 0; i < 100; ++i) {  // until the first log is finished into one file
        files = listLogs(*c);
        if (files.size() == 3) break;
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    ASSERT_EQ(files.size(), 3u);  // log 1 done: NAME.kbb; log 2 recording: NAME.kbb + -wal
    TempDir local;
    std::vector<std::string> mains;
    for (const auto& f : files) {
        fetchVerified(*c, f.name, f.size, local.file(f.name));
        if (f.name.size() > 4 && f.name.substr(f.name.size() - 4) == ".kbb")
            mains.push_back(local.file(f.name));
    }
    ASSERT_EQ(mains.size(), 2u);
    std::vector<std::unique_ptr<bb::LogReader>> opened;
    for (const auto& m : mains) {
        std::string error;
        auto log = bb::LogReader::open(m, &error);
        ASSERT_TRUE(log) << error;
        opened.push_back(std::move(log));
    }
    std::sort(opened.begin(), opened.end(), [](const auto& a, const auto& b) {
        return a->header().log_index < b->header().log_index;
    });
    EXPECT_EQ(opened[0]->header().log_index, 1);
    EXPECT_EQ(opened[1]->header().log_index, 2);
    EXPECT_TRUE(opened[0]->endedCleanly()) << opened[0]->damageReport();  // closed and done
    EXPECT_FALSE(opened[1]->endedCleanly());  // a prefix of the log being recorded
    for (const auto& log : opened) {
        EXPECT_EQ(log->header().scenario, "arena");
        EXPECT_LT(log->summary(bb::Stream::Imu).t_first, 0.05);  // t from this log's start
        EXPECT_GT(log->summary(bb::Stream::Lidar).count, 10u);
        int takeoffs = 0;
        for (const auto& e : log->read<bb::EventRecord>())
            if (e.kind == "flight" && e.name == "takeoff") ++takeoffs;
        EXPECT_EQ(takeoffs, 1) << "log " << log->header().log_index;
        // SLAM's per-scan time, measured (format 2).
        const auto fixes = log->read<bb::SlamFixRecord>();
        ASSERT_FALSE(fixes.empty());
        for (const auto& f : fixes)
            ASSERT_TRUE(std::isfinite(f.update_ms) && f.update_ms > 0) << f.update_ms;
    }
    // Issue #7 §1 in a real flight's log: every stream the simulator has, each control loop's
    // terms, the state changes and ground truth apart.
    const bb::LogReader& first = *opened[0];
    for (const bb::Stream s :
         {bb::Stream::Lidar, bb::Stream::Imu, bb::Stream::Sonar, bb::Stream::Baro,
          bb::Stream::SlamFix, bb::Stream::Estimator, bb::Stream::Setpoint, bb::Stream::Control,
          bb::Stream::Command, bb::Stream::Rllc, bb::Stream::Message, bb::Stream::Event,
          bb::Stream::Truth})
        EXPECT_GT(first.summary(s).count, 0u) << bb::streamName(s);
    // The setpoint is recorded whole: position, the ramp's velocity (the climb) and yaw.
    double fastest_climb = 0;
    for (const auto& r : opened[0]->read<bb::SetpointRecord>()) {
        ASSERT_TRUE(std::isfinite(r.vx) && std::isfinite(r.vy) && std::isfinite(r.vz) &&
                    std::isfinite(r.yaw))
            << "setpoint at t = " << r.t;
        fastest_climb = std::max(fastest_climb, r.vz);
    }
    EXPECT_GT(fastest_climb, 0.1) << "the take-off ramp's velocity is not in the log";
    std::set<std::string> loops;
    for (const auto& r : opened[0]->read<bb::ControlRecord>())
        loops.insert(r.loop);
    EXPECT_EQ(loops,
              (std::set<std::string>{"pos_x", "pos_y", "pos_z", "vel_x", "vel_y", "vel_z", "yaw"}));
    std::string states;
    for (const auto& e : opened[0]->read<bb::EventRecord>())
        if (e.kind == "state" && e.name == "flight_state") states += e.detail + "; ";
    EXPECT_NE(states.find("landed -> takeoff"), std::string::npos) << states;
    EXPECT_NE(states.find("-> landed"), std::string::npos) << states;
    for (const auto& e : opened[1]->read<bb::EventRecord>())
        if (e.kind == "blackbox" && e.name == "log_start")
            std::printf("cut in the daemon: %s\n", e.detail.c_str());
    int ends = 0;
    for (const auto& e : opened[0]->read<bb::EventRecord>())
        if (e.kind == "flight" && e.name == "log_end") ++ends;
    EXPECT_EQ(ends, 1);
    daemon->signal(SIGTERM);
    EXPECT_TRUE(daemon->waitForExit(10.0));
#ifdef KESTREL_TOOL
    for (std::size_t i = 0; i < opened.size(); ++i) {
        const std::string csv = local.file("csv" + std::to_string(i));
        std::string out;
        ASSERT_EQ(tool("export " + mains[i] + " --csv " + csv, &out), 0) << out;
        const auto [imu_head, imu_row] = headAndFirstRow(csv + "/imu.csv");
        EXPECT_EQ(imu_head.rfind("t,", 0), 0u) << imu_head;
        EXPECT_LT(std::stod(imu_row.substr(0, imu_row.find(','))), 0.05) << imu_row;
        const auto [fix_head, fix_row] = headAndFirstRow(csv + "/slam_fix.csv");
        EXPECT_NE(fix_head.find(",update_ms"), std::string::npos) << fix_head;
    }
#endif
}

}  // namespace
}  // namespace kestrel::testing
