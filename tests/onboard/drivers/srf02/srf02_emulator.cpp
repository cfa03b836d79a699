#include "srf02_emulator.h"

#include <fcntl.h>
#include <poll.h>
#include <stdlib.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>

#include "kestrel/sim/devices/srf02_model.h"

namespace kestrel::drivers::srf02::testing {

Srf02Emulator::Srf02Emulator(std::vector<std::uint16_t> script, std::uint8_t address)
    : script_(std::move(script)), address_(address) {
    if (script_.empty()) script_.push_back(0);
    thread_ = std::thread([this] { run(); });
}

Srf02Emulator::~Srf02Emulator() {
    unplug();
}

void Srf02Emulator::unplug() {
    quit_ = true;
    if (thread_.joinable()) thread_.join();
    pty_.close();
}

void Srf02Emulator::inject(std::vector<std::uint8_t> bytes) {
    std::lock_guard lock(inject_mutex_);
    injected_.insert(injected_.end(), bytes.begin(), bytes.end());
}

void Srf02Emulator::run() {
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    auto seconds = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
    sim::devices::Srf02Config config;
    config.address = address_;
    config.ranging_time = delay_ms.load() / 1000.0;
    sim::devices::Srf02Model model(config);
    std::size_t next = 0;
    std::uint8_t buffer[64];
    while (!quit_) {
        pollfd p{pty_.fd(), POLLIN, 0};
        const int ready = ::poll(&p, 1, 1);
        if (ready > 0 && (p.revents & POLLIN)) {
            const ssize_t n = pty_.read(buffer, sizeof buffer);
            if (n > 0) {
                const auto before = model.commands();
                const auto reply = model.receive(
                    std::span<const std::uint8_t>(buffer, static_cast<std::size_t>(n)), seconds());
                commands += static_cast<int>(model.commands() - before);
                if (answer && !reply.empty()) pty_.writeAll(reply);
            }
            if (n <= 0) ::usleep(1000);  // EIO: the slave side is closed
        } else if (ready > 0) {
            ::usleep(1000);  // POLLHUP: no slave open right now
        }
        std::vector<std::uint8_t> extra;
        {
            std::lock_guard lock(inject_mutex_);
            extra.swap(injected_);
        }
        if (!extra.empty()) pty_.writeAll(extra);
        // The range the pending ranging measures: the script's next value (cm), consumed by the
        // reply that carries it.
        model.setRange({0, script_[next % script_.size()] / 100.0});
        const auto done = model.due(seconds());
        if (!done.empty() && answer) {
            pty_.writeAll(done);
            ++replies;
            ++next;
        }
    }
}

}  // namespace kestrel::drivers::srf02::testing
