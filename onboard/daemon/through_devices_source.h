// ThroughDevicesSource: `kestrel-onboard --sim S --through-devices` — the simulator's LiDAR, IMU
// and sonar speak their real byte protocols on pseudo-terminals (sim/devices: an emulated
// UTM-30LX, MTi-G-710 and SRF02), and the flight loop reads them back through the real drivers
// (DeviceSensors: the same code as on the vehicle). The flight controller is emulated too (a
// PX4-like FcModel on DIR/fc, MAVLink 2): the daemon's actuator is the MavlinkActuator on that
// link (flightController()), the barometer and the battery arrive over it, and the simulator
// steps with the command the emulated flight controller gives (its offboard failsafe included).
// Only the dosimeter's samples pass from the simulator's frame unchanged.
//
// Each step: the simulator steps (SimSource: pacing at 1× real time, FAULT requests), its samples
// go to the emulators, the emulators answer the drivers' commands and write what is due, the
// drivers run, and the frame carries what the drivers delivered: the oldest IMU sample, scan and
// sonar sample not later than the step (arrival stamps on the simulator's clock; the scan's time
// from the SCIP driver's clock alignment). Byte-level faults (`--device-fault`) act on the
// emulators' output: what the drivers and the stack make of it is what a real flight would see.
// The links live in a fresh private folder ($TMPDIR/kestrel-devices-XXXXXX), removed at the end.
// Threads: as SensorSource — everything on the loop thread; devices() and requestFault() from
// any. Time: the simulator's clock, paced to wall time (the drivers' timeouts are wall-clock).
#pragma once

#include <deque>
#include <memory>
#include <mutex>
#include <string>

#include "device_sensors.h"
#include "kestrel/sim/devices/emulated_devices.h"
#include "sim_backend.h"

namespace kestrel::daemon {

// A byte-level fault on an emulated device: from `at` (s, simulation time) for `duration` s.
struct DeviceFaultOption {
    sim::devices::Device device = sim::devices::Device::Lidar;
    sim::devices::FaultKind kind = sim::devices::FaultKind::Corrupt;
    double at = 0;
    double duration = 1;
};
// "DEVICE:KIND:AT:DURATION", e.g. "imu:unplug:20:2"; nullopt with `error` set.
std::optional<DeviceFaultOption> parseDeviceFault(std::string_view text, std::string* error);

class ThroughDevicesSource final : public sensors::SensorSource {
  public:
    // `sim` outlives the source. Throws std::runtime_error when the folder or a pseudo-terminal
    // cannot be made.
    ThroughDevicesSource(sim::Simulator& sim, const sim::LidarConfig& lidar,
                         std::vector<DeviceFaultOption> faults);
    ~ThroughDevicesSource() override;

    std::optional<sensors::SensorFrame> next() override;
    const onboard::Clock& clock() const override { return sim_.clock(); }
    double period() const override { return sim_.stepDt(); }
    std::optional<double> speed() const override { return 1.0; }
    void reinitialise(const std::string& sensor) override { sensors_->reinitialise(sensor); }
    std::vector<sensors::SourceEvent> takeEvents() override;
    std::vector<sensors::DeviceStatus> devices() const override { return sensors_->devices(); }
    // The emulated devices' bytes as the drivers read and wrote them (--record-raw).
    void setRawSink(sensors::RawSink sink) override { sensors_->setRawSink(std::move(sink)); }
    std::string rawDevices() const override { return sensors_->rawDevices(); }

    void requestFault(const SimFaultRequest& r) { inner_.requestFault(r); }  // any thread
    // A device fault from `f.at` (0 = now); any thread, applied at the loop's next step.
    void requestDeviceFault(const DeviceFaultOption& f);
    // The flight-controller link to the emulated FC, for the loop's actuator (MavlinkActuator).
    std::shared_ptr<drivers::mavlink::FlightControllerLink> flightController() const {
        return sensors_->flightController();
    }
    // Where the emulated devices are (a MSG at start-up names them).
    const sim::devices::DevicePaths& paths() const { return paths_; }
    sim::devices::DeviceCounters counters(sim::devices::Device d) const {
        return emulators_->counters(d);
    }

  private:
    sim::Simulator& sim_;
    sensors::VehicleCommand fc_command_;  // what the emulated flight controller commands
    SimSource inner_;
    std::string dir_;
    std::unique_ptr<sim::devices::EmulatedDevices> emulators_;
    sim::devices::DevicePaths paths_;
    std::unique_ptr<DeviceSensors> sensors_;
    std::deque<DeviceFaultOption> faults_;  // sorted by `at`, not yet applied (loop thread)
    std::mutex requests_mutex_;
    std::vector<DeviceFaultOption> requests_;  // from requestDeviceFault, guarded
    bool started_ = false;
};

}  // namespace kestrel::daemon
