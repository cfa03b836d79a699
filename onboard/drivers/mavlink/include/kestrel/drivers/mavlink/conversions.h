// Conversions between Kestrel's types and frames and the MAVLink messages of the flight-controller
// link. Pure: no I/O, no clock (times are passed in, seconds of the caller's clock).
//
// Frames. Kestrel: body FLU (x forward, y left, z up), world ENU-like (x, y horizontal, z up;
// yaw 0 = world +x, anticlockwise positive; samples.h, vehicle_command.h). MAVLink: body FRD
// (x forward, y right, z down), world NED (yaw 0 = North, clockwise positive). Taking Kestrel's
// world x as East:
//   roll_frd = roll_flu          (both about the forward axis: the left side rises either way)
//   pitch_frd = -pitch_flu       (Kestrel: nose down positive; MAVLink: nose up positive)
//   yaw_ned = pi/2 - yaw_enu     (and rates: yawspeed_frd = -yaw_rate_flu)
//   vectors: body (x, y, z)_frd = (x, -y, -z)_flu; world (n, e, d) = (y, x, -z)_enu.
// Kestrel's world is the take-off frame, not East-North: its yaw and the flight controller's
// heading differ by a constant the stack never needs, because only the yaw *rate* is commanded
// (the attitude target carries the flight controller's own latest yaw).
// Angles in rad, rates in rad/s, everything else SI unless a name says otherwise.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "kestrel/drivers/mavlink/messages.h"
#include "kestrel/sensors/actuator.h"
#include "kestrel/sensors/samples.h"
#include "kestrel/sensors/sensor_source.h"
#include "kestrel/sensors/vehicle_command.h"

namespace kestrel::drivers::mavlink {

inline constexpr double kStandardGravity = 9.80665;  // m/s^2, SCALED_IMU's mG → m/s^2

// ATTITUDE_TARGET_TYPEMASK bits: body roll rate and body pitch rate ignored; the attitude, the
// body yaw rate and the thrust are used.
inline constexpr std::uint8_t kAttitudeTargetTypeMask = 0x01 | 0x02;

struct Euler {
    double roll = 0, pitch = 0, yaw = 0;  // rad, ZYX (yaw, then pitch, then roll)
};

// (roll, pitch, yaw) of a body FLU in world ENU → the same attitude as body FRD in world NED.
Euler enuFluToNedFrd(const Euler& e);
// The inverse.
Euler nedFrdToEnuFlu(const Euler& e);
// Quaternion (w, x, y, z) of the ZYX Euler angles `e` (the rotation body → world, in whichever
// frames `e` is written), normalised.
std::array<float, 4> quaternionFromEuler(const Euler& e);

// The attitude target for one VehicleCommand: q = (roll, -pitch, fc_yaw_ned) in FRD → NED,
// body_yaw_rate = -yaw_rate, thrust = throttle clamped to 0..1 (NaN → 0: no thrust), type_mask
// kAttitudeTargetTypeMask. A non-finite roll or pitch becomes 0 (level) rather than a NaN on the
// wire. `fc_yaw_ned`: the flight controller's latest ATTITUDE.yaw (rad, NED); `time_boot_ms` our
// milliseconds since start.
SetAttitudeTarget attitudeTargetFor(const sensors::VehicleCommand& command, double fc_yaw_ned,
                                    std::uint32_t time_boot_ms, std::uint8_t target_system,
                                    std::uint8_t target_component);

// ODOMETRY for one SLAM pose: pose frame MAV_FRAME_LOCAL_FRD (20: Z down, forward and right as
// Kestrel's take-off frame — not North-aligned, so no heading offset is invented), twist frame
// MAV_FRAME_BODY_FRD (12); position (x, -y, -z); q from the flight controller's own roll and
// pitch (`fc_roll`, `fc_pitch`, rad, from its ATTITUDE: SLAM does not measure them; 0 when not
// finite) and yaw_frd = -yaw. Velocities and rates NaN, velocity_covariance[0] NaN (not
// measured). pose_covariance (upper triangle of x, y, z, roll, pitch, yaw): the x, y and yaw
// variances on the diagonal, 1e6 for z, roll and pitch (not measured); pose_covariance[0] NaN
// (unknown) when SLAM gave no covariance. estimator_type MAV_ESTIMATOR_TYPE_VISION (2): PX4
// hands ODOMETRY to EKF2's external vision for VISION / VIO and refuses LIDAR (7) as
// unsupported. `time_usec`: the pose's time in µs on the caller's clock.
Odometry odometryFor(const sensors::PoseReport& pose, double fc_roll, double fc_pitch,
                     std::uint64_t time_usec);

// The barometer's height from pressures, hypsometric equation with the measured temperature:
// h = (R_d * T / g) * ln(p0 / p). Pressures in any one unit (> 0), temperature in K (> 0).
// nullopt for non-positive or non-finite input.
std::optional<double> hypsometricHeight(double pressure, double reference_pressure,
                                        double temperature_k);

// STATUSTEXT's MAV_SEVERITY as an operator-message level: 0..3 (emergency .. error) Error,
// 4 warning Warning, 5..7 (notice, info, debug) Info.
sensors::SourceEventLevel severityLevel(std::uint8_t severity);

// What the flight controller's telemetry gives Kestrel. Stateful only where a message needs an
// earlier one: an ImuSample needs the latest ATTITUDE (the IMU messages carry no orientation),
// the barometer's height needs a reference pressure. Not thread-safe.
class FcTelemetry {
  public:
    // ATTITUDE: kept for the next IMU sample and for the attitude target's yaw.
    void onAttitude(const Attitude& m, double t);
    // HIGHRES_IMU / SCALED_IMU → ImuSample stamped `t`: acceleration and rates converted to FLU,
    // orientation from the latest ATTITUDE. nullopt before any ATTITUDE has arrived, or when the
    // accelerometer and gyro fields are not all finite.
    std::optional<sensors::ImuSample> onHighresImu(const HighresImu& m, double t);
    std::optional<sensors::ImuSample> onScaledImu(const ScaledImu& m, double t);
    // SCALED_PRESSURE → height above the reference pressure: the first valid pressure after
    // construction or rezeroBarometer() becomes the reference (height 0). nullopt for an invalid
    // pressure (≤ 0, not finite; counted in rejected()).
    std::optional<sensors::BaroSample> onScaledPressure(const ScaledPressure& m, double t);
    // The next valid pressure becomes the reference (called when the flight controller arms:
    // heights are then above the take-off point).
    void rezeroBarometer() { reference_hpa_.reset(); }
    // SYS_STATUS → battery sample, unless the voltage is "not sent" (UINT16_MAX). Current "not
    // sent" (-1) becomes 0 A; remaining -1 becomes NaN (unknown). Both this (2 Hz) and
    // BATTERY_STATUS (1 Hz) feed the monitor: PX4 and ArduPilot fill both from one battery
    // estimate, and a 1 Hz source alone would go stale on the monitor's 2 s timeout after one
    // lost message.
    std::optional<sensors::BatterySample> onSysStatus(const SysStatus& m, double t);
    // BATTERY_STATUS of battery id 0 → voltage = sum of the cells that are present (voltages[i]
    // != UINT16_MAX, voltages_ext[i] != 0), current -1 → 0 A, remaining -1 → NaN. nullopt for
    // another id or no cell voltage.
    std::optional<sensors::BatterySample> onBatteryStatus(const BatteryStatus& m, double t);
    // DISTANCE_SENSOR facing down (orientation MAV_SENSOR_ROTATION_PITCH_270 = 25) → sonar
    // sample: range in m, NaN (no lock) outside [min_distance, max_distance]. nullopt for other
    // orientations.
    std::optional<sensors::SonarSample> onDistanceSensor(const DistanceSensor& m, double t);
    // STATUSTEXT → an operator message, source "FC". A text of one message (id 0) at once; a
    // chunked one (id ≠ 0, chunk_seq 0, 1, …) when its last chunk (shorter than 50 characters)
    // arrives, joined. A chunk lost on the way (a gap in chunk_seq, another id starting) ends the
    // text there with " [...]" rather than holding it back or dropping it. nullopt while a
    // chunked text is incomplete.
    std::optional<sensors::SourceEvent> onStatusText(const StatusText& m);

    // The latest ATTITUDE, if any.
    const std::optional<Attitude>& attitude() const { return attitude_; }
    std::optional<double> attitudeTime() const { return attitude_t_; }
    std::uint64_t rejected() const { return rejected_; }

  private:
    std::optional<sensors::ImuSample> imu(double ax, double ay, double az, double gx, double gy,
                                          double gz, double t);
    std::optional<Attitude> attitude_;
    std::optional<double> attitude_t_;
    std::optional<double> reference_hpa_;
    struct Chunks {
        std::uint16_t id = 0;
        std::uint8_t next_seq = 0;
        std::uint8_t severity = 0;
        std::string text;
    };
    std::optional<Chunks> chunks_;  // a chunked STATUSTEXT being joined
    std::uint64_t rejected_ = 0;
};

}  // namespace kestrel::drivers::mavlink
