// The real kestrel-onboard on 127.0.0.1 (ephemeral port, temporary key file) and clients that
// know nothing but protocol/: login, PING, TEL rate, roles, errors, slow clients, shutdown.
#include <sys/stat.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <memory>
#include <nlohmann/json.hpp>
#include <thread>

#include "daemon_process.h"
#include "kestrel/protocol/key_file.h"
#include "kestrel/protocol/message.h"
#include "kestrel/protocol/route_line.h"
#include "kestrel/protocol/stream_codec.h"
#include "kestrel/protocol/telemetry.h"
#include "rllc_test_client.h"
#include "temp_dir.h"
#include "test_time_scale.h"

namespace kestrel::testing {
namespace {

namespace fs = std::filesystem;
using SteadyClock = std::chrono::steady_clock;

constexpr const char* kBinary = KESTREL_ONBOARD_BINARY;

// Counts TEL lines received by `client` during `seconds` of wall time; each must parse.
struct TelCount {
    int lines = 0;
    int bad = 0;
    double first_t = -1, last_t = -1;
    std::optional<rllc::Telemetry> last;
};
TelCount countTelemetry(RllcTestClient& client, double seconds) {
    TelCount c;
    const auto end = SteadyClock::now() + std::chrono::duration_cast<SteadyClock::duration>(
                                              std::chrono::duration<double>(seconds));
    while (SteadyClock::now() < end) {
        const double left = std::chrono::duration<double>(end - SteadyClock::now()).count();
        const auto line = client.readLine(left);
        if (!line) break;
        if (line->rfind("TEL ", 0) != 0) continue;
        const auto parsed = rllc::parseLine(*line);
        std::string error;
        const auto tel =
            parsed.ok() ? rllc::telemetryFromMessage(*parsed.message, &error) : std::nullopt;
        if (!tel) {
            ++c.bad;
            continue;
        }
        ++c.lines;
        if (c.first_t < 0) c.first_t = tel->t;
        c.last_t = tel->t;
        c.last = tel;
    }
    return c;
}

class OnboardDaemon : public ::testing::Test {
  protected:
    void SetUp() override {
        key = rllc::makeRandomKey();
        const auto written = rllc::writeKeyFile(dir.file("rllc.key"), key);
        ASSERT_TRUE(written.ok) << written.error;
    }
    void TearDown() override { daemon.reset(); }  // SIGTERM, then SIGKILL if needed

    // Starts the daemon on an ephemeral port; `extra` are further options.
    void startDaemon(std::vector<std::string> extra = {}) {
        // Flight logs go to the test's own folder, not the user's.
        std::vector<std::string> args{"--listen",           "127.0.0.1:0", "--key-file",
                                      dir.file("rllc.key"), "--blackbox",  dir.file("blackbox")};
        args.insert(args.end(), extra.begin(), extra.end());
        daemon = std::make_unique<DaemonProcess>();
        ASSERT_TRUE(daemon->start(kBinary, args, dir.file("stderr.txt")));
        const auto p = daemon->waitForListening(10.0);
        ASSERT_TRUE(p) << "no listening line; stdout: " << daemon->stdoutText()
                       << "\nstderr: " << daemon->stderrText();
        port = *p;
    }

    // A connected, logged-in client with the given role.
    std::unique_ptr<RllcTestClient> loggedIn(rllc::Role expected) {
        auto c = std::make_unique<RllcTestClient>();
        EXPECT_TRUE(c->connect(port));
        const auto login = c->login(key);
        EXPECT_TRUE(login.ok) << login.error;
        EXPECT_EQ(login.role, expected);
        return c;
    }

    TempDir dir;
    std::string key;
    std::unique_ptr<DaemonProcess> daemon;
    std::uint16_t port = 0;
};

TEST_F(OnboardDaemon, PilotAuthenticatesAndPings) {
    startDaemon();
    RllcTestClient c;
    ASSERT_TRUE(c.connect(port));
    const auto hello = c.readLine();
    ASSERT_TRUE(hello);
    EXPECT_EQ(hello->rfind("HELLO RLLC/1 kestrel-onboard ", 0), 0u) << *hello;
    c.close();

    auto pilot = loggedIn(rllc::Role::Pilot);
    ASSERT_TRUE(pilot->sendLine("PING abc"));
    EXPECT_EQ(pilot->readReply(), "PONG abc");
    ASSERT_TRUE(pilot->sendLine("ping"));  // verbs are case-insensitive
    EXPECT_EQ(pilot->readReply(), "PONG");
}

TEST_F(OnboardDaemon, TelemetryArrivesAtTwentyHertzOrMoreAndIsTruthful) {
    startDaemon();
    auto c = loggedIn(rllc::Role::Pilot);
    const TelCount tel = countTelemetry(*c, 2.0);
    EXPECT_EQ(tel.bad, 0);
    EXPECT_GE(tel.lines, 40) << "TEL lines in 2 s of wall time";
    ASSERT_TRUE(tel.last);
    EXPECT_GT(tel.last_t, tel.first_t);  // t advances
    // No simulator: landed and idle at the origin, and it says where the state comes from.
    EXPECT_EQ(tel.last->mode, "landed");
    EXPECT_EQ(tel.last->x, 0.0);
    EXPECT_EQ(tel.last->z, 0.0);
    EXPECT_EQ(tel.last->roll, 0.0);
    EXPECT_EQ(tel.last->tx, tel.last->x);
    EXPECT_EQ(tel.last->battery, 100.0);
    EXPECT_EQ(tel.last->extra.get("source"), "none");
}

TEST_F(OnboardDaemon, WrongKeyIsRefusedAndTheServerCloses) {
    startDaemon();
    RllcTestClient c;
    ASSERT_TRUE(c.connect(port));
    const auto login = c.login(rllc::makeRandomKey());
    EXPECT_FALSE(login.ok);
    EXPECT_FALSE(login.error.empty());
    EXPECT_TRUE(c.waitForClose(5.0));
    // The daemon is still fine for the right key.
    loggedIn(rllc::Role::Pilot);
}

TEST_F(OnboardDaemon, WrongKeyGetsErrAuthOnTheWire) {
    startDaemon();
    RllcTestClient c;
    ASSERT_TRUE(c.connect(port));
    ASSERT_TRUE(c.readLine());  // HELLO
    ASSERT_TRUE(c.readLine());  // AUTH nonce
    ASSERT_TRUE(c.sendLine("AUTH " + std::string(64, 'a')));
    const auto err = c.readLine();
    ASSERT_TRUE(err);
    EXPECT_EQ(err->rfind("ERR auth ", 0), 0u) << *err;
    EXPECT_TRUE(c.waitForClose(5.0));
}

TEST_F(OnboardDaemon, SecondClientIsObserverAndCannotTakeOff) {
    startDaemon();
    auto pilot = loggedIn(rllc::Role::Pilot);
    auto observer = loggedIn(rllc::Role::Observer);
    ASSERT_TRUE(observer->sendLine("TAKEOFF 1.0"));
    const auto refused = observer->readReply();
    ASSERT_TRUE(refused);
    EXPECT_EQ(*refused, "ERR role observers cannot takeoff; only the pilot moves the vehicle");
    // The pilot may, but flight control does not exist yet: said so, nothing invented.
    ASSERT_TRUE(pilot->sendLine("TAKEOFF 1.0"));
    const auto unsupported = pilot->readReply();
    ASSERT_TRUE(unsupported);
    EXPECT_EQ(unsupported->rfind("ERR unsupported TAKEOFF ", 0), 0u) << *unsupported;
    // Observers still get telemetry.
    EXPECT_GT(countTelemetry(*observer, 0.5).lines, 0);
}

TEST_F(OnboardDaemon, OverlongLineIsRefusedAndTheConnectionStaysUsable) {
    startDaemon();
    auto c = loggedIn(rllc::Role::Pilot);
    ASSERT_TRUE(c->sendLine("PING " + std::string(5000, 'x')));
    const auto err = c->readReply();
    ASSERT_TRUE(err);
    EXPECT_EQ(err->rfind("ERR toolong ", 0), 0u) << *err;
    ASSERT_TRUE(c->sendLine("PING after"));
    EXPECT_EQ(c->readReply(), "PONG after");
}

TEST_F(OnboardDaemon, MalformedAndUnknownLinesGetErrors) {
    startDaemon();
    auto c = loggedIn(rllc::Role::Pilot);
    ASSERT_TRUE(c->sendLine("PING  a"));  // double space
    auto r = c->readReply();
    ASSERT_TRUE(r);
    EXPECT_EQ(r->rfind("ERR syntax ", 0), 0u) << *r;
    ASSERT_TRUE(c->sendLine("FLY 1 2"));
    r = c->readReply();
    ASSERT_TRUE(r);
    EXPECT_EQ(r->rfind("ERR unknown ", 0), 0u) << *r;
    ASSERT_TRUE(c->sendLine("TEL x=1"));  // a server-only verb
    r = c->readReply();
    ASSERT_TRUE(r);
    EXPECT_EQ(r->rfind("ERR syntax ", 0), 0u) << *r;
    ASSERT_TRUE(c->sendLine("PING ok"));
    EXPECT_EQ(c->readReply(), "PONG ok");
}

TEST_F(OnboardDaemon, StatusListsComponentsWithStateAndRate) {
    startDaemon();
    auto pilot = loggedIn(rllc::Role::Pilot);
    auto c = loggedIn(rllc::Role::Observer);  // STATUS is for everyone
    ASSERT_TRUE(c->sendLine("STATUS"));
    std::vector<std::string> components;
    std::optional<std::string> ok;
    for (int i = 0; i < 20; ++i) {
        const auto line = c->readReply();
        ASSERT_TRUE(line);
        if (line->rfind("STAT ", 0) == 0) {
            const auto parsed = rllc::parseLine(*line);
            ASSERT_TRUE(parsed.ok()) << *line;
            std::string error;
            const auto kv = rllc::parseKeyValues(parsed.message->args, 1, &error);
            ASSERT_TRUE(kv) << error;
            EXPECT_TRUE(kv->get("state")) << *line;
            EXPECT_TRUE(kv->number("rate_hz")) << *line;
            components.push_back(parsed.message->args.at(0));
            continue;
        }
        ok = line;
        break;
    }
    ASSERT_TRUE(ok);
    EXPECT_EQ(*ok, "OK STATUS " + std::to_string(components.size()));
    for (const char* name : {"server", "telemetry", "messenger", "vehicle"}) {
        EXPECT_NE(std::find(components.begin(), components.end(), name), components.end()) << name;
    }
}

TEST_F(OnboardDaemon, MessageBacklogIsDeliveredAfterLogin) {
    startDaemon();
    // Connect only after the start-up: the messages come from the backlog.
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    auto c = loggedIn(rllc::Role::Pilot);
    ASSERT_TRUE(c->sendLine("PING sync"));
    ASSERT_EQ(c->readReply(), "PONG sync");
    const auto& msgs = c->skippedMsg();
    auto has = [&](const std::string& line) {
        return std::find(msgs.begin(), msgs.end(), line) != msgs.end();
    };
    EXPECT_TRUE(has("MSG info Server Start-Up - Starting RLLC Server"));
    EXPECT_TRUE(has("MSG info Server Start-Up - Starting Messenger"));
    EXPECT_TRUE(has("MSG info Server Server Started on port " + std::to_string(port)));
    for (const auto& m : msgs) {
        std::string error;
        EXPECT_TRUE(rllc::logMessageFromMessage(*rllc::parseLine(m).message, &error)) << m;
    }
}

TEST_F(OnboardDaemon, WithoutSimTheVehicleIsReportedIdleAndFaultNeedsTheSimulator) {
    startDaemon();
    auto c = loggedIn(rllc::Role::Pilot);
    ASSERT_TRUE(c->sendLine("PING sync"));
    ASSERT_EQ(c->readReply(), "PONG sync");
    bool warned = false;
    for (const auto& m : c->skippedMsg()) {
        if (m.rfind("MSG warning Vehicle No simulator (--sim) and no vehicle drivers", 0) == 0) {
            warned = true;
        }
    }
    EXPECT_TRUE(warned);
    const TelCount tel = countTelemetry(*c, 0.5);
    ASSERT_TRUE(tel.last);
    EXPECT_EQ(tel.last->mode, "landed");
    EXPECT_EQ(tel.last->extra.get("source"), "none");
    ASSERT_TRUE(c->sendLine("FAULT sonar timeout"));
    const auto reply = c->readReply();
    ASSERT_TRUE(reply);
    EXPECT_EQ(reply->rfind("ERR state ", 0), 0u) << *reply;
}

TEST_F(OnboardDaemon, UnknownScenarioExitsWithTwoAndSaysWhichExist) {
    daemon = std::make_unique<DaemonProcess>();
    ASSERT_TRUE(daemon->start(
        kBinary, {"--listen", "127.0.0.1:0", "--key-file", dir.file("rllc.key"), "--sim", "office"},
        dir.file("stderr.txt")));
    EXPECT_EQ(daemon->waitForExit(10.0), 2);
    const std::string err = daemon->stderrText();
    EXPECT_NE(err.find("unknown scenario 'office'"), std::string::npos) << err;
    EXPECT_NE(err.find("arena"), std::string::npos) << err;
}

TEST_F(OnboardDaemon, SimulatorDrivesTelemetryFromItsSensors) {
    startDaemon({"--sim", "arena", "--seed", "7"});
    auto c = loggedIn(rllc::Role::Pilot);
    const TelCount tel = countTelemetry(*c, 1.0);
    ASSERT_TRUE(tel.last);
    EXPECT_GE(tel.lines, 20);
    EXPECT_EQ(tel.bad, 0);
    EXPECT_EQ(tel.last->mode, "landed");
    EXPECT_EQ(tel.last->extra.get("source"), "sim");
    const auto est = tel.last->extra.get("est");
    ASSERT_TRUE(est);
    EXPECT_TRUE(*est == "slam" || *est == "coasting") << *est;
    // PieEye's slices and where each comes from: ahead the scan; behind, the UTM-30LX's blind
    // 90° (slices 15 and 16 are centred 174° and 186° from the nose), the map or nothing.
    const auto src = tel.last->extra.get("pie_src");
    ASSERT_TRUE(src);
    ASSERT_EQ(src->size(), 31u) << *src;
    EXPECT_EQ(src->find_first_not_of("smu"), std::string::npos) << *src;
    EXPECT_EQ((*src)[0], 's') << *src;
    EXPECT_NE((*src)[15], 's') << *src;
    EXPECT_NE((*src)[16], 's') << *src;
    const auto mode = tel.last->extra.get("pie_mode");
    ASSERT_TRUE(mode);
    EXPECT_TRUE(*mode == "clear" || *mode == "centre" || *mode == "stop" || *mode == "push")
        << *mode;
    // Sitting on the take-off mark: the vehicle centre is above the floor, level within noise.
    const auto gt_z = tel.last->extra.number("gt_z");
    ASSERT_TRUE(gt_z);
    EXPECT_GT(*gt_z, 0.1);
    EXPECT_LT(*gt_z, 1.0);
    EXPECT_LT(std::abs(tel.last->roll), 2.0);
    EXPECT_LT(std::abs(tel.last->pitch), 2.0);
    EXPECT_GT(tel.last->battery, 90.0);
    EXPECT_GT(tel.last_t, tel.first_t);  // simulated time advances

    ASSERT_TRUE(c->sendLine("STATUS sim"));
    const auto stat = c->readReply();
    ASSERT_TRUE(stat);
    EXPECT_EQ(stat->rfind("STAT sim state=ok ", 0), 0u) << *stat;
    EXPECT_NE(stat->find("scenario=arena"), std::string::npos) << *stat;
    EXPECT_NE(stat->find("seed=7"), std::string::npos) << *stat;
    EXPECT_EQ(c->readReply(), "OK STATUS 1");
}

TEST_F(OnboardDaemon, FaultCommandInjectsSimulatorFaultsForThePilotOnly) {
    startDaemon({"--sim", "arena"});
    auto pilot = loggedIn(rllc::Role::Pilot);
    auto observer = loggedIn(rllc::Role::Observer);

    ASSERT_TRUE(observer->sendLine("FAULT sonar timeout"));
    auto reply = observer->readReply();
    ASSERT_TRUE(reply);
    EXPECT_EQ(reply->rfind("ERR role ", 0), 0u) << *reply;

    ASSERT_TRUE(pilot->sendLine("FAULT radar timeout"));
    reply = pilot->readReply();
    ASSERT_TRUE(reply);
    EXPECT_EQ(reply->rfind("ERR range unknown sensor 'radar'", 0), 0u) << *reply;
    ASSERT_TRUE(pilot->sendLine("FAULT sonar melt"));
    reply = pilot->readReply();
    ASSERT_TRUE(reply);
    EXPECT_EQ(reply->rfind("ERR range unknown fault kind 'melt'", 0), 0u) << *reply;

    ASSERT_TRUE(pilot->sendLine("FAULT sonar timeout"));
    EXPECT_EQ(pilot->readReply(), "OK FAULT sonar timeout");
    // The simulator announces the fault when it becomes active, to every client.
    bool announced = false;
    const auto end = SteadyClock::now() + std::chrono::seconds(5);
    while (!announced && SteadyClock::now() < end) {
        const auto line = observer->readLine(1.0);
        if (line && line->rfind("MSG warning Sim ", 0) == 0 &&
            line->find("sonar") != std::string::npos) {
            announced = true;
        }
    }
    EXPECT_TRUE(announced);
    ASSERT_TRUE(pilot->sendLine("FAULT sonar clear"));
    EXPECT_EQ(pilot->readReply(), "OK FAULT sonar clear");
}

TEST_F(OnboardDaemon, ScanStreamDeliversFullResolutionScansToSubscribersOnly) {
    startDaemon({"--sim", "arena"});
    auto subscriber = loggedIn(rllc::Role::Pilot);
    auto other = loggedIn(rllc::Role::Observer);
    ASSERT_TRUE(subscriber->sendLine("STREAM lidar on"));
    auto reply = subscriber->readReply();
    ASSERT_TRUE(reply);
    EXPECT_EQ(reply->rfind("ERR range ", 0), 0u) << *reply;
    ASSERT_TRUE(subscriber->sendLine("STREAM scan on"));
    EXPECT_EQ(subscriber->readReply(), "OK STREAM scan on");

    std::optional<rllc::ScanLine> scan;
    int scans = 0;
    const auto end = SteadyClock::now() + std::chrono::seconds(2);
    while (SteadyClock::now() < end) {
        const auto line = subscriber->readLine(1.0);
        if (!line || line->rfind("SCAN ", 0) != 0) continue;
        std::string error;
        scan = rllc::scanFromMessage(*rllc::parseLine(*line).message, &error);
        ASSERT_TRUE(scan) << error;
        ++scans;
    }
    EXPECT_GE(scans, 5);  // 10 Hz for 2 s, with slack for a busy machine
    ASSERT_TRUE(scan);
    EXPECT_EQ(scan->ranges.size(), 1080u);
    EXPECT_NEAR(scan->first, -135.0, 1e-6);
    EXPECT_NEAR(scan->step, 0.25, 1e-6);
    // In the closed arena hall most beams return.
    int returns = 0;
    for (const float r : scan->ranges)
        returns += std::isnan(r) ? 0 : 1;
    EXPECT_GT(returns, 540);

    // The observer did not subscribe: it sees TEL but no SCAN.
    bool other_got_scan = false;
    const auto end2 = SteadyClock::now() + std::chrono::milliseconds(500);
    while (SteadyClock::now() < end2) {
        const auto line = other->readLine(0.5);
        if (line && line->rfind("SCAN ", 0) == 0) other_got_scan = true;
    }
    EXPECT_FALSE(other_got_scan);

    ASSERT_TRUE(subscriber->sendLine("STREAM scan off"));
    EXPECT_EQ(subscriber->readReply(), "OK STREAM scan off");
}

TEST_F(OnboardDaemon, ThePilotFliesTheSimulatedVehicleOverRllcAndTheMapStreams) {
    startDaemon({"--sim", "arena", "--speed", "4"});
    auto pilot = loggedIn(rllc::Role::Pilot);
    auto observer = loggedIn(rllc::Role::Observer);
    ASSERT_TRUE(observer->sendLine("TAKEOFF 1.0"));
    auto reply = observer->readReply();
    ASSERT_TRUE(reply);
    EXPECT_EQ(reply->rfind("ERR role ", 0), 0u) << *reply;
    ASSERT_TRUE(pilot->sendLine("ESTOP NOW"));
    reply = pilot->readReply();
    ASSERT_TRUE(reply);
    EXPECT_EQ(reply->rfind("ERR syntax ESTOP needs the literal word CONFIRM", 0), 0u) << *reply;
    ASSERT_TRUE(pilot->sendLine("GOTO 1 0 1"));
    reply = pilot->readReply();
    ASSERT_TRUE(reply);
    EXPECT_EQ(reply->rfind("ERR state ", 0), 0u) << *reply;  // not airborne
    ASSERT_TRUE(pilot->sendLine("STREAM map on"));
    EXPECT_EQ(pilot->readReply(), "OK STREAM map on");

    // The stack needs its first sensor data before it accepts a take-off.
    bool accepted = false;
    for (int i = 0; i < 50 && !accepted; ++i) {
        ASSERT_TRUE(pilot->sendLine("TAKEOFF 1.0"));
        reply = pilot->readReply();
        ASSERT_TRUE(reply);
        accepted = *reply == "OK TAKEOFF";
        if (!accepted) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    ASSERT_TRUE(accepted) << *reply;

    // The true height rises (ground truth, published apart) and the mode leaves `landed`.
    double gt_z = 0;
    std::string mode;
    int map_lines = 0;
    const auto end = SteadyClock::now() + std::chrono::seconds(20);
    while (SteadyClock::now() < end && gt_z < 1.0) {
        const auto line = pilot->readLine(1.0);
        if (!line) continue;
        if (line->rfind("MAP ", 0) == 0) {
            std::string error;
            EXPECT_TRUE(rllc::mapFromMessage(*rllc::parseLine(*line).message, &error)) << error;
            ++map_lines;
        }
        if (line->rfind("TEL ", 0) != 0) continue;
        const auto tel = rllc::telemetryFromMessage(*rllc::parseLine(*line).message, nullptr);
        ASSERT_TRUE(tel);
        gt_z = tel->extra.number("gt_z").value_or(0);
        mode = tel->mode;
    }
    EXPECT_GE(gt_z, 1.0) << "mode " << mode;
    EXPECT_NE(mode, "landed");
    EXPECT_GT(map_lines, 0);
    ASSERT_TRUE(pilot->sendLine("MAPSYNC 0"));
    std::optional<std::string> ok;
    for (int i = 0; i < 100000 && !(ok && ok->rfind("OK MAPSYNC ", 0) == 0); ++i) {
        ok = pilot->readReply();
        if (!ok) break;
    }
    ASSERT_TRUE(ok);
    EXPECT_EQ(ok->rfind("OK MAPSYNC ", 0), 0u) << *ok;
    ASSERT_TRUE(pilot->sendLine("LAND"));
    EXPECT_EQ(pilot->readReply(), "OK LAND");
}

// The first line starting with `prefix` within `timeout_s`; the lines before it go to `seen`.
std::optional<std::string> lineStarting(RllcTestClient& c, const std::string& prefix,
                                        double timeout_s,
                                        std::vector<std::string>* seen = nullptr) {
    const auto end = SteadyClock::now() + std::chrono::duration<double>(timeout_s);
    while (SteadyClock::now() < end) {
        const auto line = c.readLine(0.5);
        if (!line) continue;
        if (line->rfind(prefix, 0) == 0) return line;
        if (seen) seen->push_back(*line);
    }
    return std::nullopt;
}

// Waits until TEL says the vehicle holds within 0.2 m of (x, y, z) (its estimate).
bool holdsAt(RllcTestClient& c, double x, double y, double z, double timeout_s) {
    const auto end = SteadyClock::now() + std::chrono::duration<double>(timeout_s);
    while (SteadyClock::now() < end) {
        const auto line = c.readLine(0.5);
        if (!line || line->rfind("TEL ", 0) != 0) continue;
        const auto tel = rllc::telemetryFromMessage(*rllc::parseLine(*line).message, nullptr);
        if (tel && tel->mode == "hold" && std::hypot(tel->x - x, tel->y - y, tel->z - z) < 0.2)
            return true;
    }
    return false;
}

// Issue 24 §3: the straight line from (0, -4) to (4, -4.3) passes 0.55 m from the column at
// (2, -5) (radius 0.3): PLAN proposes a route around it, FOLLOW flies it, the map stream says
// what became of it; a HOLD cancels a route, and only the newest proposed one can be flown.
TEST_F(OnboardDaemon, ThePilotPlansARouteAroundAColumnAndFliesIt) {
    startDaemon({"--sim", "arena", "--speed", "4"});
    auto pilot = loggedIn(rllc::Role::Pilot);
    auto observer = loggedIn(rllc::Role::Observer);
    ASSERT_TRUE(pilot->sendLine("STREAM map on"));
    ASSERT_TRUE(lineStarting(*pilot, "OK STREAM", 5.0));
    std::optional<std::string> reply;
    bool accepted = false;
    for (int i = 0; i < 50 && !accepted; ++i) {
        ASSERT_TRUE(pilot->sendLine("TAKEOFF 1.5"));
        reply = lineStarting(*pilot, "", 5.0);  // the reply: nothing else is on yet but pushes
        while (reply && (reply->rfind("TEL ", 0) == 0 || reply->rfind("MSG ", 0) == 0 ||
                         reply->rfind("MAP ", 0) == 0))
            reply = lineStarting(*pilot, "", 5.0);
        ASSERT_TRUE(reply);
        accepted = *reply == "OK TAKEOFF";
        if (!accepted) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    ASSERT_TRUE(accepted) << *reply;
    ASSERT_TRUE(holdsAt(*pilot, 0, 0, 1.5, scaledSeconds(20)));
    ASSERT_TRUE(pilot->sendLine("GOTO 0 -4 1.5"));
    ASSERT_TRUE(lineStarting(*pilot, "OK GOTO", 5.0));
    ASSERT_TRUE(holdsAt(*pilot, 0, -4, 1.5, scaledSeconds(20)));

    ASSERT_TRUE(pilot->sendLine("PLAN 100 0 1.5"));
    EXPECT_EQ(lineStarting(*pilot, "ERR ", 5.0), "ERR range outside geofence");

    ASSERT_TRUE(pilot->sendLine("PLAN 4 -4.3 1.5"));
    std::vector<std::string> seen;
    const auto ok = lineStarting(*pilot, "OK PLAN", 10.0, &seen);
    ASSERT_TRUE(ok);
    EXPECT_NE(ok->find(" straight=no "), std::string::npos) << *ok;
    const auto proposed = std::find_if(
        seen.begin(), seen.end(), [](const std::string& l) { return l.rfind("ROUTE ", 0) == 0; });
    ASSERT_NE(proposed, seen.end()) << "a ROUTE line comes before OK PLAN";
    std::string error;
    const auto route = rllc::routeFromMessage(*rllc::parseLine(*proposed).message, &error);
    ASSERT_TRUE(route) << error;
    EXPECT_EQ(route->state, rllc::RouteState::Proposed);
    ASSERT_GE(route->points.size(), 3u) << *proposed;
    EXPECT_NEAR(route->points.front()[1], -4.0, 0.2);
    EXPECT_EQ(route->points.back()[0], 4.0);
    EXPECT_EQ(route->points.back()[1], -4.3);
    const std::string id = std::to_string(route->id);

    ASSERT_TRUE(observer->sendLine("FOLLOW " + id));
    const auto refused = lineStarting(*observer, "ERR ", 5.0);
    ASSERT_TRUE(refused);
    EXPECT_EQ(refused->rfind("ERR role ", 0), 0u) << *refused;
    ASSERT_TRUE(pilot->sendLine("FOLLOW 999"));
    EXPECT_EQ(lineStarting(*pilot, "ERR ", 5.0), "ERR range no proposed route 999");

    // Flown, then held: the route is cancelled and cannot be flown again.
    ASSERT_TRUE(pilot->sendLine("FOLLOW " + id));
    const auto followed = lineStarting(*pilot, "OK FOLLOW", 5.0);
    ASSERT_TRUE(followed);
    EXPECT_EQ(*followed, "OK FOLLOW legs=" + std::to_string(route->points.size() - 1));
    ASSERT_TRUE(lineStarting(*pilot, "ROUTE " + id + " flying ", 5.0));
    ASSERT_TRUE(pilot->sendLine("HOLD"));
    ASSERT_TRUE(lineStarting(*pilot, "ROUTE " + id + " cancelled ", 5.0));
    ASSERT_TRUE(pilot->sendLine("FOLLOW " + id));
    EXPECT_EQ(lineStarting(*pilot, "ERR ", 5.0), "ERR range no proposed route " + id);

    // Planned again from where it holds, and flown to the end.
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    ASSERT_TRUE(pilot->sendLine("PLAN 4 -4.3 1.5"));
    const auto again = lineStarting(*pilot, "OK PLAN id=", 10.0);
    ASSERT_TRUE(again);
    const std::string id2 = again->substr(11, again->find(' ', 11) - 11);
    EXPECT_NE(id2, id);
    ASSERT_TRUE(pilot->sendLine("FOLLOW " + id2));
    ASSERT_TRUE(lineStarting(*pilot, "OK FOLLOW", 5.0));
    ASSERT_TRUE(lineStarting(*pilot, "ROUTE " + id2 + " done ", scaledSeconds(40)));
    EXPECT_TRUE(holdsAt(*pilot, 4, -4.3, 1.5, scaledSeconds(10)));
    ASSERT_TRUE(pilot->sendLine("LAND"));
}

TEST_F(OnboardDaemon, HeadlessMissionFliesAndWritesItsReport) {
    daemon = std::make_unique<DaemonProcess>();
    const std::string report = dir.file("report.json");
    ASSERT_TRUE(daemon->start(
        kBinary,
        {"--key-file", dir.file("rllc.key"), "--sim", "arena", "--seed", "3", "--speed", "max",
         "--headless", "--mission", KESTREL_TEST_MISSION_DIR "/hop.rllc", "--report", report,
         "--blackbox", dir.file("blackbox")},
        dir.file("stderr.txt")));
    const auto rc = daemon->waitForExit(scaledSeconds(110.0));  // --speed max: as fast as the build
    ASSERT_TRUE(rc) << "the mission did not end; stderr: " << daemon->stderrText();
    EXPECT_EQ(*rc, 0) << daemon->stdoutText() << daemon->stderrText();
    std::ifstream in(report);
    const std::string json((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    // The flight's black-box log is there, complete.
    std::vector<fs::path> logs;
    for (const auto& e : fs::directory_iterator(dir.file("blackbox"))) {
        if (e.path().extension() == ".kbb") logs.push_back(e.path());
    }
    ASSERT_EQ(logs.size(), 1u);  // one file: the recorder finished it at the clean exit
    EXPECT_FALSE(fs::exists(logs[0].string() + "-wal"));
    EXPECT_GT(fs::file_size(logs[0]), 100000u);
    EXPECT_NE(daemon->stderrText().find("black box " + logs[0].string()), std::string::npos);
    for (const char* key : {"\"completed\": true", "\"flight_time_s\"", "\"rmse_target_m\"",
                            "\"max_drift_m\"", "\"slam_ate_rmse_m\"", "\"slam_update_ms_median\"",
                            "\"slam_update_ms_p99\"", "\"collisions\": 0", "\"failsafes\""}) {
        EXPECT_NE(json.find(key), std::string::npos) << key << " in " << json;
    }
    // Valid JSON, and a flight that flew with SLAM fixes has every figure measured: numbers,
    // not the null of a figure without its samples.
    const auto j = nlohmann::json::parse(json);
    for (const char* key : {"flight_time_s", "rmse_target_m", "max_drift_m", "rmse_calculated_m",
                            "slam_ate_rmse_m", "slam_heading_error_deg", "slam_update_ms_median",
                            "realtime_factor", "battery_end_percent"})
        EXPECT_TRUE(j.at(key).is_number()) << key << " in " << json;
    EXPECT_EQ(j.at("sensors"), "simple");  // the built-in arena's models
}

// --sensors honest flies the built-in arena with the honest models, and the report says so.
TEST_F(OnboardDaemon, SensorsHonestIsWhatTheReportSaysWasFlown) {
    daemon = std::make_unique<DaemonProcess>();
    const std::string report = dir.file("report.json");
    ASSERT_TRUE(
        daemon->start(kBinary,
                      {"--key-file", dir.file("rllc.key"), "--sim", "arena", "--sensors", "honest",
                       "--speed", "max", "--headless", "--mission",
                       KESTREL_TEST_MISSION_DIR "/hop.rllc", "--report", report, "--no-blackbox"},
                      dir.file("stderr.txt")));
    const auto rc = daemon->waitForExit(scaledSeconds(110.0));
    ASSERT_TRUE(rc) << "the mission did not end; stderr: " << daemon->stderrText();
    EXPECT_EQ(*rc, 0) << daemon->stderrText();
    std::ifstream in(report);
    const auto j = nlohmann::json::parse(in);
    EXPECT_EQ(j.at("sensors"), "honest");
    EXPECT_EQ(j.at("completed"), true);
    EXPECT_NE(daemon->stderrText().find("sensors honest"), std::string::npos)
        << daemon->stderrText();
}

TEST_F(OnboardDaemon, SonarBackDuringABlindLandingTheMissionStillLands) {
    daemon = std::make_unique<DaemonProcess>();
    const std::string report = dir.file("report.json");
    ASSERT_TRUE(daemon->start(
        kBinary,
        {"--key-file", dir.file("rllc.key"), "--sim", "arena", "--seed", "1", "--speed", "max",
         "--headless", "--mission", KESTREL_TEST_MISSION_DIR "/sonar-back.rllc", "--report", report,
         "--no-blackbox"},
        dir.file("stderr.txt")));
    const auto rc = daemon->waitForExit(scaledSeconds(110.0));  // --speed max: as fast as the build
    ASSERT_TRUE(rc) << "the mission did not end; stderr: " << daemon->stderrText();
    std::ifstream in(report);
    const std::string json((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    // Landed within the mission's 30 s tail, not after an endless hover and a dead battery.
    EXPECT_NE(json.find("\"completed\": true"), std::string::npos) << json;
    EXPECT_NE(json.find("\"collisions\": 0"), std::string::npos) << json;
    EXPECT_NE(daemon->stderrText().find("landed: motors off"), std::string::npos)
        << daemon->stderrText();
}

TEST_F(OnboardDaemon, BadMissionFileExitsWithTwoAndNamesTheLine) {
    std::ofstream(dir.file("bad.rllc")) << "TAKEOFF 1\nGOTO 1 2\n";
    daemon = std::make_unique<DaemonProcess>();
    ASSERT_TRUE(daemon->start(kBinary,
                              {"--key-file", dir.file("rllc.key"), "--sim", "arena", "--headless",
                               "--mission", dir.file("bad.rllc")},
                              dir.file("stderr.txt")));
    EXPECT_EQ(daemon->waitForExit(10.0), 2);
    EXPECT_NE(daemon->stderrText().find("bad.rllc:2: GOTO expects 3 to 4 fields"),
              std::string::npos)
        << daemon->stderrText();
}

TEST_F(OnboardDaemon, SpeedIsReportedInStatus) {
    // How fast "max" runs is a benchmark figure (README), not a test; the pacing itself is
    // tested in SimPacer.* without a clock.
    startDaemon({"--sim", "arena", "--speed", "max"});
    auto c = loggedIn(rllc::Role::Pilot);
    ASSERT_TRUE(c->sendLine("STATUS sim"));
    const auto stat = c->readReply();
    ASSERT_TRUE(stat);
    EXPECT_NE(stat->find(" speed=max"), std::string::npos) << *stat;
    EXPECT_NE(stat->find(" realtime_factor="), std::string::npos) << *stat;
}

TEST_F(OnboardDaemon, QuitIsAnsweredThenTheServerCloses) {
    startDaemon();
    auto c = loggedIn(rllc::Role::Pilot);
    ASSERT_TRUE(c->sendLine("QUIT"));
    EXPECT_EQ(c->readReply(), "OK QUIT");
    EXPECT_TRUE(c->waitForClose(5.0));
}

TEST_F(OnboardDaemon, SlowClientDoesNotStallOthersAndIsDisconnected) {
    startDaemon();
    auto good = loggedIn(rllc::Role::Pilot);
    // The good client's telemetry without the flood: what the flood must not take away. (An
    // absolute rate would measure the build: a sanitizer build sends fewer TEL lines anyway.)
    const TelCount quiet = countTelemetry(*good, 2.0);
    ASSERT_GE(quiet.lines, 10) << "TEL lines to the good client in 2 s before the flood";
    // The slow client logs in, then never reads again (tiny receive buffer) while asking for
    // big replies: its output queue fills up and the daemon must drop it, not wait for it.
    auto slow = std::make_unique<RllcTestClient>();
    ASSERT_TRUE(slow->connect(port, 5.0, 4096));
    ASSERT_TRUE(slow->login(key).ok);
    std::atomic<bool> slow_cut{false};
    std::atomic<std::size_t> slow_bytes{0};
    // Bounded in bytes and time: 64 MiB is far beyond every buffer in the way. A send that makes
    // no progress for 2 s counts as the cut (the daemon no longer reads); both waits scale with
    // the build (a sanitizer build reads the flood several times slower), what is asserted not.
    const double send_timeout_s = scaledSeconds(2.0);
    const auto flood_for = std::chrono::duration_cast<SteadyClock::duration>(
        std::chrono::duration<double>(scaledSeconds(20.0)));
    std::thread flooder([&] {
        const std::string ping = "PING " + std::string(4000, 'p') + "\n";
        const auto end = SteadyClock::now() + flood_for;
        while (slow_bytes < (64u << 20) && SteadyClock::now() < end) {
            if (!slow->sendRaw(ping, send_timeout_s)) {
                slow_cut = true;
                return;
            }
            slow_bytes += ping.size();
        }
    });
    const TelCount tel = countTelemetry(*good, 2.0);
    flooder.join();
    EXPECT_GE(tel.lines, quiet.lines * 4 / 5)
        << "TEL lines to the good client in 2 s during the flood, " << quiet.lines << " before";
    EXPECT_TRUE(slow_cut) << "the slow client was never disconnected after " << slow_bytes
                          << " bytes";
    ASSERT_TRUE(good->sendLine("PING still"));
    EXPECT_EQ(good->readReply(), "PONG still");
    // Either guard may cut it first: the output queue's cap (replies pile up faster than the
    // client reads) or the stall timeout (no write progress while TEL lines are being dropped),
    // which wins when the daemon itself runs slowly (a sanitizer build).
    const std::string err = daemon->stderrText();
    EXPECT_TRUE(err.find("is too slow") != std::string::npos ||
                err.find("made no write progress") != std::string::npos)
        << err;
}

TEST_F(OnboardDaemon, KeyFileReadableByOthersIsRefused) {
    ASSERT_EQ(::chmod(dir.file("rllc.key").c_str(), 0644), 0);
    DaemonProcess d;
    ASSERT_TRUE(d.start(kBinary, {"--listen", "127.0.0.1:0", "--key-file", dir.file("rllc.key")},
                        dir.file("stderr.txt")));
    EXPECT_EQ(d.waitForExit(10.0), 2);
    const std::string err = d.stderrText();
    EXPECT_NE(err.find(dir.file("rllc.key")), std::string::npos) << err;
    EXPECT_NE(err.find("0644"), std::string::npos) << err;
    EXPECT_EQ(d.stdoutText().find("listening"), std::string::npos);
}

TEST_F(OnboardDaemon, MissingKeyFileIsCreatedPrivately) {
    const std::string key_path = dir.file("new/dir/rllc.key");
    DaemonProcess d;
    ASSERT_TRUE(d.start(kBinary,
                        {"--listen", "127.0.0.1:0", "--key-file", key_path, "--duration", "0.2"},
                        dir.file("stderr.txt")));
    ASSERT_TRUE(d.waitForListening());
    EXPECT_EQ(d.waitForExit(10.0), 0) << d.stderrText();
    struct stat st {};
    ASSERT_EQ(::stat(key_path.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0600u);
    ASSERT_EQ(::stat(dir.file("new/dir").c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0700u);
    const auto loaded = rllc::loadKeyFile(key_path, false);
    ASSERT_TRUE(loaded.ok) << loaded.error;
    EXPECT_GE(loaded.key.size(), 32u);
}

TEST_F(OnboardDaemon, DurationEndsTheDaemonWithASummary) {
    DaemonProcess d;
    ASSERT_TRUE(d.start(
        kBinary,
        {"--listen", "127.0.0.1:0", "--key-file", dir.file("rllc.key"), "--duration", "1.5"},
        dir.file("stderr.txt")));
    const auto p = d.waitForListening();
    ASSERT_TRUE(p);
    RllcTestClient c;
    ASSERT_TRUE(c.connect(*p));
    ASSERT_TRUE(c.login(key).ok);
    ASSERT_TRUE(c.sendLine("PING x"));
    ASSERT_EQ(c.readReply(), "PONG x");
    EXPECT_TRUE(c.waitForClose(10.0));  // the daemon closes its clients when it ends
    EXPECT_EQ(d.waitForExit(10.0), 0);
    const std::string err = d.stderrText();
    EXPECT_NE(err.find("summary: ran 1.5 s"), std::string::npos) << err;
    EXPECT_NE(err.find("clients served: 1"), std::string::npos) << err;
    EXPECT_NE(err.find("commands handled: 1"), std::string::npos) << err;
}

TEST_F(OnboardDaemon, SigtermShutsDownCleanly) {
    startDaemon();
    daemon->signal(SIGTERM);
    EXPECT_EQ(daemon->waitForExit(10.0), 0);
    EXPECT_NE(daemon->stderrText().find("(SIGTERM)"), std::string::npos);
}

TEST_F(OnboardDaemon, BadOptionExitsWithTwo) {
    DaemonProcess d;
    ASSERT_TRUE(d.start(kBinary, {"--telemetry-hz", "5"}, dir.file("stderr.txt")));
    EXPECT_EQ(d.waitForExit(10.0), 2);
    EXPECT_NE(d.stderrText().find("--telemetry-hz"), std::string::npos);
}

// ---- Safety (issue 5 §7): pre-flight checklist, link loss, Table 5.2 faults, low battery ----

// Reads `client`'s lines until `done(line)` holds or `timeout_s` of wall time pass; every MSG
// line seen is kept in `msgs`, the last TEL in `tel`.
struct LineWatch {
    std::vector<std::string> msgs;
    std::optional<rllc::Telemetry> tel;
    std::size_t absorbed = 0;  // of the client's skippedMsg() (MSGs readReply() passed over)

    void absorb(const RllcTestClient& client) {
        const auto& skipped = client.skippedMsg();
        for (; absorbed < skipped.size(); ++absorbed)
            msgs.push_back(skipped[absorbed]);
    }
    // `timeout_s` is a normal build's: the wait scales with the build (test_time_scale.h), as
    // the simulated flight it waits for runs slower under sanitizers.
    bool until(RllcTestClient& client, double timeout_s,
               const std::function<bool(const std::string&)>& done) {
        absorb(client);
        const auto end =
            SteadyClock::now() + std::chrono::duration_cast<SteadyClock::duration>(
                                     std::chrono::duration<double>(scaledSeconds(timeout_s)));
        while (SteadyClock::now() < end) {
            const auto line = client.readLine(0.5);
            if (!line) continue;
            if (line->rfind("MSG ", 0) == 0) msgs.push_back(*line);
            if (line->rfind("TEL ", 0) == 0) {
                const auto parsed = rllc::parseLine(*line);
                if (parsed.ok()) tel = rllc::telemetryFromMessage(*parsed.message, nullptr);
            }
            if (done(*line)) return true;
        }
        return false;
    }
    bool untilMode(RllcTestClient& client, double timeout_s, const std::string& mode) {
        return until(client, timeout_s,
                     [&](const std::string&) { return tel && tel->mode == mode; });
    }
    // The first MSG starting with `prefix`, seen before or within `timeout_s`.
    std::optional<std::string> untilMsg(RllcTestClient& client, double timeout_s,
                                        const std::string& prefix) {
        absorb(client);
        if (auto m = find(prefix)) return m;
        std::optional<std::string> hit;
        until(client, timeout_s, [&](const std::string& l) {
            if (l.rfind(prefix, 0) == 0) hit = l;
            return hit.has_value();
        });
        return hit;
    }
    std::optional<std::string> find(const std::string& prefix) const {
        for (const auto& m : msgs)
            if (m.rfind(prefix, 0) == 0) return m;
        return std::nullopt;
    }
    bool sawMsg(const std::string& prefix) const { return find(prefix).has_value(); }
    std::string msgText() const {
        std::string all;
        for (const auto& m : msgs)
            all += m + "\n";
        return all;
    }
};

class OnboardSafety : public OnboardDaemon {
  protected:
    // TAKEOFF until the checklist lets it through; the last reply.
    std::string takeOff(RllcTestClient& pilot, double height, double timeout_s = 20.0) {
        std::string reply;
        const auto end = SteadyClock::now() + std::chrono::duration_cast<SteadyClock::duration>(
                                                  std::chrono::duration<double>(timeout_s));
        while (SteadyClock::now() < end) {
            EXPECT_TRUE(pilot.sendLine("TAKEOFF " + rllc::formatNumber(height, 2)));
            reply = pilot.readReply().value_or("no reply");
            if (reply == "OK TAKEOFF") break;
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
        }
        return reply;
    }
    // Airborne at about `height` (ground truth), watched on `watcher`.
    void climbTo(RllcTestClient& watcher, LineWatch& w, double height) {
        ASSERT_TRUE(w.until(watcher, 40.0,
                            [&](const std::string&) {
                                return w.tel &&
                                       w.tel->extra.number("gt_z").value_or(0) > height - 0.1 &&
                                       w.tel->mode == "hold";
                            }))
            << "never reached " << height << " m; " << w.msgText();
    }
};

TEST_F(OnboardSafety, PreflightChecklistBlocksTakeoffUntilEverySensorIsHealthy) {
    startDaemon({"--sim", "arena", "--speed", "4", "--fault", "sonar:timeout:0"});
    auto pilot = loggedIn(rllc::Role::Pilot);
    LineWatch w;
    // The checklist waits for the sonar, and TAKEOFF says so.
    const auto not_ready =
        w.untilMsg(*pilot, 20.0, "MSG warning Safety CheckList - Not Good-to-Go: ");
    ASSERT_TRUE(not_ready) << w.msgText();
    EXPECT_NE(not_ready->find("sonar: no data"), std::string::npos) << *not_ready;
    ASSERT_TRUE(pilot->sendLine("TAKEOFF 1.0"));
    const auto refused = pilot->readReply();
    ASSERT_TRUE(refused);
    EXPECT_EQ(refused->rfind("ERR state preflight sonar: no data", 0), 0u) << *refused;
    ASSERT_TRUE(pilot->sendLine("FAULT sonar clear"));
    EXPECT_EQ(pilot->readReply(), "OK FAULT sonar clear");
    EXPECT_EQ(takeOff(*pilot, 1.0), "OK TAKEOFF");
    // The MSGs of the frames before the take-off may still be on their way (a loaded machine).
    ASSERT_TRUE(w.untilMsg(*pilot, 20.0, "MSG info Safety CheckList - Good-to-Go")) << w.msgText();
    // The seed's wording, every item listed.
    EXPECT_TRUE(w.sawMsg("MSG info Safety CheckList - Please wait. Testing all 7 registered items"))
        << w.msgText();
    for (const char* item : {"IMU", "LiDAR", "sonar", "barometer", "height", "SLAM", "battery"}) {
        EXPECT_TRUE(w.sawMsg(std::string("MSG info Safety CheckList - ") + item + ": ok"))
            << item << "\n"
            << w.msgText();
    }
    EXPECT_TRUE(w.sawMsg("MSG info Safety CheckList - Good-to-Go")) << w.msgText();
}

TEST_F(OnboardSafety, LinkLossHoldsAtOnceThenLandsAfterTheConfiguredTime) {
    startDaemon({"--sim", "arena", "--speed", "4", "--link-loss-land", "4"});
    auto pilot = loggedIn(rllc::Role::Pilot);
    auto observer = loggedIn(rllc::Role::Observer);
    ASSERT_EQ(takeOff(*pilot, 1.0), "OK TAKEOFF");
    LineWatch w;
    climbTo(*observer, w, 1.0);
    // A move in progress, then the pilot vanishes: the move is not continued.
    ASSERT_TRUE(pilot->sendLine("GOTO 4 0 1"));
    ASSERT_EQ(pilot->readReply(), "OK GOTO");
    pilot->close();
    ASSERT_TRUE(w.untilMsg(*observer, 10.0, "MSG warning Safety link lost: no pilot connected"))
        << w.msgText();
    ASSERT_TRUE(w.untilMode(*observer, 5.0, "hold")) << w.msgText();
    ASSERT_TRUE(w.untilMsg(*observer, 20.0, "MSG warning Safety link lost for 4 s: landing"))
        << w.msgText();
    ASSERT_TRUE(w.untilMode(*observer, 30.0, "landed")) << w.msgText();
    ASSERT_TRUE(w.tel);
    EXPECT_LT(w.tel->extra.number("gt_x").value_or(99), 2.0) << "the GOTO went on";
    EXPECT_LT(w.tel->extra.number("gt_z").value_or(99), 0.5);
}

TEST_F(OnboardSafety, SonarTimeoutInFlightDescendsUnderControlAndReinitialises) {
    startDaemon({"--sim", "arena", "--speed", "4"});
    auto pilot = loggedIn(rllc::Role::Pilot);
    ASSERT_EQ(takeOff(*pilot, 1.5), "OK TAKEOFF");
    LineWatch w;
    climbTo(*pilot, w, 1.5);
    ASSERT_TRUE(pilot->sendLine("FAULT sonar timeout"));
    const auto timeout = w.untilMsg(*pilot, 10.0, "MSG error Safety sonar timeout");
    ASSERT_TRUE(timeout) << w.msgText();
    EXPECT_NE(timeout->find("controlled descent"), std::string::npos) << *timeout;
    ASSERT_TRUE(w.untilMsg(*pilot, 10.0, "MSG warning Safety re-initialising the sonar (attempt"))
        << w.msgText();
    ASSERT_TRUE(w.untilMode(*pilot, 40.0, "landed")) << w.msgText();
    EXPECT_FALSE(w.sawMsg("MSG error Sim collision")) << w.msgText();
    ASSERT_TRUE(pilot->sendLine("FAULT sonar clear"));
    ASSERT_TRUE(w.untilMsg(*pilot, 10.0, "MSG info Safety sonar re-initialised")) << w.msgText();
}

TEST_F(OnboardSafety, LidarTimeoutHoldsAndReinitialises) {
    startDaemon({"--sim", "arena", "--speed", "4"});
    auto pilot = loggedIn(rllc::Role::Pilot);
    ASSERT_EQ(takeOff(*pilot, 1.0), "OK TAKEOFF");
    LineWatch w;
    climbTo(*pilot, w, 1.0);
    ASSERT_TRUE(pilot->sendLine("GOTO 3 0 1"));
    ASSERT_EQ(pilot->readReply(), "OK GOTO");
    ASSERT_TRUE(pilot->sendLine("FAULT lidar timeout"));
    ASSERT_TRUE(w.untilMsg(*pilot, 10.0, "MSG error Safety LiDAR timeout")) << w.msgText();
    ASSERT_TRUE(w.untilMode(*pilot, 5.0, "hold")) << w.msgText();
    ASSERT_TRUE(w.untilMsg(*pilot, 10.0, "MSG warning Safety re-initialising the LiDAR (attempt"))
        << w.msgText();
    ASSERT_TRUE(pilot->sendLine("FAULT lidar clear"));
    ASSERT_TRUE(w.untilMsg(*pilot, 10.0, "MSG info Safety LiDAR re-initialised")) << w.msgText();
    ASSERT_TRUE(pilot->sendLine("LAND"));
    ASSERT_TRUE(w.untilMode(*pilot, 40.0, "landed")) << w.msgText();
}

TEST_F(OnboardSafety, OrientationSensorTimeoutLevelsTheTrimAndReinitialises) {
    startDaemon({"--sim", "arena", "--speed", "2"});
    auto pilot = loggedIn(rllc::Role::Pilot);
    ASSERT_EQ(takeOff(*pilot, 1.5), "OK TAKEOFF");
    LineWatch w;
    climbTo(*pilot, w, 1.5);
    ASSERT_TRUE(pilot->sendLine("FAULT imu timeout"));
    ASSERT_TRUE(w.untilMsg(*pilot, 10.0, "MSG error Control IMU timeout: level trim"))
        << w.msgText();
    ASSERT_TRUE(w.untilMsg(*pilot, 5.0, "MSG error Safety orientation sensor timeout"))
        << w.msgText();
    ASSERT_TRUE(pilot->sendLine("FAULT imu clear"));
    ASSERT_TRUE(w.untilMsg(*pilot, 10.0, "MSG info Safety orientation sensor re-initialised"))
        << w.msgText();
    ASSERT_TRUE(pilot->sendLine("LAND"));
    ASSERT_TRUE(w.untilMode(*pilot, 40.0, "landed")) << w.msgText();
}

// Garbage from the LiDAR (NaN, far out of range, random: the simulator's FAULT lidar garbage):
// the frame check drops each scan as a broken device's, saying so, and the LiDAR watchdog's
// Table 5.2 response follows — hold, re-initialise — until the data is sane again. (Scans that
// are plausible but match nothing take the localisation-error path: INS only, then a new map;
// VehicleStackLocalisation.UnmatchedScansCoastOnTheImuThenStartANewMap.)
TEST_F(OnboardSafety, AbsurdLidarDataIsAMissingLidarHoldsAndReinitialises) {
    startDaemon({"--sim", "arena", "--speed", "4"});
    auto pilot = loggedIn(rllc::Role::Pilot);
    ASSERT_EQ(takeOff(*pilot, 1.0), "OK TAKEOFF");
    LineWatch w;
    climbTo(*pilot, w, 1.0);
    ASSERT_TRUE(pilot->sendLine("GOTO 3 0 1"));
    ASSERT_EQ(pilot->readReply(), "OK GOTO");
    ASSERT_TRUE(pilot->sendLine("FAULT lidar garbage"));
    ASSERT_TRUE(w.untilMsg(*pilot, 10.0, "MSG warning Sensors LiDAR dropped: ")) << w.msgText();
    ASSERT_TRUE(w.untilMsg(*pilot, 10.0, "MSG error Safety LiDAR timeout")) << w.msgText();
    ASSERT_TRUE(w.untilMode(*pilot, 5.0, "hold")) << w.msgText();
    ASSERT_TRUE(w.untilMsg(*pilot, 10.0, "MSG warning Safety re-initialising the LiDAR (attempt"))
        << w.msgText();
    ASSERT_TRUE(pilot->sendLine("FAULT lidar clear"));
    ASSERT_TRUE(w.untilMsg(*pilot, 10.0, "MSG info Safety LiDAR re-initialised")) << w.msgText();
    ASSERT_TRUE(pilot->sendLine("LAND"));
    ASSERT_TRUE(w.untilMode(*pilot, 40.0, "landed")) << w.msgText();
}

TEST_F(OnboardSafety, LowBatteryReturnsToTheTakeOffPointAndLands) {
    // 21 % at start, 20 % low: about 7 s of flight (5 Ah at 25 A). At 4x real time, divided by
    // the build's slowdown: SLAM keeps only the newest scan when it falls behind (realtime
    // timing), so a sanitizer build at 4x drifted 1.2 m on this flight (TSan).
    const std::string speed = rllc::formatNumber(4.0 / testTimeScale(), 3);
    startDaemon({"--sim", "arena", "--speed", speed, "--battery", "21.5", "--low-battery", "20"});
    auto pilot = loggedIn(rllc::Role::Pilot);
    ASSERT_EQ(takeOff(*pilot, 1.0), "OK TAKEOFF");
    LineWatch w;
    climbTo(*pilot, w, 1.0);
    ASSERT_TRUE(pilot->sendLine("GOTO 2.5 1 1"));
    ASSERT_EQ(pilot->readReply(), "OK GOTO");
    const auto low = w.untilMsg(*pilot, 60.0, "MSG warning Safety battery low (");
    ASSERT_TRUE(low) << w.msgText();
    EXPECT_NE(low->find("returning to the take-off point"), std::string::npos) << *low;
    ASSERT_TRUE(pilot->sendLine("GOTO 3 0 1"));  // the return is not the pilot's to cancel
    const auto refused = pilot->readReply();
    ASSERT_TRUE(refused);
    EXPECT_EQ(refused->rfind("ERR state battery low: returning to the take-off point", 0), 0u)
        << *refused;
    ASSERT_TRUE(w.untilMode(*pilot, 60.0, "landed")) << w.msgText();
    EXPECT_TRUE(w.sawMsg("MSG warning Safety battery low: over the take-off point, landing"))
        << w.msgText();
    ASSERT_TRUE(w.tel);
    // The vehicle lands where it believes the take-off point is, and that is where it is: SLAM
    // in real time (late fixes, dropped scans on a loaded machine) still localises to
    // centimetres (scripts/realtime-figures.py).
    EXPECT_LT(std::hypot(w.tel->x, w.tel->y), 0.4);
    EXPECT_LT(std::hypot(*w.tel->extra.number("gt_x"), *w.tel->extra.number("gt_y")), 0.4);
    // And a charge at the low level is refused for the next take-off, with the reason.
    ASSERT_TRUE(pilot->sendLine("TAKEOFF 1.0"));
    const auto again = pilot->readReply();
    ASSERT_TRUE(again);
    EXPECT_EQ(again->rfind("ERR state preflight battery: ", 0), 0u) << *again;
}

}  // namespace
}  // namespace kestrel::testing
