#include "device_source.h"

#include <algorithm>
#include <stdexcept>

namespace kestrel::daemon {

std::optional<sensors::SensorFrame> takeFrame(DeviceSensors& sensors, double t) {
    sensors::SensorFrame frame;
    frame.t = t;
    bool any = false;
    auto take = [&](auto& queue, auto& slot) {
        if (queue.empty() || queue.front().t > t) return;
        slot = std::move(queue.front());
        queue.pop_front();
        any = true;
    };
    take(sensors.imu(), frame.imu);
    take(sensors.lidar(), frame.lidar);
    take(sensors.sonar(), frame.sonar);
    take(sensors.baro(), frame.baro);
    take(sensors.battery(), frame.battery);
    if (!any) return std::nullopt;
    return frame;
}

DeviceSource::DeviceSource(DeviceSetup setup, const onboard::Clock& clock)
    : clock_(clock), sensors_(std::move(setup), [&clock] { return clock.now(); }) {
    if (auto why = sensors_.validate()) throw std::invalid_argument(*why);
}

std::optional<sensors::SensorFrame> DeviceSource::next() {
    if (!started_) {
        started_ = true;
        sensors_.start();
    }
    sensors_.poll(sensors_.hasSamples() ? 0.0 : kMaxWaitS);
    if (!sensors_.hasSamples()) return std::nullopt;
    // Strictly increasing even when two frames are built within the clock's resolution.
    const double t = std::max(clock_.now(), last_t_ + 1e-6);
    auto frame = takeFrame(sensors_, t);
    if (frame) last_t_ = t;
    return frame;
}

}  // namespace kestrel::daemon
