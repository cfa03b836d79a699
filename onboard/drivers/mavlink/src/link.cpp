#include "kestrel/drivers/mavlink/link.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <charconv>
#include <chrono>
#include <cmath>
#include <deque>
#include <mutex>
#include <vector>

#include <boost/asio/dispatch.hpp>
#include <boost/asio/ip/address.hpp>
#include <boost/asio/ip/udp.hpp>
#include <boost/asio/serial_port.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/write.hpp>

#include "kestrel/drivers/asio_time.h"
#include "kestrel/drivers/mavlink/stream_decoder.h"

namespace kestrel::drivers::mavlink {
namespace {
namespace asio = boost::asio;
using asio::ip::udp;

std::optional<unsigned> number(std::string_view digits) {
    unsigned value = 0;
    if (digits.empty()) return std::nullopt;
    const auto [end, err] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (err != std::errc() || end != digits.data() + digits.size()) return std::nullopt;
    return value;
}

}  // namespace

std::string MavlinkEndpoint::text() const {
    if (kind == Kind::Udp) return "udp " + address + ":" + std::to_string(port);
    return path + " at " + std::to_string(baud) + " baud";
}

bool isSupportedBaud(unsigned baud) {
    for (unsigned b :
         {57600u, 115200u, 230400u, 460800u, 500000u, 921600u, 1000000u, 1500000u, 2000000u})
        if (b == baud) return true;
    return false;
}

Result<MavlinkEndpoint> parseEndpoint(std::string_view spec) {
    using R = Result<MavlinkEndpoint>;
    MavlinkEndpoint e;
    if (spec.empty()) return R::failure("no endpoint given (PATH[:BAUD] or udp:ADDR:PORT)");
    if (spec.substr(0, 4) == "udp:") {
        const std::string_view rest = spec.substr(4);
        const auto colon = rest.rfind(':');
        if (colon == std::string_view::npos)
            return R::failure("'" + std::string(spec) + "': no port (udp:ADDR:PORT)");
        const auto port = number(rest.substr(colon + 1));
        if (!port || *port == 0 || *port > 65535)
            return R::failure("'" + std::string(spec) + "': port '" +
                              std::string(rest.substr(colon + 1)) + "' is not 1..65535");
        e.kind = MavlinkEndpoint::Kind::Udp;
        e.address = std::string(rest.substr(0, colon));
        if (e.address.empty())
            return R::failure("'" + std::string(spec) + "': no address (0.0.0.0 for any)");
        boost::system::error_code ec;
        asio::ip::make_address(e.address, ec);
        if (ec)
            return R::failure("'" + std::string(spec) + "': '" + e.address +
                              "' is not an IP address (" + ec.message() + ")");
        e.port = static_cast<std::uint16_t>(*port);
        return R::success(std::move(e));
    }
    e.kind = MavlinkEndpoint::Kind::Serial;
    e.path = std::string(spec);
    const auto colon = spec.rfind(':');
    if (colon != std::string_view::npos) {
        if (const auto baud = number(spec.substr(colon + 1))) {
            e.path = std::string(spec.substr(0, colon));
            e.baud = *baud;
        }
    }
    if (e.path.empty()) return R::failure("'" + std::string(spec) + "': no serial port path");
    if (!isSupportedBaud(e.baud))
        return R::failure("'" + std::string(spec) + "': baud rate " + std::to_string(e.baud) +
                          " not supported: use 57600, 115200, 230400, 460800, 500000, 921600, "
                          "1000000, 1500000 or 2000000");
    return R::success(std::move(e));
}

std::optional<std::string> validate(const MavlinkLinkConfig& c) {
    if (c.endpoint.kind == MavlinkEndpoint::Kind::Serial) {
        if (c.endpoint.path.empty()) return "no serial port path given";
        if (!isSupportedBaud(c.endpoint.baud))
            return "baud rate " + std::to_string(c.endpoint.baud) + " not supported";
    } else if (c.endpoint.port == 0) {
        return "UDP port 0: give the port to listen on";
    }
    if (c.system_id == 0) return "system id 0 is the broadcast id";
    if (!std::isfinite(c.reconnect_period) || c.reconnect_period <= 0)
        return "reconnect_period must be > 0 s";
    return std::nullopt;
}

const char* linkEventKindName(LinkEventKind kind) {
    switch (kind) {
        case LinkEventKind::Connected:
            return "Connected";
        case LinkEventKind::Error:
            return "Error";
        case LinkEventKind::Reconnecting:
            return "Reconnecting";
        case LinkEventKind::Warning:
            return "Warning";
    }
    return "Unknown";
}

// All state lives here, shared with the pending handlers; `generation_` counts closes so that a
// handler of an earlier open does nothing (as in the other drivers' I/O parts).
class MavlinkLink::Impl : public std::enable_shared_from_this<MavlinkLink::Impl> {
  public:
    Impl(asio::io_context& io, MavlinkLinkConfig config, std::function<double()> clock,
         MavlinkLinkCallbacks callbacks)
        : io_(io),
          port_(io),
          socket_(io),
          reconnect_timer_(io),
          config_(std::move(config)),
          clock_(std::move(clock)),
          callbacks_(std::move(callbacks)) {
        if (config_.signing_key) verifier_.emplace(*config_.signing_key);
    }

    asio::io_context& io() { return io_; }
    bool udp() const { return config_.endpoint.kind == MavlinkEndpoint::Kind::Udp; }

    void start() {
        if (running_) return;
        running_ = true;
        open();
    }
    void stop() {
        running_ = false;
        close();
        reconnect_timer_.cancel();
    }
    MavlinkLinkStats stats() const {
        std::lock_guard lock(stats_mutex_);
        return stats_;
    }
    bool connected() const { return connected_; }

    void send(const AnyMessage& m) {
        if (!connected_) return;
        const auto payload = packMessage(m);
        const std::uint32_t id = messageId(m);
        const MessageInfo* info = messageInfo(id);
        FrameHeader h;
        h.seq = seq_++;
        h.sysid = config_.system_id;
        h.compid = config_.component_id;
        std::vector<std::uint8_t> bytes;
        if (config_.signing_key) {
            // Strictly increasing per stream: the receiver refuses an equal timestamp.
            const std::uint64_t now = signingTimestampFromUnixMicros(unixMicros());
            sign_ts_ = std::max(now, sign_ts_ + 1);
            const SignParams sign{&*config_.signing_key, config_.signing_link_id, sign_ts_};
            bytes = encodeV2(h, id, payload, info ? info->crc_extra : 0, &sign);
        } else {
            bytes = encodeV2(h, id, payload, info ? info->crc_extra : 0);
        }
        if (udp() && !peer_) {
            std::lock_guard lock(stats_mutex_);
            ++stats_.unaddressed;
            return;
        }
        if (callbacks_.on_raw) callbacks_.on_raw(sensors::RawDirection::Tx, bytes, clock_());
        {
            std::lock_guard lock(stats_mutex_);
            ++stats_.sent;
        }
        tx_.push_back(std::move(bytes));
        if (!writing_) writeNext();
    }

  private:
    void open() {
        if (!running_) return;
        boost::system::error_code ec;
        const auto& e = config_.endpoint;
        if (udp()) {
            const udp::endpoint local(asio::ip::make_address(e.address, ec), e.port);
            if (!ec) socket_.open(local.protocol(), ec);
            if (!ec) socket_.bind(local, ec);
            if (ec) {
                failure("cannot listen on udp " + e.address + ":" + std::to_string(e.port) + ": " +
                        ec.message());
                return;
            }
        } else {
            port_.open(e.path, ec);
            if (ec) {
                failure("cannot open " + e.path + ": " + ec.message());
                return;
            }
            std::string what;
            const auto set = [&](const auto& option, const char* name) {
                if (ec) return;
                port_.set_option(option, ec);
                if (ec) what = name;
            };
            set(asio::serial_port_base::baud_rate(e.baud), "baud rate");
            set(asio::serial_port_base::character_size(8), "8 data bits");
            set(asio::serial_port_base::parity(asio::serial_port_base::parity::none), "no parity");
            set(asio::serial_port_base::stop_bits(asio::serial_port_base::stop_bits::one),
                "1 stop bit");
            set(asio::serial_port_base::flow_control(asio::serial_port_base::flow_control::none),
                "no flow control");
            if (ec) {
                failure("cannot set " + what + " (" + std::to_string(e.baud) + " 8N1) on " +
                        e.path + ": " + ec.message());
                return;
            }
        }
        {
            std::lock_guard lock(stats_mutex_);
            ++stats_.opens;
        }
        decoder_.reset();
        crc_at_open_ = decoder_.stats().crc_failures;
        crc_reported_ = false;
        unsigned_reported_ = replay_reported_ = bad_sig_reported_ = false;
        last_failure_.clear();
        connected_ = true;
        event(LinkEventKind::Connected, udp() ? "listening on " + e.text() : "opened " + e.text());
        if (!running_) return;
        read();
    }

    void failure(const std::string& why) {
        {
            std::lock_guard lock(stats_mutex_);
            ++stats_.failures;
        }
        close();
        if (why != last_failure_) event(LinkEventKind::Error, why);
        last_failure_ = why;
        if (!running_) return;
        event(LinkEventKind::Reconnecting, "reopening " + config_.endpoint.text() + " in " +
                                               secondsText(config_.reconnect_period));
        if (!running_) return;
        reconnect_timer_.expires_after(timerDuration(config_.reconnect_period));
        reconnect_timer_.async_wait([self = shared_from_this()](boost::system::error_code ec) {
            if (ec || !self->running_) return;
            self->open();
        });
    }

    void close() {
        ++generation_;
        boost::system::error_code ignored;
        if (port_.is_open()) {
            port_.cancel(ignored);
            port_.close(ignored);
        }
        if (socket_.is_open()) {
            socket_.cancel(ignored);
            socket_.close(ignored);
        }
        tx_.clear();
        writing_ = false;
        connected_ = false;
        peer_.reset();
    }

    void read() {
        const auto generation = generation_;
        auto handler = [self = shared_from_this(), generation](boost::system::error_code ec,
                                                               std::size_t n) {
            if (!self->running_ || generation != self->generation_) return;
            if (ec) {
                self->failure("read from " + self->config_.endpoint.text() +
                              " failed: " + ec.message());
                return;
            }
            if (self->udp()) self->peer_ = self->sender_;
            self->received(n);
            if (self->running_ && generation == self->generation_) self->read();
        };
        if (udp())
            socket_.async_receive_from(asio::buffer(rx_), sender_, std::move(handler));
        else
            port_.async_read_some(asio::buffer(rx_), std::move(handler));
    }

    void received(std::size_t n) {
        const double now = clock_();
        const std::span<const std::uint8_t> chunk(rx_.data(), n);
        if (callbacks_.on_raw) callbacks_.on_raw(sensors::RawDirection::Rx, chunk, now);
        frames_.clear();
        decoder_.feed(chunk, frames_);
        {
            std::lock_guard lock(stats_mutex_);
            stats_.bytes_read += n;
            const auto& d = decoder_.stats();
            stats_.frames = d.frames;
            stats_.crc_failures = d.crc_failures;
            stats_.unchecked = d.unchecked_frames;
            stats_.skipped_bytes = d.skipped_bytes;
        }
        const auto generation = generation_;
        if (!crc_reported_ && decoder_.stats().crc_failures > crc_at_open_) {
            crc_reported_ = true;
            event(LinkEventKind::Warning, "frame dropped on " + config_.endpoint.text() +
                                              ": bad checksum (further ones only counted)");
            if (!running_ || generation != generation_) return;
        }
        for (const Frame& f : frames_) {
            if (verifier_ && !signatureOk(f)) {
                if (!running_ || generation != generation_) return;
                continue;
            }
            if (callbacks_.on_frame) callbacks_.on_frame(f, now);
            if (!running_ || generation != generation_) return;
        }
    }

    std::uint64_t unixMicros() const {
        if (config_.signing_clock) return config_.signing_clock();
        const auto since = std::chrono::system_clock::now().time_since_epoch();
        return static_cast<std::uint64_t>(
            std::chrono::duration_cast<std::chrono::microseconds>(since).count());
    }

    // Signing on: whether `f` may be delivered; a refusal is counted and its first of a kind per
    // connection is a Warning.
    bool signatureOk(const Frame& f) {
        const SignatureCheck c = verifier_->check(f);
        if (c.ok()) return true;
        std::string why;
        bool* reported = nullptr;
        {
            std::lock_guard lock(stats_mutex_);
            switch (c.verdict) {
                case SignatureVerdict::Unsigned:
                    ++stats_.unsigned_dropped;
                    why = "an unsigned frame (message " + std::to_string(f.msgid) +
                          " from system " + std::to_string(f.sysid) +
                          ") dropped: signing is on (is the key set on "
                          "the flight controller?)";
                    reported = &unsigned_reported_;
                    break;
                case SignatureVerdict::Replayed:
                    ++stats_.replayed;
                    why = c.reason;
                    reported = &replay_reported_;
                    break;
                default:
                    ++stats_.bad_signatures;
                    why = c.reason;
                    reported = &bad_sig_reported_;
                    break;
            }
        }
        if (!*reported) {
            *reported = true;
            event(LinkEventKind::Warning, why + " (further ones only counted)");
        }
        return false;
    }

    void writeNext() {
        if (tx_.empty()) {
            writing_ = false;
            return;
        }
        writing_ = true;
        const auto generation = generation_;
        auto handler = [self = shared_from_this(), generation](boost::system::error_code ec,
                                                               std::size_t n) {
            if (!self->running_ || generation != self->generation_) return;
            if (ec) {
                self->failure("write to " + self->config_.endpoint.text() +
                              " failed: " + ec.message());
                return;
            }
            {
                std::lock_guard lock(self->stats_mutex_);
                self->stats_.bytes_written += n;
            }
            self->tx_.pop_front();
            self->writeNext();
        };
        if (udp())
            socket_.async_send_to(asio::buffer(tx_.front()), *peer_, std::move(handler));
        else
            asio::async_write(port_, asio::buffer(tx_.front()), std::move(handler));
    }

    void event(LinkEventKind kind, std::string text) {
        if (running_ && callbacks_.on_event)
            callbacks_.on_event(LinkEvent{kind, clock_(), std::move(text)});
    }

    asio::io_context& io_;
    asio::serial_port port_;
    udp::socket socket_;
    asio::steady_timer reconnect_timer_;
    MavlinkLinkConfig config_;
    std::function<double()> clock_;
    MavlinkLinkCallbacks callbacks_;
    StreamDecoder decoder_;
    std::optional<SignatureVerifier> verifier_;
    std::uint64_t sign_ts_ = 0;
    bool unsigned_reported_ = false, replay_reported_ = false, bad_sig_reported_ = false;
    std::array<std::uint8_t, 2048> rx_{};
    std::vector<Frame> frames_;
    std::deque<std::vector<std::uint8_t>> tx_;
    udp::endpoint sender_;
    std::optional<udp::endpoint> peer_;
    std::string last_failure_;
    std::uint8_t seq_ = 0;
    bool writing_ = false;
    bool running_ = false;
    bool crc_reported_ = false;
    std::uint64_t crc_at_open_ = 0;
    std::uint64_t generation_ = 0;
    std::atomic<bool> connected_{false};
    mutable std::mutex stats_mutex_;
    MavlinkLinkStats stats_;
};

MavlinkLink::MavlinkLink(asio::io_context& io, MavlinkLinkConfig config,
                         std::function<double()> clock, MavlinkLinkCallbacks callbacks)
    : invalid_(clock ? validate(config) : std::optional<std::string>("no clock given")),
      impl_(std::make_shared<Impl>(io, std::move(config), std::move(clock), std::move(callbacks))) {
}

MavlinkLink::~MavlinkLink() {
    stop();
}

std::optional<std::string> MavlinkLink::start() {
    if (invalid_) return invalid_;
    asio::dispatch(impl_->io(), [impl = impl_] { impl->start(); });
    return std::nullopt;
}

void MavlinkLink::stop() {
    asio::dispatch(impl_->io(), [impl = impl_] { impl->stop(); });
}

void MavlinkLink::send(const AnyMessage& m) {
    impl_->send(m);
}

MavlinkLinkStats MavlinkLink::stats() const {
    return impl_->stats();
}

bool MavlinkLink::connected() const {
    return impl_->connected();
}

}  // namespace kestrel::drivers::mavlink
