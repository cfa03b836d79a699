#include "mti_emulator.h"

#include <fcntl.h>
#include <poll.h>
#include <stdlib.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <numbers>
#include <stdexcept>

#include "kestrel/drivers/xbus/encoder.h"
#include "kestrel/drivers/xbus/stream_decoder.h"

namespace kestrel::drivers::xbus::testing {
namespace {

// The product code padded as a device pads it (the driver strips it).
sim::devices::MtiIdentity identity() {
    return {kDeviceId, "MTi-G-710-2A8G4 ", {1, 8, 2, {}, {}}};
}

sensors::ImuSample fixedSample(double t) {
    constexpr double kDeg = std::numbers::pi / 180.0;
    sensors::ImuSample s;
    s.t = t;
    s.roll = kRollDeg * kDeg;
    s.pitch = kPitchDeg * kDeg;
    s.yaw = kYawDeg * kDeg;
    s.ax = kAcc[0];
    s.ay = kAcc[1];
    s.az = kAcc[2];
    s.gx = kGyro[0];
    s.gy = kGyro[1];
    s.gz = kGyro[2];
    return s;
}

}  // namespace

MtiEmulator::MtiEmulator() : model_(identity()) {
    thread_ = std::thread([this] { run(); });
}

MtiEmulator::~MtiEmulator() {
    unplug();
}

void MtiEmulator::unplug() {
    quit_ = true;
    if (thread_.joinable()) thread_.join();
    pty_.close();
}

void MtiEmulator::inject(std::vector<std::uint8_t> bytes) {
    std::lock_guard lock(inject_mutex_);
    injected_.insert(injected_.end(), bytes.begin(), bytes.end());
}

void MtiEmulator::run() {
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    auto seconds = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
    // The emulator decodes first so that it can refuse SetOutputConfiguration itself; the
    // requests it lets through go to the model as the bytes they came in.
    StreamDecoder decoder;
    std::vector<Message> messages;
    auto next = Clock::now();
    std::uint8_t buffer[512];
    while (!quit_) {
        pollfd p{pty_.fd(), POLLIN, 0};
        const int ready = ::poll(&p, 1, 2);
        if (ready > 0 && (p.revents & POLLIN)) {
            const ssize_t n = pty_.read(buffer, sizeof buffer);
            if (n > 0) {
                messages.clear();
                decoder.feed(std::span<const std::uint8_t>(buffer, static_cast<std::size_t>(n)),
                             messages);
                for (const auto& m : messages) {
                    if (!answer) continue;
                    if (m.mid == mid::kSetOutputConfiguration && error_on_set_output >= 0) {
                        pty_.writeAll(encode(mid::kError,
                                             std::vector<std::uint8_t>{
                                                 static_cast<std::uint8_t>(error_on_set_output)}));
                        continue;
                    }
                    pty_.writeAll(model_.receive(encode(m), seconds()));
                    if (m.mid == mid::kGoToMeasurement) ++measurement_entries;
                }
            } else {
                ::usleep(2000);  // EIO: the slave side is closed
            }
        } else if (ready > 0) {
            // POLLHUP: no slave open right now (the driver is between opens).
            ::usleep(2000);
        }
        const auto now = Clock::now();
        if (model_.measuring() && now >= next) {
            next = now + std::chrono::microseconds(static_cast<long>(1e6 / rate_hz.load()));
            std::vector<std::uint8_t> extra;
            {
                std::lock_guard lock(inject_mutex_);
                extra.swap(injected_);
            }
            if (!extra.empty()) pty_.writeAll(extra);
            if (streaming) {
                const auto frame = model_.sample(fixedSample(seconds()));
                if (!frame.empty()) {
                    pty_.writeAll(frame);
                    ++samples_sent;
                }
            }
        }
    }
}

}  // namespace kestrel::drivers::xbus::testing
