// DeviceSource: the flight loop's sensor source on a real vehicle — the drivers of DeviceSensors
// (device_sensors.h) on the host's monotonic clock. The barometer and the battery come over the
// flight-controller link (`--fc mavlink:…`); without it frames never carry them (the checklist
// says so: "barometer: no data"). There is no dosimeter driver.
//
// Frames: each call to next() runs the drivers for at most kMaxWaitS and returns one frame when
// a sample has arrived — one IMU sample, and the oldest queued scan, sonar, barometer and battery
// sample — stamped
// with the clock at that moment (strictly increasing, never before its samples' arrival).
// Samples carry their own times: the IMU's and the sonar's are their arrival, the scan's the
// middle of its sweep on the host clock (the SCIP driver's clock alignment).
// Threads: as SensorSource; the drivers run inside next() on the loop thread.
#pragma once

#include <memory>

#include "device_sensors.h"

namespace kestrel::daemon {

class DeviceSource final : public sensors::SensorSource {
  public:
    // `clock` outlives the source (the daemon's SteadyClock). The drivers start at the first
    // next(), on the loop thread; a configuration they refuse throws std::invalid_argument here
    // (device_options.h has checked it already).
    DeviceSource(DeviceSetup setup, const onboard::Clock& clock);

    std::optional<sensors::SensorFrame> next() override;
    const onboard::Clock& clock() const override { return clock_; }
    double period() const override { return kPeriodS; }
    std::optional<double> speed() const override { return 1.0; }
    void reinitialise(const std::string& sensor) override { sensors_.reinitialise(sensor); }
    std::vector<sensors::SourceEvent> takeEvents() override { return sensors_.takeEvents(); }
    std::vector<sensors::DeviceStatus> devices() const override { return sensors_.devices(); }
    void setRawSink(sensors::RawSink sink) override { sensors_.setRawSink(std::move(sink)); }
    std::string rawDevices() const override { return sensors_.rawDevices(); }
    // The flight-controller link (null without one): MavlinkActuator sends through it.
    std::shared_ptr<drivers::mavlink::FlightControllerLink> flightController() const {
        return sensors_.flightController();
    }

    // The MTi's nominal output period (100 Hz): the loop's timing reference.
    static constexpr double kPeriodS = 0.01;

  private:
    const onboard::Clock& clock_;
    DeviceSensors sensors_;
    double last_t_ = -1;
    bool started_ = false;
};

// Builds one frame at `t` from what `sensors` has queued: the oldest IMU sample, scan, sonar,
// barometer and battery sample whose times are not after `t`. nullopt when none is.
std::optional<sensors::SensorFrame> takeFrame(DeviceSensors& sensors, double t);

}  // namespace kestrel::daemon
