// SensorSource: where the flight loop's SensorFrames come from — the simulator in process, the
// simulator behind emulated devices, or real drivers. The flight loop (onboard/daemon/
// flight_loop.h) cannot tell them apart.
//
// Contract:
//   - next() returns the next frame once it is due, or nullopt when none is due yet, after
//     waiting at most `kMaxWaitS` of wall time: the loop uses the gap for its housekeeping
//     (streams, MSGs, stop requests). A source paces the loop: the simulator by its pacer
//     (--speed), hardware by the IMU's arrival.
//   - Frame times come from clock(), strictly increasing; samples carry their own sensor time
//     (at or before the frame's). A source that misbehaves (time going back, NaN) is not trusted
//     blindly: the loop checks every frame (frame_guard.h).
//   - A real-time source whose devices all fall silent still lets its clock run: the loop then
//     processes empty frames at clock time, so the watchdogs fire (never a stale command).
//   - reinitialise(sensor) asks the driver to reopen and reconfigure a device ("imu", "lidar",
//     "sonar", "baro"); takeEvents() returns what the source has to tell the operator.
//   - setRawSink(sink): a source with device drivers hands every chunk its drivers read or write
//     to `sink` (raw_bytes.h: device name, direction, bytes, arrival time on clock()), from
//     inside next() on the loop thread; the sink must be cheap (the black box's queue push).
//     Install it before the first next(). The default (the simulator in process) has no bytes
//     and ignores it; rawDevices() then is "".
// Threads: next(), reinitialise(), takeEvents() and setRawSink() on the loop thread only (or
// before it runs); clock(), devices() and rawDevices() from any.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "kestrel/onboard/clock.h"
#include "kestrel/sensors/device_status.h"
#include "kestrel/sensors/raw_bytes.h"
#include "kestrel/sensors/samples.h"

namespace kestrel::sensors {

enum class SourceEventLevel { Info, Warning, Error, Fatal };

// A message for the operator (MSG <level> <source> <text>), e.g. a device reconnected.
struct SourceEvent {
    SourceEventLevel level = SourceEventLevel::Info;
    std::string source;  // MSG source, e.g. "Sim", "LiDAR"
    std::string text;
};

class SensorSource {
  public:
    static constexpr double kMaxWaitS = 0.005;  // s of wall time next() may block

    virtual ~SensorSource() = default;
    virtual std::optional<SensorFrame> next() = 0;
    // The time base of the frames (s): the simulator's clock, or the host's monotonic clock.
    virtual const onboard::Clock& clock() const = 0;
    // Nominal time between frames (s), e.g. 0.0025 for the 400 Hz simulator step.
    virtual double period() const = 0;
    // Wall seconds per second of frame time when paced (1 on hardware); nullopt: as fast as the
    // machine goes (the simulator at --speed max).
    virtual std::optional<double> speed() const = 0;
    virtual void reinitialise(const std::string& sensor) = 0;
    virtual std::vector<SourceEvent> takeEvents() { return {}; }
    // The devices behind the source (drivers), for STATUS and the checklist; empty for the
    // simulator in process. Any thread.
    virtual std::vector<DeviceStatus> devices() const { return {}; }
    // Every driver's raw-bytes tap into `sink` (see the contract above); an empty sink stops it.
    virtual void setRawSink(RawSink sink) { (void)sink; }
    // What a replay of those bytes needs: the devices and their drivers and the LiDAR driver's
    // settings (black-box header raw_devices, records.h FlightHeader); "" without devices.
    virtual std::string rawDevices() const { return {}; }
};

}  // namespace kestrel::sensors
