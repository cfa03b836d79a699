// TelemetryBroadcaster: pushes `TEL` built from a VehicleStateSource to every authenticated
// session at a fixed rate (default 25 Hz; RLLC requires >= 20 Hz), and measures the rate it
// actually achieves (STATUS `telemetry` component: rate_hz over the last 2 s).
//
// Ticks are scheduled on absolute deadlines (no drift); when the I/O thread falls more than one
// period behind, missed ticks are skipped rather than bunched.
// Threads: start()/stop() and statusReport() are thread-safe; ticks run on the I/O thread.
#pragma once

#include <atomic>
#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>
#include <chrono>
#include <cstdint>
#include <mutex>

#include "kestrel/onboard/clock.h"
#include "kestrel/protocol/telemetry.h"
#include "kestrel/server/rate_meter.h"
#include "kestrel/server/vehicle_state_source.h"

namespace kestrel::server {

class Server;

class TelemetryBroadcaster {
  public:
    static constexpr double kDefaultRateHz = 25.0;

    // Throws std::invalid_argument unless 0 < rate_hz <= 1000. All references must outlive this.
    TelemetryBroadcaster(boost::asio::io_context& io, Server& server,
                         const VehicleStateSource& source, const onboard::Clock& clock,
                         double rate_hz = kDefaultRateHz);

    void start();
    void stop();

    double targetRateHz() const { return rate_hz_; }
    std::uint64_t ticks() const { return ticks_.load(); }
    // state=ok|failed|off rate_hz=<achieved> target_hz=<configured> ticks=<n> errors=<n>
    rllc::KeyValues statusReport() const;

  private:
    void schedule();
    void tick();

    boost::asio::io_context& io_;
    Server& server_;
    const VehicleStateSource& source_;
    const onboard::Clock& clock_;
    const double rate_hz_;
    const std::chrono::steady_clock::duration period_;
    boost::asio::steady_timer timer_;
    std::chrono::steady_clock::time_point next_;
    bool running_ = false;  // I/O thread only

    mutable std::mutex meter_mutex_;
    mutable RateMeter meter_;
    std::atomic<std::uint64_t> ticks_{0};
    std::atomic<std::uint64_t> errors_{0};
    std::atomic<bool> failing_{false};
    std::atomic<bool> active_{false};
};

}  // namespace kestrel::server
