#include "kestrel/drivers/mavlink/fc_link.h"

#include <cmath>
#include <mutex>

#include <boost/asio/dispatch.hpp>
#include <boost/asio/steady_timer.hpp>

#include "kestrel/drivers/asio_time.h"

namespace kestrel::drivers::mavlink {
namespace {
namespace asio = boost::asio;
using Level = sensors::SourceEventLevel;

OffboardSessionConfig sessionConfig(const FcLinkConfig& c) {
    OffboardSessionConfig s = c.session;
    s.system_id = c.link.system_id;
    s.component_id = c.link.component_id;
    return s;
}

}  // namespace

std::optional<std::string> validate(const FcLinkConfig& c) {
    if (auto why = validate(c.link)) return why;
    if (auto why = validate(c.session)) return why;
    if (!(c.tick > 0 && c.tick <= 0.1)) return "tick must be in (0, 0.1] s";
    return std::nullopt;
}

class FlightControllerLink::Impl : public std::enable_shared_from_this<FlightControllerLink::Impl> {
  public:
    Impl(asio::io_context& io, FcLinkConfig config, std::function<double()> clock,
         FcLinkCallbacks callbacks)
        : io_(io),
          timer_(io),
          config_(std::move(config)),
          clock_(std::move(clock)),
          callbacks_(std::move(callbacks)),
          session_(sessionConfig(config_)) {
        status_ = session_.status();
    }

    void init() {
        // The link's callbacks hold a weak reference: the link lives inside this Impl.
        std::weak_ptr<Impl> weak = weak_from_this();
        MavlinkLinkCallbacks cb;
        cb.on_frame = [weak](const Frame& f, double t) {
            if (auto self = weak.lock()) self->frame(f, t);
        };
        cb.on_event = [weak](const LinkEvent& e) {
            if (auto self = weak.lock()) self->linkEvent(e);
        };
        cb.on_raw = callbacks_.on_raw;
        link_ = std::make_unique<MavlinkLink>(io_, config_.link, clock_, std::move(cb));
    }

    asio::io_context& io() { return io_; }

    std::optional<std::string> start() {
        if (auto why = link_->start()) return why;
        asio::dispatch(io_, [self = shared_from_this()] {
            if (self->running_) return;
            self->running_ = true;
            self->tick();
        });
        return std::nullopt;
    }
    void stop() {
        asio::dispatch(io_, [self = shared_from_this()] {
            self->running_ = false;
            self->timer_.cancel();
        });
        link_->stop();
    }

    void command(const sensors::VehicleCommand& c) {
        asio::dispatch(io_, [self = shared_from_this(), c] {
            if (!self->running_) return;
            const double now = self->clock_();
            const auto& a = self->telemetry_.attitude();
            self->session_.command(c, a ? a->yaw : 0.0, now);
            self->flush();
        });
    }

    void pose(const sensors::PoseReport& p) {
        asio::dispatch(io_, [self = shared_from_this(), p] {
            if (!self->running_ || !std::isfinite(p.x) || !std::isfinite(p.y) ||
                !std::isfinite(p.yaw) || !(p.t >= 0))
                return;
            const auto& a = self->telemetry_.attitude();
            const double z = std::isfinite(p.z) ? p.z : 0.0;
            sensors::PoseReport q = p;
            q.z = z;
            self->link_->send(odometryFor(q, a ? a->roll : 0.0, a ? a->pitch : 0.0,
                                          static_cast<std::uint64_t>(p.t * 1e6)));
        });
    }

    OffboardStatus status() const {
        std::lock_guard lock(mutex_);
        return status_;
    }
    MavlinkLinkStats stats() const { return link_->stats(); }

  private:
    void tick() {
        timer_.expires_after(timerDuration(config_.tick));
        timer_.async_wait([weak = weak_from_this()](boost::system::error_code ec) {
            auto self = weak.lock();
            if (ec || !self || !self->running_) return;
            self->session_.tick(self->clock_());
            self->flush();
            if (self->running_) self->tick();
        });
    }

    void frame(const Frame& f, double t) {
        session_.onFrame(f, t);
        if (f.checksum_verified && f.sysid == config_.session.target_system &&
            f.compid == config_.session.target_component) {
            if (const auto m = unpackMessage(f.msgid, f.payload)) telemetry(*m, t);
        }
        const bool armed = session_.status().armed;
        if (armed && !was_armed_) telemetry_.rezeroBarometer();  // heights above take-off
        was_armed_ = armed;
        flush();
    }

    void telemetry(const AnyMessage& m, double t) {
        if (const auto* a = std::get_if<Attitude>(&m)) {
            telemetry_.onAttitude(*a, t);
        } else if (const auto* h = std::get_if<HighresImu>(&m)) {
            if (auto s = telemetry_.onHighresImu(*h, t); s && callbacks_.on_imu)
                callbacks_.on_imu(*s);
        } else if (const auto* si = std::get_if<ScaledImu>(&m)) {
            if (auto s = telemetry_.onScaledImu(*si, t); s && callbacks_.on_imu)
                callbacks_.on_imu(*s);
        } else if (const auto* p = std::get_if<ScaledPressure>(&m)) {
            if (auto s = telemetry_.onScaledPressure(*p, t); s && callbacks_.on_baro)
                callbacks_.on_baro(*s);
        } else if (const auto* ss = std::get_if<SysStatus>(&m)) {
            if (auto s = telemetry_.onSysStatus(*ss, t); s && callbacks_.on_battery)
                callbacks_.on_battery(*s);
        } else if (const auto* b = std::get_if<BatteryStatus>(&m)) {
            if (auto s = telemetry_.onBatteryStatus(*b, t); s && callbacks_.on_battery)
                callbacks_.on_battery(*s);
        } else if (const auto* d = std::get_if<DistanceSensor>(&m)) {
            if (auto s = telemetry_.onDistanceSensor(*d, t); s && callbacks_.on_sonar)
                callbacks_.on_sonar(*s);
        } else if (const auto* st = std::get_if<StatusText>(&m)) {
            if (auto e = telemetry_.onStatusText(*st); e && callbacks_.on_event)
                callbacks_.on_event(*e);
        }
    }

    void linkEvent(const LinkEvent& e) {
        link_error_ = e.kind == LinkEventKind::Connected ? std::string() : link_error_;
        if (e.kind == LinkEventKind::Error) link_error_ = e.text;
        if (!callbacks_.on_event) {
            publish();
            return;
        }
        const Level level = e.kind == LinkEventKind::Connected ? Level::Info
                            : e.kind == LinkEventKind::Error   ? Level::Error
                                                               : Level::Warning;
        callbacks_.on_event({level, "FC", e.text});
        publish();
    }

    // Sends what the session queued, hands its events on, and publishes its status.
    void flush() {
        for (const auto& m : session_.takeOutgoing())
            link_->send(m);
        if (callbacks_.on_event) {
            for (auto& e : session_.takeEvents())
                callbacks_.on_event(e);
        } else {
            session_.takeEvents();
        }
        publish();
    }

    // The status other threads read: the session's, overridden by a closed link.
    void publish() {
        OffboardStatus s = session_.status();
        if (!link_->connected()) {
            s.ok = false;
            s.link_up = false;
            s.detail = link_error_.empty() ? "the link to the flight controller is not open"
                                           : "link to the flight controller: " + link_error_;
        }
        std::lock_guard lock(mutex_);
        status_ = std::move(s);
    }

    asio::io_context& io_;
    asio::steady_timer timer_;
    FcLinkConfig config_;
    std::function<double()> clock_;
    FcLinkCallbacks callbacks_;
    OffboardSession session_;
    FcTelemetry telemetry_;
    std::unique_ptr<MavlinkLink> link_;
    std::string link_error_;
    bool running_ = false;
    bool was_armed_ = false;
    mutable std::mutex mutex_;
    OffboardStatus status_;
};

FlightControllerLink::FlightControllerLink(asio::io_context& io, FcLinkConfig config,
                                           std::function<double()> clock, FcLinkCallbacks callbacks)
    : invalid_(clock ? validate(config) : std::optional<std::string>("no clock given")),
      endpoint_(config.link.endpoint),
      impl_(std::make_shared<Impl>(io, std::move(config), std::move(clock), std::move(callbacks))) {
    impl_->init();
}

FlightControllerLink::~FlightControllerLink() {
    stop();
}

std::optional<std::string> FlightControllerLink::start() {
    if (invalid_) return invalid_;
    return impl_->start();
}

void FlightControllerLink::stop() {
    impl_->stop();
}

void FlightControllerLink::command(const sensors::VehicleCommand& c) {
    impl_->command(c);
}

void FlightControllerLink::pose(const sensors::PoseReport& p) {
    impl_->pose(p);
}

OffboardStatus FlightControllerLink::status() const {
    return impl_->status();
}

MavlinkLinkStats FlightControllerLink::stats() const {
    return impl_->stats();
}

}  // namespace kestrel::drivers::mavlink
