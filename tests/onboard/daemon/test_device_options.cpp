// The vehicle's devices on kestrel-onboard's command line and in a vehicle file
// (device_options.h): what each spelling gives the drivers, and a precise refusal otherwise.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "device_options.h"
#include "options.h"
#include "temp_dir.h"

namespace kestrel::daemon {
namespace {

CommandLine parse(std::vector<std::string> args) {
    return parseCommandLine(args, std::string("/home/test"));
}

TEST(DeviceOptions, LidarSerialAndTcp) {
    std::string error;
    auto c = parseLidarSpec("scip2:/dev/ttyACM0", &error);
    ASSERT_TRUE(c) << error;
    EXPECT_EQ(c->endpoint, "/dev/ttyACM0");
    c = parseLidarSpec("scip2:tcp:192.168.0.10:10940", &error);
    ASSERT_TRUE(c) << error;
    EXPECT_EQ(c->endpoint, "tcp:192.168.0.10:10940");
    EXPECT_FALSE(parseLidarSpec("urg:/dev/ttyACM0", &error));
    EXPECT_NE(error.find("expected scip2:PATH"), std::string::npos) << error;
    EXPECT_FALSE(parseLidarSpec("scip2:", &error));
    EXPECT_NE(error.find("no device path"), std::string::npos) << error;
    EXPECT_FALSE(parseLidarSpec("scip2:tcp:10.0.0.1:99999", &error));
    EXPECT_NE(error.find("--lidar 'scip2:tcp:10.0.0.1:99999'"), std::string::npos) << error;
}

TEST(DeviceOptions, ImuBaudRateAndPathsWithColons) {
    std::string error;
    auto c = parseImuSpec("xbus:/dev/ttyUSB0", &error);
    ASSERT_TRUE(c) << error;
    EXPECT_EQ(c->path, "/dev/ttyUSB0");
    EXPECT_EQ(c->baud, 115200u);
    c = parseImuSpec("xbus:/dev/ttyUSB0:921600", &error);
    ASSERT_TRUE(c) << error;
    EXPECT_EQ(c->path, "/dev/ttyUSB0");
    EXPECT_EQ(c->baud, 921600u);
    // A udev by-path name holds colons; its last field is not a number, so it is all path.
    const std::string by_path = "/dev/serial/by-path/pci-0000:00:14.0-usb-0:1:1.0-port0";
    c = parseImuSpec("xbus:" + by_path, &error);
    ASSERT_TRUE(c) << error;
    EXPECT_EQ(c->path, by_path);
    EXPECT_FALSE(parseImuSpec("xbus:/dev/ttyUSB0:9600", &error));
    EXPECT_NE(error.find("9600"), std::string::npos) << error;
}

TEST(DeviceOptions, SonarAddress) {
    std::string error;
    auto c = parseSonarSpec("srf02:/dev/ttyUSB1", &error);
    ASSERT_TRUE(c) << error;
    EXPECT_EQ(c->address, 0);
    c = parseSonarSpec("srf02:/dev/ttyUSB1:3", &error);
    ASSERT_TRUE(c) << error;
    EXPECT_EQ(c->path, "/dev/ttyUSB1");
    EXPECT_EQ(c->address, 3);
    EXPECT_FALSE(parseSonarSpec("srf02:/dev/ttyUSB1:16", &error));
    EXPECT_NE(error.find("address 16 above 15"), std::string::npos) << error;
}

TEST(DeviceOptions, VehicleFileWithMount) {
    std::string error;
    const auto v = parseVehicleFile(R"({
        "lidar": {"device": "scip2:/dev/ttyACM0",
                  "mount": {"x": 0.05, "y": 0, "z": 0.12, "yaw_deg": 90, "upside_down": true}},
        "imu": {"device": "xbus:/dev/ttyUSB0:460800"},
        "sonar": {"device": "srf02:/dev/ttyUSB1"}})",
                                    "v.json", &error);
    ASSERT_TRUE(v) << error;
    ASSERT_TRUE(v->setup.lidar && v->setup.imu && v->setup.sonar);
    EXPECT_TRUE(v->setup.lidar->mount.upside_down);
    EXPECT_NEAR(v->setup.lidar->mount.yaw, std::numbers::pi / 2, 1e-12);
    EXPECT_NEAR(v->mounts.lidar_offset.z(), 0.12, 1e-12);
    EXPECT_NEAR(v->mounts.lidar_offset.x(), 0.05, 1e-12);
    EXPECT_EQ(v->setup.imu->baud, 460800u);
}

TEST(DeviceOptions, VehicleFileRefusesWhatItDoesNotKnow) {
    std::string error;
    EXPECT_FALSE(
        parseVehicleFile(R"({"lidar": {"device": "scip2:/dev/x", "mnt": {}}})", "v.json", &error));
    EXPECT_NE(error.find("--vehicle v.json: unknown key 'mnt' in lidar"), std::string::npos)
        << error;
    EXPECT_FALSE(parseVehicleFile(R"({"camera": {}})", "v.json", &error));
    EXPECT_NE(error.find("unknown key 'camera'"), std::string::npos) << error;
    EXPECT_FALSE(parseVehicleFile(R"({"lidar": {"device": "scip2:/dev/x",
        "mount": {"z": 12}}})",
                                  "v.json", &error));
    EXPECT_NE(error.find("within ±2 m"), std::string::npos) << error;
    EXPECT_FALSE(parseVehicleFile(R"({"imu": {}})", "v.json", &error));
    EXPECT_NE(error.find("imu needs \"device\""), std::string::npos) << error;
    EXPECT_FALSE(parseVehicleFile("{\"imu\": ", "v.json", &error));
    EXPECT_NE(error.find("not valid JSON"), std::string::npos) << error;
}

TEST(DeviceOptions, CommandLineReplacesTheFilesPortsNotItsMount) {
    DeviceOptions o;
    o.lidar = "scip2:/dev/ttyACM1";
    std::string error;
    auto v = loadVehicleDevices(o, &error);
    ASSERT_TRUE(v) << error;
    ASSERT_TRUE(v->setup.lidar);
    EXPECT_EQ(v->setup.lidar->endpoint, "/dev/ttyACM1");
    EXPECT_FALSE(v->setup.imu);
    o.vehicle_file = "/nonexistent/vehicle.json";
    EXPECT_FALSE(loadVehicleDevices(o, &error));
    EXPECT_NE(error.find("/nonexistent/vehicle.json: cannot be read"), std::string::npos) << error;
}

TEST(DeviceOptions, FlightControllerSerialAndUdp) {
    std::string error;
    auto c = parseFcSpec("mavlink:/dev/ttyAMA0:921600", &error);
    ASSERT_TRUE(c) << error;
    EXPECT_EQ(c->link.endpoint.kind, drivers::mavlink::MavlinkEndpoint::Kind::Serial);
    EXPECT_EQ(c->link.endpoint.path, "/dev/ttyAMA0");
    EXPECT_EQ(c->link.endpoint.baud, 921600u);
    c = parseFcSpec("mavlink:udp:0.0.0.0:14540", &error);
    ASSERT_TRUE(c) << error;
    EXPECT_EQ(c->link.endpoint.kind, drivers::mavlink::MavlinkEndpoint::Kind::Udp);
    EXPECT_EQ(c->link.endpoint.port, 14540);
    EXPECT_FALSE(parseFcSpec("px4:/dev/ttyAMA0", &error));
    EXPECT_NE(error.find("expected mavlink:PATH"), std::string::npos) << error;
    EXPECT_FALSE(parseFcSpec("mavlink:/dev/ttyAMA0:1234", &error));
    EXPECT_NE(error.find("--fc 'mavlink:/dev/ttyAMA0:1234': '/dev/ttyAMA0:1234': baud rate 1234"),
              std::string::npos)
        << error;
    EXPECT_FALSE(parseFcSpec("mavlink:udp:127.0.0.1:0", &error));
    EXPECT_NE(error.find("port '0' is not 1..65535"), std::string::npos) << error;

    auto v =
        parseVehicleFile(R"({"fc": {"device": "mavlink:udp:127.0.0.1:14540"}})", "v.json", &error);
    ASSERT_TRUE(v) << error;
    ASSERT_TRUE(v->setup.fc);
    EXPECT_EQ(v->setup.fc->link.endpoint.address, "127.0.0.1");
    EXPECT_FALSE(parseVehicleFile(R"({"fc": {"port": "x"}})", "v.json", &error));
    EXPECT_NE(error.find("unknown key 'port' in fc"), std::string::npos) << error;
    EXPECT_FALSE(parseVehicleFile(R"({"fc": {}})", "v.json", &error));
    EXPECT_NE(error.find("fc needs \"device\""), std::string::npos) << error;

    auto cl = parse({"--fc", "mavlink:/dev/ttyAMA0", "--lidar", "scip2:/dev/ttyACM0"});
    ASSERT_EQ(cl.action, CommandLine::Action::Run) << cl.error;
    EXPECT_EQ(cl.options.devices.fc, "mavlink:/dev/ttyAMA0");
    cl = parse({"--fc"});
    EXPECT_EQ(cl.action, CommandLine::Action::Error);
    EXPECT_EQ(cl.error, "--fc: 1 required mavlink:PATH[:BAUD]|mavlink:udp:ADDR:PORT missing");
    cl = parse({"--sim", "--fc", "mavlink:/dev/ttyAMA0"});
    EXPECT_EQ(cl.action, CommandLine::Action::Error);
    EXPECT_NE(cl.error.find("not with --sim"), std::string::npos) << cl.error;
}

TEST(DeviceOptions, FlightControllerSigningKeyFile) {
    kestrel::testing::TempDir dir("fc-key");
    const std::string path = dir.file("fc.key");
    {
        std::ofstream out(path);
        out << std::string(64, 'a') << "\n";
    }
    std::filesystem::permissions(
        path, std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
    DeviceOptions o;
    o.fc = "mavlink:/dev/ttyAMA0";
    o.fc_key = path;
    std::string error;
    auto v = loadVehicleDevices(o, &error);
    ASSERT_TRUE(v) << error;
    ASSERT_TRUE(v->setup.fc->link.signing_key);
    EXPECT_EQ(v->setup.fc->link.signing_key->secret[0], 0xAA);
    std::filesystem::permissions(path, std::filesystem::perms::group_read,
                                 std::filesystem::perm_options::add);
    EXPECT_FALSE(loadVehicleDevices(o, &error));
    EXPECT_NE(error.find("readable by group or others; chmod 600 it"), std::string::npos) << error;
    {
        std::ofstream out(path);
        out << "not a key";
    }
    std::filesystem::permissions(
        path, std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
    EXPECT_FALSE(loadVehicleDevices(o, &error));
    EXPECT_NE(error.find("--fc-key " + path + ": "), std::string::npos) << error;
    o.fc.reset();
    EXPECT_FALSE(loadVehicleDevices(o, &error));
    EXPECT_NE(error.find("it needs --fc"), std::string::npos) << error;
    auto cl = parse({"--lidar", "scip2:/dev/ttyACM0", "--fc-key", path});
    EXPECT_EQ(cl.action, CommandLine::Action::Error);
    EXPECT_NE(cl.error.find("--fc-key signs the flight controller's link"), std::string::npos)
        << cl.error;
}

TEST(DeviceOptions, CommandLineCombinations) {
    auto cl = parse({"--lidar", "scip2:/dev/ttyACM0", "--imu=xbus:/dev/ttyUSB0:921600"});
    ASSERT_EQ(cl.action, CommandLine::Action::Run) << cl.error;
    EXPECT_EQ(cl.options.devices.lidar, "scip2:/dev/ttyACM0");
    EXPECT_EQ(cl.options.devices.imu, "xbus:/dev/ttyUSB0:921600");
    EXPECT_TRUE(cl.options.devices.any());
    cl = parse({"--sim", "arena", "--through-devices"});
    ASSERT_EQ(cl.action, CommandLine::Action::Run) << cl.error;
    EXPECT_TRUE(cl.options.through_devices);
    cl = parse({"--through-devices"});
    EXPECT_EQ(cl.action, CommandLine::Action::Error);
    EXPECT_NE(cl.error.find("--through-devices needs --sim"), std::string::npos) << cl.error;
    cl = parse({"--sim", "--through-devices", "--speed", "max"});
    EXPECT_EQ(cl.action, CommandLine::Action::Error);
    EXPECT_NE(cl.error.find("real time"), std::string::npos) << cl.error;
    cl = parse({"--sim", "--lidar", "scip2:/dev/ttyACM0"});
    EXPECT_EQ(cl.action, CommandLine::Action::Error);
    EXPECT_NE(cl.error.find("not with --sim"), std::string::npos) << cl.error;
    // A mission on devices: flown through a flight controller, refused without one.
    cl = parse({"--lidar", "scip2:/dev/ttyACM0", "--fc", "mavlink:/dev/ttyAMA0", "--mission",
                "m.rllc", "--headless"});
    ASSERT_EQ(cl.action, CommandLine::Action::Run) << cl.error;
    EXPECT_EQ(cl.options.mission, "m.rllc");
    cl = parse({"--lidar", "scip2:/dev/ttyACM0", "--mission", "m.rllc"});
    EXPECT_EQ(cl.action, CommandLine::Action::Error);
    EXPECT_NE(cl.error.find("--mission on devices needs a flight controller"), std::string::npos)
        << cl.error;
    cl = parse({"--sonar"});
    EXPECT_EQ(cl.action, CommandLine::Action::Error);
    EXPECT_EQ(cl.error, "--sonar: 1 required srf02:PATH[:ADDRESS] missing");
    // --record-raw: with devices or --through-devices only, and not without the black box.
    cl = parse({"--lidar", "scip2:/dev/ttyACM0", "--record-raw"});
    ASSERT_EQ(cl.action, CommandLine::Action::Run) << cl.error;
    EXPECT_TRUE(cl.options.record_raw);
    cl = parse({"--sim", "arena", "--through-devices", "--record-raw"});
    ASSERT_EQ(cl.action, CommandLine::Action::Run) << cl.error;
    EXPECT_TRUE(cl.options.record_raw);
    EXPECT_FALSE(parse({"--sim", "arena"}).options.record_raw);
    for (const auto& args : {std::vector<std::string>{"--record-raw"},
                             std::vector<std::string>{"--sim", "arena", "--record-raw"}}) {
        cl = parse(args);
        EXPECT_EQ(cl.action, CommandLine::Action::Error);
        EXPECT_EQ(cl.error,
                  "--record-raw records the devices' bytes: it needs devices (--lidar, --imu, "
                  "--sonar or --vehicle) or --sim with --through-devices")
            << cl.error;
    }
    cl = parse({"--sim", "arena", "--through-devices", "--record-raw", "--no-blackbox"});
    EXPECT_EQ(cl.action, CommandLine::Action::Error);
    EXPECT_EQ(cl.error, "--record-raw records into the black box: not with --no-blackbox");
    cl = parse({"--record-raw=yes"});
    EXPECT_EQ(cl.action, CommandLine::Action::Error);
    EXPECT_EQ(cl.error, "--record-raw takes no value");
    const std::string usage = usageText();
    for (const char* opt :
         {"--through-devices", "--lidar", "--imu", "--sonar", "--vehicle", "--record-raw"})
        EXPECT_NE(usage.find(opt), std::string::npos) << opt;
}

}  // namespace
}  // namespace kestrel::daemon
