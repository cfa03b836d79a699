#include "kestrel/sim/devices/emulated_devices.h"

#include <stdexcept>

#include "kestrel/drivers/srf02/command.h"

namespace kestrel::sim::devices {
namespace {

std::span<const std::uint8_t> asBytes(const std::string& s) {
    return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

}  // namespace

const char* deviceName(Device device) {
    switch (device) {
        case Device::Lidar:
            return "lidar";
        case Device::LidarTcp:
            return "lidar-tcp";
        case Device::Imu:
            return "imu";
        case Device::Sonar:
            return "sonar";
        case Device::Fc:
            return "fc";
    }
    return "unknown";
}

std::optional<Device> parseDevice(std::string_view name, std::string* error) {
    for (const auto d : {Device::Lidar, Device::LidarTcp, Device::Imu, Device::Sonar, Device::Fc})
        if (name == deviceName(d)) return d;
    if (error)
        *error = "unknown device '" + std::string(name) + "' (lidar, lidar-tcp, imu, sonar, fc)";
    return std::nullopt;
}

const char* fcFaultName(FcFault kind) {
    switch (kind) {
        case FcFault::HeartbeatStop:
            return "heartbeat-stop";
        case FcFault::RefuseArm:
            return "refuse-arm";
        case FcFault::RefuseMode:
            return "refuse-mode";
    }
    return "unknown";
}

std::optional<FcFault> parseFcFault(std::string_view name, std::string* error) {
    for (const auto k : {FcFault::HeartbeatStop, FcFault::RefuseArm, FcFault::RefuseMode})
        if (name == fcFaultName(k)) return k;
    if (error)
        *error = "unknown flight-controller fault '" + std::string(name) +
                 "' (heartbeat-stop, refuse-arm, refuse-mode)";
    return std::nullopt;
}

EmulatedDevices::EmulatedDevices(EmulatorConfig config) : config_(std::move(config)) {
    for (std::size_t i = 0; i < kDeviceCount; ++i)
        slots_[i].faults = FaultInjector(config_.seed * kDeviceCount + i);
    config_.srf02.address = config_.sonar_address;
    if (config_.lidar) {
        urg_ = std::make_unique<UrgModel>(config_.urg_identity, geometryFor(config_.lidar_config),
                                          config_.urg_options);
        lidar_port_ = std::make_unique<PtyPort>(config_.dir, "lidar");
    }
    if (config_.tcp_port) {
        urg_tcp_ = std::make_unique<UrgModel>(
            config_.urg_identity, geometryFor(config_.lidar_config), config_.urg_options);
        tcp_port_ = std::make_unique<TcpLidarPort>(*config_.tcp_port);
    }
    if (config_.imu) {
        mti_ = std::make_unique<MtiModel>(config_.mti_identity);
        imu_port_ = std::make_unique<PtyPort>(config_.dir, "imu");
    }
    if (config_.sonar) {
        srf02_ = std::make_unique<Srf02Model>(config_.srf02);
        sonar_port_ = std::make_unique<PtyPort>(config_.dir, "sonar");
    }
    if (config_.fc) {
        fc_ = std::make_unique<FcModel>(config_.fc_config);
        fc_port_ = std::make_unique<PtyPort>(config_.dir, "fc");
    }
}

EmulatedDevices::~EmulatedDevices() = default;

DevicePaths EmulatedDevices::paths() const {
    DevicePaths p;
    if (lidar_port_) p.lidar = lidar_port_->linkPath();
    if (imu_port_) p.imu = imu_port_->linkPath();
    if (sonar_port_) p.sonar = sonar_port_->linkPath();
    if (fc_port_) p.fc = fc_port_->linkPath();
    if (tcp_port_) p.tcp_port = tcp_port_->port();
    return p;
}

bool EmulatedDevices::enabled(Device device) const {
    switch (device) {
        case Device::Lidar:
            return lidar_port_ != nullptr;
        case Device::LidarTcp:
            return tcp_port_ != nullptr;
        case Device::Imu:
            return imu_port_ != nullptr;
        case Device::Sonar:
            return sonar_port_ != nullptr;
        case Device::Fc:
            return fc_port_ != nullptr;
    }
    return false;
}

const UrgModel* EmulatedDevices::urg(Device device) const {
    return device == Device::LidarTcp ? urg_tcp_.get()
           : device == Device::Lidar  ? urg_.get()
                                      : nullptr;
}

bool EmulatedDevices::baudMatches(Device device) const {
    const PtyPort* port = device == Device::Imu     ? imu_port_.get()
                          : device == Device::Sonar ? sonar_port_.get()
                          : device == Device::Fc    ? fc_port_.get()
                                                    : nullptr;
    if (!port) return true;  // the LiDAR: USB CDC-ACM or TCP, no line speed
    const unsigned want = device == Device::Imu  ? config_.mti_baud
                          : device == Device::Fc ? config_.fc_baud
                                                 : drivers::srf02::kBaudRate;
    const auto have = port->baud();
    return !have || *have == want;  // unplugged: nothing to mismatch
}

void EmulatedDevices::publish(const sensors::SensorFrame& frame) {
    if (frame.imu && mti_) {
        const auto bytes = mti_->sample(*frame.imu);
        if (!bytes.empty()) send(Device::Imu, bytes, frame.t);
    }
    if (frame.lidar) {
        if (urg_) urg_->publish(*frame.lidar);
        if (urg_tcp_) urg_tcp_->publish(*frame.lidar);
    }
    if (frame.sonar && srf02_) srf02_->setRange(*frame.sonar);
    if (fc_) fc_->sense(frame);
}

void EmulatedDevices::send(Device device, std::span<const std::uint8_t> bytes, double t) {
    Slot& s = slot(device);
    auto pieces = s.faults.apply(bytes, t);
    if (!baudMatches(device))
        for (auto& piece : pieces)
            for (auto& b : piece)
                b = garbleByte(b);
    writePieces(device, pieces);
}

void EmulatedDevices::writePieces(Device device,
                                  const std::vector<std::vector<std::uint8_t>>& pieces) {
    Slot& s = slot(device);
    for (const auto& piece : pieces) {
        // Each piece is its own write() (a Split fault's fragments reach the host separately
        // when it reads as fast as they come; a pty may still join pieces it has not read).
        std::uint64_t dropped_before = 0, dropped_after = 0;
        switch (device) {
            case Device::Lidar:
                dropped_before = lidar_port_->dropped();
                lidar_port_->write(piece);
                dropped_after = lidar_port_->dropped();
                break;
            case Device::LidarTcp:
                dropped_before = tcp_port_->dropped();
                tcp_port_->write(piece);
                dropped_after = tcp_port_->dropped();
                break;
            case Device::Imu:
                dropped_before = imu_port_->dropped();
                imu_port_->write(piece);
                dropped_after = imu_port_->dropped();
                break;
            case Device::Sonar:
                dropped_before = sonar_port_->dropped();
                sonar_port_->write(piece);
                dropped_after = sonar_port_->dropped();
                break;
            case Device::Fc:
                dropped_before = fc_port_->dropped();
                fc_port_->write(piece);
                dropped_after = fc_port_->dropped();
                break;
        }
        const std::uint64_t lost = dropped_after - dropped_before;
        s.counters.bytes_out += piece.size() > lost ? piece.size() - lost : 0;
    }
}

void EmulatedDevices::service(double t) {
    for (const auto d : {Device::Lidar, Device::LidarTcp, Device::Imu, Device::Sonar, Device::Fc}) {
        if (!enabled(d)) continue;
        Slot& s = slot(d);
        if (s.replug_at && t >= *s.replug_at) replug(d);
        const bool baud_ok = baudMatches(d);
        switch (d) {
            case Device::Lidar: {
                const auto in = lidar_port_->read();
                s.counters.bytes_in += in.size();
                const std::string host(in.begin(), in.end());
                const std::string reply = urg_->receive(host, t) + urg_->due(t);
                if (!reply.empty()) send(d, asBytes(reply), t);
                lidar_port_->flush();
                break;
            }
            case Device::LidarTcp: {
                bool connected = false;
                const auto in = tcp_port_->read(&connected);
                // A new connection is a new session: nothing of the last client's requests.
                if (connected) {
                    retire(d);
                    urg_tcp_ = std::make_unique<UrgModel>(config_.urg_identity,
                                                          geometryFor(config_.lidar_config),
                                                          config_.urg_options);
                }
                s.counters.bytes_in += in.size();
                const std::string host(in.begin(), in.end());
                const std::string reply = urg_tcp_->receive(host, t) + urg_tcp_->due(t);
                if (!reply.empty()) send(d, asBytes(reply), t);
                tcp_port_->flush();
                break;
            }
            case Device::Imu: {
                const auto in = imu_port_->read();
                s.counters.bytes_in += in.size();
                // At the wrong speed the device reads noise: nothing it could answer.
                if (baud_ok && !in.empty()) {
                    const auto reply = mti_->receive(in, t);
                    if (!reply.empty()) send(d, reply, t);
                }
                imu_port_->flush();
                break;
            }
            case Device::Sonar: {
                const auto in = sonar_port_->read();
                s.counters.bytes_in += in.size();
                std::vector<std::uint8_t> reply;
                if (baud_ok && !in.empty()) reply = srf02_->receive(in, t);
                const auto done = srf02_->due(t);
                reply.insert(reply.end(), done.begin(), done.end());
                if (!reply.empty()) send(d, reply, t);
                sonar_port_->flush();
                break;
            }
            case Device::Fc: {
                // The fault windows switch the model's behaviour faults on and off; the run's
                // configured ones stay on throughout.
                auto on = [&](FcFault k) {
                    for (const auto& w : fc_faults_)
                        if (w.kind == k && t >= w.start && t < w.end) return true;
                    return false;
                };
                fc_->setHeartbeatStop(config_.fc_config.heartbeat_stop ||
                                      on(FcFault::HeartbeatStop));
                fc_->setRefuseArm(config_.fc_config.refuse_arm || on(FcFault::RefuseArm));
                fc_->setRefuseMode(config_.fc_config.refuse_mode || on(FcFault::RefuseMode));
                const auto in = fc_port_->read();
                s.counters.bytes_in += in.size();
                // The FC runs whether or not a host listens (it flies the vehicle): due() every
                // step; each frame is its own write, so a Corrupt fault spoils every frame.
                if (baud_ok && !in.empty())
                    for (const auto& f : fc_->receive(in, t))
                        send(d, f, t);
                for (const auto& f : fc_->due(t))
                    send(d, f, t);
                fc_port_->flush();
                break;
            }
        }
        auto held = s.faults.poll(t);
        if (!held.empty()) {
            if (!baud_ok)
                for (auto& piece : held)
                    for (auto& b : piece)
                        b = garbleByte(b);
            writePieces(d, held);
        }
    }
}

void EmulatedDevices::fault(Device device, FaultKind kind, double duration, double t) {
    if (!enabled(device)) return;
    if (kind == FaultKind::Unplug) {
        unplug(device);
        slot(device).replug_at = t + duration;
        return;
    }
    slot(device).faults.set(kind, t, duration);
}

void EmulatedDevices::fcFault(FcFault kind, double duration, double t) {
    if (!fc_ || !(duration > 0)) return;
    fc_faults_.push_back({kind, t, t + duration});
}

std::optional<sensors::VehicleCommand> EmulatedDevices::fcCommand() const {
    if (!fc_) return std::nullopt;
    return fc_->command();
}

void EmulatedDevices::unplug(Device device) {
    if (!enabled(device)) return;
    Slot& s = slot(device);
    bool was = false;
    switch (device) {
        case Device::Lidar:
            was = lidar_port_->plugged();
            lidar_port_->unplug();
            break;
        case Device::LidarTcp:
            was = tcp_port_->plugged();
            tcp_port_->unplug();
            break;
        case Device::Imu:
            was = imu_port_->plugged();
            imu_port_->unplug();
            break;
        case Device::Sonar:
            was = sonar_port_->plugged();
            sonar_port_->unplug();
            break;
        case Device::Fc:
            was = fc_port_->plugged();
            fc_port_->unplug();
            break;
    }
    if (was) ++s.counters.unplugs;
}

void EmulatedDevices::replug(Device device) {
    if (!enabled(device)) return;
    Slot& s = slot(device);
    s.replug_at.reset();
    // A replugged device has been powered off: it starts from its power-up state.
    retire(device);
    const auto geometry = geometryFor(config_.lidar_config);
    switch (device) {
        case Device::Lidar:
            if (lidar_port_->plugged()) return;
            lidar_port_->replug();
            urg_ = std::make_unique<UrgModel>(config_.urg_identity, geometry, config_.urg_options);
            break;
        case Device::LidarTcp:
            if (tcp_port_->plugged()) return;
            tcp_port_->replug();
            urg_tcp_ =
                std::make_unique<UrgModel>(config_.urg_identity, geometry, config_.urg_options);
            break;
        case Device::Imu:
            if (imu_port_->plugged()) return;
            imu_port_->replug();
            mti_ = std::make_unique<MtiModel>(config_.mti_identity);
            break;
        case Device::Sonar:
            if (sonar_port_->plugged()) return;
            sonar_port_->replug();
            srf02_ = std::make_unique<Srf02Model>(config_.srf02);
            break;
        case Device::Fc:
            // The cable, not the flight controller's power: the same FcModel goes on.
            if (fc_port_->plugged()) return;
            fc_port_->replug();
            break;
    }
}

void EmulatedDevices::retire(Device device) {
    // The slot keeps the counts of a model about to be replaced (counters() adds the live model's).
    DeviceCounters& c = slot(device).counters;
    switch (device) {
        case Device::Lidar:
        case Device::LidarTcp:
            if (const auto* u = urg(device)) {
                c.commands += u->commands();
                c.frames += u->scansSent();
            }
            break;
        case Device::Imu:
            if (mti_) {
                c.commands += mti_->commands();
                c.frames += mti_->samplesSent();
            }
            break;
        case Device::Sonar:
            if (srf02_) {
                c.commands += srf02_->commands();
                c.frames += srf02_->rangings();
            }
            break;
        case Device::Fc:
            break;  // the FcModel is never replaced: counters() reads it
    }
}

DeviceCounters EmulatedDevices::counters(Device device) const {
    DeviceCounters c = slot(device).counters;
    // The models count requests and frames; retire() kept the counts of earlier power-ups.
    switch (device) {
        case Device::Lidar:
        case Device::LidarTcp:
            if (const auto* u = urg(device)) {
                c.commands += u->commands();
                c.frames += u->scansSent();
            }
            if (device == Device::Lidar && lidar_port_) c.dropped = lidar_port_->dropped();
            if (device == Device::LidarTcp && tcp_port_) c.dropped = tcp_port_->dropped();
            break;
        case Device::Imu:
            if (mti_) {
                c.commands += mti_->commands();
                c.frames += mti_->samplesSent();
            }
            if (imu_port_) c.dropped = imu_port_->dropped();
            break;
        case Device::Sonar:
            if (srf02_) {
                c.commands += srf02_->commands();
                c.frames += srf02_->rangings();
            }
            if (sonar_port_) c.dropped = sonar_port_->dropped();
            break;
        case Device::Fc:
            if (fc_) {
                c.commands += fc_->counters().commands;
                c.frames += fc_->counters().frames_out;
            }
            if (fc_port_) c.dropped = fc_port_->dropped();
            break;
    }
    c.dropped += slot(device).faults.dropped();
    return c;
}

}  // namespace kestrel::sim::devices
