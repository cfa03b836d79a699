#include "through_devices_source.h"

#include <stdlib.h>  // mkdtemp

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "device_source.h"
#include "kestrel/protocol/message.h"

namespace kestrel::daemon {
namespace {

std::string makePrivateDir() {
    std::error_code ec;
    std::filesystem::path base = std::filesystem::temp_directory_path(ec);
    if (ec) base = "/tmp";
    std::string pattern = (base / "kestrel-devices-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr)
        throw std::runtime_error("cannot make a folder for the emulated devices (" + pattern + ")");
    return pattern;
}

// The flight controller's UART as a PX4 TELEM2 for a companion computer is usually set.
constexpr unsigned kFcBaud = 921600;

// The drivers as a vehicle would configure them, pointed at the emulators' links.
DeviceSetup setupFor(const sim::devices::DevicePaths& paths, unsigned mti_baud) {
    DeviceSetup s;
    s.lidar.emplace();
    s.lidar->endpoint = paths.lidar;
    s.imu.emplace();
    s.imu->path = paths.imu;
    s.imu->baud = mti_baud;
    s.sonar.emplace();
    s.sonar->path = paths.sonar;
    s.fc.emplace();
    s.fc->link.endpoint.path = paths.fc;
    s.fc->link.endpoint.baud = kFcBaud;
    return s;
}

// The MTi's rate as the seed's vehicle ran it (thesis Table 4.2: 921600 baud).
constexpr unsigned kMtiBaud = 921600;

}  // namespace

std::optional<DeviceFaultOption> parseDeviceFault(std::string_view text, std::string* error) {
    std::vector<std::string_view> parts;
    std::size_t start = 0;
    while (true) {
        const auto colon = text.find(':', start);
        parts.push_back(text.substr(start, colon - start));
        if (colon == std::string_view::npos) break;
        start = colon + 1;
    }
    if (parts.size() != 4) {
        *error = "expected DEVICE:KIND:AT:DURATION, e.g. imu:unplug:20:2";
        return std::nullopt;
    }
    DeviceFaultOption f;
    const auto device = sim::devices::parseDevice(parts[0], error);
    if (!device) return std::nullopt;
    const auto kind = sim::devices::parseFaultKind(parts[1], error);
    if (!kind) return std::nullopt;
    const auto at = rllc::parseNumber(parts[2]);
    const auto duration = rllc::parseNumber(parts[3]);
    if (!at || !(*at >= 0)) {
        *error = "AT must be a simulation time >= 0 s";
        return std::nullopt;
    }
    if (!duration || !(*duration > 0) || *duration > 3600) {
        *error = "DURATION must be from 0 to 3600 s";
        return std::nullopt;
    }
    f.device = *device;
    f.kind = *kind;
    f.at = *at;
    f.duration = *duration;
    return f;
}

ThroughDevicesSource::ThroughDevicesSource(sim::Simulator& sim, const sim::LidarConfig& lidar,
                                           std::vector<DeviceFaultOption> faults)
    : sim_(sim), inner_(sim, fc_command_, 1.0), dir_(makePrivateDir()) {
    fc_command_.armed = false;
    sim::devices::EmulatorConfig c;
    c.dir = dir_;
    c.lidar_config = lidar;
    c.mti_baud = kMtiBaud;
    c.fc = true;
    c.fc_baud = kFcBaud;
    try {
        emulators_ = std::make_unique<sim::devices::EmulatedDevices>(c);
    } catch (...) {
        std::error_code ec;
        std::filesystem::remove_all(dir_, ec);
        throw;
    }
    paths_ = emulators_->paths();
    sensors_ = std::make_unique<DeviceSensors>(setupFor(paths_, kMtiBaud),
                                               [&sim] { return sim.clock().now(); });
    if (auto why = sensors_->validate()) throw std::runtime_error(*why);
    std::sort(faults.begin(), faults.end(),
              [](const auto& a, const auto& b) { return a.at < b.at; });
    faults_.assign(faults.begin(), faults.end());
}

ThroughDevicesSource::~ThroughDevicesSource() {
    sensors_.reset();  // the drivers close their ends first (the LiDAR's QT goes out)
    emulators_.reset();
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
}

void ThroughDevicesSource::requestDeviceFault(const DeviceFaultOption& f) {
    std::lock_guard lock(requests_mutex_);
    requests_.push_back(f);
}

std::optional<sensors::SensorFrame> ThroughDevicesSource::next() {
    if (!started_) {
        started_ = true;
        sensors_->start();  // validated in the constructor
    }
    // The simulator flies what the emulated flight controller makes of the attitude targets it
    // received (its own failsafes included); motors off until it has an opinion.
    fc_command_ = emulators_->fcCommand().value_or(sensors::VehicleCommand{});
    std::optional<sensors::SensorFrame> step = inner_.next();
    const double t = sim_.time();
    {
        std::lock_guard lock(requests_mutex_);
        for (const DeviceFaultOption& f : requests_) {
            const auto at =
                std::upper_bound(faults_.begin(), faults_.end(), f.at,
                                 [](double v, const DeviceFaultOption& x) { return v < x.at; });
            faults_.insert(at, f);
        }
        requests_.clear();
    }
    while (!faults_.empty() && faults_.front().at <= t) {
        const DeviceFaultOption& f = faults_.front();
        emulators_->fault(f.device, f.kind, f.duration, t);
        faults_.pop_front();
    }
    if (!step) {
        // Between batches (or while waiting for the next step): the drivers' handshakes and
        // replies go on.
        emulators_->service(t);
        sensors_->poll(0);
        return std::nullopt;
    }
    emulators_->publish(*step);
    emulators_->service(step->t);
    sensors_->poll(0);
    sensors::SensorFrame out = takeFrame(*sensors_, step->t).value_or(sensors::SensorFrame{});
    out.t = step->t;
    // The barometer and the battery come over the flight controller's link, as on the vehicle;
    // the dosimeter has no emulated device, so its sample comes from the simulator directly.
    out.dose = step->dose;
    return out;
}

std::vector<sensors::SourceEvent> ThroughDevicesSource::takeEvents() {
    std::vector<sensors::SourceEvent> out = inner_.takeEvents();
    for (auto& e : sensors_->takeEvents())
        out.push_back(std::move(e));
    return out;
}

}  // namespace kestrel::daemon
