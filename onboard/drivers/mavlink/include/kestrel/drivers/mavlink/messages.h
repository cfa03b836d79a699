// The MAVLink messages Kestrel sends or reads, one struct each, fields in the order and with the
// types of the public definitions (mavlink/mavlink message_definitions/v1.0/common.xml and
// minimal.xml; README.md names the revision). Units are the definition's, written next to each
// field; frames are MAVLink's (NED / FRD unless the message says otherwise) — nothing is
// converted here. Arrays keep the definition's lengths; char arrays are not NUL-terminated when
// full.
//
// Each struct has kId, kName, kCrcExtra (the published CRC_EXTRA, checked against the field list
// by a unit test) and fields() for the generic codec in message_codec.h.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>

#include "kestrel/drivers/mavlink/message_codec.h"

namespace kestrel::drivers::mavlink {

// HEARTBEAT (0, minimal.xml). mavlink_version is the definition's "uint8_t_mavlink_version":
// a uint8_t on the wire and in CRC_EXTRA; 3 for the current dialects.
struct Heartbeat {
    static constexpr std::uint32_t kId = 0;
    static constexpr std::string_view kName = "HEARTBEAT";
    static constexpr std::uint8_t kCrcExtra = 50;
    std::uint8_t type = 0;           // MAV_TYPE
    std::uint8_t autopilot = 0;      // MAV_AUTOPILOT
    std::uint8_t base_mode = 0;      // MAV_MODE_FLAG bits
    std::uint32_t custom_mode = 0;   // autopilot-specific
    std::uint8_t system_status = 0;  // MAV_STATE
    std::uint8_t mavlink_version = 3;
    template <class Self, class V>
    static void fields(Self& m, V& v) {
        v("type", m.type);
        v("autopilot", m.autopilot);
        v("base_mode", m.base_mode);
        v("custom_mode", m.custom_mode);
        v("system_status", m.system_status);
        v("mavlink_version", m.mavlink_version);
    }
};

// SYS_STATUS (1).
struct SysStatus {
    static constexpr std::uint32_t kId = 1;
    static constexpr std::string_view kName = "SYS_STATUS";
    static constexpr std::uint8_t kCrcExtra = 124;
    std::uint32_t onboard_control_sensors_present = 0;  // MAV_SYS_STATUS_SENSOR bits
    std::uint32_t onboard_control_sensors_enabled = 0;
    std::uint32_t onboard_control_sensors_health = 0;
    std::uint16_t load = 0;             // d% (0..1000)
    std::uint16_t voltage_battery = 0;  // mV, UINT16_MAX: not sent
    std::int16_t current_battery = 0;   // cA, -1: not sent
    std::int8_t battery_remaining = 0;  // %, -1: not sent
    std::uint16_t drop_rate_comm = 0;   // c%
    std::uint16_t errors_comm = 0;
    std::uint16_t errors_count1 = 0;
    std::uint16_t errors_count2 = 0;
    std::uint16_t errors_count3 = 0;
    std::uint16_t errors_count4 = 0;
    std::uint32_t onboard_control_sensors_present_extended = 0;  // extension
    std::uint32_t onboard_control_sensors_enabled_extended = 0;  // extension
    std::uint32_t onboard_control_sensors_health_extended = 0;   // extension
    template <class Self, class V>
    static void fields(Self& m, V& v) {
        v("onboard_control_sensors_present", m.onboard_control_sensors_present);
        v("onboard_control_sensors_enabled", m.onboard_control_sensors_enabled);
        v("onboard_control_sensors_health", m.onboard_control_sensors_health);
        v("load", m.load);
        v("voltage_battery", m.voltage_battery);
        v("current_battery", m.current_battery);
        v("battery_remaining", m.battery_remaining);
        v("drop_rate_comm", m.drop_rate_comm);
        v("errors_comm", m.errors_comm);
        v("errors_count1", m.errors_count1);
        v("errors_count2", m.errors_count2);
        v("errors_count3", m.errors_count3);
        v("errors_count4", m.errors_count4);
        v.extensions();
        v("onboard_control_sensors_present_extended", m.onboard_control_sensors_present_extended);
        v("onboard_control_sensors_enabled_extended", m.onboard_control_sensors_enabled_extended);
        v("onboard_control_sensors_health_extended", m.onboard_control_sensors_health_extended);
    }
};

// SCALED_IMU (26).
struct ScaledImu {
    static constexpr std::uint32_t kId = 26;
    static constexpr std::string_view kName = "SCALED_IMU";
    static constexpr std::uint8_t kCrcExtra = 170;
    std::uint32_t time_boot_ms = 0;  // ms since boot
    std::int16_t xacc = 0;           // mG
    std::int16_t yacc = 0;
    std::int16_t zacc = 0;
    std::int16_t xgyro = 0;  // mrad/s
    std::int16_t ygyro = 0;
    std::int16_t zgyro = 0;
    std::int16_t xmag = 0;  // mgauss
    std::int16_t ymag = 0;
    std::int16_t zmag = 0;
    std::int16_t temperature = 0;  // cdegC, extension; 0: not provided
    template <class Self, class V>
    static void fields(Self& m, V& v) {
        v("time_boot_ms", m.time_boot_ms);
        v("xacc", m.xacc);
        v("yacc", m.yacc);
        v("zacc", m.zacc);
        v("xgyro", m.xgyro);
        v("ygyro", m.ygyro);
        v("zgyro", m.zgyro);
        v("xmag", m.xmag);
        v("ymag", m.ymag);
        v("zmag", m.zmag);
        v.extensions();
        v("temperature", m.temperature);
    }
};

// SCALED_PRESSURE (29).
struct ScaledPressure {
    static constexpr std::uint32_t kId = 29;
    static constexpr std::string_view kName = "SCALED_PRESSURE";
    static constexpr std::uint8_t kCrcExtra = 115;
    std::uint32_t time_boot_ms = 0;           // ms since boot
    float press_abs = 0;                      // hPa
    float press_diff = 0;                     // hPa
    std::int16_t temperature = 0;             // cdegC
    std::int16_t temperature_press_diff = 0;  // cdegC, extension; 0: not available
    template <class Self, class V>
    static void fields(Self& m, V& v) {
        v("time_boot_ms", m.time_boot_ms);
        v("press_abs", m.press_abs);
        v("press_diff", m.press_diff);
        v("temperature", m.temperature);
        v.extensions();
        v("temperature_press_diff", m.temperature_press_diff);
    }
};

// ATTITUDE (30): aeronautical frame (right-handed, Z down, X front, Y right).
struct Attitude {
    static constexpr std::uint32_t kId = 30;
    static constexpr std::string_view kName = "ATTITUDE";
    static constexpr std::uint8_t kCrcExtra = 39;
    std::uint32_t time_boot_ms = 0;  // ms since boot
    float roll = 0;                  // rad, -pi..pi
    float pitch = 0;                 // rad
    float yaw = 0;                   // rad
    float rollspeed = 0;             // rad/s
    float pitchspeed = 0;            // rad/s
    float yawspeed = 0;              // rad/s
    template <class Self, class V>
    static void fields(Self& m, V& v) {
        v("time_boot_ms", m.time_boot_ms);
        v("roll", m.roll);
        v("pitch", m.pitch);
        v("yaw", m.yaw);
        v("rollspeed", m.rollspeed);
        v("pitchspeed", m.pitchspeed);
        v("yawspeed", m.yawspeed);
    }
};

// COMMAND_LONG (76).
struct CommandLong {
    static constexpr std::uint32_t kId = 76;
    static constexpr std::string_view kName = "COMMAND_LONG";
    static constexpr std::uint8_t kCrcExtra = 152;
    std::uint8_t target_system = 0;
    std::uint8_t target_component = 0;  // 0: all components
    std::uint16_t command = 0;          // MAV_CMD
    std::uint8_t confirmation = 0;      // 0: first transmission
    float param1 = 0;
    float param2 = 0;
    float param3 = 0;
    float param4 = 0;
    float param5 = 0;
    float param6 = 0;
    float param7 = 0;
    template <class Self, class V>
    static void fields(Self& m, V& v) {
        v("target_system", m.target_system);
        v("target_component", m.target_component);
        v("command", m.command);
        v("confirmation", m.confirmation);
        v("param1", m.param1);
        v("param2", m.param2);
        v("param3", m.param3);
        v("param4", m.param4);
        v("param5", m.param5);
        v("param6", m.param6);
        v("param7", m.param7);
    }
};

// COMMAND_ACK (77).
struct CommandAck {
    static constexpr std::uint32_t kId = 77;
    static constexpr std::string_view kName = "COMMAND_ACK";
    static constexpr std::uint8_t kCrcExtra = 143;
    std::uint16_t command = 0;          // MAV_CMD acknowledged
    std::uint8_t result = 0;            // MAV_RESULT
    std::uint8_t progress = 0;          // extension; %, UINT8_MAX: unknown
    std::int32_t result_param2 = 0;     // extension
    std::uint8_t target_system = 0;     // extension
    std::uint8_t target_component = 0;  // extension
    template <class Self, class V>
    static void fields(Self& m, V& v) {
        v("command", m.command);
        v("result", m.result);
        v.extensions();
        v("progress", m.progress);
        v("result_param2", m.result_param2);
        v("target_system", m.target_system);
        v("target_component", m.target_component);
    }
};

// SET_ATTITUDE_TARGET (82).
struct SetAttitudeTarget {
    static constexpr std::uint32_t kId = 82;
    static constexpr std::string_view kName = "SET_ATTITUDE_TARGET";
    static constexpr std::uint8_t kCrcExtra = 49;
    std::uint32_t time_boot_ms = 0;  // ms since boot
    std::uint8_t target_system = 0;
    std::uint8_t target_component = 0;
    std::uint8_t type_mask = 0;          // ATTITUDE_TARGET_TYPEMASK: dimensions to ignore
    std::array<float, 4> q{};            // w, x, y, z; zero rotation 1, 0, 0, 0
    float body_roll_rate = 0;            // rad/s
    float body_pitch_rate = 0;           // rad/s
    float body_yaw_rate = 0;             // rad/s
    float thrust = 0;                    // 0..1 (-1..1 with reverse thrust)
    std::array<float, 3> thrust_body{};  // extension; body NED, -1..1
    template <class Self, class V>
    static void fields(Self& m, V& v) {
        v("time_boot_ms", m.time_boot_ms);
        v("target_system", m.target_system);
        v("target_component", m.target_component);
        v("type_mask", m.type_mask);
        v("q", m.q);
        v("body_roll_rate", m.body_roll_rate);
        v("body_pitch_rate", m.body_pitch_rate);
        v("body_yaw_rate", m.body_yaw_rate);
        v("thrust", m.thrust);
        v.extensions();
        v("thrust_body", m.thrust_body);
    }
};

// VISION_POSITION_ESTIMATE (102).
struct VisionPositionEstimate {
    static constexpr std::uint32_t kId = 102;
    static constexpr std::string_view kName = "VISION_POSITION_ESTIMATE";
    static constexpr std::uint8_t kCrcExtra = 158;
    std::uint64_t usec = 0;  // us, UNIX time or since boot
    float x = 0;             // m, local
    float y = 0;
    float z = 0;
    float roll = 0;  // rad
    float pitch = 0;
    float yaw = 0;
    std::array<float, 21> covariance{};  // extension; upper triangle of 6x6, NaN first: unknown
    std::uint8_t reset_counter = 0;      // extension
    template <class Self, class V>
    static void fields(Self& m, V& v) {
        v("usec", m.usec);
        v("x", m.x);
        v("y", m.y);
        v("z", m.z);
        v("roll", m.roll);
        v("pitch", m.pitch);
        v("yaw", m.yaw);
        v.extensions();
        v("covariance", m.covariance);
        v("reset_counter", m.reset_counter);
    }
};

// HIGHRES_IMU (105): SI units, NED body frame.
struct HighresImu {
    static constexpr std::uint32_t kId = 105;
    static constexpr std::string_view kName = "HIGHRES_IMU";
    static constexpr std::uint8_t kCrcExtra = 93;
    std::uint64_t time_usec = 0;  // us
    float xacc = 0;               // m/s/s
    float yacc = 0;
    float zacc = 0;
    float xgyro = 0;  // rad/s
    float ygyro = 0;
    float zgyro = 0;
    float xmag = 0;  // gauss
    float ymag = 0;
    float zmag = 0;
    float abs_pressure = 0;            // hPa
    float diff_pressure = 0;           // hPa
    float pressure_alt = 0;            // m (from pressure)
    float temperature = 0;             // degC
    std::uint16_t fields_updated = 0;  // HIGHRES_IMU_UPDATED_FLAGS
    std::uint8_t id = 0;               // extension; IMU instance, 0-based
    template <class Self, class V>
    static void fields(Self& m, V& v) {
        v("time_usec", m.time_usec);
        v("xacc", m.xacc);
        v("yacc", m.yacc);
        v("zacc", m.zacc);
        v("xgyro", m.xgyro);
        v("ygyro", m.ygyro);
        v("zgyro", m.zgyro);
        v("xmag", m.xmag);
        v("ymag", m.ymag);
        v("zmag", m.zmag);
        v("abs_pressure", m.abs_pressure);
        v("diff_pressure", m.diff_pressure);
        v("pressure_alt", m.pressure_alt);
        v("temperature", m.temperature);
        v("fields_updated", m.fields_updated);
        v.extensions();
        v("id", m.id);
    }
};

// DISTANCE_SENSOR (132).
struct DistanceSensor {
    static constexpr std::uint32_t kId = 132;
    static constexpr std::string_view kName = "DISTANCE_SENSOR";
    static constexpr std::uint8_t kCrcExtra = 85;
    std::uint32_t time_boot_ms = 0;      // ms since boot
    std::uint16_t min_distance = 0;      // cm
    std::uint16_t max_distance = 0;      // cm
    std::uint16_t current_distance = 0;  // cm
    std::uint8_t type = 0;               // MAV_DISTANCE_SENSOR
    std::uint8_t id = 0;
    std::uint8_t orientation = 0;       // MAV_SENSOR_ORIENTATION (25: ROTATION_PITCH_270, down)
    std::uint8_t covariance = 0;        // cm^2, UINT8_MAX: unknown
    float horizontal_fov = 0;           // extension; rad, 0: unknown
    float vertical_fov = 0;             // extension; rad
    std::array<float, 4> quaternion{};  // extension; w, x, y, z; 0: invalid
    std::uint8_t signal_quality = 0;    // extension; %, 0: unknown
    template <class Self, class V>
    static void fields(Self& m, V& v) {
        v("time_boot_ms", m.time_boot_ms);
        v("min_distance", m.min_distance);
        v("max_distance", m.max_distance);
        v("current_distance", m.current_distance);
        v("type", m.type);
        v("id", m.id);
        v("orientation", m.orientation);
        v("covariance", m.covariance);
        v.extensions();
        v("horizontal_fov", m.horizontal_fov);
        v("vertical_fov", m.vertical_fov);
        v("quaternion", m.quaternion);
        v("signal_quality", m.signal_quality);
    }
};

// BATTERY_STATUS (147).
struct BatteryStatus {
    static constexpr std::uint32_t kId = 147;
    static constexpr std::string_view kName = "BATTERY_STATUS";
    static constexpr std::uint8_t kCrcExtra = 154;
    std::uint8_t id = 0;
    std::uint8_t battery_function = 0;            // MAV_BATTERY_FUNCTION
    std::uint8_t type = 0;                        // MAV_BATTERY_TYPE
    std::int16_t temperature = 0;                 // cdegC, INT16_MAX: unknown
    std::array<std::uint16_t, 10> voltages{};     // mV per cell, UINT16_MAX: no cell
    std::int16_t current_battery = 0;             // cA, -1: not measured
    std::int32_t current_consumed = 0;            // mAh, -1: not estimated
    std::int32_t energy_consumed = 0;             // hJ, -1: not estimated
    std::int8_t battery_remaining = 0;            // %, -1: not estimated
    std::int32_t time_remaining = 0;              // extension; s, 0: not provided
    std::uint8_t charge_state = 0;                // extension; MAV_BATTERY_CHARGE_STATE
    std::array<std::uint16_t, 4> voltages_ext{};  // extension; mV, cells 11-14, 0: none
    std::uint8_t mode = 0;                        // extension; MAV_BATTERY_MODE
    std::uint32_t fault_bitmask = 0;              // extension; MAV_BATTERY_FAULT
    template <class Self, class V>
    static void fields(Self& m, V& v) {
        v("id", m.id);
        v("battery_function", m.battery_function);
        v("type", m.type);
        v("temperature", m.temperature);
        v("voltages", m.voltages);
        v("current_battery", m.current_battery);
        v("current_consumed", m.current_consumed);
        v("energy_consumed", m.energy_consumed);
        v("battery_remaining", m.battery_remaining);
        v.extensions();
        v("time_remaining", m.time_remaining);
        v("charge_state", m.charge_state);
        v("voltages_ext", m.voltages_ext);
        v("mode", m.mode);
        v("fault_bitmask", m.fault_bitmask);
    }
};

// STATUSTEXT (253). text: up to 50 characters, NUL-terminated only when shorter.
struct StatusText {
    static constexpr std::uint32_t kId = 253;
    static constexpr std::string_view kName = "STATUSTEXT";
    static constexpr std::uint8_t kCrcExtra = 83;
    std::uint8_t severity = 0;  // MAV_SEVERITY (RFC 5424: 0 emergency .. 7 debug)
    std::array<char, 50> text{};
    std::uint16_t id = 0;        // extension; 0: the only chunk
    std::uint8_t chunk_seq = 0;  // extension
    template <class Self, class V>
    static void fields(Self& m, V& v) {
        v("severity", m.severity);
        v("text", m.text);
        v.extensions();
        v("id", m.id);
        v("chunk_seq", m.chunk_seq);
    }
    // The text up to its first NUL (or all 50 characters).
    std::string textString() const;
    // Sets text from `s`, cut at 50 characters, NUL-padded.
    void setText(std::string_view s);
};

// ODOMETRY (331).
struct Odometry {
    static constexpr std::uint32_t kId = 331;
    static constexpr std::string_view kName = "ODOMETRY";
    static constexpr std::uint8_t kCrcExtra = 91;
    std::uint64_t time_usec = 0;      // us
    std::uint8_t frame_id = 0;        // MAV_FRAME of the pose
    std::uint8_t child_frame_id = 0;  // MAV_FRAME of the twist
    float x = 0;                      // m
    float y = 0;
    float z = 0;
    std::array<float, 4> q{};  // w, x, y, z
    float vx = 0;              // m/s
    float vy = 0;
    float vz = 0;
    float rollspeed = 0;  // rad/s
    float pitchspeed = 0;
    float yawspeed = 0;
    std::array<float, 21> pose_covariance{};      // upper triangle of 6x6; NaN first: unknown
    std::array<float, 21> velocity_covariance{};  // likewise
    std::uint8_t reset_counter = 0;               // extension
    std::uint8_t estimator_type = 0;              // extension; MAV_ESTIMATOR_TYPE
    template <class Self, class V>
    static void fields(Self& m, V& v) {
        v("time_usec", m.time_usec);
        v("frame_id", m.frame_id);
        v("child_frame_id", m.child_frame_id);
        v("x", m.x);
        v("y", m.y);
        v("z", m.z);
        v("q", m.q);
        v("vx", m.vx);
        v("vy", m.vy);
        v("vz", m.vz);
        v("rollspeed", m.rollspeed);
        v("pitchspeed", m.pitchspeed);
        v("yawspeed", m.yawspeed);
        v("pose_covariance", m.pose_covariance);
        v("velocity_covariance", m.velocity_covariance);
        v.extensions();
        v("reset_counter", m.reset_counter);
        v("estimator_type", m.estimator_type);
    }
};

using AnyMessage = std::variant<Heartbeat, SysStatus, ScaledImu, ScaledPressure, Attitude,
                                CommandLong, CommandAck, SetAttitudeTarget, VisionPositionEstimate,
                                HighresImu, DistanceSensor, BatteryStatus, StatusText, Odometry>;

// What the codec knows of a message id.
struct MessageInfo {
    std::uint32_t id;
    std::string_view name;
    std::uint8_t crc_extra;
    std::size_t base_length;  // bytes without extensions (a MAVLink 1 payload)
    std::size_t max_length;   // bytes with every extension
};

// Every message above, by id ascending.
std::span<const MessageInfo> knownMessages();
// nullptr for an id the codec does not know (its CRC_EXTRA is then unknown too).
const MessageInfo* messageInfo(std::uint32_t id);

// The payload of a known id unpacked (zero-extended); nullopt for an unknown id.
std::optional<AnyMessage> unpackMessage(std::uint32_t id, std::span<const std::uint8_t> payload);
// The full payload of any message, and its id.
std::vector<std::uint8_t> packMessage(const AnyMessage& m);
std::uint32_t messageId(const AnyMessage& m);

}  // namespace kestrel::drivers::mavlink
