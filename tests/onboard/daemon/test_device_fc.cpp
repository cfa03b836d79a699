// The daemon's vehicle with a MAVLink flight controller (`--fc`): DeviceSource over the real
// FlightControllerLink against the scripted flight controller of the MAVLink link tests on a
// pseudo-terminal — frames carry the FC's barometer, battery and (no XSens fitted) IMU; the
// MavlinkActuator is not ready until the FC is seen, then engages it (OFFBOARD, armed) and
// reports a cut cable. Every wait is bounded; nothing is timed.
#include <gtest/gtest.h>

#include <chrono>

#include "device_source.h"
#include "kestrel/drivers/mavlink/mavlink_actuator.h"
#include "pty_master.h"
#include "scripted_fc.h"

namespace kestrel::daemon {
namespace {

using Clock = std::chrono::steady_clock;

DeviceSetup fcSetup(const std::string& path) {
    DeviceSetup s;
    s.fc.emplace();
    s.fc->link.endpoint.path = path;
    s.fc->link.reconnect_period = 0.05;
    s.fc->session.heartbeat_period = 0.1;
    s.fc->session.heartbeat_timeout = 0.5;
    s.fc->session.px4_stream_lead = 0.1;
    return s;
}

struct Seen {
    std::size_t imu = 0, baro = 0, battery = 0;
    std::vector<sensors::SourceEvent> events;
};

// Runs the loop's side — source.next(), one command per frame through the actuator — and the
// peer until `done` or `limit_s` of wall time.
template <class Done>
bool runUntil(DeviceSource& source, sensors::Actuator& actuator, testing::ScriptedPeer& peer,
              const sensors::VehicleCommand& command, Seen& seen, Done done, double limit_s = 10) {
    const auto end = Clock::now() + std::chrono::duration<double>(limit_s);
    while (Clock::now() < end) {
        peer.pump();
        if (auto f = source.next()) {
            seen.imu += f->imu.has_value();
            seen.baro += f->baro.has_value();
            seen.battery += f->battery.has_value();
            actuator.send(command);
        }
        for (auto& e : source.takeEvents())
            seen.events.push_back(std::move(e));
        if (done()) return true;
    }
    return false;
}

TEST(DeviceSourceFc, FramesCarryTheFcSamplesAndTheActuatorEngagesIt) {
    kestrel::testing::PtyMaster pty;
    testing::ScriptedPeer peer;
    peer.full_telemetry = true;
    peer.period = 0.02;
    peer.write = [&pty](const std::vector<std::uint8_t>& b) { pty.writeAll(b); };
    peer.read = [&pty] {
        std::vector<std::uint8_t> out(4096);
        const ssize_t n = pty.open() ? pty.read(out.data(), out.size()) : -1;
        out.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
        return out;
    };
    onboard::SteadyClock clock;
    DeviceSource source(fcSetup(pty.slavePath()), clock);
    ASSERT_TRUE(source.flightController());
    drivers::mavlink::MavlinkActuator actuator(source.flightController());
    EXPECT_FALSE(actuator.health().ok) << "not seen yet";
    EXPECT_EQ(actuator.health().name, "mavlink");
    EXPECT_FALSE(actuator.health().detail.empty());

    Seen seen;
    sensors::VehicleCommand idle;
    ASSERT_TRUE(runUntil(source, actuator, peer, idle, seen, [&] {
        return actuator.health().ok && seen.imu > 0 && seen.baro > 0 && seen.battery > 0;
    })) << actuator.health().detail;
    const auto devices = source.devices();
    ASSERT_EQ(devices.size(), 1u);
    EXPECT_EQ(devices[0].sensor, "fc");
    EXPECT_EQ(devices[0].driver, "mavlink");
    EXPECT_EQ(devices[0].state, "ok");
    EXPECT_GT(devices[0].samples, 0u);

    sensors::VehicleCommand takeoff;
    takeoff.armed = true;
    takeoff.throttle = 0.2;
    ASSERT_TRUE(runUntil(source, actuator, peer, takeoff, seen, [&] {
        return source.flightController()->status().engaged;
    })) << actuator.health().detail;
    EXPECT_TRUE(peer.armed);
    EXPECT_TRUE(actuator.health().ok);
    EXPECT_GT(peer.targets, 0);

    // The cable cut while flying: the actuator reports not ok, with the link's reason.
    pty.close();
    ASSERT_TRUE(
        runUntil(source, actuator, peer, takeoff, seen, [&] { return !actuator.health().ok; }));
    EXPECT_NE(actuator.health().detail.find("link to the flight controller"), std::string::npos)
        << actuator.health().detail;
    bool told = false;
    for (const auto& e : seen.events)
        told = told ||
               (e.source == "FC" && e.text.find("flight controller seen") != std::string::npos);
    EXPECT_TRUE(told);
}

}  // namespace
}  // namespace kestrel::daemon
