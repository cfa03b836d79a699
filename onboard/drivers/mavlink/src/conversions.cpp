#include "kestrel/drivers/mavlink/conversions.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "kestrel/sensors/frames.h"

namespace kestrel::drivers::mavlink {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kDryAirGasConstant = 287.053;  // J/(kg K)
constexpr std::uint8_t kOrientationDown = 25;   // MAV_SENSOR_ROTATION_PITCH_270

double finiteOr(double v, double fallback) {
    return std::isfinite(v) ? v : fallback;
}

}  // namespace

Euler enuFluToNedFrd(const Euler& e) {
    return {e.roll, -e.pitch, frames::wrapAngle(kPi / 2 - e.yaw)};
}

Euler nedFrdToEnuFlu(const Euler& e) {
    // The map is its own inverse: pitch negated twice, pi/2 - (pi/2 - yaw) = yaw.
    return {e.roll, -e.pitch, frames::wrapAngle(kPi / 2 - e.yaw)};
}

std::array<float, 4> quaternionFromEuler(const Euler& e) {
    const double cr = std::cos(e.roll / 2), sr = std::sin(e.roll / 2);
    const double cp = std::cos(e.pitch / 2), sp = std::sin(e.pitch / 2);
    const double cy = std::cos(e.yaw / 2), sy = std::sin(e.yaw / 2);
    // q = q_z(yaw) * q_y(pitch) * q_x(roll)
    double w = cy * cp * cr + sy * sp * sr;
    double x = cy * cp * sr - sy * sp * cr;
    double y = cy * sp * cr + sy * cp * sr;
    double z = sy * cp * cr - cy * sp * sr;
    const double n = std::sqrt(w * w + x * x + y * y + z * z);
    w /= n, x /= n, y /= n, z /= n;
    return {static_cast<float>(w), static_cast<float>(x), static_cast<float>(y),
            static_cast<float>(z)};
}

SetAttitudeTarget attitudeTargetFor(const sensors::VehicleCommand& command, double fc_yaw_ned,
                                    std::uint32_t time_boot_ms, std::uint8_t target_system,
                                    std::uint8_t target_component) {
    SetAttitudeTarget m;
    m.time_boot_ms = time_boot_ms;
    m.target_system = target_system;
    m.target_component = target_component;
    m.type_mask = kAttitudeTargetTypeMask;
    // Only roll and pitch are converted with the frame map: the yaw is the flight controller's
    // own (already NED), so that the quaternion asks for no change of heading.
    const Euler frd{finiteOr(command.roll, 0), -finiteOr(command.pitch, 0),
                    finiteOr(fc_yaw_ned, 0)};
    m.q = quaternionFromEuler(frd);
    m.body_roll_rate = 0;
    m.body_pitch_rate = 0;
    m.body_yaw_rate = static_cast<float>(-finiteOr(command.yaw_rate, 0));
    m.thrust = static_cast<float>(std::clamp(finiteOr(command.throttle, 0), 0.0, 1.0));
    return m;
}

Odometry odometryFor(const sensors::PoseReport& pose, double fc_roll, double fc_pitch,
                     std::uint64_t time_usec) {
    constexpr std::uint8_t kFrameLocalFrd = 20;
    constexpr std::uint8_t kFrameBodyFrd = 12;
    constexpr std::uint8_t kEstimatorVision = 2;
    constexpr float kNotMeasured = 1e6f;  // a variance that tells the estimator to ignore it
    Odometry m;
    m.time_usec = time_usec;
    m.frame_id = kFrameLocalFrd;
    m.child_frame_id = kFrameBodyFrd;
    m.x = static_cast<float>(pose.x);
    m.y = static_cast<float>(-pose.y);
    m.z = static_cast<float>(-pose.z);
    m.q = quaternionFromEuler({finiteOr(fc_roll, 0), finiteOr(fc_pitch, 0), -pose.yaw});
    const float nan = std::numeric_limits<float>::quiet_NaN();
    m.vx = m.vy = m.vz = nan;
    m.rollspeed = m.pitchspeed = m.yawspeed = nan;
    m.velocity_covariance.fill(0);
    m.velocity_covariance[0] = nan;
    m.pose_covariance.fill(0);
    if (std::isfinite(pose.var_x) && std::isfinite(pose.var_y) && std::isfinite(pose.var_yaw)) {
        // Upper triangle of the 6x6 (x, y, z, roll, pitch, yaw), row by row: the diagonal is at
        // 0, 6, 11, 15, 18, 20.
        m.pose_covariance[0] = static_cast<float>(pose.var_x);
        m.pose_covariance[6] = static_cast<float>(pose.var_y);
        m.pose_covariance[11] = kNotMeasured;
        m.pose_covariance[15] = kNotMeasured;
        m.pose_covariance[18] = kNotMeasured;
        m.pose_covariance[20] = static_cast<float>(pose.var_yaw);
    } else {
        m.pose_covariance[0] = nan;
    }
    m.estimator_type = kEstimatorVision;
    return m;
}

std::optional<double> hypsometricHeight(double pressure, double reference_pressure,
                                        double temperature_k) {
    if (!std::isfinite(pressure) || !std::isfinite(reference_pressure) ||
        !std::isfinite(temperature_k) || pressure <= 0 || reference_pressure <= 0 ||
        temperature_k <= 0)
        return std::nullopt;
    return kDryAirGasConstant * temperature_k / kStandardGravity *
           std::log(reference_pressure / pressure);
}

sensors::SourceEventLevel severityLevel(std::uint8_t severity) {
    if (severity <= 3) return sensors::SourceEventLevel::Error;
    if (severity == 4) return sensors::SourceEventLevel::Warning;
    return sensors::SourceEventLevel::Info;
}

void FcTelemetry::onAttitude(const Attitude& m, double t) {
    if (!std::isfinite(m.roll) || !std::isfinite(m.pitch) || !std::isfinite(m.yaw)) {
        ++rejected_;
        return;
    }
    attitude_ = m;
    attitude_t_ = t;
}

std::optional<sensors::ImuSample> FcTelemetry::imu(double ax, double ay, double az, double gx,
                                                   double gy, double gz, double t) {
    if (!attitude_) return std::nullopt;
    for (double v : {ax, ay, az, gx, gy, gz}) {
        if (!std::isfinite(v)) {
            ++rejected_;
            return std::nullopt;
        }
    }
    const Euler flu = nedFrdToEnuFlu({attitude_->roll, attitude_->pitch, attitude_->yaw});
    sensors::ImuSample s;
    s.t = t;
    s.roll = flu.roll;
    s.pitch = flu.pitch;
    s.yaw = flu.yaw;
    // FRD → FLU: y and z change sign (specific force at rest: FRD z ≈ -g, FLU z ≈ +g).
    s.ax = ax;
    s.ay = -ay;
    s.az = -az;
    s.gx = gx;
    s.gy = -gy;
    s.gz = -gz;
    return s;
}

std::optional<sensors::ImuSample> FcTelemetry::onHighresImu(const HighresImu& m, double t) {
    return imu(m.xacc, m.yacc, m.zacc, m.xgyro, m.ygyro, m.zgyro, t);
}

std::optional<sensors::ImuSample> FcTelemetry::onScaledImu(const ScaledImu& m, double t) {
    const double a = kStandardGravity / 1000.0;  // mG → m/s^2
    const double g = 1e-3;                       // mrad/s → rad/s
    return imu(m.xacc * a, m.yacc * a, m.zacc * a, m.xgyro * g, m.ygyro * g, m.zgyro * g, t);
}

std::optional<sensors::BaroSample> FcTelemetry::onScaledPressure(const ScaledPressure& m,
                                                                 double t) {
    const double p = m.press_abs;
    if (!std::isfinite(p) || p <= 0) {
        ++rejected_;
        return std::nullopt;
    }
    if (!reference_hpa_) reference_hpa_ = p;
    const double kelvin = m.temperature / 100.0 + 273.15;
    // An absurd temperature (a sensor that reports 0 cdegC as "none" is plausible; -273 is not)
    // falls back to the standard atmosphere's 15 °C rather than losing the height.
    const double temperature = (kelvin > 150 && kelvin < 400) ? kelvin : 288.15;
    const auto h = hypsometricHeight(p, *reference_hpa_, temperature);
    if (!h) {
        ++rejected_;
        return std::nullopt;
    }
    return sensors::BaroSample{t, *h};
}

std::optional<sensors::BatterySample> FcTelemetry::onSysStatus(const SysStatus& m, double t) {
    if (m.voltage_battery == UINT16_MAX) return std::nullopt;
    sensors::BatterySample s;
    s.t = t;
    s.voltage = m.voltage_battery / 1000.0;
    s.current = m.current_battery < 0 ? 0.0 : m.current_battery / 100.0;
    s.percent = m.battery_remaining < 0 ? kNaN : static_cast<double>(m.battery_remaining);
    return s;
}

std::optional<sensors::BatterySample> FcTelemetry::onBatteryStatus(const BatteryStatus& m,
                                                                   double t) {
    if (m.id != 0) return std::nullopt;
    double millivolts = 0;
    int cells = 0;
    for (std::uint16_t v : m.voltages) {
        if (v == UINT16_MAX) continue;
        millivolts += v;
        ++cells;
    }
    for (std::uint16_t v : m.voltages_ext) {
        if (v == 0 || v == UINT16_MAX) continue;
        millivolts += v;
        ++cells;
    }
    if (cells == 0) return std::nullopt;
    sensors::BatterySample s;
    s.t = t;
    s.voltage = millivolts / 1000.0;
    s.current = m.current_battery < 0 ? 0.0 : m.current_battery / 100.0;
    s.percent = m.battery_remaining < 0 ? kNaN : static_cast<double>(m.battery_remaining);
    return s;
}

std::optional<sensors::SonarSample> FcTelemetry::onDistanceSensor(const DistanceSensor& m,
                                                                  double t) {
    if (m.orientation != kOrientationDown) return std::nullopt;
    const bool locked = m.current_distance >= m.min_distance &&
                        m.current_distance <= m.max_distance && m.max_distance > 0;
    return sensors::SonarSample{t, locked ? m.current_distance / 100.0 : kNaN};
}

std::optional<sensors::SourceEvent> FcTelemetry::onStatusText(const StatusText& m) {
    const std::string text = m.textString();
    if (m.id == 0) return sensors::SourceEvent{severityLevel(m.severity), "FC", text};
    std::optional<sensors::SourceEvent> cut;
    if (chunks_ && (chunks_->id != m.id || chunks_->next_seq != m.chunk_seq)) {
        cut =
            sensors::SourceEvent{severityLevel(chunks_->severity), "FC", chunks_->text + " [...]"};
        chunks_.reset();
    }
    if (!chunks_) {
        if (m.chunk_seq != 0) {
            // The start is lost: say so, keep the rest.
            chunks_ = Chunks{m.id, m.chunk_seq, m.severity, "[...] "};
        } else {
            chunks_ = Chunks{m.id, 0, m.severity, {}};
        }
    }
    chunks_->text += text;
    chunks_->next_seq = static_cast<std::uint8_t>(m.chunk_seq + 1);
    if (text.size() < m.text.size()) {  // the last chunk: NUL-terminated before the end
        sensors::SourceEvent done{severityLevel(chunks_->severity), "FC", chunks_->text};
        chunks_.reset();
        // One call returns one line: a cut text and a finished one arriving together share it.
        if (cut) done.text = cut->text + " | " + done.text;
        return done;
    }
    return cut;
}

}  // namespace kestrel::drivers::mavlink
