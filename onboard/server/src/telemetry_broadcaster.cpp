#include "kestrel/server/telemetry_broadcaster.h"

#include <boost/asio/post.hpp>
#include <exception>
#include <stdexcept>

#include "kestrel/server/log.h"
#include "kestrel/server/server.h"

namespace kestrel::server {

TelemetryBroadcaster::TelemetryBroadcaster(boost::asio::io_context& io, Server& server,
                                           const VehicleStateSource& source,
                                           const onboard::Clock& clock, double rate_hz)
    : io_(io),
      server_(server),
      source_(source),
      clock_(clock),
      rate_hz_(rate_hz),
      period_(std::chrono::duration_cast<std::chrono::steady_clock::duration>(
          std::chrono::duration<double>(rate_hz > 0 ? 1.0 / rate_hz : 1.0))),
      timer_(io) {
    if (!(rate_hz > 0 && rate_hz <= 1000)) {
        throw std::invalid_argument("telemetry rate must be in (0, 1000] Hz");
    }
}

void TelemetryBroadcaster::start() {
    boost::asio::post(io_, [this] {
        if (running_) return;
        running_ = true;
        active_ = true;
        next_ = std::chrono::steady_clock::now();
        tick();
    });
}

void TelemetryBroadcaster::stop() {
    boost::asio::post(io_, [this] {
        running_ = false;
        active_ = false;
        timer_.cancel();
    });
}

void TelemetryBroadcaster::schedule() {
    const auto now = std::chrono::steady_clock::now();
    next_ += period_;
    if (next_ + period_ < now) next_ = now + period_;  // fell behind: skip, don't bunch
    timer_.expires_at(next_);
    timer_.async_wait([this](const boost::system::error_code& ec) {
        if (ec || !running_) return;
        tick();
    });
}

void TelemetryBroadcaster::tick() {
    try {
        server_.broadcast(rllc::toMessage(source_.telemetry()));
        if (failing_.exchange(false)) logInfo("Broadcaster", "telemetry source recovered");
    } catch (const std::exception& e) {
        ++errors_;
        if (!failing_.exchange(true)) {
            logError("Broadcaster", std::string("telemetry source failed: ") + e.what());
        }
    }
    ++ticks_;
    {
        std::lock_guard lock(meter_mutex_);
        meter_.tick(clock_.now());
    }
    schedule();
}

rllc::KeyValues TelemetryBroadcaster::statusReport() const {
    double rate = 0;
    {
        std::lock_guard lock(meter_mutex_);
        rate = meter_.rate(clock_.now());
    }
    rllc::KeyValues kv;
    kv.set("state", !active_ ? "off" : (failing_ ? "failed" : "ok"));
    kv.set("rate_hz", rllc::formatNumber(rate, 1));
    kv.set("target_hz", rllc::formatNumber(rate_hz_, 1));
    kv.set("ticks", std::to_string(ticks_.load()));
    kv.set("errors", std::to_string(errors_.load()));
    return kv;
}

}  // namespace kestrel::server
