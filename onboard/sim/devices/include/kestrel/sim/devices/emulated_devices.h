// EmulatedDevices: the simulator behind the real devices' byte protocols. It owns the pure
// models (UrgModel, MtiModel, Srf02Model, FcModel), one FaultInjector per device, and the ports:
//   DIR/lidar  pty, UTM-30LX over USB (SCIP 2.0; a CDC-ACM device: the baud is ignored)
//   DIR/imu    pty, MTi-G-710 (Xbus) at EmulatorConfig::mti_baud
//   DIR/sonar  pty, SRF02 in serial mode (9600 8N2)
//   127.0.0.1:tcp_port  UTM-30LX-EW over Ethernet (optional; its own UrgModel, fed the same scans)
//   DIR/fc     pty, a PX4-like flight controller (MAVLink 2) at EmulatorConfig::fc_baud
//              (optional, EmulatorConfig::fc): it reads the IMU, baro and battery samples and
//              gives the simulator its VehicleCommand (fcCommand()) every step
// Baud mismatch: when the driver set its pty to another speed than the device's (MTi: mti_baud,
// SRF02: 9600, FC: fc_baud), every byte the device sends is garbled (garbleByte), as a UART at the
// wrong speed reads them; the host's bytes to the device are dropped likewise (the device cannot
// read them). A pty whose speed was never set (38400, the pty's default) counts as a mismatch too.
//
// Time: publish() and service() take the simulator's time (s); faults start at the t they are
// given. Threads: single-threaded and non-blocking — one thread (the simulator's loop) calls
// every method; service() never blocks (all ports are non-blocking) and should run every
// simulator step (2.5 ms), which is the emulated devices' time resolution.
// The FC differs from the sensors in one way: unplugging it cuts the link only — the flight
// controller is powered by the vehicle, keeps flying and runs its link-loss failsafe; replug
// gives a new pty to the same FcModel (no power-up reset).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "kestrel/sensors/samples.h"
#include "kestrel/sim/devices/fault_injector.h"
#include "kestrel/sim/devices/fc_model.h"
#include "kestrel/sim/devices/mti_model.h"
#include "kestrel/sim/devices/pty_port.h"
#include "kestrel/sim/devices/srf02_model.h"
#include "kestrel/sim/devices/tcp_lidar_port.h"
#include "kestrel/sim/devices/urg_model.h"
#include "kestrel/sim/lidar.h"

namespace kestrel::sim::devices {

enum class Device : std::uint8_t { Lidar, LidarTcp, Imu, Sonar, Fc };
inline constexpr std::size_t kDeviceCount = 5;
// "lidar", "lidar-tcp", "imu", "sonar", "fc".
const char* deviceName(Device device);
// nullopt with `error` set for another name ("unknown device 'x' (lidar, lidar-tcp, imu, sonar,
// fc)").
std::optional<Device> parseDevice(std::string_view name, std::string* error = nullptr);

// The flight controller's behaviour faults (its byte faults are FaultKind's, as the others'):
//   HeartbeatStop  no HEARTBEAT is sent (the other telemetry goes on)
//   RefuseArm      every arm request is DENIED ("preflight check failed")
//   RefuseMode     every DO_SET_MODE is DENIED
enum class FcFault : std::uint8_t { HeartbeatStop, RefuseArm, RefuseMode };
// "heartbeat-stop", "refuse-arm", "refuse-mode".
const char* fcFaultName(FcFault kind);
// nullopt with `error` set for another name.
std::optional<FcFault> parseFcFault(std::string_view name, std::string* error = nullptr);

struct EmulatorConfig {
    std::string dir;  // where the links go (must exist)
    bool lidar = true;
    bool imu = true;
    bool sonar = true;
    std::optional<std::uint16_t> tcp_port;  // the Ethernet UTM: nullopt none, 0 ephemeral
    sim::LidarConfig lidar_config;          // the sim's LiDAR: the PP geometry (geometryFor)
    unsigned mti_baud = 115200;             // the MTi's configured speed
    std::uint8_t sonar_address = 0x00;
    std::uint64_t seed = 1;  // Garbage faults' bytes
    UrgIdentity urg_identity;
    UrgOptions urg_options;
    MtiIdentity mti_identity;
    Srf02Config srf02;          // its address is replaced by sonar_address
    bool fc = false;            // the flight controller (DIR/fc)
    unsigned fc_baud = 921600;  // its UART's speed
    FcConfig fc_config;         // refuse_arm / refuse_mode / heartbeat_stop: for the whole run
};

struct DevicePaths {
    std::string lidar, imu, sonar, fc;  // link paths, empty for a device not emulated
    std::optional<std::uint16_t> tcp_port;
};

struct DeviceCounters {
    std::uint64_t bytes_in = 0;   // from the host
    std::uint64_t bytes_out = 0;  // to the port (after faults)
    std::uint64_t commands = 0;   // requests the model received
    std::uint64_t frames = 0;     // data frames out: scans, MTData2, sonar ranges, MAVLink frames
    std::uint64_t dropped = 0;    // bytes lost: Stop faults, no host, full queue
    std::uint64_t unplugs = 0;
};

class EmulatedDevices {
  public:
    // Throws std::runtime_error when a port cannot be made (the text names the path or port).
    explicit EmulatedDevices(EmulatorConfig config);
    ~EmulatedDevices();
    EmulatedDevices(const EmulatedDevices&) = delete;
    EmulatedDevices& operator=(const EmulatedDevices&) = delete;

    DevicePaths paths() const;
    bool enabled(Device device) const;

    // imu → MtiModel::sample, written at once; lidar → UrgModel::publish (the reply leaves by a
    // later service()); sonar → Srf02Model::setRange; fc → FcModel::sense. frame.t is the time
    // of the writes.
    void publish(const sensors::SensorFrame& frame);
    // Reads every port, feeds the models, writes their replies and due() bytes through the
    // device's FaultInjector; ends Unplug faults whose time is over.
    void service(double t);

    // `kind` on `device` from t for `duration` s; Unplug unplugs now and replugs at t + duration.
    void fault(Device device, FaultKind kind, double duration, double t);
    void unplug(Device device);
    void replug(Device device);
    // `kind` on the flight controller over [t, t + duration) (s); nothing without the FC.
    void fcFault(FcFault kind, double duration, double t);

    // The flight controller's command to the vehicle as of the last service() (disarmed before
    // the first); nullopt when no FC is emulated.
    std::optional<sensors::VehicleCommand> fcCommand() const;

    DeviceCounters counters(Device device) const;
    // Whether the host's speed matches the device's (always true for the USB/TCP LiDAR).
    bool baudMatches(Device device) const;

    const UrgModel* urg(Device device) const;  // Lidar or LidarTcp
    const MtiModel* mti() const { return mti_.get(); }
    const Srf02Model* srf02() const { return srf02_.get(); }
    const FcModel* fc() const { return fc_.get(); }

  private:
    struct Slot {
        FaultInjector faults;
        DeviceCounters counters;
        std::optional<double> replug_at;
    };
    void send(Device device, std::span<const std::uint8_t> bytes, double t);
    void retire(Device device);
    void writePieces(Device device, const std::vector<std::vector<std::uint8_t>>& pieces);
    Slot& slot(Device d) { return slots_[static_cast<std::size_t>(d)]; }
    const Slot& slot(Device d) const { return slots_[static_cast<std::size_t>(d)]; }

    EmulatorConfig config_;
    std::unique_ptr<UrgModel> urg_, urg_tcp_;
    std::unique_ptr<MtiModel> mti_;
    std::unique_ptr<Srf02Model> srf02_;
    std::unique_ptr<FcModel> fc_;
    std::unique_ptr<PtyPort> lidar_port_, imu_port_, sonar_port_, fc_port_;
    struct FcWindow {
        FcFault kind;
        double start, end;
    };
    std::vector<FcWindow> fc_faults_;
    std::unique_ptr<TcpLidarPort> tcp_port_;
    std::array<Slot, kDeviceCount> slots_;
};

}  // namespace kestrel::sim::devices
