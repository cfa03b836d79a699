#include "kestrel/sim/devices/fc_model.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

namespace kestrel::sim::devices {
namespace mavlink = drivers::mavlink;
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kGravity = 9.81;  // m/s², the simulator's (VehicleConfig::gravity)

// Vertical estimator: a second-order complementary filter (IMU acceleration predicts, the baro
// corrects), natural frequency and damping of the correction.
constexpr double kEstOmega = 2.0;  // rad/s
constexpr double kEstZeta = 0.7;
// Vertical loop: climb-rate P + I onto an acceleration, then thrust = m (g + a) / tilt.
constexpr double kVzGain = 3.0;           // 1/s
constexpr double kVzIntegralGain = 1.0;   // 1/s²
constexpr double kVzIntegralLimit = 3.0;  // m/s²
constexpr double kHoldGain = 1.0;         // 1/s, altitude error → climb rate
constexpr double kHoldMaxRate = 1.0;      // m/s
// Land detector: thrust below this fraction of hover and |climb rate| below kLandedClimb, for
// land_detect_time, means the ground carries the vehicle; airborne once it rose kTakeoffRise.
constexpr double kLowThrustFraction = 0.9;
constexpr double kLandedClimb = 0.15;  // m/s
constexpr double kTakeoffRise = 0.3;   // m
// MAV_SEVERITY.
constexpr std::uint8_t kCritical = 2, kWarning = 4, kInfo = 6;
// MAV_SYS_STATUS_SENSOR bits.
constexpr std::uint32_t kSensorGyro = 1, kSensorAccel = 2, kSensorAbsPressure = 8,
                        kSensorBattery = 1u << 25;

double wrap(double a) {
    a = std::remainder(a, 2.0 * kPi);
    return a <= -kPi ? a + 2.0 * kPi : a;
}

bool finite(double v) {
    return std::isfinite(v);
}

bool finiteImu(const sensors::ImuSample& s) {
    return finite(s.t) && finite(s.roll) && finite(s.pitch) && finite(s.yaw) && finite(s.ax) &&
           finite(s.ay) && finite(s.az) && finite(s.gx) && finite(s.gy) && finite(s.gz);
}

std::string degrees(double rad) {
    char b[16];
    std::snprintf(b, sizeof b, "%.0f", rad * 180.0 / kPi);
    return b;
}

template <class T>
T clampTo(double v) {
    const double lo = static_cast<double>(std::numeric_limits<T>::min());
    const double hi = static_cast<double>(std::numeric_limits<T>::max());
    return static_cast<T>(std::clamp(std::round(v), lo, hi));
}

}  // namespace

const char* fcModeName(FcMode mode, Autopilot autopilot) {
    if (autopilot == Autopilot::ArduPilot) {
        switch (mode) {
            case FcMode::Altctl:
                return "ALT_HOLD";
            case FcMode::Land:
                return "LAND";
            case FcMode::GuidedNoGps:
                return "GUIDED_NOGPS";
            default:
                return "?";
        }
    }
    switch (mode) {
        case FcMode::Manual:
            return "MANUAL";
        case FcMode::Altctl:
            return "ALTCTL";
        case FcMode::Posctl:
            return "POSCTL";
        case FcMode::Loiter:
            return "AUTO.LOITER";
        case FcMode::Land:
            return "AUTO.LAND";
        case FcMode::Offboard:
            return "OFFBOARD";
        case FcMode::GuidedNoGps:
            return "GUIDED_NOGPS";
    }
    return "?";
}

std::uint32_t ardupilotCustomMode(FcMode mode) {
    switch (mode) {
        case FcMode::Manual:
            return ardupilot::kStabilize;
        case FcMode::Altctl:
            return ardupilot::kAltHold;
        case FcMode::Posctl:
            return ardupilot::kPosHold;
        case FcMode::Loiter:
            return ardupilot::kLoiter;
        case FcMode::Land:
            return ardupilot::kLand;
        case FcMode::Offboard:
            return ardupilot::kGuided;
        case FcMode::GuidedNoGps:
            return ardupilot::kGuidedNoGps;
    }
    return 0;
}

std::uint32_t px4CustomMode(FcMode mode) {
    auto cm = [](std::uint32_t main, std::uint32_t sub) { return main << 16 | sub << 24; };
    switch (mode) {
        case FcMode::Manual:
            return cm(px4::kMainManual, 0);
        case FcMode::Altctl:
            return cm(px4::kMainAltctl, 0);
        case FcMode::Posctl:
            return cm(px4::kMainPosctl, 0);
        case FcMode::Loiter:
            return cm(px4::kMainAuto, px4::kSubAutoLoiter);
        case FcMode::Land:
            return cm(px4::kMainAuto, px4::kSubAutoLand);
        case FcMode::Offboard:
            return cm(px4::kMainOffboard, 0);
        case FcMode::GuidedNoGps:
            return 0;  // no PX4 mode
    }
    return 0;
}

KestrelAttitude kestrelFromNedQuaternion(const std::array<float, 4>& qf) {
    double w = qf[0], x = qf[1], y = qf[2], z = qf[3];
    const double n = std::sqrt(w * w + x * x + y * y + z * z);
    if (n > 0) w /= n, x /= n, y /= n, z /= n;
    // Z-Y-X Euler angles of the FRD → NED rotation.
    const double roll = std::atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y));
    const double pitch = std::asin(std::clamp(2 * (w * y - z * x), -1.0, 1.0));
    const double yaw = std::atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z));
    // R_ned = P R_enu D with D = diag(1,-1,-1) (FLU → FRD) and P the ENU → NED swap; since
    // D Ry(θ) D = Ry(-θ), D Rz(ψ) D = Rz(-ψ) and P D = Rz(π/2), R_ned = Rz(π/2 - ψ) Ry(-θ) Rx(φ).
    return {roll, -pitch, wrap(kPi / 2 - yaw)};
}

std::array<float, 4> nedQuaternionFromKestrel(double roll, double pitch, double yaw) {
    const double hr = roll / 2, hp = -pitch / 2, hy = wrap(kPi / 2 - yaw) / 2;
    const double cr = std::cos(hr), sr = std::sin(hr), cp = std::cos(hp), sp = std::sin(hp),
                 cy = std::cos(hy), sy = std::sin(hy);
    return {static_cast<float>(cr * cp * cy + sr * sp * sy),
            static_cast<float>(sr * cp * cy - cr * sp * sy),
            static_cast<float>(cr * sp * cy + sr * cp * sy),
            static_cast<float>(cr * cp * sy - sr * sp * cy)};
}

// ISA troposphere: T = T0 - L h, p = p0 (T / T0)^(g M / (R L)); T0 288.15 K, L 0.0065 K/m,
// p0 1013.25 hPa, exponent 5.25588.
double isaPressureHpa(double h) {
    return 1013.25 * std::pow(1.0 - 0.0065 * h / 288.15, 5.25588);
}
double isaTemperatureC(double h) {
    return 15.0 - 0.0065 * h;
}
double isaHeightFromPressure(double p) {
    return 288.15 / 0.0065 * (1.0 - std::pow(p / 1013.25, 1.0 / 5.25588));
}

FcModel::FcModel(FcConfig config) : config_(config), mode_(config.initial_mode) {
    // Each personality starts in a mode it has.
    const bool ap_mode =
        mode_ == FcMode::Altctl || mode_ == FcMode::Land || mode_ == FcMode::GuidedNoGps;
    if (ardupilot() && !ap_mode) mode_ = FcMode::Altctl;
    if (!ardupilot() && mode_ == FcMode::GuidedNoGps) mode_ = FcMode::Loiter;
}

template <class M>
void FcModel::emit(Frames& out, const M& message) {
    const auto payload = mavlink::packMessage(mavlink::AnyMessage{message});
    out.push_back(mavlink::encodeV2({seq_++, config_.sysid, config_.compid, 0}, M::kId, payload,
                                    M::kCrcExtra));
    ++counters_.frames_out;
}

void FcModel::statusText(Frames& out, std::uint8_t severity, const std::string& text) {
    mavlink::StatusText s;
    s.severity = severity;
    s.setText(text);
    emit(out, s);
    status_log_.push_back(text);
}

bool FcModel::imuFresh(double t) const {
    return imu_ && t - imu_->t <= config_.imu_timeout;
}

bool FcModel::streamEstablished(double t) const {
    return setpoint_t_ >= 0 && t - setpoint_t_ <= config_.offboard_loss_timeout &&
           setpoint_t_ - stream_since_ >= config_.offboard_warmup - 1e-9;
}

void FcModel::sense(const sensors::SensorFrame& frame) {
    if (frame.imu && finiteImu(*frame.imu)) {
        const auto& s = *frame.imu;
        // Predict the vertical state with the world-up specific force minus gravity (R's third
        // row of frames::bodyToWorld's Z-Y-X rotation; yaw does not enter).
        if (last_imu_t_ >= 0) {
            const double dt = std::clamp(s.t - last_imu_t_, 0.0, 0.1);
            const double cr = std::cos(s.roll), sr = std::sin(s.roll), cp = std::cos(s.pitch),
                         sp = std::sin(s.pitch);
            const double a = -sp * s.ax + cp * sr * s.ay + cp * cr * s.az - kGravity;
            h_ += vz_ * dt + 0.5 * a * dt * dt;
            vz_ += a * dt;
        }
        last_imu_t_ = s.t;
        imu_ = s;
    }
    if (frame.baro && finite(frame.baro->height) && finite(frame.baro->t)) {
        const auto& b = *frame.baro;
        if (!baro_seen_) {
            h_ = b.height;
            vz_ = 0;
            baro_seen_ = true;
        } else {
            const double dt = std::clamp(b.t - baro_->t, 0.005, 0.2);
            const double e = b.height - h_;
            h_ += std::min(1.0, 2 * kEstZeta * kEstOmega * dt) * e;
            vz_ += kEstOmega * kEstOmega * dt * e;
        }
        baro_ = b;
    }
    if (frame.battery && finite(frame.battery->voltage) && finite(frame.battery->current) &&
        finite(frame.battery->t)) {
        if (battery_) {
            const double dt = std::clamp(frame.battery->t - battery_->t, 0.0, 1.0);
            consumed_mah_ += frame.battery->current * dt / 3.6;  // A·s → mAh
        }
        battery_ = frame.battery;
    }
    if (frame.sonar && finite(frame.sonar->t) && config_.distance_sensor) sonar_ = frame.sonar;
}

std::vector<std::vector<std::uint8_t>> FcModel::receive(std::span<const std::uint8_t> host_bytes,
                                                        double t) {
    Frames out;
    counters_.bytes_in += host_bytes.size();
    for (const auto& f : decoder_.feed(host_bytes))
        handle(f, t, out);
    const auto& st = decoder_.stats();
    counters_.crc_failures = st.crc_failures + st.bad_flags;
    counters_.skipped_bytes = st.skipped_bytes;
    return out;
}

void FcModel::handle(const mavlink::Frame& f, double t, Frames& out) {
    if (!f.checksum_verified) {
        ++counters_.unknown_frames;  // unknown id: unverified bytes, nothing to act on
        return;
    }
    ++counters_.frames_in;
    if (f.sysid == config_.sysid && f.compid == config_.compid) return;  // our own echo
    const auto m = mavlink::unpackMessage(f.msgid, f.payload);
    if (!m) return;
    auto forUs = [&](std::uint8_t sys, std::uint8_t comp) {
        const bool ours = sys == config_.sysid && (comp == config_.compid || comp == 0);
        if (!ours) ++counters_.not_for_us;
        return ours;
    };
    if (std::holds_alternative<mavlink::Heartbeat>(*m)) {
        companion_hb_t_ = t;
    } else if (const auto* c = std::get_if<mavlink::CommandLong>(&*m)) {
        if (forUs(c->target_system, c->target_component)) onCommand(*c, f.sysid, f.compid, t, out);
    } else if (const auto* s = std::get_if<mavlink::SetAttitudeTarget>(&*m)) {
        if (forUs(s->target_system, s->target_component)) onSetpoint(*s, t);
    }
    // Everything else (telemetry of other systems, ODOMETRY, ...) is read and dropped.
}

void FcModel::onSetpoint(const mavlink::SetAttitudeTarget& s, double t) {
    const auto& q = s.q;
    const double n = std::sqrt(double(q[0]) * q[0] + double(q[1]) * q[1] + double(q[2]) * q[2] +
                               double(q[3]) * q[3]);
    const bool usable = !(s.type_mask & (mav::kIgnoreAttitude | mav::kIgnoreThrust)) && finite(n) &&
                        std::abs(n - 1.0) <= 0.1 && finite(s.thrust) && finite(s.body_yaw_rate);
    if (!usable) {
        ++counters_.rejected_setpoints;
        return;
    }
    ++counters_.setpoints;
    if (setpoint_t_ < 0 || t - setpoint_t_ > config_.offboard_loss_timeout) stream_since_ = t;
    setpoint_ = s;
    setpoint_t_ = t;
}

void FcModel::onCommand(const mavlink::CommandLong& c, std::uint8_t from_sys,
                        std::uint8_t from_comp, double t, Frames& out) {
    ++counters_.commands;
    // Decide first, then ACK before the STATUSTEXTs it raised, as a GCS expects the answer first.
    Frames texts;
    std::uint8_t result = mav::kUnsupported;
    if (c.command == mav::kCmdDoSetMode)
        result = setMode(c, t, texts);
    else if (c.command == mav::kCmdComponentArmDisarm)
        result = armDisarm(c, t, texts);
    mavlink::CommandAck ack;
    ack.command = c.command;
    ack.result = result;
    ack.target_system = from_sys;
    ack.target_component = from_comp;
    emit(out, ack);
    out.insert(out.end(), texts.begin(), texts.end());
}

std::uint8_t FcModel::setMode(const mavlink::CommandLong& c, double t, Frames& out) {
    auto deny = [&](std::uint8_t result, const std::string& why) {
        statusText(out, kWarning, why);
        return ardupilot() ? static_cast<std::uint8_t>(mav::kFailed) : result;  // ArduPilot: FAILED
    };
    if (config_.refuse_mode) return deny(mav::kDenied, "Mode switch denied (emulated fault)");
    auto integral = [](float v) {
        return std::isfinite(v) && v >= 0 && v <= 255 && v == std::floor(v);
    };
    if (!integral(c.param1) || !(static_cast<int>(c.param1) & mav::kModeFlagCustom))
        return deny(mav::kDenied, "Mode switch denied: custom mode flag not set");
    if (!integral(c.param2) || !integral(c.param3))
        return deny(mav::kDenied, "Mode switch denied: bad mode numbers");
    if (ardupilot()) return setModeArduPilot(static_cast<int>(c.param2), t, out);
    const int main = static_cast<int>(c.param2), sub = static_cast<int>(c.param3);
    std::optional<FcMode> want;
    switch (main) {
        case px4::kMainAltctl:
            want = FcMode::Altctl;
            break;
        case px4::kMainPosctl:
            want = FcMode::Posctl;
            break;
        case px4::kMainOffboard:
            want = FcMode::Offboard;
            break;
        case px4::kMainAuto:
            if (sub == px4::kSubAutoLoiter) want = FcMode::Loiter;
            if (sub == px4::kSubAutoLand) want = FcMode::Land;
            if (!want)
                return deny(mav::kDenied,
                            "Mode switch denied: AUTO sub-mode " + std::to_string(sub) + " absent");
            break;
        case px4::kMainManual:
        case px4::kMainAcro:
        case px4::kMainStabilized:
        case 8:  // RATTITUDE
            return deny(mav::kDenied, "Mode switch denied: needs RC (none fitted)");
        default:
            return deny(mav::kDenied,
                        "Mode switch denied: unknown main mode " + std::to_string(main));
    }
    if (*want == FcMode::Offboard && !streamEstablished(t))
        return deny(mav::kTemporarilyRejected, "Offboard denied: no setpoint stream");
    failsafe_ = false;  // an accepted switch takes over from a failsafe
    enterMode(*want, t, out);
    return mav::kAccepted;
}

std::uint8_t FcModel::setModeArduPilot(int number, double t, Frames& out) {
    auto fail = [&](const std::string& why) {
        statusText(out, kWarning, "Flight mode change failed: " + why);
        return static_cast<std::uint8_t>(mav::kFailed);
    };
    FcMode want;
    switch (number) {
        case ardupilot::kGuidedNoGps:
            want = FcMode::GuidedNoGps;
            break;
        case ardupilot::kAltHold:
            want = FcMode::Altctl;
            break;
        case ardupilot::kLand:
            want = FcMode::Land;
            break;
        case ardupilot::kStabilize:
        case ardupilot::kAcro:
        case ardupilot::kDrift:
        case ardupilot::kSport:
        case ardupilot::kFlip:
            return fail("needs RC");
        case ardupilot::kAuto:
        case ardupilot::kGuided:
        case ardupilot::kLoiter:
        case ardupilot::kRtl:
        case ardupilot::kCircle:
        case ardupilot::kPosHold:
        case ardupilot::kBrake:
        case ardupilot::kSmartRtl:
            return fail("needs position");
        default:
            return fail("mode " + std::to_string(number) + " absent");
    }
    failsafe_ = false;
    enterMode(want, t, out);
    return mav::kAccepted;
}

std::uint8_t FcModel::armDisarm(const mavlink::CommandLong& c, double t, Frames& out) {
    // PX4 answers a refusal DENIED with its own wording, ArduPilot FAILED with "PreArm:"/"Arm:".
    auto deny = [&](const std::string& px4_text, const std::string& ap_text) {
        statusText(out, kWarning, ardupilot() ? ap_text : px4_text);
        return static_cast<std::uint8_t>(ardupilot() ? mav::kFailed : mav::kDenied);
    };
    if (!std::isfinite(c.param1) || (c.param1 != 0 && c.param1 != 1))
        return deny("Arm/disarm denied: param1 must be 0 or 1", "Arm: param1 must be 0 or 1");
    const bool force = std::abs(c.param2 - mav::kForceMagic) < 0.5f;
    if (c.param1 == 0) {
        if (!armed_) return mav::kAccepted;
        if (!force && !landed_) return deny("Disarming denied: not landed", "Disarm: not landed");
        disarm(t, out, force ? "forced" : "by command");
        return mav::kAccepted;
    }
    if (armed_) return mav::kAccepted;
    if (!force) {
        // Preflight checks, in PX4's spirit; the first that fails is the reason given.
        if (config_.refuse_arm)
            return deny("Arming denied: preflight check failed (emulated)",
                        "PreArm: check failed (emulated)");
        if (!imuFresh(t)) return deny("Arming denied: no IMU data", "PreArm: no IMU data");
        const double tilt = std::max(std::abs(imu_->roll), std::abs(imu_->pitch));
        if (tilt > config_.max_arm_tilt)
            return deny("Arming denied: tilted " + degrees(tilt) + " deg > " +
                            degrees(config_.max_arm_tilt),
                        "Arm: Leaning");
        if (mode_ == FcMode::Manual) return deny("Arming denied: MANUAL needs RC", "");
        if (mode_ == FcMode::Land)
            return deny("Arming denied: in AUTO.LAND", "Arm: Mode not armable");
        if (mode_ == FcMode::Offboard && !streamEstablished(t))
            return deny("Arming denied: no offboard setpoints", "");
        if (battery_ && std::isfinite(battery_->percent) && battery_->percent < 5)
            return deny("Arming denied: battery low", "PreArm: Battery low");
    }
    armed_ = true;
    landed_ = true;
    ground_height_ = h_;
    hold_height_ = h_;
    vz_integral_ = 0;
    low_thrust_since_ = -1;
    statusText(out, kInfo, std::string(force ? "Armed (forced) in " : "Armed in ") + modeName());
    return mav::kAccepted;
}

void FcModel::enterMode(FcMode mode, double /*t*/, Frames& out, const std::string& why) {
    const bool changed = mode != mode_;
    mode_ = mode;
    hold_height_ = h_;
    vz_integral_ = 0;
    if (!why.empty())
        statusText(out, failsafe_ ? kCritical : kInfo, why);
    else if (changed)
        statusText(out, kInfo, std::string("Mode: ") + modeName());
}

void FcModel::disarm(double /*t*/, Frames& out, const std::string& why) {
    armed_ = false;
    failsafe_ = false;
    landed_ = true;
    command_.armed = false;
    statusText(out, kInfo, "Disarmed " + why);
}

void FcModel::updateControl(double t) {
    const double dt = std::clamp(t - last_t_, 0.0, 0.1);
    last_t_ = t;
    command_ = {};
    command_.t = t;
    if (!armed_) return;
    command_.armed = true;
    const double hover = config_.hover_throttle;
    auto vertical = [&](double vz_sp) {
        const double err = vz_sp - vz_;
        vz_integral_ = std::clamp(vz_integral_ + kVzIntegralGain * err * dt, -kVzIntegralLimit,
                                  kVzIntegralLimit);
        const double a = kVzGain * err + vz_integral_;
        double tilt = 1;
        if (imu_) tilt = std::max(0.5, std::cos(imu_->roll) * std::cos(imu_->pitch));
        return std::clamp(hover * (kGravity + a) / kGravity / tilt, 0.0, 1.0);
    };
    auto attitude = [&] {
        const auto att = kestrelFromNedQuaternion(setpoint_->q);
        command_.roll = att.roll;
        command_.pitch = att.pitch;
        if (setpoint_->type_mask & mav::kIgnoreYawRate)
            command_.yaw_rate = imu_ ? config_.yaw_gain * wrap(att.yaw - imu_->yaw) : 0;
        else
            command_.yaw_rate = -setpoint_->body_yaw_rate;  // FRD z down → FLU z up
    };
    switch (mode_) {
        case FcMode::Offboard:
            if (setpoint_) {
                attitude();
                command_.throttle = std::clamp(double(setpoint_->thrust), 0.0, 1.0);
            }
            break;
        case FcMode::GuidedNoGps: {
            // ArduPilot: a target older than the attitude timeout is replaced by level with no
            // climb; thrust is a climb rate unless GUID_OPTIONS says thrust.
            const bool fresh = setpoint_ && t - setpoint_t_ <= config_.ardupilot_attitude_timeout;
            if (fresh) attitude();
            if (fresh && config_.ardupilot_thrust_is_thrust) {
                command_.throttle = std::clamp(double(setpoint_->thrust), 0.0, 1.0);
                break;
            }
            double climb = 0;
            if (fresh) {
                const double th = std::clamp(double(setpoint_->thrust), 0.0, 1.0) - 0.5;
                climb =
                    2 * th * (th > 0 ? config_.ardupilot_speed_up : config_.ardupilot_speed_down);
            }
            if (landed_ && climb <= 0) {
                command_.throttle = 0;  // on the ground, not asked to climb: idle
                hold_height_ = h_;
            } else {
                command_.throttle = vertical(climb);
            }
            break;
        }
        case FcMode::Land:
            command_.throttle = vertical(-config_.land_speed);
            break;
        case FcMode::Manual:
        case FcMode::Altctl:
        case FcMode::Posctl:
        case FcMode::Loiter:
            // Armed on the ground in a holding mode the motors idle (PX4 does not take off in
            // Hold); in the air the altitude of the mode's entry is held, level.
            if (landed_) {
                command_.throttle = 0;
                hold_height_ = h_;
            } else {
                command_.throttle = vertical(
                    std::clamp(kHoldGain * (hold_height_ - h_), -kHoldMaxRate, kHoldMaxRate));
            }
            break;
    }
    // Land detector.
    const bool low = command_.throttle < kLowThrustFraction * hover && std::abs(vz_) < kLandedClimb;
    if (landed_) {
        if (h_ - ground_height_ > kTakeoffRise) {
            landed_ = false;
            low_thrust_since_ = -1;
        }
    } else if (low) {
        if (low_thrust_since_ < 0) low_thrust_since_ = t;
        if (t - low_thrust_since_ >= config_.land_detect_time) {
            landed_ = true;
            ground_height_ = h_;
        }
    } else {
        low_thrust_since_ = -1;
    }
}

std::vector<std::vector<std::uint8_t>> FcModel::due(double t) {
    Frames out;
    // Offboard loss (COM_OF_LOSS_T) and companion loss.
    if (mode_ == FcMode::Offboard) {
        const bool stream_lost = setpoint_t_ < 0 || t - setpoint_t_ > config_.offboard_loss_timeout;
        const bool companion_lost = config_.companion_loss_timeout > 0 && companion_hb_t_ >= 0 &&
                                    t - companion_hb_t_ > config_.companion_loss_timeout;
        if (stream_lost || (companion_lost && armed_)) {
            const std::string what = stream_lost ? "offboard setpoints lost" : "companion lost";
            if (armed_) {
                failsafe_ = true;
                enterMode(FcMode::Land, t, out, "Failsafe: " + what + ", landing");
            } else {
                enterMode(FcMode::Loiter, t, out, "Offboard left: " + what);
            }
        }
    }
    updateControl(t);
    if (armed_ && mode_ == FcMode::Land && landed_) {
        disarm(t, out, "after landing");
        command_ = {};
        command_.t = t;
    }
    telemetry(t, out);
    return out;
}

void FcModel::telemetry(double t, Frames& out) {
    auto due_now = [&](double& next, double period) {
        if (t + 1e-9 < next) return false;
        next = t - next > period ? t + period : next + period;  // late: no burst to catch up
        return true;
    };
    const auto boot_ms = static_cast<std::uint32_t>(std::max(0.0, std::round(t * 1000)));
    if (due_now(next_heartbeat_, 1.0) && !config_.heartbeat_stop) {
        mavlink::Heartbeat hb;
        hb.type = mav::kTypeHexarotor;
        hb.autopilot = ardupilot() ? mav::kAutopilotArduPilot : mav::kAutopilotPx4;
        hb.base_mode = mav::kModeFlagCustom | (armed_ ? mav::kModeFlagArmed : 0);
        hb.custom_mode = ardupilot() ? ardupilotCustomMode(mode_) : px4CustomMode(mode_);
        hb.system_status = failsafe_ ? mav::kStateCritical
                           : armed_  ? mav::kStateActive
                                     : mav::kStateStandby;
        emit(out, hb);
        ++counters_.heartbeats_out;
    }
    const bool imu_ok = imuFresh(t);
    if (due_now(next_attitude_, 0.02) && imu_ok) {
        mavlink::Attitude a;
        a.time_boot_ms = boot_ms;
        a.roll = static_cast<float>(imu_->roll);
        a.pitch = static_cast<float>(-imu_->pitch);
        a.yaw = static_cast<float>(wrap(kPi / 2 - imu_->yaw));
        a.rollspeed = static_cast<float>(imu_->gx);
        a.pitchspeed = static_cast<float>(-imu_->gy);
        a.yawspeed = static_cast<float>(-imu_->gz);
        emit(out, a);
    }
    const double amsl = baro_ ? config_.field_elevation + baro_->height : 0;
    if (due_now(next_imu_, 0.02) && imu_ok) {
        mavlink::HighresImu m;
        m.time_usec = static_cast<std::uint64_t>(std::max(0.0, std::round(t * 1e6)));
        m.xacc = static_cast<float>(imu_->ax);
        m.yacc = static_cast<float>(-imu_->ay);
        m.zacc = static_cast<float>(-imu_->az);
        m.xgyro = static_cast<float>(imu_->gx);
        m.ygyro = static_cast<float>(-imu_->gy);
        m.zgyro = static_cast<float>(-imu_->gz);
        m.fields_updated = 0x3F;  // accel and gyro x, y, z
        if (baro_) {
            m.abs_pressure = static_cast<float>(isaPressureHpa(amsl));
            m.pressure_alt = static_cast<float>(amsl);
            m.temperature = static_cast<float>(isaTemperatureC(amsl));
            m.fields_updated |= 0x200 | 0x800 | 0x1000;  // abs pressure, pressure alt, temperature
        }
        emit(out, m);
    }
    if (due_now(next_pressure_, 0.1) && baro_) {
        mavlink::ScaledPressure p;
        p.time_boot_ms = boot_ms;
        p.press_abs = static_cast<float>(isaPressureHpa(amsl));
        p.temperature = clampTo<std::int16_t>(isaTemperatureC(amsl) * 100);
        emit(out, p);
    }
    if (due_now(next_sys_status_, 0.5)) {
        mavlink::SysStatus s;
        const std::uint32_t present =
            kSensorGyro | kSensorAccel | kSensorAbsPressure | kSensorBattery;
        s.onboard_control_sensors_present = present;
        s.onboard_control_sensors_enabled = present;
        s.onboard_control_sensors_health = (imu_ok ? kSensorGyro | kSensorAccel : 0u) |
                                           (baro_ ? kSensorAbsPressure : 0u) |
                                           (battery_ ? kSensorBattery : 0u);
        s.voltage_battery = battery_ ? clampTo<std::uint16_t>(battery_->voltage * 1000) : 0xFFFF;
        s.current_battery = battery_ ? clampTo<std::int16_t>(battery_->current * 100) : -1;
        s.battery_remaining = battery_ && std::isfinite(battery_->percent)
                                  ? clampTo<std::int8_t>(std::clamp(battery_->percent, 0.0, 100.0))
                                  : -1;
        emit(out, s);
    }
    if (sonar_) {
        mavlink::DistanceSensor d;
        d.time_boot_ms = static_cast<std::uint32_t>(std::max(0.0, std::round(sonar_->t * 1000)));
        d.min_distance = clampTo<std::uint16_t>(config_.sonar_min * 100);
        d.max_distance = clampTo<std::uint16_t>(config_.sonar_max * 100);
        const bool lock = finite(sonar_->range) && sonar_->range >= 0;
        d.current_distance = lock ? clampTo<std::uint16_t>(sonar_->range * 100)
                                  : static_cast<std::uint16_t>(d.max_distance + 1);
        d.type = 1;                       // MAV_DISTANCE_SENSOR_ULTRASOUND
        d.orientation = 25;               // MAV_SENSOR_ROTATION_PITCH_270: facing down
        d.covariance = 255;               // unknown
        d.signal_quality = lock ? 0 : 1;  // 0 unknown, 1 invalid
        emit(out, d);
        sonar_.reset();
    }
    if (due_now(next_battery_, 1.0) && battery_) {
        mavlink::BatteryStatus b;
        b.id = 0;
        b.battery_function = 1;                                    // MAV_BATTERY_FUNCTION_ALL
        b.type = 1;                                                // MAV_BATTERY_TYPE_LIPO
        b.temperature = std::numeric_limits<std::int16_t>::max();  // unknown
        // No cell voltages: the total in cell 0, the rest UINT16_MAX (common.xml's rule), the
        // total split over cells 0 and 1 above 65534 mV.
        b.voltages.fill(0xFFFF);
        const double mv = std::max(0.0, battery_->voltage * 1000);
        b.voltages[0] = clampTo<std::uint16_t>(std::min(mv, 65534.0));
        if (mv > 65534.0) b.voltages[1] = clampTo<std::uint16_t>(mv - 65534.0);
        b.current_battery = clampTo<std::int16_t>(battery_->current * 100);
        b.current_consumed = clampTo<std::int32_t>(consumed_mah_);
        b.energy_consumed = -1;
        b.battery_remaining = std::isfinite(battery_->percent)
                                  ? clampTo<std::int8_t>(std::clamp(battery_->percent, 0.0, 100.0))
                                  : -1;
        emit(out, b);
    }
}

}  // namespace kestrel::sim::devices
