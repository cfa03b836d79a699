// DeviceSensors: the vehicle's sensor drivers — a SCIP 2.0 LiDAR, an Xbus IMU, an SRF02 sonar, a
// MAVLink flight controller (barometer, battery, and IMU / sonar where no XSens / SRF02 is), each
// optional — on one Boost.Asio io_context that the owner runs by calling poll() from its
// own thread (the flight loop's). Samples are queued in arrival order for the owner to put into
// SensorFrames; driver events become operator messages; each device's state (model, firmware,
// serial, rate, errors, last sample) is kept for STATUS, the checklist and the station.
//
// Used twice: by DeviceSource (real devices, host clock) and, under the simulator, by the source
// that reads the emulated devices back through these same drivers (--through-devices).
//
// Events (SourceEvent, source "LiDAR" / "IMU" / "Sonar" / "FC"): Connected → Info naming the device
// ("UTM-30LX firmware 1.2.0 serial H1234567 on /dev/ttyACM0"); Error → Error; Stalled → Warning;
// Resumed → Info; the first Reconnecting after a loss → Warning (the retries that follow are
// counted, not repeated).
// Raw bytes (--record-raw): setRawSink() forwards every driver's tap (raw_bytes.h) to the sink,
// with the device's name ("lidar", "imu", "sonar"), inside poll() (and stop(), for the LiDAR's
// QT); without a sink a chunk costs one call of the tap and a test (the taps are set at
// construction, before a sink can be).
// Threads: poll(), take*(), reinitialise(), takeEvents(), setRawSink(), start() and stop() on the
// owner's thread; the drivers' callbacks run inside poll() on that thread. devices() and
// rawDevices() from any thread.
// Time: `clock` (s) stamps arrivals; it must advance with real time (the drivers' timeouts are
// wall-clock timers).
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <boost/asio/io_context.hpp>

#include "kestrel/drivers/mavlink/fc_link.h"
#include "kestrel/drivers/scip2/device.h"
#include "kestrel/drivers/srf02/serial_device.h"
#include "kestrel/drivers/xbus/serial_device.h"
#include "kestrel/sensors/device_status.h"
#include "kestrel/sensors/sensor_source.h"

namespace kestrel::daemon {

struct DeviceSetup {
    std::optional<drivers::scip2::Scip2Config> lidar;
    std::optional<drivers::xbus::XbusSerialConfig> imu;
    std::optional<drivers::srf02::Srf02SerialConfig> sonar;
    // The flight controller (MAVLink): its barometer and battery always feed the frames; its IMU
    // only when no XSens is fitted, its downward DISTANCE_SENSOR only when no SRF02 is.
    std::optional<drivers::mavlink::FcLinkConfig> fc;

    bool empty() const { return !lidar && !imu && !sonar && !fc; }
};

class DeviceSensors {
  public:
    DeviceSensors(DeviceSetup setup, std::function<double()> clock);
    ~DeviceSensors();
    DeviceSensors(const DeviceSensors&) = delete;
    DeviceSensors& operator=(const DeviceSensors&) = delete;

    // nullopt when every configuration can be used, else the first refusal naming the device
    // ("--lidar scip2:tcp:host:0: port 0 ...").
    std::optional<std::string> validate() const;
    // Validates (the same refusal, nothing started) and starts the drivers.
    std::optional<std::string> start();
    void stop();

    // Runs the drivers' ready handlers, then waits for more for at most `max_wait_s` of wall
    // time or until a sample has been queued.
    void poll(double max_wait_s);

    bool hasSamples() const {
        return !imu_.empty() || !lidar_.empty() || !sonar_.empty() || !baro_.empty() ||
               !battery_.empty();
    }
    std::deque<sensors::ImuSample>& imu() { return imu_; }
    std::deque<sensors::LidarScan>& lidar() { return lidar_; }
    std::deque<sensors::SonarSample>& sonar() { return sonar_; }
    std::deque<sensors::BaroSample>& baro() { return baro_; }
    std::deque<sensors::BatterySample>& battery() { return battery_; }

    // The flight-controller link (null without `fc`), for the actuator (MavlinkActuator): it runs
    // on this object's io_context, inside poll().
    std::shared_ptr<drivers::mavlink::FlightControllerLink> flightController() const {
        return fc_link_;
    }

    // Stops and restarts one device's driver ("imu", "lidar", "sonar"; others are ignored) when it
    // is connected; one that is not is already reopening and configuring its device.
    void reinitialise(const std::string& sensor);
    std::vector<sensors::SourceEvent> takeEvents();

    std::vector<sensors::DeviceStatus> devices() const;

    void setRawSink(sensors::RawSink sink) { raw_sink_ = std::move(sink); }
    // "lidar=scip2 imu=xbus sonar=srf02 lidar.upside_down=0 lidar.yaw=0 lidar.extra_latency_s=0"
    // for the devices configured (FlightHeader::raw_devices).
    std::string rawDevices() const;

  private:
    struct Rate {
        std::deque<double> times;  // arrivals within the last second
        double hz(double now);
    };
    void scan(const drivers::scip2::DecodedScan& s);
    void imuSample(const sensors::ImuSample& s);
    void sonarSample(const sensors::SonarSample& s);
    void fcSample(double t, std::string text);
    void event(std::size_t index, const char* source, sensors::SourceEventLevel level,
               std::string state, std::string text);
    void refreshErrors();
    sensors::RawTap rawTap(const char* device);

    boost::asio::io_context io_;
    DeviceSetup setup_;
    std::function<double()> clock_;
    sensors::RawSink raw_sink_;  // owner's thread
    std::unique_ptr<drivers::scip2::Scip2Device> lidar_device_;
    std::unique_ptr<drivers::xbus::XbusSerialDevice> imu_device_;
    std::unique_ptr<drivers::srf02::Srf02SerialDevice> sonar_device_;
    std::shared_ptr<drivers::mavlink::FlightControllerLink> fc_link_;
    std::deque<sensors::ImuSample> imu_;
    std::deque<sensors::LidarScan> lidar_;
    std::deque<sensors::SonarSample> sonar_;
    std::deque<sensors::BaroSample> baro_;
    std::deque<sensors::BatterySample> battery_;
    std::vector<sensors::SourceEvent> events_;
    std::vector<bool> lost_;  // per device: a loss was announced, retries are quiet
    Rate rates_[4];
    std::size_t lidar_index_ = 0, imu_index_ = 0, sonar_index_ = 0, fc_index_ = 0;
    bool started_ = false;
    mutable std::mutex mutex_;
    std::vector<sensors::DeviceStatus> status_;  // guarded by mutex_
};

}  // namespace kestrel::daemon
