#include "kestrel/drivers/srf02/serial_device.h"

#include "kestrel/drivers/asio_time.h"

#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <vector>

#include <boost/asio/dispatch.hpp>
#include <boost/asio/serial_port.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/write.hpp>

#include "kestrel/drivers/srf02/command.h"

namespace kestrel::drivers::srf02 {
namespace {
namespace asio = boost::asio;

constexpr Command kRanging = Command::RangeCentimetresAutoTx;

using drivers::secondsText;
using drivers::timerDuration;

std::string hexByte(unsigned v) {
    char text[8];
    std::snprintf(text, sizeof text, "0x%02X", v);
    return text;
}
}  // namespace

std::optional<std::string> validate(const Srf02SerialConfig& config) {
    if (config.path.empty()) return "no serial port path given";
    if (config.address > kMaxAddress)
        return "address " + hexByte(config.address) + " above " + hexByte(kMaxAddress);
    const auto positive = [](double v) { return std::isfinite(v) && v > 0; };
    if (!positive(config.period)) return "period must be > 0 s";
    if (!positive(config.reply_timeout)) return "reply_timeout must be > 0 s";
    if (!positive(config.reconnect_period)) return "reconnect_period must be > 0 s";
    if (config.stall_after == 0) return "stall_after must be >= 1";
    return std::nullopt;
}

const char* eventKindName(Srf02EventKind kind) {
    switch (kind) {
        case Srf02EventKind::Connected:
            return "Connected";
        case Srf02EventKind::Error:
            return "Error";
        case Srf02EventKind::Stalled:
            return "Stalled";
        case Srf02EventKind::Resumed:
            return "Resumed";
        case Srf02EventKind::Reconnecting:
            return "Reconnecting";
    }
    return "Unknown";
}

// All state lives here, shared with the pending handlers, so that a handler that runs after the
// facade is gone (cancelled, with operation_aborted) still finds valid memory. `generation_`
// counts port closes: a handler from an earlier open sees a different number and does nothing.
class Srf02SerialDevice::Impl : public std::enable_shared_from_this<Srf02SerialDevice::Impl> {
  public:
    Impl(asio::io_context& io, Srf02SerialConfig config, std::function<double()> clock,
         Srf02Callbacks callbacks)
        : io_(io),
          port_(io),
          poll_timer_(io),
          reply_timer_(io),
          reconnect_timer_(io),
          config_(std::move(config)),
          clock_(std::move(clock)),
          callbacks_(std::move(callbacks)) {
        if (auto bytes = encode(config_.address, kRanging)) command_ = *bytes;
    }

    asio::io_context& io() { return io_; }

    void start() {
        if (running_) return;
        running_ = true;
        open();
    }

    void stop() {
        running_ = false;
        closePort();
        reconnect_timer_.cancel();
    }

    Srf02SerialStats stats() const {
        std::lock_guard lock(stats_mutex_);
        return stats_;
    }
    bool connected() const { return connected_; }

  private:
    template <class F>
    void count(F&& f) {
        std::lock_guard lock(stats_mutex_);
        f(stats_);
    }

    void open() {
        if (!running_) return;
        boost::system::error_code ec;
        port_.open(config_.path, ec);
        if (ec) {
            failure("cannot open " + config_.path + ": " + ec.message());
            return;
        }
        std::string what;
        const auto set = [&](const auto& option, const char* name) {
            if (ec) return;
            port_.set_option(option, ec);
            if (ec) what = name;
        };
        set(asio::serial_port_base::baud_rate(kBaudRate), "baud rate");
        set(asio::serial_port_base::character_size(kDataBits), "8 data bits");
        set(asio::serial_port_base::parity(asio::serial_port_base::parity::none), "no parity");
        set(asio::serial_port_base::stop_bits(asio::serial_port_base::stop_bits::two),
            "2 stop bits");
        set(asio::serial_port_base::flow_control(asio::serial_port_base::flow_control::none),
            "no flow control");
        if (ec) {
            failure("cannot set " + what + " (9600 8N2) on " + config_.path + ": " + ec.message());
            return;
        }
        count([](Srf02SerialStats& s) { ++s.opens; });
        connected_ = true;
        last_failure_.clear();
        pending_ = false;
        reply_.clear();
        misses_ = 0;
        stalled_ = false;
        const auto generation = generation_;
        event(Srf02EventKind::Connected, config_.path + " open at 9600 8N2, polling address " +
                                             hexByte(config_.address) + " every " +
                                             secondsText(config_.period));
        if (!running_ || generation != generation_) return;
        read();
        request();
    }

    // Reports `why`, closes, and schedules the next open.
    void failure(const std::string& why) {
        count([](Srf02SerialStats& s) { ++s.failures; });
        closePort();
        if (why != last_failure_) event(Srf02EventKind::Error, why);
        last_failure_ = why;
        if (!running_) return;
        event(Srf02EventKind::Reconnecting,
              "reopening " + config_.path + " in " + secondsText(config_.reconnect_period));
        if (!running_) return;  // a callback may have stopped us
        reconnect_timer_.expires_after(timerDuration(config_.reconnect_period));
        reconnect_timer_.async_wait([self = shared_from_this()](boost::system::error_code ec) {
            if (ec || !self->running_) return;
            self->open();
        });
    }

    void closePort() {
        ++generation_;
        boost::system::error_code ignored;
        if (port_.is_open()) {
            port_.cancel(ignored);
            port_.close(ignored);
        }
        poll_timer_.cancel();
        reply_timer_.cancel();
        pending_ = false;
        reply_.clear();
        connected_ = false;
    }

    // Sends one ranging command and arms the reply timeout; the next request is due `period`
    // after this one.
    void request() {
        const auto generation = generation_;
        pending_ = true;
        reply_.clear();
        next_request_ = std::chrono::steady_clock::now() + timerDuration(config_.period);
        count([](Srf02SerialStats& s) { ++s.requests; });
        if (callbacks_.on_raw)
            callbacks_.on_raw(sensors::RawDirection::Tx,
                              std::span<const std::uint8_t>(command_.data(), command_.size()),
                              clock_());
        asio::async_write(
            port_, asio::buffer(command_),
            [self = shared_from_this(), generation](boost::system::error_code ec, std::size_t) {
                if (!self->running_ || generation != self->generation_) return;
                if (ec)
                    self->failure("write to " + self->config_.path + " failed: " + ec.message());
            });
        reply_timer_.expires_after(timerDuration(config_.reply_timeout));
        reply_timer_.async_wait(
            [self = shared_from_this(), generation](boost::system::error_code ec) {
                if (ec || !self->running_ || generation != self->generation_ || !self->pending_)
                    return;
                self->missed();
            });
    }

    void missed() {
        pending_ = false;
        reply_.clear();  // a partial reply is dropped
        ++misses_;
        count([](Srf02SerialStats& s) { ++s.missed; });
        const auto generation = generation_;
        if (!stalled_ && misses_ >= config_.stall_after) {
            stalled_ = true;
            count([](Srf02SerialStats& s) { ++s.stalls; });
            event(Srf02EventKind::Stalled, "no reply from the SRF02 at address " +
                                               hexByte(config_.address) + " on " + config_.path +
                                               " to " + std::to_string(misses_) +
                                               " requests in a row (timeout " +
                                               secondsText(config_.reply_timeout) + " each)");
        }
        if (!running_ || generation != generation_) return;
        scheduleRequest();
    }

    void scheduleRequest() {
        const auto generation = generation_;
        poll_timer_.expires_at(next_request_);
        poll_timer_.async_wait(
            [self = shared_from_this(), generation](boost::system::error_code ec) {
                if (ec || !self->running_ || generation != self->generation_) return;
                self->request();
            });
    }

    void read() {
        const auto generation = generation_;
        port_.async_read_some(asio::buffer(rx_), [self = shared_from_this(), generation](
                                                     boost::system::error_code ec, std::size_t n) {
            if (!self->running_ || generation != self->generation_) return;
            if (ec) {
                // EOF or EIO: the adapter (or the pty master) went away.
                self->failure("read from " + self->config_.path + " failed: " + ec.message());
                return;
            }
            self->received(n);
            if (self->running_ && generation == self->generation_) self->read();
        });
    }

    void received(std::size_t n) {
        const double now = clock_();
        if (callbacks_.on_raw)
            callbacks_.on_raw(sensors::RawDirection::Rx,
                              std::span<const std::uint8_t>(rx_.data(), n), now);
        std::uint64_t garbage = 0;
        std::size_t i = 0;
        if (pending_) {
            while (i < n && reply_.size() < 2)
                reply_.push_back(rx_[i++]);
        }
        garbage = n - i;
        count([&](Srf02SerialStats& s) {
            s.bytes_read += n;
            s.garbage += garbage;
        });
        if (pending_ && reply_.size() == 2) replied(now);
    }

    void replied(double now) {
        pending_ = false;
        reply_timer_.cancel();
        misses_ = 0;
        const auto generation = generation_;
        // Never decreasing, even with a clock that is not strictly monotonic.
        const double t = std::max(now, last_stamp_);
        last_stamp_ = t;
        const RangeDecode d = decodeRange(reply_, Unit::Centimetres, t, config_.limits);
        reply_.clear();
        count([&](Srf02SerialStats& s) {
            ++s.replies;
            if (d.sample) {
                ++s.samples;
                s.no_lock += !d.lock;
            }
        });
        if (stalled_) {
            stalled_ = false;
            event(Srf02EventKind::Resumed, "replies again from the SRF02 on " + config_.path);
            if (!running_ || generation != generation_) return;
        }
        if (d.sample && callbacks_.on_sample) callbacks_.on_sample(*d.sample);
        if (!running_ || generation != generation_) return;
        scheduleRequest();
    }

    void event(Srf02EventKind kind, std::string text) {
        if (running_ && callbacks_.on_event)
            callbacks_.on_event(Srf02Event{kind, clock_(), std::move(text)});
    }

    asio::io_context& io_;
    asio::serial_port port_;
    asio::steady_timer poll_timer_;
    asio::steady_timer reply_timer_;
    asio::steady_timer reconnect_timer_;
    Srf02SerialConfig config_;
    std::function<double()> clock_;
    Srf02Callbacks callbacks_;
    std::array<std::uint8_t, 2> command_{};
    std::array<std::uint8_t, 256> rx_{};
    std::vector<std::uint8_t> reply_;
    std::string last_failure_;  // reported once until it changes or a connection succeeds
    std::chrono::steady_clock::time_point next_request_{};
    bool running_ = false;
    bool pending_ = false;  // a request is written and its reply not complete nor timed out
    bool stalled_ = false;
    unsigned misses_ = 0;
    double last_stamp_ = -INFINITY;
    std::uint64_t generation_ = 0;
    std::atomic<bool> connected_{false};
    mutable std::mutex stats_mutex_;
    Srf02SerialStats stats_;
};

Srf02SerialDevice::Srf02SerialDevice(asio::io_context& io, Srf02SerialConfig config,
                                     std::function<double()> clock, Srf02Callbacks callbacks)
    : invalid_(clock ? validate(config) : std::optional<std::string>("no clock given")),
      impl_(std::make_shared<Impl>(io, std::move(config), std::move(clock), std::move(callbacks))) {
}

Srf02SerialDevice::~Srf02SerialDevice() {
    stop();
}

std::optional<std::string> Srf02SerialDevice::start() {
    if (invalid_) return invalid_;
    asio::dispatch(impl_->io(), [impl = impl_] { impl->start(); });
    return std::nullopt;
}

void Srf02SerialDevice::stop() {
    asio::dispatch(impl_->io(), [impl = impl_] { impl->stop(); });
}

Srf02SerialStats Srf02SerialDevice::stats() const {
    return impl_->stats();
}
bool Srf02SerialDevice::connected() const {
    return impl_->connected();
}

}  // namespace kestrel::drivers::srf02
