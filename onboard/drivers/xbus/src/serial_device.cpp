#include "kestrel/drivers/xbus/serial_device.h"

#include "kestrel/drivers/asio_time.h"

#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <mutex>
#include <vector>

#include <boost/asio/dispatch.hpp>
#include <boost/asio/serial_port.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/write.hpp>

#include "kestrel/drivers/xbus/stream_decoder.h"

namespace kestrel::drivers::xbus {
namespace {
namespace asio = boost::asio;

using drivers::secondsText;
using drivers::timerDuration;
}  // namespace

bool isSupportedBaud(unsigned baud) {
    return baud == 115200 || baud == 230400 || baud == 460800 || baud == 921600;
}

std::optional<std::string> validate(const XbusSerialConfig& config) {
    if (config.path.empty()) return "no serial port path given";
    if (!isSupportedBaud(config.baud))
        return "baud rate " + std::to_string(config.baud) +
               " not supported: use 115200, 230400, 460800 or 921600";
    const auto positive = [](double v) { return std::isfinite(v) && v > 0; };
    if (!positive(config.stall_timeout)) return "stall_timeout must be > 0 s";
    if (!positive(config.reconnect_period)) return "reconnect_period must be > 0 s";
    if (!positive(config.tick)) return "tick must be > 0 s";
    if (!positive(config.sequencer.step_timeout)) return "step_timeout must be > 0 s";
    if (config.sequencer.rate_hz == 0 || config.sequencer.rate_hz == kMaxRate)
        return "output rate must be a rate in Hz (1..65534)";
    return std::nullopt;
}

const char* eventKindName(XbusEventKind kind) {
    switch (kind) {
        case XbusEventKind::Connected:
            return "Connected";
        case XbusEventKind::Error:
            return "Error";
        case XbusEventKind::Stalled:
            return "Stalled";
        case XbusEventKind::Warning:
            return "Warning";
        case XbusEventKind::Resumed:
            return "Resumed";
        case XbusEventKind::Reconnecting:
            return "Reconnecting";
    }
    return "Unknown";
}

// All state lives here, shared with the pending handlers, so that a handler that runs after the
// facade is gone (cancelled, with operation_aborted) still finds valid memory. `generation_`
// counts port closes: a handler from an earlier open sees a different number and does nothing.
class XbusSerialDevice::Impl : public std::enable_shared_from_this<XbusSerialDevice::Impl> {
  public:
    Impl(asio::io_context& io, XbusSerialConfig config, std::function<double()> clock,
         XbusCallbacks callbacks)
        : io_(io),
          port_(io),
          tick_timer_(io),
          reconnect_timer_(io),
          config_(std::move(config)),
          clock_(std::move(clock)),
          callbacks_(std::move(callbacks)),
          sequencer_(sequencerConfig(config_)) {}

    static SequencerConfig sequencerConfig(const XbusSerialConfig& c) {
        SequencerConfig s = c.sequencer;
        s.baud = c.baud;
        return s;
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

    XbusSerialStats stats() const {
        std::lock_guard lock(stats_mutex_);
        return stats_;
    }
    bool connected() const { return connected_; }

  private:
    void open() {
        if (!running_) return;
        boost::system::error_code ec;
        port_.open(config_.path, ec);
        if (ec) {
            failure("cannot open " + config_.path + ": " + ec.message());
            return;
        }
        const auto set = [&](const auto& option, const char* what) {
            if (ec) return;
            port_.set_option(option, ec);
            if (ec) ec_what_ = what;
        };
        set(asio::serial_port_base::baud_rate(config_.baud), "baud rate");
        set(asio::serial_port_base::character_size(8), "8 data bits");
        set(asio::serial_port_base::parity(asio::serial_port_base::parity::none), "no parity");
        set(asio::serial_port_base::stop_bits(asio::serial_port_base::stop_bits::one),
            "1 stop bit");
        set(asio::serial_port_base::flow_control(asio::serial_port_base::flow_control::none),
            "no flow control");
        if (ec) {
            failure("cannot set " + ec_what_ + " (" + std::to_string(config_.baud) + " 8N1) on " +
                    config_.path + ": " + ec.message());
            return;
        }
        {
            std::lock_guard lock(stats_mutex_);
            ++stats_.opens;
        }
        decoder_.reset();
        bad_sample_reported_ = false;
        checksum_reported_ = false;
        checksum_failures_at_open_ = decoder_.stats().checksum_failures;
        bytes_since_data_ = 0;
        const double now = clock_();
        handle(sequencer_.start(now), now);
        read();
        tick();
    }

    // Reports `why`, closes, and schedules the next open.
    void failure(const std::string& why) {
        {
            std::lock_guard lock(stats_mutex_);
            ++stats_.failures;
        }
        closePort();
        if (why != last_failure_) event(XbusEventKind::Error, why);
        last_failure_ = why;
        if (!running_) return;
        event(XbusEventKind::Reconnecting,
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
        tick_timer_.cancel();
        tx_.clear();
        writing_ = false;
        connected_ = false;
        stalled_ = false;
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
        messages_.clear();
        decoder_.feed(std::span<const std::uint8_t>(rx_.data(), n), messages_);
        {
            std::lock_guard lock(stats_mutex_);
            stats_.bytes_read += n;
            const auto& d = decoder_.stats();
            stats_.messages = d.messages;
            stats_.checksum_failures = d.checksum_failures;
            stats_.skipped_bytes = d.skipped_bytes;
            stats_.oversize_frames = d.oversize_frames;
        }
        bytes_since_data_ += n;
        const auto generation = generation_;
        if (!checksum_reported_ &&
            decoder_.stats().checksum_failures > checksum_failures_at_open_) {
            checksum_reported_ = true;
            event(XbusEventKind::Warning, "frame dropped on " + config_.path +
                                              ": bad checksum (further ones only counted in "
                                              "stats)");
            if (!running_ || generation != generation_) return;
        }
        for (const Message& message : messages_) {
            if (message.mid == mid::kMtData2 && sequencer_.measuring()) arrived(now);
            handle(sequencer_.onMessage(message, now), now);
            if (!running_ || generation != generation_) return;
        }
    }

    // An MTData2 in measurement: whatever it holds, the device is alive.
    void arrived(double now) {
        last_data_ = now;
        bytes_since_data_ = 0;
        if (stalled_) {
            stalled_ = false;
            event(XbusEventKind::Resumed, "MTData2 again on " + config_.path);
        }
    }

    void handle(const SequencerOutput& out, double now) {
        const auto generation = generation_;
        if (!out.write.empty()) write(out.write);
        if (out.restarted) {
            connected_ = false;
            event(XbusEventKind::Error,
                  "the device on " + config_.path +
                      " restarted (WakeUp in measurement): configuring again");
        }
        if (out.configured) {
            connected_ = true;
            last_failure_.clear();
            last_data_ = now;
            bytes_since_data_ = 0;
            XbusEvent e{XbusEventKind::Connected, now, describe(*sequencer_.deviceInfo()),
                        sequencer_.deviceInfo()};
            emit(e);
        }
        if (!running_ || generation != generation_) return;
        if (out.sample) {
            {
                std::lock_guard lock(stats_mutex_);
                stats_.samples = sequencer_.stats().samples;
            }
            if (callbacks_.on_sample) callbacks_.on_sample(*out.sample);
        }
        if (out.sample_error) {
            {
                std::lock_guard lock(stats_mutex_);
                stats_.bad_mtdata2 = sequencer_.stats().bad_mtdata2;
            }
            // Once per connection: at 100 Hz a wrong configuration would flood the log.
            if (!bad_sample_reported_) {
                bad_sample_reported_ = true;
                event(XbusEventKind::Error, *out.sample_error);
            }
        }
        if (!running_ || generation != generation_) return;
        if (out.failed)
            failure(sequencer_.failure().value_or("configuration failed") + " on " + config_.path);
    }

    void write(const std::vector<std::uint8_t>& bytes) {
        if (callbacks_.on_raw) callbacks_.on_raw(sensors::RawDirection::Tx, bytes, clock_());
        tx_.push_back(bytes);
        if (!writing_) writeNext();
    }

    void writeNext() {
        if (tx_.empty()) {
            writing_ = false;
            return;
        }
        writing_ = true;
        const auto generation = generation_;
        asio::async_write(
            port_, asio::buffer(tx_.front()),
            [self = shared_from_this(), generation](boost::system::error_code ec, std::size_t) {
                if (!self->running_ || generation != self->generation_) return;
                if (ec) {
                    self->failure("write to " + self->config_.path + " failed: " + ec.message());
                    return;
                }
                self->tx_.pop_front();
                self->writeNext();
            });
    }

    void tick() {
        const auto generation = generation_;
        tick_timer_.expires_after(timerDuration(config_.tick));
        tick_timer_.async_wait(
            [self = shared_from_this(), generation](boost::system::error_code ec) {
                if (ec || !self->running_ || generation != self->generation_) return;
                const double now = self->clock_();
                self->handle(self->sequencer_.onTime(now), now);
                if (!self->running_ || generation != self->generation_) return;
                if (self->sequencer_.measuring() && !self->stalled_ &&
                    now - self->last_data_ > self->config_.stall_timeout) {
                    self->stalled_ = true;
                    {
                        std::lock_guard lock(self->stats_mutex_);
                        ++self->stats_.stalls;
                    }
                    std::string text = "no MTData2 on " + self->config_.path + " for " +
                                       secondsText(now - self->last_data_);
                    if (self->bytes_since_data_ > 0) {
                        text += ", though " + std::to_string(self->bytes_since_data_) +
                                " bytes arrived (a wrong baud rate, or a damaged line?)";
                    }
                    self->event(XbusEventKind::Stalled, std::move(text));
                }
                if (self->running_ && generation == self->generation_) self->tick();
            });
    }

    void event(XbusEventKind kind, std::string text) {
        emit(XbusEvent{kind, clock_(), std::move(text), std::nullopt});
    }
    void emit(const XbusEvent& e) {
        if (running_ && callbacks_.on_event) callbacks_.on_event(e);
    }

    asio::io_context& io_;
    asio::serial_port port_;
    asio::steady_timer tick_timer_;
    asio::steady_timer reconnect_timer_;
    XbusSerialConfig config_;
    std::function<double()> clock_;
    XbusCallbacks callbacks_;
    ConfigSequencer sequencer_;
    StreamDecoder decoder_;
    std::array<std::uint8_t, 1024> rx_{};
    std::vector<Message> messages_;
    std::deque<std::vector<std::uint8_t>> tx_;
    std::string ec_what_;
    std::string last_failure_;  // reported once until it changes or a connection succeeds
    bool writing_ = false;
    bool running_ = false;
    bool stalled_ = false;
    bool bad_sample_reported_ = false;
    bool checksum_reported_ = false;               // a Warning this connection already
    std::uint64_t checksum_failures_at_open_ = 0;  // the decoder's count when it opened
    std::uint64_t bytes_since_data_ = 0;           // read since the last MTData2
    double last_data_ = 0;
    std::uint64_t generation_ = 0;
    std::atomic<bool> connected_{false};
    mutable std::mutex stats_mutex_;
    XbusSerialStats stats_;
};

XbusSerialDevice::XbusSerialDevice(asio::io_context& io, XbusSerialConfig config,
                                   std::function<double()> clock, XbusCallbacks callbacks)
    : invalid_(clock ? validate(config) : std::optional<std::string>("no clock given")),
      impl_(std::make_shared<Impl>(io, std::move(config), std::move(clock), std::move(callbacks))) {
}

XbusSerialDevice::~XbusSerialDevice() {
    stop();
}

std::optional<std::string> XbusSerialDevice::start() {
    if (invalid_) return invalid_;
    asio::dispatch(impl_->io(), [impl = impl_] { impl->start(); });
    return std::nullopt;
}

void XbusSerialDevice::stop() {
    asio::dispatch(impl_->io(), [impl = impl_] { impl->stop(); });
}

XbusSerialStats XbusSerialDevice::stats() const {
    return impl_->stats();
}
bool XbusSerialDevice::connected() const {
    return impl_->connected();
}

}  // namespace kestrel::drivers::xbus
