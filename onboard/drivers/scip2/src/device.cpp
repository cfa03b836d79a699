#include "kestrel/drivers/scip2/device.h"

#include "kestrel/drivers/asio_time.h"

#include <fcntl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <mutex>
#include <utility>
#include <variant>

#include <boost/asio/connect.hpp>
#include <boost/asio/dispatch.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/serial_port.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/write.hpp>

#include "kestrel/drivers/scip2/handshake.h"
#include "kestrel/drivers/scip2/status.h"
#include "kestrel/drivers/scip2/stream_decoder.h"

namespace kestrel::drivers::scip2 {
namespace {
namespace asio = boost::asio;
using boost::system::error_code;

using drivers::secondsText;
using drivers::timerDuration;

// The link to the sensor, whichever it is. Every asynchronous operation's handler keeps the
// transport alive (shared_from_this), so a transport dropped at a close is destroyed only once
// its cancelled operations have completed.
class Transport : public std::enable_shared_from_this<Transport> {
  public:
    // error empty: open; warning: something harmless worth reporting.
    using Opened = std::function<void(std::string error, std::string warning)>;
    using Handler = std::function<void(error_code, std::size_t)>;
    virtual ~Transport() = default;
    // `done` runs exactly once, inline (serial) or later on the io_context (TCP).
    virtual void open(Opened done) = 0;
    virtual void readSome(asio::mutable_buffer buffer, Handler handler) = 0;
    virtual void write(asio::const_buffer buffer, Handler handler) = 0;
    // One non-blocking write attempt; whatever does not fit now is dropped.
    virtual void writeNow(std::string_view bytes) = 0;
    virtual void close() = 0;
};

class SerialTransport final : public Transport {
  public:
    SerialTransport(asio::io_context& io, std::string path) : port_(io), path_(std::move(path)) {}

    void open(Opened done) override {
        error_code ec;
        // Opening by name every time: a symlink (a udev name) is resolved again.
        port_.open(path_, ec);
        if (ec) {
            done("cannot open " + path_ + ": " + ec.message(), {});
            return;
        }
        std::string what;
        const auto set = [&](const auto& option, const char* name) {
            if (ec) return;
            port_.set_option(option, ec);
            if (ec) what = name;
        };
        set(asio::serial_port_base::baud_rate(115200), "baud rate");
        set(asio::serial_port_base::character_size(8), "8 data bits");
        set(asio::serial_port_base::parity(asio::serial_port_base::parity::none), "no parity");
        set(asio::serial_port_base::stop_bits(asio::serial_port_base::stop_bits::one),
            "1 stop bit");
        set(asio::serial_port_base::flow_control(asio::serial_port_base::flow_control::none),
            "no flow control");
        if (ec == boost::system::errc::inappropriate_io_control_operation) {
            // Not a terminal at all: nothing a sensor could be behind.
            error_code ignored;
            port_.close(ignored);
            done("cannot set " + what + " (115200 8N1) on " + path_ + ": " + ec.message() +
                     " (not a serial port)",
                 {});
            return;
        }
        std::string warning;
        if (ec)
            warning = "cannot set " + what + " (115200 8N1) on " + path_ + ": " + ec.message() +
                      " (harmless on USB-ACM; going on)";
        done({}, warning);
    }

    void readSome(asio::mutable_buffer buffer, Handler handler) override {
        port_.async_read_some(buffer, [self = shared_from_this(), handler = std::move(handler)](
                                          error_code ec, std::size_t n) { handler(ec, n); });
    }

    void write(asio::const_buffer buffer, Handler handler) override {
        asio::async_write(port_, buffer,
                          [self = shared_from_this(), handler = std::move(handler)](
                              error_code ec, std::size_t n) { handler(ec, n); });
    }

    void writeNow(std::string_view bytes) override {
        if (!port_.is_open()) return;
        const int fd = port_.native_handle();
        ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
        if (::write(fd, bytes.data(), bytes.size()) < 0) {
            // Best effort: the sensor may be gone already.
        }
    }

    void close() override {
        error_code ignored;
        if (port_.is_open()) {
            port_.cancel(ignored);
            port_.close(ignored);
        }
    }

  private:
    asio::serial_port port_;
    std::string path_;
};

class TcpTransport final : public Transport {
  public:
    TcpTransport(asio::io_context& io, Endpoint endpoint, double connect_timeout)
        : socket_(io),
          resolver_(io),
          timer_(io),
          endpoint_(std::move(endpoint)),
          timeout_(connect_timeout) {}

    void open(Opened done) override {
        auto self = std::static_pointer_cast<TcpTransport>(shared_from_this());
        timer_.expires_after(timerDuration(timeout_));
        timer_.async_wait([self](error_code ec) {
            if (ec) return;
            self->timed_out_ = true;
            self->resolver_.cancel();
            error_code ignored;
            self->socket_.close(ignored);
        });
        error_code ec;
        const auto address = asio::ip::make_address(endpoint_.host, ec);
        if (!ec) {
            socket_.async_connect(
                asio::ip::tcp::endpoint(address, static_cast<unsigned short>(endpoint_.port)),
                [self, done = std::move(done)](error_code e) { self->connected(e, done); });
            return;
        }
        resolver_.async_resolve(
            endpoint_.host, std::to_string(endpoint_.port),
            [self, done = std::move(done)](error_code e,
                                           const asio::ip::tcp::resolver::results_type& results) {
                if (e || self->timed_out_) {
                    self->timer_.cancel();
                    done(self->timed_out_
                             ? self->timeoutText()
                             : "cannot resolve " + self->endpoint_.host + ": " + e.message(),
                         {});
                    return;
                }
                asio::async_connect(self->socket_, results,
                                    [self, done](error_code e2, const asio::ip::tcp::endpoint&) {
                                        self->connected(e2, done);
                                    });
            });
    }

    void readSome(asio::mutable_buffer buffer, Handler handler) override {
        socket_.async_read_some(buffer, [self = shared_from_this(), handler = std::move(handler)](
                                            error_code ec, std::size_t n) { handler(ec, n); });
    }

    void write(asio::const_buffer buffer, Handler handler) override {
        asio::async_write(socket_, buffer,
                          [self = shared_from_this(), handler = std::move(handler)](
                              error_code ec, std::size_t n) { handler(ec, n); });
    }

    void writeNow(std::string_view bytes) override {
        if (!socket_.is_open()) return;
        // MSG_NOSIGNAL: a peer that is gone must not raise SIGPIPE in the host process.
        if (::send(socket_.native_handle(), bytes.data(), bytes.size(),
                   MSG_DONTWAIT | MSG_NOSIGNAL) < 0) {
            // Best effort.
        }
    }

    void close() override {
        timer_.cancel();
        resolver_.cancel();
        error_code ignored;
        if (socket_.is_open()) {
            socket_.shutdown(asio::ip::tcp::socket::shutdown_both, ignored);
            socket_.close(ignored);
        }
    }

  private:
    std::string timeoutText() const {
        return "cannot connect to " + describe(endpoint_) + ": no connection within " +
               secondsText(timeout_);
    }

    void connected(error_code ec, const Opened& done) {
        timer_.cancel();
        if (timed_out_) {
            done(timeoutText(), {});
            return;
        }
        if (ec) {
            done("cannot connect to " + describe(endpoint_) + ": " + ec.message(), {});
            return;
        }
        error_code ignored;
        // Scans are read, commands are a few bytes: no reason to let Nagle delay a command.
        socket_.set_option(asio::ip::tcp::no_delay(true), ignored);
        done({}, {});
    }

    asio::ip::tcp::socket socket_;
    asio::ip::tcp::resolver resolver_;
    asio::steady_timer timer_;
    Endpoint endpoint_;
    double timeout_;
    bool timed_out_ = false;
};

std::string stepsText(const ScanRequest& r) {
    return "steps " + std::to_string(r.start_step) + ".." + std::to_string(r.end_step) +
           " cluster " + std::to_string(r.cluster_count);
}

}  // namespace

Result<Endpoint> parseEndpoint(std::string_view text) {
    using R = Result<Endpoint>;
    if (text.empty()) return R::failure("empty endpoint: give a serial path or tcp:HOST[:PORT]");
    Endpoint e;
    constexpr std::string_view kTcp = "tcp:";
    if (text.substr(0, kTcp.size()) != kTcp) {
        e.kind = Endpoint::Kind::Serial;
        e.path = std::string(text);
        return R::success(std::move(e));
    }
    e.kind = Endpoint::Kind::Tcp;
    std::string_view rest = text.substr(kTcp.size());
    std::string_view host = rest, port;
    bool has_port = false;
    if (!rest.empty() && rest.front() == '[') {  // [IPv6]:port
        const auto close = rest.find(']');
        if (close == std::string_view::npos)
            return R::failure("no ']' after the IPv6 address in '" + std::string(text) + "'");
        host = rest.substr(1, close - 1);
        const std::string_view after = rest.substr(close + 1);
        if (!after.empty()) {
            if (after.front() != ':')
                return R::failure("unexpected text after ']' in '" + std::string(text) + "'");
            port = after.substr(1);
            has_port = true;
        }
    } else if (const auto colon = rest.find(':'); colon != std::string_view::npos) {
        host = rest.substr(0, colon);
        port = rest.substr(colon + 1);
        has_port = true;
    }
    if (host.empty()) return R::failure("no host in '" + std::string(text) + "'");
    e.host = std::string(host);
    if (has_port) {
        unsigned long value = 0;
        bool digits = !port.empty() && port.size() <= 5;
        for (const char c : port) {
            if (c < '0' || c > '9') {
                digits = false;
                break;
            }
            value = value * 10 + static_cast<unsigned long>(c - '0');
        }
        if (!digits || value < 1 || value > 65535)
            return R::failure("bad port '" + std::string(port) + "' in '" + std::string(text) +
                              "': a number in 1..65535 expected");
        e.port = static_cast<unsigned>(value);
    }
    return R::success(std::move(e));
}

std::string describe(const Endpoint& e) {
    if (e.kind == Endpoint::Kind::Serial) return e.path;
    const bool v6 = e.host.find(':') != std::string::npos;
    return "tcp:" + (v6 ? "[" + e.host + "]" : e.host) + ":" + std::to_string(e.port);
}

std::optional<std::string> validate(const Scip2Config& config) {
    const auto endpoint = parseEndpoint(config.endpoint);
    if (!endpoint) return endpoint.error();
    if (config.cluster < 0 || config.cluster > 99)
        return "cluster count " + std::to_string(config.cluster) + " outside 0..99";
    for (const auto& [step, name] :
         {std::pair{config.start_step, "start step"}, std::pair{config.end_step, "end step"}})
        if (step && (*step < 0 || *step > 9999))
            return std::string(name) + " " + std::to_string(*step) + " outside 0..9999";
    if (config.start_step && config.end_step && *config.end_step < *config.start_step)
        return "end step " + std::to_string(*config.end_step) + " before start step " +
               std::to_string(*config.start_step);
    const auto positive = [](double v) { return std::isfinite(v) && v > 0; };
    if (!positive(config.reply_timeout)) return "reply_timeout must be > 0 s";
    if (!positive(config.stall_timeout)) return "stall_timeout must be > 0 s";
    if (!positive(config.reconnect_period)) return "reconnect_period must be > 0 s";
    if (!positive(config.tick)) return "tick must be > 0 s";
    if (!std::isfinite(config.extra_latency_s)) return "extra_latency_s must be finite";
    return std::nullopt;
}

const char* eventKindName(Scip2EventKind kind) {
    switch (kind) {
        case Scip2EventKind::Connected:
            return "Connected";
        case Scip2EventKind::Error:
            return "Error";
        case Scip2EventKind::Warning:
            return "Warning";
        case Scip2EventKind::Stalled:
            return "Stalled";
        case Scip2EventKind::Resumed:
            return "Resumed";
        case Scip2EventKind::Reconnecting:
            return "Reconnecting";
    }
    return "Unknown";
}

// All state lives here, shared with the pending handlers, so that a handler that runs after the
// facade is gone (cancelled, with operation_aborted) still finds valid memory. `generation_`
// counts link closes: a handler from an earlier open sees a different number and does nothing.
class Scip2Device::Impl : public std::enable_shared_from_this<Scip2Device::Impl> {
  public:
    Impl(asio::io_context& io, Scip2Config config, std::function<double()> clock,
         Scip2Callbacks callbacks)
        : io_(io),
          tick_timer_(io),
          reconnect_timer_(io),
          config_(std::move(config)),
          clock_(std::move(clock)),
          callbacks_(std::move(callbacks)),
          handshake_(HandshakeConfig{config_.intensities, config_.cluster, config_.start_step,
                                     config_.end_step, config_.reply_timeout}) {
        if (auto e = parseEndpoint(config_.endpoint)) endpoint_ = *e;
        name_ = describe(endpoint_);
    }

    asio::io_context& io() { return io_; }

    void start() {
        if (running_) return;
        running_ = true;
        open();
    }

    void stop() {
        // Ends the stream the sensor would otherwise keep sending to nobody (and to the next
        // session's QT). Not waited for.
        if (link_open_ && transport_) {
            constexpr std::string_view kQuit = "QT\n";
            tap(sensors::RawDirection::Tx, kQuit);
            transport_->writeNow(kQuit);
        }
        running_ = false;
        closeLink();
        reconnect_timer_.cancel();
    }

    Scip2Stats stats() const {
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
        if (endpoint_.kind == Endpoint::Kind::Serial)
            transport_ = std::make_shared<SerialTransport>(io_, endpoint_.path);
        else
            transport_ = std::make_shared<TcpTransport>(io_, endpoint_, config_.reply_timeout);
        const auto generation = generation_;
        // A local owner: `done` may run inline and close (reset transport_) before open() returns.
        const auto transport = transport_;
        transport->open(
            [self = shared_from_this(), generation](std::string error, std::string warning) {
                if (!self->running_ || generation != self->generation_) return;
                if (!error.empty()) {
                    self->failure(error);
                    return;
                }
                self->opened(warning);
            });
    }

    void opened(const std::string& warning) {
        link_open_ = true;
        count([](Scip2Stats& s) { ++s.opens; });
        decoder_.reset();
        decode_warned_ = false;
        scan_warned_ = false;
        stalled_ = false;
        const auto generation = generation_;
        if (!warning.empty()) event(Scip2EventKind::Warning, warning);
        if (!running_ || generation != generation_) return;
        const double now = clock_();
        handle(handshake_.start(now), now);
        if (!running_ || generation != generation_) return;
        read();
        tick();
    }

    // Reports `why`, closes, and schedules the next open.
    void failure(const std::string& why) {
        count([](Scip2Stats& s) { ++s.failures; });
        closeLink();
        if (why != last_failure_) event(Scip2EventKind::Error, why);
        last_failure_ = why;
        if (!running_) return;
        event(Scip2EventKind::Reconnecting,
              "reopening " + name_ + " in " + secondsText(config_.reconnect_period));
        if (!running_) return;  // a callback may have stopped us
        reconnect_timer_.expires_after(timerDuration(config_.reconnect_period));
        reconnect_timer_.async_wait([self = shared_from_this()](error_code ec) {
            if (ec || !self->running_) return;
            self->open();
        });
    }

    void closeLink() {
        ++generation_;
        if (transport_) transport_->close();
        transport_.reset();
        tick_timer_.cancel();
        tx_.clear();
        writing_ = false;
        link_open_ = false;
        connected_ = false;
        stalled_ = false;
    }

    void read() {
        const auto generation = generation_;
        transport_->readSome(asio::buffer(rx_), [self = shared_from_this(), generation](
                                                    error_code ec, std::size_t n) {
            if (!self->running_ || generation != self->generation_) return;
            if (ec) {
                // EOF or EIO: the USB device (or the pty master) went away, or TCP closed.
                self->failure("read from " + self->name_ + " failed: " + ec.message());
                return;
            }
            self->received(n);
            if (self->running_ && generation == self->generation_) self->read();
        });
    }

    void received(std::size_t n) {
        // The arrival of every reply this read completed.
        const double now = clock_();
        if (callbacks_.on_raw)
            callbacks_.on_raw(sensors::RawDirection::Rx,
                              std::span<const std::uint8_t>(rx_.data(), n), now);
        const auto events = decoder_.feed(std::span<const std::uint8_t>(rx_.data(), n));
        count([&](Scip2Stats& s) {
            s.bytes_read += n;
            const auto& d = decoder_.stats();
            s.responses = d.responses;
            s.rejected = d.rejected;
            s.checksum_failures = d.checksum_failures;
        });
        const auto generation = generation_;
        for (const DecodeEvent& e : events) {
            if (const auto* error = std::get_if<DecodeError>(&e)) {
                if (!decode_warned_) {
                    decode_warned_ = true;
                    event(Scip2EventKind::Warning, "reply dropped on " + name_ + ": " +
                                                       error->message +
                                                       " (further ones only counted in stats)");
                }
            } else {
                const auto& r = std::get<Response>(e);
                if (handshake_.streaming())
                    streamed(r, now);
                else
                    handle(handshake_.onResponse(r, now), now);
            }
            if (!running_ || generation != generation_) return;
        }
    }

    void handle(const HandshakeOutput& out, double now) {
        const auto generation = generation_;
        if (!out.write.empty()) write(out.write);
        for (const auto& w : out.warnings)
            event(Scip2EventKind::Warning, w + " on " + name_);
        if (!running_ || generation != generation_) return;
        if (out.configured) streamingStarted(now);
        if (!running_ || generation != generation_) return;
        if (out.failed) failure(handshake_.failure().value_or("handshake failed") + " on " + name_);
    }

    void streamingStarted(double now) {
        const ScanGeometry& g = handshake_.geometry();
        const ScanRequest& r = handshake_.request();
        AlignerConfig a = config_.aligner;
        a.fixed_latency_s = dataLatency(g, r.end_step) + config_.extra_latency_s;
        aligner_ = ClockAligner(a);
        aligner_resets_ = 0;
        connected_ = true;
        last_failure_.clear();
        last_scan_ = now;
        stalled_ = false;
        const VersionInfo& v = handshake_.version();
        Scip2DeviceInfo info{v, g, name_};
        std::string text = g.model + " firmware " + v.firmware + " serial " + v.serial + " on " +
                           name_ + ": " + handshake_.scanCommand() + " " + stepsText(r);
        emit(Scip2Event{Scip2EventKind::Connected, now, std::move(text), std::move(info)});
    }

    // A reply while streaming.
    void streamed(const Response& r, double now) {
        if (r.command != handshake_.scanCommand()) return;  // e.g. a late handshake reply
        if (r.status == "99") {
            scanArrived(r, now);
        } else if (r.status == "00") {
            // The acknowledgement repeated: nothing to do.
        } else if (r.status == "98") {
            event(Scip2EventKind::Warning, handshake_.geometry().model + " on " + name_ + ": " +
                                               r.command + " status 98 (" +
                                               statusText(r.command, r.status) + ")");
        } else {
            count([](Scip2Stats& s) { ++s.status_errors; });
            failure(handshake_.geometry().model + " on " + name_ + " reported " + r.command +
                    " status " + r.status + " (" + statusText(r.command, r.status) +
                    "): restarting the handshake");
        }
    }

    void scanArrived(const Response& r, double now) {
        auto scan = decodeScan(r);
        if (!scan) {
            count([](Scip2Stats& s) { ++s.bad_scans; });
            if (!scan_warned_) {
                scan_warned_ = true;
                event(Scip2EventKind::Warning, "scan dropped on " + name_ + ": " + scan.error() +
                                                   " (further ones only counted in stats)");
            }
            return;
        }
        const double stamp = aligner_.update(scan->timestamp_ms, now);
        const std::uint64_t resets = aligner_.resets() - aligner_resets_;
        aligner_resets_ = aligner_.resets();
        DecodedScan d =
            toLidarScan(*scan, handshake_.geometry(), stamp, ConvertOptions{config_.mount, 0.0});
        // Never decreasing, even across a clock-fit restart or a reconnect.
        d.scan.t = std::max(d.scan.t, last_scan_t_);
        last_scan_t_ = d.scan.t;
        last_scan_ = now;
        count([&](Scip2Stats& s) {
            ++s.scans;
            s.clock_resets += resets;
        });
        const auto generation = generation_;
        if (stalled_) {
            stalled_ = false;
            event(Scip2EventKind::Resumed, "scans again from " + name_);
            if (!running_ || generation != generation_) return;
        }
        if (callbacks_.on_scan) callbacks_.on_scan(d);
    }

    void tap(sensors::RawDirection dir, std::string_view bytes) {
        if (!callbacks_.on_raw) return;
        callbacks_.on_raw(dir,
                          std::span<const std::uint8_t>(
                              reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()),
                          clock_());
    }

    void write(const std::string& bytes) {
        tap(sensors::RawDirection::Tx, bytes);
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
        transport_->write(asio::buffer(tx_.front()), [self = shared_from_this(), generation](
                                                         error_code ec, std::size_t) {
            if (!self->running_ || generation != self->generation_) return;
            if (ec) {
                self->failure("write to " + self->name_ + " failed: " + ec.message());
                return;
            }
            self->tx_.pop_front();
            self->writeNext();
        });
    }

    void tick() {
        const auto generation = generation_;
        tick_timer_.expires_after(timerDuration(config_.tick));
        tick_timer_.async_wait([self = shared_from_this(), generation](error_code ec) {
            if (ec || !self->running_ || generation != self->generation_) return;
            self->checkTime();
            if (self->running_ && generation == self->generation_) self->tick();
        });
    }

    void checkTime() {
        const auto generation = generation_;
        const double now = clock_();
        handle(handshake_.onTime(now), now);
        if (!running_ || generation != generation_ || !handshake_.streaming()) return;
        const double gap = now - last_scan_;
        if (!stalled_ && gap > config_.stall_timeout) {
            stalled_ = true;
            count([](Scip2Stats& s) { ++s.stalls; });
            event(Scip2EventKind::Stalled, "no scan from " + name_ + " for " + secondsText(gap));
            if (!running_ || generation != generation_) return;
        }
        if (gap > 4 * config_.stall_timeout)
            failure("no scan from " + name_ + " for " + secondsText(gap) +
                    " (4 x stall_timeout): restarting the handshake");
    }

    void event(Scip2EventKind kind, std::string text) {
        emit(Scip2Event{kind, clock_(), std::move(text), std::nullopt});
    }
    void emit(const Scip2Event& e) {
        if (running_ && callbacks_.on_event) callbacks_.on_event(e);
    }

    asio::io_context& io_;
    asio::steady_timer tick_timer_;
    asio::steady_timer reconnect_timer_;
    Scip2Config config_;
    std::function<double()> clock_;
    Scip2Callbacks callbacks_;
    Endpoint endpoint_;
    std::string name_;  // describe(endpoint_), for texts
    Handshake handshake_;
    StreamDecoder decoder_;  // kept across reconnects (reset at each open): stats accumulate
    ClockAligner aligner_;
    std::uint64_t aligner_resets_ = 0;
    std::shared_ptr<Transport> transport_;
    std::array<std::uint8_t, 4096> rx_{};
    std::deque<std::string> tx_;
    std::string last_failure_;  // reported once until it changes or a connection succeeds
    bool writing_ = false;
    bool running_ = false;
    bool link_open_ = false;
    bool stalled_ = false;
    bool decode_warned_ = false;
    bool scan_warned_ = false;
    double last_scan_ = 0;
    double last_scan_t_ = -INFINITY;
    std::uint64_t generation_ = 0;
    std::atomic<bool> connected_{false};
    mutable std::mutex stats_mutex_;
    Scip2Stats stats_;
};

Scip2Device::Scip2Device(asio::io_context& io, Scip2Config config, std::function<double()> clock,
                         Scip2Callbacks callbacks)
    : invalid_(clock ? validate(config) : std::optional<std::string>("no clock given")),
      impl_(std::make_shared<Impl>(io, std::move(config), std::move(clock), std::move(callbacks))) {
}

Scip2Device::~Scip2Device() {
    stop();
}

std::optional<std::string> Scip2Device::start() {
    if (invalid_) return invalid_;
    asio::dispatch(impl_->io(), [impl = impl_] { impl->start(); });
    return std::nullopt;
}

void Scip2Device::stop() {
    asio::dispatch(impl_->io(), [impl = impl_] { impl->stop(); });
}

Scip2Stats Scip2Device::stats() const {
    return impl_->stats();
}
bool Scip2Device::connected() const {
    return impl_->connected();
}

}  // namespace kestrel::drivers::scip2
