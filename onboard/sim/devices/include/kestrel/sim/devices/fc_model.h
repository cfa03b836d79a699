// FcModel: a PX4-like multicopter flight controller as the companion computer sees it over
// MAVLink (issue 19 §2), fed with the simulator's IMU, barometer and battery samples, and giving
// the simulator the VehicleCommand its attitude loop is to follow. Pure: bytes in, bytes out,
// times passed in (the simulator's seconds); no I/O, no clock. Built on the drivers' MAVLink
// codec (onboard/drivers/mavlink): StreamDecoder for the host's bytes (MAVLink 2 and 1), encodeV2
// for every frame the model sends (its own sequence numbers, never signed). Signing is absent:
// a signed host frame is read like an unsigned one (its signature is not verified).
//
// Identity (the wire conventions shared with the companion side, issue 19): system 1,
// component 1 (MAV_COMP_ID_AUTOPILOT1); HEARTBEAT type 13 (MAV_TYPE_HEXAROTOR), autopilot 12
// (MAV_AUTOPILOT_PX4), base_mode 1 (CUSTOM_MODE_ENABLED) | 128 (SAFETY_ARMED) when armed,
// custom_mode = main_mode << 16 | sub_mode << 24 (PX4: MANUAL 1, ALTCTL 2, POSCTL 3, AUTO 4 with
// sub LOITER 3 / LAND 6, OFFBOARD 6), system_status 3 STANDBY disarmed, 4 ACTIVE armed,
// 5 CRITICAL while a failsafe acts.
//
// What it sends (due()): HEARTBEAT 1 Hz, ATTITUDE 50 Hz and HIGHRES_IMU 50 Hz (from the latest
// IMU sample, not sent while the IMU is silent > imu_timeout), SCALED_PRESSURE 10 Hz (the baro's
// height through the standard atmosphere), SYS_STATUS 2 Hz, BATTERY_STATUS 1 Hz (when a battery
// sample exists); STATUSTEXT on events (mode changes, arming, failsafes, refusals with reasons);
// with FcConfig::distance_sensor, DISTANCE_SENSOR at the sonar's rate (a downward sonar wired to
// the flight controller, from the sim's sonar samples).
// What it answers (receive()): every COMMAND_LONG addressed to it (target system 1, component 1
// or 0) gets exactly one COMMAND_ACK to its sender:
//   176 DO_SET_MODE  param1 bit 0 (custom) set, param2 main mode, param3 sub mode:
//        OFFBOARD → ACCEPTED only while a SET_ATTITUDE_TARGET stream is established (every gap
//          <= offboard_loss_timeout, for at least offboard_warmup s), else TEMPORARILY_REJECTED;
//        ALTCTL, POSCTL, AUTO.LOITER (level, altitude hold), AUTO.LAND (level descent, disarm on
//          the ground) → ACCEPTED; MANUAL and the rate modes (no RC is emulated), other AUTO
//          sub-modes, a base mode without the custom flag, the refuse-mode fault → DENIED;
//   400 COMPONENT_ARM_DISARM  param1 1 arm: checks (IMU data present, tilt <= max_arm_tilt, not
//          in MANUAL/AUTO.LAND, OFFBOARD needs the stream, the refuse-arm fault) → ACCEPTED or
//          DENIED with a STATUSTEXT naming the check; param1 0 disarm: ACCEPTED when landed, else
//          DENIED; param2 21196 forces either at any time (the emergency stop);
//   any other command → UNSUPPORTED.
// Commands and setpoints for another system or component are ignored (no ACK) and counted.
// SET_ATTITUDE_TARGET: used when its attitude and thrust are not masked (type_mask bits 7, 6),
// the quaternion is finite with a norm within 0.1 of 1 and thrust is finite; else counted as
// rejected (it does not feed the stream). Yaw: body_yaw_rate unless bit 2 masks it, then a
// proportional yaw loop onto the quaternion's yaw.
//
// Frames (all conversions here, so the rest of Kestrel keeps its own):
//   MAVLink body FRD (x forward, y right, z down), world NED (x north, y east, z down);
//   Kestrel body FLU, world ENU-like (world x = "east", as the MTi model's yaw 0).
//   roll_kestrel = roll_frd; pitch_kestrel = -pitch_frd (Kestrel pitch > 0 is nose down);
//   yaw_kestrel = pi/2 - yaw_ned (wrapped); body rates: p same, q and r negated;
//   specific force / gyro vectors: x same, y and z negated. Euler angles are Z-Y-X in both.
// Offboard loss: no usable SET_ATTITUDE_TARGET for > offboard_loss_timeout while in OFFBOARD →
// the failsafe (COM_OF_LOSS_T / COM_OBL_ACT-like): armed → AUTO.LAND (hold level, descend at
// land_speed on the model's own baro + IMU vertical estimate, disarm once landed for
// land_detect_time); disarmed → AUTO.LOITER. Likewise the companion's HEARTBEAT missing for
// > companion_loss_timeout (once one has been seen) while armed in OFFBOARD.
//
// ArduPilot personality (FcConfig::autopilot = ArduPilot; ArduCopter as its Guided-mode page and
// mode_guided.cpp describe it): HEARTBEAT autopilot 3 (ARDUPILOTMEGA), custom_mode = the Copter
// mode number (ALT_HOLD 2, LAND 9, GUIDED_NOGPS 20), start in ALT_HOLD. DO_SET_MODE param1 1,
// param2 = the mode number: GUIDED_NOGPS, ALT_HOLD, LAND → ACCEPTED (no stream is needed
// before GUIDED_NOGPS); the modes needing RC (STABILIZE 0, ACRO 1, DRIFT 11, SPORT 13, FLIP 14)
// or a position estimate (AUTO 3, GUIDED 4, LOITER 5, RTL 6, CIRCLE 7, POSHOLD 16, BRAKE 17,
// SMART_RTL 21, ...) → FAILED, as ArduPilot answers a mode change it cannot make. Refused
// arming and disarming are FAILED too, with "PreArm: …" / "Arm: …" / "Disarm: …" texts.
// SET_ATTITUDE_TARGET's thrust is a climb rate (0.5 none, 0 → -ardupilot_speed_down,
// 1 → +ardupilot_speed_up) unless ardupilot_thrust_is_thrust (GUID_OPTIONS bit 3). No
// SET_ATTITUDE_TARGET for ardupilot_attitude_timeout (1 s): level, climb rate 0, still in
// GUIDED_NOGPS — ArduPilot's guided attitude timeout, no failsafe; no companion-loss failsafe.
// Not thread-safe: one thread (the simulator's) calls everything.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "kestrel/drivers/mavlink/frame.h"
#include "kestrel/drivers/mavlink/messages.h"
#include "kestrel/drivers/mavlink/stream_decoder.h"
#include "kestrel/sensors/samples.h"
#include "kestrel/sensors/vehicle_command.h"

namespace kestrel::sim::devices {

namespace px4 {
// PX4 main modes and AUTO sub-modes (px4_custom_mode.h's numbering, as the wire carries it).
inline constexpr std::uint8_t kMainManual = 1, kMainAltctl = 2, kMainPosctl = 3, kMainAuto = 4,
                              kMainAcro = 5, kMainOffboard = 6, kMainStabilized = 7;
inline constexpr std::uint8_t kSubAutoLoiter = 3, kSubAutoLand = 6;
}  // namespace px4

namespace ardupilot {
// ArduCopter flight mode numbers (its custom_mode).
inline constexpr std::uint8_t kStabilize = 0, kAcro = 1, kAltHold = 2, kAuto = 3, kGuided = 4,
                              kLoiter = 5, kRtl = 6, kCircle = 7, kLand = 9, kDrift = 11,
                              kSport = 13, kFlip = 14, kPosHold = 16, kBrake = 17,
                              kGuidedNoGps = 20, kSmartRtl = 21;
}  // namespace ardupilot

namespace mav {
inline constexpr std::uint16_t kCmdDoSetMode = 176, kCmdComponentArmDisarm = 400;
inline constexpr float kForceMagic = 21196.0f;  // param2 of 400: arm/disarm regardless of checks
enum Result : std::uint8_t {
    kAccepted = 0,
    kTemporarilyRejected = 1,
    kDenied = 2,
    kUnsupported = 3,
    kFailed = 4
};
inline constexpr std::uint8_t kTypeHexarotor = 13, kAutopilotPx4 = 12, kAutopilotArduPilot = 3;
inline constexpr std::uint8_t kModeFlagCustom = 1, kModeFlagArmed = 128;
inline constexpr std::uint8_t kStateStandby = 3, kStateActive = 4, kStateCritical = 5;
// SET_ATTITUDE_TARGET type_mask bits (set = ignore).
inline constexpr std::uint8_t kIgnoreRollRate = 1, kIgnorePitchRate = 2, kIgnoreYawRate = 4,
                              kIgnoreThrust = 64, kIgnoreAttitude = 128;
}  // namespace mav

enum class Autopilot : std::uint8_t { Px4, ArduPilot };

// The modes the model can be in. GuidedNoGps is ArduPilot's; Altctl and Land are also
// ArduPilot's ALT_HOLD and LAND; the others are PX4's only.
enum class FcMode : std::uint8_t { Manual, Altctl, Posctl, Loiter, Land, Offboard, GuidedNoGps };
// PX4: "MANUAL", "ALTCTL", "POSCTL", "AUTO.LOITER", "AUTO.LAND", "OFFBOARD"; ArduPilot:
// "ALT_HOLD", "LAND", "GUIDED_NOGPS" (the others "?").
const char* fcModeName(FcMode mode, Autopilot autopilot = Autopilot::Px4);
// HEARTBEAT's custom_mode: PX4 main << 16 | sub << 24; ArduPilot the Copter mode number.
std::uint32_t px4CustomMode(FcMode mode);
std::uint32_t ardupilotCustomMode(FcMode mode);

struct FcConfig {
    std::uint8_t sysid = 1;
    std::uint8_t compid = 1;
    Autopilot autopilot = Autopilot::Px4;
    FcMode initial_mode = FcMode::Loiter;  // PX4 "Hold": arming there idles on the ground
                                           // (ArduPilot: ALT_HOLD unless Land/GuidedNoGps)
    double offboard_loss_timeout = 0.5;    // s, COM_OF_LOSS_T-like (gap > this: stream lost)
    double offboard_warmup = 1.0;          // s of stream before OFFBOARD may be entered
    double companion_loss_timeout = 3.0;   // s, companion HEARTBEAT gap; 0: not watched
    double land_speed = 0.5;               // m/s, AUTO.LAND / failsafe descent (MPC_LAND_SPEED)
    double hover_throttle = 0.5;           // 0..1, MPC_THR_HOVER: the vertical loop's trim
    double max_arm_tilt = 0.35;            // rad, arming check on |roll|, |pitch|
    double imu_timeout = 0.5;              // s, IMU silent longer: "no IMU data"
    double land_detect_time = 1.0;         // s of "low thrust and no vertical motion"
    double field_elevation = 0;            // m above sea level of the take-off point (baro)
    double yaw_gain = 2.0;                 // 1/s, yaw loop when body_yaw_rate is masked
    bool refuse_arm = false;               // fault: every arm request DENIED
    bool refuse_mode = false;              // fault: every DO_SET_MODE DENIED
    bool heartbeat_stop = false;           // fault: no HEARTBEAT sent (the rest continues)
    // A downward sonar on the flight controller: DISTANCE_SENSOR per sonar sample (type
    // ULTRASOUND, orientation PITCH_270; no lock → max + 1 cm, signal quality 1 "invalid").
    bool distance_sensor = false;
    double sonar_min = 0.16, sonar_max = 6.0;  // m, the sensor's limits sent with each range
    // ArduPilot only.
    bool ardupilot_thrust_is_thrust = false;  // GUID_OPTIONS bit 3; false: thrust = climb rate
    double ardupilot_attitude_timeout = 1.0;  // s, then level with climb rate 0
    double ardupilot_speed_up = 2.5;          // m/s at thrust 1 (PILOT_SPEED_UP)
    double ardupilot_speed_down = 1.5;        // m/s at thrust 0 (PILOT_SPEED_DN)
};

// Kestrel's attitude (body FLU in the ENU-like world; Z-Y-X Euler, rad) from a MAVLink
// quaternion (w, x, y, z; body FRD → NED), and back. Round trip exact up to float precision.
struct KestrelAttitude {
    double roll = 0, pitch = 0, yaw = 0;
};
KestrelAttitude kestrelFromNedQuaternion(const std::array<float, 4>& q);
std::array<float, 4> nedQuaternionFromKestrel(double roll, double pitch, double yaw);

// Sea-level standard atmosphere (ISA troposphere): pressure (hPa) and temperature (°C) at a
// height (m above sea level), and the height of a pressure (hPa).
double isaPressureHpa(double height_m);
double isaTemperatureC(double height_m);
double isaHeightFromPressure(double pressure_hpa);

struct FcCounters {
    std::uint64_t bytes_in = 0;
    std::uint64_t frames_in = 0;       // decoded (checked) frames
    std::uint64_t crc_failures = 0;    // the decoder's counts
    std::uint64_t skipped_bytes = 0;   // garbage between frames
    std::uint64_t unknown_frames = 0;  // unknown message ids (ignored)
    std::uint64_t commands = 0;        // COMMAND_LONGs for this FC (each got one ACK)
    std::uint64_t setpoints = 0;       // SET_ATTITUDE_TARGETs used
    std::uint64_t rejected_setpoints = 0;
    std::uint64_t not_for_us = 0;  // commands / setpoints for another system or component
    std::uint64_t frames_out = 0;
    std::uint64_t heartbeats_out = 0;
};

class FcModel {
  public:
    explicit FcModel(FcConfig config = {});

    // The sim's samples of this step: imu (attitude, specific force, rates; FLU), baro (height
    // above take-off), battery. Non-finite values are ignored (the sample is treated as absent).
    void sense(const sensors::SensorFrame& frame);
    // Host bytes arriving at time t; returns the frames to send now (COMMAND_ACKs, STATUSTEXTs),
    // one encoded MAVLink 2 frame per element.
    std::vector<std::vector<std::uint8_t>> receive(std::span<const std::uint8_t> host_bytes,
                                                   double t);
    // Advances the model to t (failsafes, land detector, vertical loop) and returns the frames
    // due: telemetry and event STATUSTEXTs. Call every simulator step, after receive().
    std::vector<std::vector<std::uint8_t>> due(double t);
    // What the vehicle's attitude loop follows, as of the last due().
    const sensors::VehicleCommand& command() const { return command_; }

    // Fault switches (EmulatedDevices sets them from timed faults); take effect at once.
    void setRefuseArm(bool on) { config_.refuse_arm = on; }
    void setRefuseMode(bool on) { config_.refuse_mode = on; }
    void setHeartbeatStop(bool on) { config_.heartbeat_stop = on; }

    FcMode mode() const { return mode_; }
    const char* modeName() const { return fcModeName(mode_, config_.autopilot); }
    bool armed() const { return armed_; }
    bool failsafe() const { return failsafe_; }
    bool landed() const { return landed_; }
    // The model's own vertical estimate (baro + IMU): height above take-off (m), up speed (m/s).
    double estimatedHeight() const { return h_; }
    double estimatedClimbRate() const { return vz_; }
    const FcCounters& counters() const { return counters_; }
    const FcConfig& config() const { return config_; }
    // Every STATUSTEXT sent, oldest first (for tests and the tool's log).
    const std::vector<std::string>& statusLog() const { return status_log_; }

  private:
    using Frames = std::vector<std::vector<std::uint8_t>>;
    template <class M>
    void emit(Frames& out, const M& message);
    void statusText(Frames& out, std::uint8_t severity, const std::string& text);
    void handle(const drivers::mavlink::Frame& frame, double t, Frames& out);
    void onCommand(const drivers::mavlink::CommandLong& c, std::uint8_t from_sys,
                   std::uint8_t from_comp, double t, Frames& out);
    std::uint8_t setMode(const drivers::mavlink::CommandLong& c, double t, Frames& out);
    std::uint8_t setModeArduPilot(int number, double t, Frames& out);
    bool ardupilot() const { return config_.autopilot == Autopilot::ArduPilot; }
    std::uint8_t armDisarm(const drivers::mavlink::CommandLong& c, double t, Frames& out);
    void onSetpoint(const drivers::mavlink::SetAttitudeTarget& s, double t);
    bool streamEstablished(double t) const;
    bool imuFresh(double t) const;
    void enterMode(FcMode mode, double t, Frames& out, const std::string& why = {});
    void disarm(double t, Frames& out, const std::string& why);
    void updateControl(double t);
    void telemetry(double t, Frames& out);

    FcConfig config_;
    drivers::mavlink::StreamDecoder decoder_;
    std::uint8_t seq_ = 0;
    FcCounters counters_;
    std::vector<std::string> status_log_;

    FcMode mode_;
    bool armed_ = false;
    bool failsafe_ = false;
    bool landed_ = true;
    double low_thrust_since_ = -1;  // s, start of "low thrust, no vertical motion"; -1: not now
    double ground_height_ = 0;      // m, the estimate's height when last on the ground
    double hold_height_ = 0;        // m, altitude hold target
    double vz_integral_ = 0;        // m/s², the vertical loop's integrator

    // The setpoint stream.
    std::optional<drivers::mavlink::SetAttitudeTarget> setpoint_;
    double setpoint_t_ = -1;      // s, last usable setpoint
    double stream_since_ = -1;    // s, first setpoint of the current unbroken stream
    double companion_hb_t_ = -1;  // s, last companion HEARTBEAT; -1: none seen

    // Sensors.
    std::optional<sensors::ImuSample> imu_;
    std::optional<sensors::BaroSample> baro_;
    std::optional<sensors::BatterySample> battery_;
    std::optional<sensors::SonarSample> sonar_;  // a sample not yet sent as DISTANCE_SENSOR
    double consumed_mah_ = 0;
    double h_ = 0, vz_ = 0;   // vertical estimate
    double last_imu_t_ = -1;  // s, the estimate's last prediction
    bool baro_seen_ = false;

    double last_t_ = 0;  // s, the last due()
    sensors::VehicleCommand command_;
    double next_heartbeat_ = 0, next_attitude_ = 0, next_imu_ = 0, next_pressure_ = 0,
           next_sys_status_ = 0, next_battery_ = 0;
};

}  // namespace kestrel::sim::devices
