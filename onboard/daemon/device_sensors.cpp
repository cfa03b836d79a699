#include "device_sensors.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace kestrel::daemon {
namespace {

namespace scip2 = drivers::scip2;
namespace xbus = drivers::xbus;
namespace srf02 = drivers::srf02;
using sensors::SourceEventLevel;

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

std::string scanText(const sensors::LidarScan& s) {
    std::size_t returns = 0;
    for (float r : s.range)
        returns += std::isfinite(r);
    return std::to_string(s.range.size()) + " beams, " + std::to_string(returns) + " returns";
}

std::string imuText(const sensors::ImuSample& s) {
    char text[128];
    std::snprintf(text, sizeof text, "roll %.1f pitch %.1f yaw %.1f deg, az %.2f m/s2",
                  s.roll * kRadToDeg, s.pitch * kRadToDeg, s.yaw * kRadToDeg, s.az);
    return text;
}

std::string sonarText(const sensors::SonarSample& s) {
    if (!std::isfinite(s.range)) return "no lock";
    char text[32];
    std::snprintf(text, sizeof text, "%.2f m", s.range);
    return text;
}

std::string hex(std::uint64_t v) {
    char text[24];
    std::snprintf(text, sizeof text, "%08llX", static_cast<unsigned long long>(v));
    return text;
}

}  // namespace

double DeviceSensors::Rate::hz(double now) {
    while (!times.empty() && times.front() < now - 1.0)
        times.pop_front();
    return static_cast<double>(times.size());
}

DeviceSensors::DeviceSensors(DeviceSetup setup, std::function<double()> clock)
    : setup_(std::move(setup)), clock_(std::move(clock)) {
    auto add = [this](const char* sensor, const char* driver, std::string endpoint) {
        sensors::DeviceStatus s;
        s.sensor = sensor;
        s.driver = driver;
        s.endpoint = std::move(endpoint);
        s.state = "connecting";
        status_.push_back(std::move(s));
        lost_.push_back(false);
        return status_.size() - 1;
    };
    if (setup_.lidar) {
        lidar_index_ = add("lidar", "scip2", setup_.lidar->endpoint);
        scip2::Scip2Callbacks callbacks;
        callbacks.on_scan = [this](const scip2::DecodedScan& s) { scan(s); };
        callbacks.on_event = [this](const scip2::Scip2Event& e) {
            using K = scip2::Scip2EventKind;
            if (e.device) {
                std::lock_guard lock(mutex_);
                sensors::DeviceStatus& d = status_[lidar_index_];
                d.model = !e.device->version.product.empty() ? e.device->version.product
                                                             : e.device->geometry.model;
                d.firmware = e.device->version.firmware;
                d.serial = e.device->version.serial;
            }
            switch (e.kind) {
                case K::Connected:
                    event(lidar_index_, "LiDAR", SourceEventLevel::Info, "ok", e.text);
                    break;
                case K::Error:
                    event(lidar_index_, "LiDAR", SourceEventLevel::Error, "", e.text);
                    break;
                case K::Warning:
                    event(lidar_index_, "LiDAR", SourceEventLevel::Warning, "", e.text);
                    break;
                case K::Stalled:
                    event(lidar_index_, "LiDAR", SourceEventLevel::Warning, "stalled", e.text);
                    break;
                case K::Resumed:
                    event(lidar_index_, "LiDAR", SourceEventLevel::Info, "ok", e.text);
                    break;
                case K::Reconnecting:
                    event(lidar_index_, "LiDAR", SourceEventLevel::Warning, "reconnecting", e.text);
                    break;
            }
        };
        callbacks.on_raw = rawTap("lidar");
        lidar_device_ =
            std::make_unique<scip2::Scip2Device>(io_, *setup_.lidar, clock_, std::move(callbacks));
    }
    if (setup_.imu) {
        imu_index_ = add("imu", "xbus", setup_.imu->path);
        xbus::XbusCallbacks callbacks;
        callbacks.on_sample = [this](const sensors::ImuSample& s) { imuSample(s); };
        callbacks.on_event = [this](const xbus::XbusEvent& e) {
            using K = xbus::XbusEventKind;
            if (e.device) {
                std::lock_guard lock(mutex_);
                sensors::DeviceStatus& d = status_[imu_index_];
                d.model = e.device->product_code;
                d.firmware = xbus::firmwareText(e.device->firmware);
                d.serial = hex(e.device->device_id);
            }
            switch (e.kind) {
                case K::Connected:
                    event(imu_index_, "IMU", SourceEventLevel::Info, "ok", e.text);
                    break;
                case K::Error:
                    event(imu_index_, "IMU", SourceEventLevel::Error, "", e.text);
                    break;
                case K::Stalled:
                    event(imu_index_, "IMU", SourceEventLevel::Warning, "stalled", e.text);
                    break;
                case K::Resumed:
                    event(imu_index_, "IMU", SourceEventLevel::Info, "ok", e.text);
                    break;
                case K::Reconnecting:
                    event(imu_index_, "IMU", SourceEventLevel::Warning, "reconnecting", e.text);
                    break;
                case K::Warning:
                    event(imu_index_, "IMU", SourceEventLevel::Warning, "", e.text);
                    break;
            }
        };
        callbacks.on_raw = rawTap("imu");
        imu_device_ = std::make_unique<xbus::XbusSerialDevice>(io_, *setup_.imu, clock_,
                                                               std::move(callbacks));
    }
    if (setup_.sonar) {
        sonar_index_ = add("sonar", "srf02", setup_.sonar->path);
        srf02::Srf02Callbacks callbacks;
        callbacks.on_sample = [this](const sensors::SonarSample& s) { sonarSample(s); };
        callbacks.on_event = [this](const srf02::Srf02Event& e) {
            using K = srf02::Srf02EventKind;
            switch (e.kind) {
                case K::Connected:
                    // The SRF02 has no handshake: the port is open, the samples will tell.
                    event(sonar_index_, "Sonar", SourceEventLevel::Info, "ok", e.text);
                    break;
                case K::Error:
                    event(sonar_index_, "Sonar", SourceEventLevel::Error, "", e.text);
                    break;
                case K::Stalled:
                    event(sonar_index_, "Sonar", SourceEventLevel::Warning, "stalled", e.text);
                    break;
                case K::Resumed:
                    event(sonar_index_, "Sonar", SourceEventLevel::Info, "ok", e.text);
                    break;
                case K::Reconnecting:
                    event(sonar_index_, "Sonar", SourceEventLevel::Warning, "reconnecting", e.text);
                    break;
            }
        };
        callbacks.on_raw = rawTap("sonar");
        sonar_device_ = std::make_unique<srf02::Srf02SerialDevice>(io_, *setup_.sonar, clock_,
                                                                   std::move(callbacks));
    }
    if (setup_.fc) {
        fc_index_ = add("fc", "mavlink", setup_.fc->link.endpoint.text());
        drivers::mavlink::FcLinkCallbacks callbacks;
        // The FC's IMU and distance sensor stand in only for a missing XSens / SRF02: two
        // sources of one quantity would interleave in the frames.
        const bool fc_imu = !setup_.imu, fc_sonar = !setup_.sonar;
        callbacks.on_imu = [this, fc_imu](const sensors::ImuSample& s) {
            if (!fc_imu) return;
            imu_.push_back(s);
            fcSample(s.t, "IMU " + imuText(s));
        };
        callbacks.on_sonar = [this, fc_sonar](const sensors::SonarSample& s) {
            if (!fc_sonar) return;
            sonar_.push_back(s);
            fcSample(s.t, "distance " + sonarText(s));
        };
        callbacks.on_baro = [this](const sensors::BaroSample& s) {
            baro_.push_back(s);
            char text[48];
            std::snprintf(text, sizeof text, "baro %.2f m", s.height);
            fcSample(s.t, text);
        };
        callbacks.on_battery = [this](const sensors::BatterySample& s) {
            battery_.push_back(s);
            char text[64];
            std::snprintf(text, sizeof text, "battery %.2f V %.1f A", s.voltage, s.current);
            fcSample(s.t, text);
        };
        callbacks.on_event = [this](const sensors::SourceEvent& e) {
            // The link's and the session's lines; the device's state follows the link.
            std::string state;
            if (e.text.rfind("opened ", 0) == 0 || e.text.rfind("listening on ", 0) == 0 ||
                e.text.rfind("flight controller seen", 0) == 0 ||
                e.text.find("link up") != std::string::npos)
                state = "ok";
            if (e.text.rfind("reopening ", 0) == 0) state = "reconnecting";
            if (e.text.find(": link lost") != std::string::npos) state = "stalled";
            event(fc_index_, "FC", e.level, state, e.text);
        };
        // Not into the raw sink: the black box's raw records know the sensors only (absent).
        fc_link_ = std::make_shared<drivers::mavlink::FlightControllerLink>(io_, *setup_.fc, clock_,
                                                                            std::move(callbacks));
    }
}

void DeviceSensors::fcSample(double t, std::string text) {
    rates_[fc_index_].times.push_back(t);
    std::lock_guard lock(mutex_);
    sensors::DeviceStatus& d = status_[fc_index_];
    ++d.samples;
    d.rate_hz = rates_[fc_index_].hz(t);
    d.last_sample_t = t;
    d.last_sample = std::move(text);
}

sensors::RawTap DeviceSensors::rawTap(const char* device) {
    return
        [this, device](sensors::RawDirection dir, std::span<const std::uint8_t> bytes, double t) {
            if (raw_sink_) raw_sink_(device, dir, bytes, t);
        };
}

std::string DeviceSensors::rawDevices() const {
    std::string s;
    const auto add = [&](const std::string& word) { s += (s.empty() ? "" : " ") + word; };
    if (setup_.lidar) add("lidar=scip2");
    if (setup_.imu) add("imu=xbus");
    if (setup_.sonar) add("sonar=srf02");
    if (setup_.lidar) {
        // What shapes a scan beyond the bytes (scip2::ScanReplayConfig); %.17g reads back exactly.
        char text[160];
        std::snprintf(text, sizeof text,
                      "lidar.upside_down=%d lidar.yaw=%.17g lidar.extra_latency_s=%.17g",
                      setup_.lidar->mount.upside_down ? 1 : 0, setup_.lidar->mount.yaw,
                      setup_.lidar->extra_latency_s);
        add(text);
    }
    return s;
}

DeviceSensors::~DeviceSensors() {
    stop();
}

std::optional<std::string> DeviceSensors::start() {
    if (started_) return std::nullopt;
    if (auto why = validate()) return why;
    if (lidar_device_) lidar_device_->start();
    if (imu_device_) imu_device_->start();
    if (sonar_device_) sonar_device_->start();
    if (fc_link_) fc_link_->start();
    started_ = true;
    return std::nullopt;
}

std::optional<std::string> DeviceSensors::validate() const {
    if (setup_.lidar) {
        if (auto why = scip2::validate(*setup_.lidar))
            return "--lidar scip2:" + setup_.lidar->endpoint + ": " + *why;
    }
    if (setup_.imu) {
        if (auto why = xbus::validate(*setup_.imu))
            return "--imu xbus:" + setup_.imu->path + ": " + *why;
    }
    if (setup_.sonar) {
        if (auto why = srf02::validate(*setup_.sonar))
            return "--sonar srf02:" + setup_.sonar->path + ": " + *why;
    }
    if (setup_.fc) {
        if (auto why = drivers::mavlink::validate(*setup_.fc))
            return "--fc mavlink: " + setup_.fc->link.endpoint.text() + ": " + *why;
    }
    return std::nullopt;
}

void DeviceSensors::stop() {
    if (!started_) return;
    started_ = false;
    if (lidar_device_) lidar_device_->stop();
    if (imu_device_) imu_device_->stop();
    if (sonar_device_) sonar_device_->stop();
    if (fc_link_) fc_link_->stop();
    // Run the stops (and the LiDAR's QT) to completion; the handlers they cancel finish here.
    if (io_.stopped()) io_.restart();
    io_.poll();
}

void DeviceSensors::poll(double max_wait_s) {
    if (io_.stopped()) io_.restart();
    io_.poll();
    if (hasSamples() || !(max_wait_s > 0)) {
        // Also on this early return, which is every call of a caller that never waits
        // (ThroughDevicesSource polls with 0) or that finds samples queued: otherwise STATUS's
        // error counts stayed 0 whatever the drivers dropped.
        refreshErrors();
        return;
    }
    const auto deadline = std::chrono::steady_clock::now() +
                          std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                              std::chrono::duration<double>(max_wait_s));
    while (!hasSamples()) {
        const auto now = std::chrono::steady_clock::now();
        if (now >= deadline) break;
        if (io_.stopped()) io_.restart();
        if (io_.run_one_until(deadline) == 0 && io_.stopped()) break;  // no work at all
    }
    if (io_.stopped()) io_.restart();
    io_.poll();
    refreshErrors();
}

// A driver that is not connected is already opening and configuring its device on its own:
// restarting it would only cut that short (the safety monitor asks every second, an MTi's
// configuration may take 1.5 s to give up), and it would never get to say what is wrong.
void DeviceSensors::reinitialise(const std::string& sensor) {
    if (!started_) return;
    auto restart = [](auto& device) {
        if (!device || !device->connected()) return;
        device->stop();
        device->start();
    };
    if (sensor == "lidar") restart(lidar_device_);
    if (sensor == "imu") restart(imu_device_);
    if (sensor == "sonar") restart(sonar_device_);
}

std::vector<sensors::SourceEvent> DeviceSensors::takeEvents() {
    std::vector<sensors::SourceEvent> out;
    out.swap(events_);
    return out;
}

std::vector<sensors::DeviceStatus> DeviceSensors::devices() const {
    std::lock_guard lock(mutex_);
    return status_;
}

void DeviceSensors::scan(const drivers::scip2::DecodedScan& s) {
    const double now = clock_();
    lidar_.push_back(s.scan);
    rates_[lidar_index_].times.push_back(now);
    std::lock_guard lock(mutex_);
    sensors::DeviceStatus& d = status_[lidar_index_];
    ++d.samples;
    d.rate_hz = rates_[lidar_index_].hz(now);
    d.last_sample_t = s.scan.t;
    d.last_sample = scanText(s.scan);
}

void DeviceSensors::imuSample(const sensors::ImuSample& s) {
    imu_.push_back(s);
    rates_[imu_index_].times.push_back(s.t);
    std::lock_guard lock(mutex_);
    sensors::DeviceStatus& d = status_[imu_index_];
    ++d.samples;
    d.rate_hz = rates_[imu_index_].hz(s.t);
    d.last_sample_t = s.t;
    d.last_sample = imuText(s);
}

void DeviceSensors::sonarSample(const sensors::SonarSample& s) {
    sonar_.push_back(s);
    rates_[sonar_index_].times.push_back(s.t);
    std::lock_guard lock(mutex_);
    sensors::DeviceStatus& d = status_[sonar_index_];
    ++d.samples;
    d.rate_hz = rates_[sonar_index_].hz(s.t);
    d.last_sample_t = s.t;
    d.last_sample = sonarText(s);
}

void DeviceSensors::event(std::size_t index, const char* source, SourceEventLevel level,
                          std::string state, std::string text) {
    const bool reconnecting = state == "reconnecting";
    {
        std::lock_guard lock(mutex_);
        sensors::DeviceStatus& d = status_[index];
        if (!state.empty()) d.state = state;
        if (level == SourceEventLevel::Error) d.last_error = text;
        if (state == "ok") {
            lost_[index] = false;
            // The connection names the device as it identified itself, and where it is.
            if (level == SourceEventLevel::Info && d.samples == 0 && !d.model.empty() &&
                text.find(d.endpoint) == std::string::npos) {
                text = text.find(d.model) != std::string::npos ? d.describe()
                                                               : d.describe() + ": " + text;
            }
        }
    }
    if (reconnecting) {
        if (lost_[index]) return;  // the retries of one loss: counted by the driver, not told
        lost_[index] = true;
    }
    events_.push_back({level, source, std::move(text)});
}

void DeviceSensors::refreshErrors() {
    std::lock_guard lock(mutex_);
    if (lidar_device_) {
        const auto s = lidar_device_->stats();
        status_[lidar_index_].errors = s.rejected + s.bad_scans + s.status_errors + s.failures;
    }
    if (imu_device_) {
        const auto s = imu_device_->stats();
        status_[imu_index_].errors = s.checksum_failures + s.bad_mtdata2 + s.failures;
    }
    if (sonar_device_) {
        const auto s = sonar_device_->stats();
        status_[sonar_index_].errors = s.missed + s.failures;
    }
    if (fc_link_) {
        const auto s = fc_link_->stats();
        status_[fc_index_].errors = s.crc_failures + s.failures;
    }
}

}  // namespace kestrel::daemon
