#include "kestrel/drivers/mavlink/offboard_session.h"

#include <cmath>
#include <cstdio>

#include "kestrel/drivers/asio_time.h"

namespace kestrel::drivers::mavlink {
namespace {

using Level = sensors::SourceEventLevel;

constexpr std::uint8_t kMavTypeOnboardController = 18;
constexpr std::uint8_t kStateCalibrating = 2;
constexpr std::uint8_t kStateStandby = 3;
constexpr std::uint8_t kStateActive = 4;

const char* stateName(std::uint8_t s) {
    static const char* const names[] = {"UNINIT",    "BOOT",     "CALIBRATING",
                                        "STANDBY",   "ACTIVE",   "CRITICAL",
                                        "EMERGENCY", "POWEROFF", "FLIGHT_TERMINATION"};
    return s < std::size(names) ? names[s] : "unknown MAV_STATE";
}

std::string px4Mode(std::uint32_t custom_mode) {
    const std::uint32_t main = (custom_mode >> 16) & 0xFF;
    const std::uint32_t sub = (custom_mode >> 24) & 0xFF;
    static const char* const mains[] = {nullptr,     "MANUAL", "ALTCTL",     "POSCTL",
                                        "AUTO",      "ACRO",   "OFFBOARD",   "STABILIZED",
                                        "RATTITUDE", "SIMPLE", "TERMINATION"};
    static const char* const autos[] = {nullptr,         "READY",    "TAKEOFF",     "LOITER",
                                        "MISSION",       "RTL",      "LAND",        "RTGS",
                                        "FOLLOW_TARGET", "PRECLAND", "VTOL_TAKEOFF"};
    if (main == 0 || main >= std::size(mains)) return "PX4 main mode " + std::to_string(main);
    std::string name = mains[main];
    if (main == 4) {
        name += ".";
        name += (sub > 0 && sub < std::size(autos)) ? autos[sub]
                                                    : ("sub mode " + std::to_string(sub)).c_str();
    }
    return name;
}

std::string copterMode(std::uint32_t m) {
    switch (m) {
        case 0:
            return "STABILIZE";
        case 1:
            return "ACRO";
        case 2:
            return "ALT_HOLD";
        case 3:
            return "AUTO";
        case 4:
            return "GUIDED";
        case 5:
            return "LOITER";
        case 6:
            return "RTL";
        case 7:
            return "CIRCLE";
        case 9:
            return "LAND";
        case 11:
            return "DRIFT";
        case 13:
            return "SPORT";
        case 14:
            return "FLIP";
        case 15:
            return "AUTOTUNE";
        case 16:
            return "POSHOLD";
        case 17:
            return "BRAKE";
        case 18:
            return "THROW";
        case 19:
            return "AVOID_ADSB";
        case 20:
            return "GUIDED_NOGPS";
        case 21:
            return "SMART_RTL";
        case 22:
            return "FLOWHOLD";
        case 23:
            return "FOLLOW";
        case 24:
            return "ZIGZAG";
        case 25:
            return "SYSTEMID";
        case 26:
            return "AUTOROTATE";
        case 27:
            return "AUTO_RTL";
        default:
            return "copter mode " + std::to_string(m);
    }
}

}  // namespace

const char* autopilotName(Autopilot a) {
    switch (a) {
        case Autopilot::Unknown:
            return "unknown";
        case Autopilot::Px4:
            return "PX4";
        case Autopilot::ArduPilot:
            return "ArduPilot";
        case Autopilot::Other:
            return "other";
    }
    return "unknown";
}

std::string resultName(std::uint8_t result) {
    static const char* const names[] = {"ACCEPTED",         "TEMPORARILY_REJECTED",
                                        "DENIED",           "UNSUPPORTED",
                                        "FAILED",           "IN_PROGRESS",
                                        "CANCELLED",        "COMMAND_LONG_ONLY",
                                        "COMMAND_INT_ONLY", "COMMAND_UNSUPPORTED_MAV_FRAME"};
    if (result < std::size(names)) return names[result];
    return "MAV_RESULT " + std::to_string(result);
}

std::string modeName(Autopilot a, std::uint8_t base_mode, std::uint32_t custom_mode) {
    if (!(base_mode & kModeFlagCustomModeEnabled)) return "no custom mode";
    if (a == Autopilot::Px4) return px4Mode(custom_mode);
    if (a == Autopilot::ArduPilot) return copterMode(custom_mode);
    return "custom mode " + std::to_string(custom_mode);
}

std::optional<std::string> validate(const OffboardSessionConfig& c) {
    const auto positive = [](double v) { return std::isfinite(v) && v > 0; };
    if (!positive(c.heartbeat_period)) return "heartbeat_period must be > 0 s";
    if (!positive(c.heartbeat_timeout) || c.heartbeat_timeout <= c.heartbeat_period)
        return "heartbeat_timeout must be longer than heartbeat_period";
    if (!positive(c.ack_timeout)) return "ack_timeout must be > 0 s";
    if (c.max_attempts < 1 || c.max_attempts > 10) return "max_attempts must be 1..10";
    if (!std::isfinite(c.px4_stream_lead) || c.px4_stream_lead < 0)
        return "px4_stream_lead must be >= 0 s";
    if (!positive(c.stream_gap)) return "stream_gap must be > 0 s";
    if (c.target_system == 0) return "target_system must be 1..255 (0 is broadcast)";
    return std::nullopt;
}

OffboardSession::OffboardSession(OffboardSessionConfig config) : config_(config) {
    status_.detail = readiness().value_or("");
}

void OffboardSession::onFrame(const Frame& frame, double now) {
    if (!frame.checksum_verified) return;  // unknown id: nothing we use
    const auto m = unpackMessage(frame.msgid, frame.payload);
    if (!m) return;
    onMessage(*m, frame.sysid, frame.compid, now);
}

void OffboardSession::onMessage(const AnyMessage& message, std::uint8_t sysid, std::uint8_t compid,
                                double now) {
    if (!have_start_) {
        have_start_ = true;
        started_ = now;
    }
    if (sysid != config_.target_system || compid != config_.target_component) {
        ++foreign_;
        return;
    }
    if (const auto* h = std::get_if<Heartbeat>(&message)) {
        heartbeat(*h, now);
    } else if (const auto* a = std::get_if<CommandAck>(&message)) {
        ack(*a, now);
    } else if (const auto* s = std::get_if<SysStatus>(&message)) {
        sensors_present_ = s->onboard_control_sensors_present;
        sensors_health_ = s->onboard_control_sensors_health;
    } else if (std::holds_alternative<Attitude>(message)) {
        attitude_seen_ = true;
    }
    progress(now);
    refresh(now);
}

void OffboardSession::heartbeat(const Heartbeat& h, double now) {
    if (h.autopilot == kAutopilotInvalid) {  // a ground station or another companion
        ++foreign_;
        return;
    }
    const Autopilot autopilot = h.autopilot == kAutopilotPx4         ? Autopilot::Px4
                                : h.autopilot == kAutopilotArdupilot ? Autopilot::ArduPilot
                                                                     : Autopilot::Other;
    const bool armed = (h.base_mode & kModeFlagSafetyArmed) != 0;
    const std::string mode = modeName(autopilot, h.base_mode, h.custom_mode);
    if (!status_.seen) {
        event(Level::Info, std::string("flight controller seen: ") + autopilotName(autopilot) +
                               " (MAV_AUTOPILOT " + std::to_string(h.autopilot) + "), " + mode +
                               ", " + (armed ? "armed" : "disarmed") + ", " +
                               stateName(h.system_status));
    } else {
        if (!status_.link_up)
            event(Level::Info, "HEARTBEAT from the flight controller again: link up");
        if (mode != status_.mode) event(Level::Info, "mode " + status_.mode + " -> " + mode);
        if (armed != status_.armed)
            event(armed ? Level::Info : Level::Warning, armed ? "armed" : "disarmed");
    }
    status_.seen = true;
    status_.link_up = true;
    link_lost_reported_ = false;
    status_.last_heartbeat = now;
    status_.autopilot = autopilot;
    status_.system_status = h.system_status;
    status_.armed = armed;
    status_.mode = mode;
    base_mode_ = h.base_mode;
    custom_mode_ = h.custom_mode;
}

void OffboardSession::ack(const CommandAck& a, double now) {
    if (!pending_ || a.command != pending_->message.command) return;
    if (a.target_system != 0 && a.target_system != config_.system_id) return;  // someone else's
    const std::string what = pending_->what;
    switch (a.result) {
        case 0:  // ACCEPTED
            if (what == "OFFBOARD mode") mode_accepted_at_ = now;
            if (what == "arming") arm_accepted_at_ = now;
            if (what == "disarming" || what == "forced disarm") disarm_accepted_at_ = now;
            pending_.reset();
            return;
        case 5:  // IN_PROGRESS: the flight controller is working on it
            pending_->sent_at = now;
            return;
        case 1:  // TEMPORARILY_REJECTED: tick() resends after ack_timeout, within max_attempts
            pending_->last_result = a.result;
            return;
        default:
            break;
    }
    const std::string text = what + " refused by the flight controller: " + resultName(a.result);
    if (what == "disarming") {  // PX4 refuses a normal disarm in the air: force it
        event(Level::Warning, text + "; forcing the disarm");
        pending_.reset();
        forceDisarm(now);
        return;
    }
    pending_.reset();
    fail(text);
}

CommandLong OffboardSession::commandLong(std::uint16_t command) const {
    CommandLong c;
    c.target_system = config_.target_system;
    c.target_component = config_.target_component;
    c.command = command;
    return c;
}

void OffboardSession::send(CommandLong c, std::string what, double now) {
    c.confirmation = 0;
    outgoing_.push_back(c);
    pending_ = Pending{c, std::move(what), now, 1, std::nullopt};
}

void OffboardSession::forceDisarm(double now) {
    CommandLong c = commandLong(kCmdComponentArmDisarm);
    c.param1 = 0;
    c.param2 = kForceDisarmMagic;
    disarm_forced_ = true;
    disarm_accepted_at_.reset();
    send(c, "forced disarm", now);
}

void OffboardSession::fail(std::string why) {
    phase_ = Phase::Failed;
    status_.engaged = false;
    status_.last_refusal = why;
    event(Level::Error, std::move(why));
}

void OffboardSession::event(Level level, std::string text) {
    events_.push_back({level, "FC", std::move(text)});
}

std::uint32_t OffboardSession::targetMode() const {
    return status_.autopilot == Autopilot::Px4 ? kPx4MainModeOffboard : kArduCopterGuidedNoGps;
}

bool OffboardSession::inTargetMode() const {
    if (!(base_mode_ & kModeFlagCustomModeEnabled)) return false;
    if (status_.autopilot == Autopilot::Px4)
        return ((custom_mode_ >> 16) & 0xFF) == kPx4MainModeOffboard;
    if (status_.autopilot == Autopilot::ArduPilot) return custom_mode_ == kArduCopterGuidedNoGps;
    return false;
}

const char* OffboardSession::targetModeName() const {
    return status_.autopilot == Autopilot::ArduPilot ? "GUIDED_NOGPS" : "OFFBOARD";
}

void OffboardSession::command(const sensors::VehicleCommand& cmd, double fc_yaw_ned, double now) {
    if (!have_start_) {
        have_start_ = true;
        started_ = now;
    }
    if (!have_command_ || now - last_command_t_ > config_.stream_gap) stream_since_ = now;
    have_command_ = true;
    last_command_t_ = now;
    const double ms = std::max(0.0, (now - started_) * 1000.0);
    outgoing_.push_back(attitudeTargetFor(cmd, fc_yaw_ned, static_cast<std::uint32_t>(ms),
                                          config_.target_system, config_.target_component));
    if (cmd.armed && !want_armed_) {
        want_armed_ = true;
        phase_ = Phase::Engaging;
        pending_.reset();
        mode_accepted_at_.reset();
        arm_accepted_at_.reset();
    } else if (!cmd.armed && want_armed_) {
        want_armed_ = false;
        status_.engaged = false;
        pending_.reset();
        disarm_accepted_at_.reset();
        disarm_forced_ = false;
        phase_ = status_.armed ? Phase::Disengaging : Phase::Idle;
    }
    progress(now);
    refresh(now);
}

void OffboardSession::tick(double now) {
    if (!have_start_) {
        have_start_ = true;
        started_ = now;
    }
    if (!last_heartbeat_sent_ || now - *last_heartbeat_sent_ >= config_.heartbeat_period) {
        Heartbeat h;
        h.type = kMavTypeOnboardController;
        h.autopilot = kAutopilotInvalid;
        h.base_mode = 0;
        h.custom_mode = 0;
        h.system_status = want_armed_ ? kStateActive : kStateStandby;
        outgoing_.push_back(h);
        // Keep the 1 Hz grid even when a tick comes late, but never send a burst.
        last_heartbeat_sent_ =
            (last_heartbeat_sent_ && now - *last_heartbeat_sent_ < 2 * config_.heartbeat_period)
                ? *last_heartbeat_sent_ + config_.heartbeat_period
                : now;
    }
    if (status_.link_up && now - status_.last_heartbeat > config_.heartbeat_timeout) {
        status_.link_up = false;
        if (!link_lost_reported_) {
            link_lost_reported_ = true;
            event(Level::Error, "no HEARTBEAT from the flight controller for " +
                                    secondsText(now - status_.last_heartbeat) + ": link lost");
        }
    }
    if (pending_ && now - pending_->sent_at >= config_.ack_timeout) {
        if (pending_->attempts < config_.max_attempts) {
            CommandLong c = pending_->message;
            c.confirmation = static_cast<std::uint8_t>(pending_->attempts);
            outgoing_.push_back(c);
            ++pending_->attempts;
            pending_->sent_at = now;
        } else if (pending_->what == "disarming") {
            event(Level::Warning, "no COMMAND_ACK for disarming after " +
                                      std::to_string(pending_->attempts) +
                                      " attempts; forcing the disarm");
            pending_.reset();
            forceDisarm(now);
        } else {
            const Pending p = *pending_;
            pending_.reset();
            if (p.last_result)
                fail(p.what + " refused by the flight controller: " + resultName(*p.last_result) +
                     " (" + std::to_string(p.attempts) + " attempts)");
            else
                fail("no COMMAND_ACK from the flight controller for " + p.what + " after " +
                     std::to_string(p.attempts) + " attempts " + secondsText(config_.ack_timeout) +
                     " apart");
        }
    }
    progress(now);
    refresh(now);
}

void OffboardSession::progress(double now) {
    switch (phase_) {
        case Phase::Idle:
            return;
        case Phase::Failed:
            // A failed disarm ends when the flight controller is disarmed after all (its own
            // failsafe, the link back): the refusal stays in last_refusal, take-off is possible.
            if (!want_armed_ && !status_.armed && status_.link_up) phase_ = Phase::Idle;
            return;
        case Phase::Engaged:
            if (!status_.link_up) return;  // reported as link lost; the FC has its own failsafe
            if (!status_.armed) {
                fail(
                    "the flight controller disarmed on its own (its failsafe or the pilot); "
                    "Kestrel does not re-arm it");
            } else if (!inTargetMode()) {
                fail(std::string("the flight controller left ") + targetModeName() + " for " +
                     status_.mode + " (its failsafe or the pilot); Kestrel does not switch back");
            }
            return;
        case Phase::Disengaging:
            if (!status_.armed) {
                pending_.reset();
                phase_ = Phase::Idle;
                return;
            }
            if (pending_) return;
            if (!disarm_accepted_at_) {
                CommandLong c = commandLong(kCmdComponentArmDisarm);
                c.param1 = 0;
                send(c, "disarming", now);
            } else if (now - *disarm_accepted_at_ > config_.heartbeat_timeout && !disarm_forced_) {
                // Accepted, yet the HEARTBEAT still says armed: force it (once).
                event(Level::Warning,
                      "the flight controller accepted disarming but still "
                      "reports armed after " +
                          secondsText(now - *disarm_accepted_at_) + "; forcing the disarm");
                forceDisarm(now);
            }
            return;
        case Phase::Engaging:
            break;
    }
    if (!status_.link_up || pending_) return;
    if (status_.armed && inTargetMode()) {
        phase_ = Phase::Engaged;
        status_.engaged = true;
        event(Level::Info, std::string("engaged: armed in ") + targetModeName() +
                               ", Kestrel's attitude targets fly the vehicle");
        return;
    }
    if (status_.autopilot != Autopilot::Px4 && status_.autopilot != Autopilot::ArduPilot) {
        fail(std::string("the flight controller's autopilot is ") +
             autopilotName(status_.autopilot) +
             ": Kestrel knows the offboard modes of PX4 and ArduPilot only");
        return;
    }
    // An accepted command that its HEARTBEAT never confirms is a failure too, not a wait for ever.
    for (const auto& [at, what] :
         {std::pair{mode_accepted_at_, "the mode switch"}, std::pair{arm_accepted_at_, "arming"}}) {
        if (at && now - *at > config_.heartbeat_timeout) {
            fail(std::string("the flight controller accepted ") + what +
                 " but its HEARTBEAT still shows " + status_.mode + ", " +
                 (status_.armed ? "armed" : "disarmed") + " after " + secondsText(now - *at));
            return;
        }
    }
    if (!inTargetMode() && !mode_accepted_at_) {
        if (status_.autopilot == Autopilot::Px4 &&
            (!stream_since_ || now - last_command_t_ > config_.stream_gap ||
             now - *stream_since_ < config_.px4_stream_lead))
            return;  // PX4 refuses OFFBOARD without a setpoint stream already flowing
        CommandLong c = commandLong(kCmdDoSetMode);
        c.param1 = kModeFlagCustomModeEnabled;
        c.param2 = static_cast<float>(targetMode());
        c.param3 = 0;
        send(c, std::string(targetModeName()) + " mode", now);
        return;
    }
    if (!status_.armed && !arm_accepted_at_) {
        CommandLong c = commandLong(kCmdComponentArmDisarm);
        c.param1 = 1;
        send(c, "arming", now);
    }
}

std::optional<std::string> OffboardSession::readiness() const {
    if (!status_.seen)
        return "no HEARTBEAT from the flight controller (system " +
               std::to_string(config_.target_system) + ", component " +
               std::to_string(config_.target_component) + ") yet";
    if (!status_.link_up) return "no HEARTBEAT from the flight controller: link lost";
    if (status_.autopilot != Autopilot::Px4 && status_.autopilot != Autopilot::ArduPilot)
        return std::string("autopilot ") + autopilotName(status_.autopilot) +
               ": Kestrel knows the offboard modes of PX4 and ArduPilot only";
    if (status_.system_status != kStateStandby && status_.system_status != kStateActive) {
        std::string why =
            std::string("the flight controller reports ") + stateName(status_.system_status);
        if (status_.system_status <= kStateCalibrating)
            why += " (not ready yet)";
        else
            why += " (its failsafe)";
        return why;
    }
    if (phase_ == Phase::Failed) return status_.last_refusal;
    if (!sensors_present_)
        return "no SYS_STATUS from the flight controller yet (pre-arm state unknown)";
    if ((*sensors_present_ & kSysStatusPrearmCheck) && !(*sensors_health_ & kSysStatusPrearmCheck))
        return "the flight controller's pre-arm checks fail (its STATUSTEXT says why)";
    if (!attitude_seen_)
        return "no ATTITUDE from the flight controller yet (the attitude target needs its heading)";
    return std::nullopt;
}

void OffboardSession::refresh(double now) {
    std::optional<std::string> why;
    switch (phase_) {
        case Phase::Engaged:
        case Phase::Engaging:
            // Engaging: the request is under way; a failure of it ends in Failed.
            if (!status_.seen || !status_.link_up) why = readiness();
            break;
        case Phase::Failed:
            why = status_.last_refusal;
            break;
        case Phase::Idle:
        case Phase::Disengaging:
            why = readiness();
            // PX4 takes OFFBOARD only after the stream has run px4_stream_lead: until then a
            // TAKEOFF would wind the height loop up against a vehicle that cannot move yet.
            if (!why && status_.autopilot == Autopilot::Px4 &&
                (!stream_since_ || now - last_command_t_ > config_.stream_gap ||
                 now - *stream_since_ < config_.px4_stream_lead))
                why = "setpoint stream to the flight controller not yet " +
                      secondsText(config_.px4_stream_lead) + " long (PX4 takes OFFBOARD after)";
            break;
    }
    status_.ok = !why;
    status_.detail = why.value_or("");
}

std::vector<AnyMessage> OffboardSession::takeOutgoing() {
    std::vector<AnyMessage> out;
    out.swap(outgoing_);
    return out;
}

std::vector<sensors::SourceEvent> OffboardSession::takeEvents() {
    std::vector<sensors::SourceEvent> out;
    out.swap(events_);
    return out;
}

}  // namespace kestrel::drivers::mavlink
