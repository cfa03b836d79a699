// `kestrel-onboard --sim arena --through-devices`: the simulator's LiDAR, IMU and sonar behind
// emulated devices on pseudo-terminals, read back through the real SCIP 2.0, Xbus and SRF02
// drivers (issue 18 §2), and the vehicle flown through an emulated PX4-like flight controller
// over MAVLink 2 (issue 19 §2). The real daemon flies in real time (≈ 20 s a flight): the short hop
// completes with no collision and RMSE from target ≤ 0.10 m; so it does again with byte-level
// damage on every device (bad checksums, split and merged frames, garbage), which the drivers
// drop and say; and a LiDAR unplugged for a second in the hover is a LiDAR timeout (hold on the
// IMU, Table 5.2) until the driver has reopened it and streams again, then the vehicle lands.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>

#include "daemon_process.h"
#include "kestrel/protocol/key_file.h"
#include "report_number.h"
#include "rllc_test_client.h"
#include "temp_dir.h"
#include "test_time_scale.h"

namespace kestrel::testing {
namespace {

struct Flight {
    int rc = -1;
    std::string report;
    std::string log;  // stderr
};

Flight fly(const TempDir& dir, const std::string& mission, std::vector<std::string> extra) {
    Flight f;
    const auto written = rllc::writeKeyFile(dir.file("rllc.key"), rllc::makeRandomKey());
    EXPECT_TRUE(written.ok) << written.error;
    std::vector<std::string> args = {"--key-file",
                                     dir.file("rllc.key"),
                                     "--sim",
                                     "arena",
                                     "--seed",
                                     "1",
                                     "--through-devices",
                                     "--headless",
                                     "--mission",
                                     std::string(KESTREL_TEST_MISSION_DIR "/") + mission,
                                     "--report",
                                     dir.file("report.json"),
                                     "--no-blackbox"};
    args.insert(args.end(), extra.begin(), extra.end());
    DaemonProcess daemon;
    EXPECT_TRUE(daemon.start(KESTREL_ONBOARD_BINARY, args, dir.file("stderr.txt")));
    const auto rc = daemon.waitForExit(scaledSeconds(90.0));
    f.log = daemon.stderrText();
    EXPECT_TRUE(rc) << "the mission did not end; stderr: " << f.log;
    if (rc) f.rc = *rc;
    std::ifstream in(dir.file("report.json"));
    f.report.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    return f;
}

TEST(ThroughDevices, TheHopFliesThroughTheRealDrivers) {
    TempDir dir("kestrel-through-devices");
    const Flight f = fly(dir, "hop.rllc", {});
    EXPECT_EQ(f.rc, 0) << f.log;
    ASSERT_FALSE(f.report.empty()) << f.log;
    EXPECT_NE(f.report.find("\"completed\": true"), std::string::npos) << f.report;
    EXPECT_EQ(number(f.report, "collisions"), 0) << f.report;
    EXPECT_LE(number(f.report, "rmse_target_m"), 0.10) << f.report;
    // Each device named as it identified itself, through its driver.
    EXPECT_NE(f.log.find("UTM-30LX"), std::string::npos) << f.log;
    EXPECT_NE(f.log.find("MTi-G-710"), std::string::npos) << f.log;
    EXPECT_NE(f.log.find("Emulated devices, read through the drivers"), std::string::npos) << f.log;
    // Flown through the emulated flight controller: OFFBOARD, armed, on Kestrel's targets.
    EXPECT_NE(f.log.find("engaged: armed in OFFBOARD"), std::string::npos) << f.log;
}

TEST(ThroughDevices, TheDriversRideOutDamagedBytes) {
    // Shorter than the LiDAR timeout (0.3 s, Table 5.2): a few scans lost, nothing more.
    TempDir dir("kestrel-through-devices-bytes");
    const Flight f =
        fly(dir, "hop.rllc",
            {"--device-fault", "lidar:corrupt:6:0.1", "--device-fault", "imu:split:6:2",
             "--device-fault", "imu:corrupt:9:0.05", "--device-fault", "sonar:garbage:7:2",
             "--device-fault", "lidar:merge:10:1", "--device-fault", "sonar:split:11:2",
             "--device-fault", "fc:corrupt:8:1"});
    EXPECT_EQ(f.rc, 0) << f.log;
    ASSERT_FALSE(f.report.empty()) << f.log;
    EXPECT_NE(f.report.find("\"completed\": true"), std::string::npos) << f.report;
    EXPECT_EQ(number(f.report, "collisions"), 0) << f.report;
    EXPECT_LE(number(f.report, "rmse_target_m"), 0.10) << f.report;
    // The damage was seen and said, not hidden.
    EXPECT_NE(f.log.find("LiDAR: MSG warning: reply dropped"), std::string::npos) << f.log;
}

TEST(ThroughDevices, AnUnpluggedLidarIsHeldThroughAndComesBack) {
    TempDir dir("kestrel-through-devices-unplug");
    const Flight f = fly(dir, "hover-and-land.rllc", {"--device-fault", "lidar:unplug:9:1"});
    EXPECT_EQ(f.rc, 0) << f.log;
    ASSERT_FALSE(f.report.empty()) << f.log;
    EXPECT_NE(f.report.find("\"completed\": true"), std::string::npos) << f.report;
    EXPECT_EQ(number(f.report, "collisions"), 0) << f.report;
    // The stack held on the IMU (Table 5.2), the driver reopened the port and streamed again.
    const auto timeout = f.log.find("LiDAR timeout");
    ASSERT_NE(timeout, std::string::npos) << f.log;
    const auto back = f.log.find("LiDAR: MSG info: UTM-30LX", timeout);
    EXPECT_NE(back, std::string::npos) << f.log;
    EXPECT_NE(f.report.find("lidar_timeout"), std::string::npos) << f.report;
}

// The flight controller's cable cut for 3 s in the hover: each side's failsafe. The flight
// controller hears no setpoints for 0.5 s and lands on its own (AUTO.LAND, then disarms);
// Kestrel sees the link closed, lands too, sends no further mission step, and fails the mission
// with the reason once down; when the link is back it reports the flight controller's own mode
// and does not switch it back to OFFBOARD.
TEST(ThroughDevices, TheFlightControllersCableCutInFlightEndsInBothFailsafes) {
    TempDir dir("kestrel-through-devices-fc-cut");
    const Flight f = fly(dir, "hover-and-land.rllc", {"--device-fault", "fc:unplug:6:3"});
    EXPECT_NE(f.rc, 0) << f.log;
    ASSERT_FALSE(f.report.empty()) << f.log;
    EXPECT_NE(f.report.find("\"completed\": false"), std::string::npos) << f.report;
    EXPECT_NE(f.report.find("actuator lost in flight"), std::string::npos) << f.report;
    EXPECT_EQ(number(f.report, "collisions"), 0) << f.report;
    EXPECT_NE(f.log.find("actuator lost in flight"), std::string::npos) << f.log;
    EXPECT_EQ(f.log.find("line 6: LAND"), std::string::npos) << "a mission step after the loss";
    EXPECT_NE(f.log.find("left OFFBOARD for AUTO.LAND"), std::string::npos) << f.log;
}

// A client sees the daemon through devices exactly as a simulated one, plus one STAT component
// per device with what its driver knows.
TEST(ThroughDevices, StatusNamesEachDeviceOverRllc) {
    TempDir dir("kestrel-through-devices-status");
    const std::string key = rllc::makeRandomKey();
    ASSERT_TRUE(rllc::writeKeyFile(dir.file("rllc.key"), key).ok);
    DaemonProcess daemon;
    ASSERT_TRUE(daemon.start(KESTREL_ONBOARD_BINARY,
                             {"--key-file", dir.file("rllc.key"), "--listen", "127.0.0.1:0",
                              "--sim", "arena", "--through-devices", "--no-blackbox"},
                             dir.file("stderr.txt")));
    const auto port = daemon.waitForListening(scaledSeconds(10.0));
    ASSERT_TRUE(port) << daemon.stderrText();
    RllcTestClient c;
    ASSERT_TRUE(c.connect(*port));
    const auto login = c.login(key);
    ASSERT_TRUE(login.ok) << login.error;
    // Until every driver has finished its handshake a device may still say link=connecting.
    std::string lidar, imu, sonar;
    for (int attempt = 0; attempt < 50; ++attempt) {
        ASSERT_TRUE(c.sendLine("STATUS"));
        lidar.clear(), imu.clear(), sonar.clear();
        while (true) {
            const auto line = c.readReply(scaledSeconds(5.0));
            ASSERT_TRUE(line) << daemon.stderrText();
            if (line->rfind("OK STATUS", 0) == 0) break;
            if (line->rfind("STAT lidar ", 0) == 0) lidar = *line;
            if (line->rfind("STAT imu ", 0) == 0) imu = *line;
            if (line->rfind("STAT sonar ", 0) == 0) sonar = *line;
        }
        const bool all_ok = lidar.find(" link=ok") != std::string::npos &&
                            imu.find(" link=ok") != std::string::npos &&
                            sonar.find(" link=ok") != std::string::npos &&
                            sonar.find(" samples=0 ") == std::string::npos;
        if (all_ok) break;
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    EXPECT_NE(lidar.find(" state=ok"), std::string::npos) << lidar;
    EXPECT_NE(lidar.find(" driver=scip2"), std::string::npos) << lidar;
    EXPECT_NE(lidar.find(" serial=H0000001"), std::string::npos) << lidar;
    EXPECT_NE(lidar.find(" last=1080_beams,_"), std::string::npos) << lidar;
    EXPECT_NE(imu.find(" driver=xbus"), std::string::npos) << imu;
    EXPECT_NE(imu.find(" model=MTi-G-710"), std::string::npos) << imu;
    EXPECT_NE(imu.find(" serial=037003F2"), std::string::npos) << imu;
    EXPECT_NE(sonar.find(" driver=srf02"), std::string::npos) << sonar;
    EXPECT_NE(sonar.find(" link=ok"), std::string::npos) << sonar;
    // A byte-level fault on demand: the sonar unplugged for 0.5 s is seen by its driver.
    ASSERT_TRUE(c.sendLine("FAULT sonar device-unplug 0 0.5"));
    EXPECT_EQ(c.readReply(), "OK FAULT sonar device-unplug at=0.000 duration=0.500");
    ASSERT_TRUE(c.sendLine("FAULT sonar device-melt"));
    const auto refused = c.readReply();
    ASSERT_TRUE(refused);
    EXPECT_EQ(refused->rfind("ERR range unknown fault 'melt'", 0), 0u) << *refused;
    ASSERT_TRUE(c.sendLine("FAULT sonar timeout 0 2"));
    EXPECT_EQ(c.readReply(), "ERR range a duration is for device faults (device-<kind>) only");
    bool reconnecting = false;
    for (int attempt = 0; attempt < 50 && !reconnecting; ++attempt) {
        ASSERT_TRUE(c.sendLine("STATUS sonar"));
        const auto line = c.readReply(scaledSeconds(5.0));
        ASSERT_TRUE(line);
        reconnecting = line->find(" link=reconnecting") != std::string::npos;
        EXPECT_EQ(c.readReply(), "OK STATUS 1");
        if (!reconnecting) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    EXPECT_TRUE(reconnecting) << daemon.stderrText();
    daemon.signal(SIGTERM);
    EXPECT_EQ(daemon.waitForExit(scaledSeconds(10.0)), 0) << daemon.stderrText();
}

// Real devices without a flight-controller link: the sensors run and report, TAKEOFF is refused
// with the reason, and a device that is not there is an error message, not a hang.
TEST(RealDevices, AMissingDeviceIsSaidAndTakeoffIsRefused) {
    TempDir dir("kestrel-real-devices");
    const std::string key = rllc::makeRandomKey();
    ASSERT_TRUE(rllc::writeKeyFile(dir.file("rllc.key"), key).ok);
    DaemonProcess daemon;
    ASSERT_TRUE(daemon.start(KESTREL_ONBOARD_BINARY,
                             {"--key-file", dir.file("rllc.key"), "--listen", "127.0.0.1:0",
                              "--imu", "xbus:" + dir.file("no-such-imu"), "--no-blackbox"},
                             dir.file("stderr.txt")));
    const auto port = daemon.waitForListening(scaledSeconds(10.0));
    ASSERT_TRUE(port) << daemon.stderrText();
    RllcTestClient c;
    ASSERT_TRUE(c.connect(*port));
    ASSERT_TRUE(c.login(key).ok);
    ASSERT_TRUE(c.sendLine("STATUS imu"));
    const auto stat = c.readReply(scaledSeconds(5.0));
    ASSERT_TRUE(stat);
    EXPECT_EQ(stat->rfind("STAT imu ", 0), 0u) << *stat;
    EXPECT_NE(stat->find(" endpoint=" + dir.file("no-such-imu")), std::string::npos) << *stat;
    EXPECT_EQ(c.readReply(), "OK STATUS 1");
    ASSERT_TRUE(c.sendLine("TAKEOFF 1.0"));
    const auto refused = c.readReply(scaledSeconds(5.0));
    ASSERT_TRUE(refused);
    EXPECT_EQ(refused->rfind("ERR ", 0), 0u) << *refused;
    daemon.signal(SIGTERM);
    EXPECT_EQ(daemon.waitForExit(scaledSeconds(10.0)), 0) << daemon.stderrText();
    EXPECT_NE(daemon.stderrText().find("cannot open " + dir.file("no-such-imu")), std::string::npos)
        << daemon.stderrText();
}

}  // namespace
}  // namespace kestrel::testing
