// The black box's record types: one struct per stream, each with its fields listed once in
// `fields()` (name, member, unit). The writer's schema, the reader, and the CSV export are all
// generated from these lists, so a field added here appears everywhere (bump kFormatVersion).
//
// Units: SI and radians; frames as in onboard's samples.h (world x forward at take-off, y left,
// z up; body x forward, y left, z up). Every record's `t` is seconds since the flight's start
// (the recorder subtracts the flight's start time of the injected clock). NaN is a legal value
// for every double (SQLite stores it as NULL; the reader turns NULL back into NaN).
//
// Pure data, no I/O; safe to use from any thread.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <tuple>
#include <variant>
#include <vector>

namespace kestrel::protocol::blackbox {

// Bump when a stream or field is added or changes meaning; stored in the log (PRAGMA user_version
// and meta.format_version). Readers refuse logs of a newer format and read older ones: a column
// an older log lacks reads as NaN (double), 0 (integer, bool) or "" (text).
//   1: the first format.
//   2: slam_fix.update_ms (the SLAM processing time of the fix's scan).
//   3: the `raw` stream (every device's bytes, kestrel-onboard --record-raw) and the header's
//      raw_devices.
inline constexpr int kFormatVersion = 3;

template <class R, class T>
struct Field {
    const char* name;
    T R::*member;
    const char* unit;  // "" when dimensionless or text
};

template <class R, class T>
constexpr Field<R, T> field(const char* name, T R::*member, const char* unit) {
    return {name, member, unit};
}

// One LiDAR sweep at full resolution. Beam i has bearing first_bearing + i * bearing_step.
// Stored as a BLOB of float32 little-endian values; NaN = no return.
struct LidarRecord {
    static constexpr const char* kStream = "lidar";
    double t = 0;               // s, sweep middle
    double first_bearing = 0;   // rad, 0 = body +x, anticlockwise from above
    double bearing_step = 0;    // rad
    std::vector<float> ranges;  // m
    static constexpr auto fields() {
        return std::tuple{field("t", &LidarRecord::t, "s"),
                          field("first_bearing", &LidarRecord::first_bearing, "rad"),
                          field("bearing_step", &LidarRecord::bearing_step, "rad"),
                          field("ranges", &LidarRecord::ranges, "m")};
    }
};

struct ImuRecord {
    static constexpr const char* kStream = "imu";
    double t = 0;
    double roll = 0, pitch = 0, yaw = 0;  // rad
    double ax = 0, ay = 0, az = 0;        // m/s², specific force, body frame
    double gx = 0, gy = 0, gz = 0;        // rad/s, body rates
    static constexpr auto fields() {
        return std::tuple{
            field("t", &ImuRecord::t, "s"),           field("roll", &ImuRecord::roll, "rad"),
            field("pitch", &ImuRecord::pitch, "rad"), field("yaw", &ImuRecord::yaw, "rad"),
            field("ax", &ImuRecord::ax, "m/s2"),      field("ay", &ImuRecord::ay, "m/s2"),
            field("az", &ImuRecord::az, "m/s2"),      field("gx", &ImuRecord::gx, "rad/s"),
            field("gy", &ImuRecord::gy, "rad/s"),     field("gz", &ImuRecord::gz, "rad/s")};
    }
};

struct SonarRecord {
    static constexpr const char* kStream = "sonar";
    double t = 0;
    double range = 0;  // m, NaN = no lock
    static constexpr auto fields() {
        return std::tuple{field("t", &SonarRecord::t, "s"),
                          field("range", &SonarRecord::range, "m")};
    }
};

struct BaroRecord {
    static constexpr const char* kStream = "baro";
    double t = 0;
    double height = 0;  // m above the take-off point
    static constexpr auto fields() {
        return std::tuple{field("t", &BaroRecord::t, "s"),
                          field("height", &BaroRecord::height, "m")};
    }
};

struct DoseRecord {
    static constexpr const char* kStream = "dose";
    double t = 0;
    double rate = 0;  // µSv/h
    static constexpr auto fields() {
        return std::tuple{field("t", &DoseRecord::t, "s"),
                          field("rate", &DoseRecord::rate, "uSv/h")};
    }
};

// A SLAM fix with its quality. cov is the 3×3 covariance of (x, y, yaw), row-major
// (c01 = cov(x, y), c02 = cov(x, yaw), ...): m², m·rad, rad². update_ms (format 2): the wall time
// the SLAM engine took to process this fix's scan (registration + map insertion; the same
// per-scan figure as the flight report's slam_update_ms_median) — NaN when not measured or when
// read from a version-1 log.
struct SlamFixRecord {
    static constexpr const char* kStream = "slam_fix";
    double t = 0;                // s, time of the scan the fix belongs to
    double x = 0, y = 0, z = 0;  // m, world
    double yaw = 0;              // rad
    double c00 = 0, c01 = 0, c02 = 0, c10 = 0, c11 = 0, c12 = 0, c20 = 0, c21 = 0, c22 = 0;
    std::int64_t inliers = 0;  // matched points
    double rms = 0;            // m, RMS point-to-map residual of the inliers
    bool degenerate = false;   // the match was unconstrained in some direction
    double update_ms = std::numeric_limits<double>::quiet_NaN();  // ms, wall time (format 2)
    static constexpr auto fields() {
        using R = SlamFixRecord;
        return std::tuple{field("t", &R::t, "s"),
                          field("x", &R::x, "m"),
                          field("y", &R::y, "m"),
                          field("z", &R::z, "m"),
                          field("yaw", &R::yaw, "rad"),
                          field("c00", &R::c00, "m2"),
                          field("c01", &R::c01, "m2"),
                          field("c02", &R::c02, "m*rad"),
                          field("c10", &R::c10, "m2"),
                          field("c11", &R::c11, "m2"),
                          field("c12", &R::c12, "m*rad"),
                          field("c20", &R::c20, "m*rad"),
                          field("c21", &R::c21, "m*rad"),
                          field("c22", &R::c22, "rad2"),
                          field("inliers", &R::inliers, ""),
                          field("rms", &R::rms, "m"),
                          field("degenerate", &R::degenerate, ""),
                          field("update_ms", &R::update_ms, "ms")};
    }
};

// The state estimator's output (world frame).
struct EstimatorRecord {
    static constexpr const char* kStream = "estimator";
    double t = 0;
    double x = 0, y = 0, z = 0;           // m
    double vx = 0, vy = 0, vz = 0;        // m/s
    double roll = 0, pitch = 0, yaw = 0;  // rad
    static constexpr auto fields() {
        using R = EstimatorRecord;
        return std::tuple{field("t", &R::t, "s"),           field("x", &R::x, "m"),
                          field("y", &R::y, "m"),           field("z", &R::z, "m"),
                          field("vx", &R::vx, "m/s"),       field("vy", &R::vy, "m/s"),
                          field("vz", &R::vz, "m/s"),       field("roll", &R::roll, "rad"),
                          field("pitch", &R::pitch, "rad"), field("yaw", &R::yaw, "rad")};
    }
};

// The motion planner's ramped setpoint (world frame).
struct SetpointRecord {
    static constexpr const char* kStream = "setpoint";
    double t = 0;
    double x = 0, y = 0, z = 0;     // m
    double vx = 0, vy = 0, vz = 0;  // m/s
    double yaw = 0;                 // rad
    static constexpr auto fields() {
        using R = SetpointRecord;
        return std::tuple{field("t", &R::t, "s"),     field("x", &R::x, "m"),
                          field("y", &R::y, "m"),     field("z", &R::z, "m"),
                          field("vx", &R::vx, "m/s"), field("vy", &R::vy, "m/s"),
                          field("vz", &R::vz, "m/s"), field("yaw", &R::yaw, "rad")};
    }
};

// One control loop's terms in one step: output = p + i + d (in the loop's output unit, e.g. rad
// for the positional loop's attitude targets, throttle fraction for the height loop).
struct ControlRecord {
    static constexpr const char* kStream = "control";
    double t = 0;
    std::string loop;  // e.g. "pos_x", "pos_y", "height", "yaw"
    double p = 0, i = 0, d = 0, output = 0;
    static constexpr auto fields() {
        using R = ControlRecord;
        return std::tuple{field("t", &R::t, "s"), field("loop", &R::loop, ""),
                          field("p", &R::p, ""),  field("i", &R::i, ""),
                          field("d", &R::d, ""),  field("output", &R::output, "")};
    }
};

// What was sent to the flight controller (see onboard's vehicle_command.h).
struct CommandRecord {
    static constexpr const char* kStream = "command";
    double t = 0;
    double roll = 0, pitch = 0;  // rad
    double yaw_rate = 0;         // rad/s
    double throttle = 0;         // 0..1
    bool armed = false;
    static constexpr auto fields() {
        using R = CommandRecord;
        return std::tuple{field("t", &R::t, "s"),
                          field("roll", &R::roll, "rad"),
                          field("pitch", &R::pitch, "rad"),
                          field("yaw_rate", &R::yaw_rate, "rad/s"),
                          field("throttle", &R::throttle, ""),
                          field("armed", &R::armed, "")};
    }
};

// One RLLC line, without its line terminator.
struct RllcRecord {
    static constexpr const char* kStream = "rllc";
    double t = 0;
    std::int64_t session = 0;  // the server's session id
    std::string direction;     // "in" (received by the daemon) or "out" (sent)
    std::string line;
    static constexpr auto fields() {
        using R = RllcRecord;
        return std::tuple{field("t", &R::t, "s"), field("session", &R::session, ""),
                          field("direction", &R::direction, ""), field("line", &R::line, "")};
    }
};

// One operator message (RLLC MSG).
struct MessageRecord {
    static constexpr const char* kStream = "message";
    double t = 0;
    std::string level;   // "info", "warning", "error" or "fatal"
    std::string source;  // component, e.g. "safety"
    std::string text;
    static constexpr auto fields() {
        using R = MessageRecord;
        return std::tuple{field("t", &R::t, "s"), field("level", &R::level, ""),
                          field("source", &R::source, ""), field("text", &R::text, "")};
    }
};

// A failsafe, a state change, or the recorder's own notes (dropped records).
struct EventRecord {
    static constexpr const char* kStream = "event";
    double t = 0;
    std::string kind;    // "failsafe", "state" or "blackbox"
    std::string name;    // e.g. "link_loss", "flight_state"
    std::string detail;  // free text, e.g. "HOVER -> LANDING"
    static constexpr auto fields() {
        using R = EventRecord;
        return std::tuple{field("t", &R::t, "s"), field("kind", &R::kind, ""),
                          field("name", &R::name, ""), field("detail", &R::detail, "")};
    }
};

// Simulation only: the simulator's ground truth (never fed to the stack).
struct TruthRecord {
    static constexpr const char* kStream = "truth";
    double t = 0;
    double x = 0, y = 0, z = 0;           // m, world
    double vx = 0, vy = 0, vz = 0;        // m/s, world
    double roll = 0, pitch = 0, yaw = 0;  // rad
    double battery_percent = 0;           // %
    double battery_voltage = 0;           // V
    bool collided = false;                // latched
    static constexpr auto fields() {
        using R = TruthRecord;
        return std::tuple{field("t", &R::t, "s"),
                          field("x", &R::x, "m"),
                          field("y", &R::y, "m"),
                          field("z", &R::z, "m"),
                          field("vx", &R::vx, "m/s"),
                          field("vy", &R::vy, "m/s"),
                          field("vz", &R::vz, "m/s"),
                          field("roll", &R::roll, "rad"),
                          field("pitch", &R::pitch, "rad"),
                          field("yaw", &R::yaw, "rad"),
                          field("battery_percent", &R::battery_percent, "%"),
                          field("battery_voltage", &R::battery_voltage, "V"),
                          field("collided", &R::collided, "")};
    }
};

// Format 3: one chunk of a device's bytes exactly as its driver read or wrote it
// (kestrel-onboard --record-raw). `t` of a received chunk is the arrival stamp the driver gave
// the samples decoded from it (the read's return, on the source's clock, as flight time); of a
// sent chunk the moment the driver queued it. A device's received chunks in recording order are
// its byte stream from the moment its link opened, handshake included, so the drivers' codecs
// decode them again (BLACKBOX.md §4.3).
struct RawRecord {
    static constexpr const char* kStream = "raw";
    double t = 0;                     // s
    std::string device;               // "lidar", "imu" or "sonar"
    std::string direction;            // "rx" (read from the device) or "tx" (written to it)
    std::vector<std::uint8_t> bytes;  // the chunk, unchanged
    static constexpr auto fields() {
        using R = RawRecord;
        return std::tuple{field("t", &R::t, "s"), field("device", &R::device, ""),
                          field("direction", &R::direction, ""), field("bytes", &R::bytes, "")};
    }
};

// Any record. The alternative's index is the stream's number (Stream).
using Record =
    std::variant<LidarRecord, ImuRecord, SonarRecord, BaroRecord, DoseRecord, SlamFixRecord,
                 EstimatorRecord, SetpointRecord, ControlRecord, CommandRecord, RllcRecord,
                 MessageRecord, EventRecord, TruthRecord, RawRecord>;

enum class Stream : std::size_t {
    Lidar,
    Imu,
    Sonar,
    Baro,
    Dose,
    SlamFix,
    Estimator,
    Setpoint,
    Control,
    Command,
    Rllc,
    Message,
    Event,
    Truth,
    Raw
};
inline constexpr std::size_t kStreamCount = std::variant_size_v<Record>;

// The format version that introduced stream s (its table is absent from older logs).
constexpr int streamSince(Stream s) {
    return s == Stream::Raw ? 3 : 1;
}

// The stream's table / CSV name ("lidar", "imu", ...).
const char* streamName(Stream s);
inline Stream streamOf(const Record& r) {
    return static_cast<Stream>(r.index());
}
// Sensor streams are the ones the recorder may drop under overload (lidar, imu, sonar, baro, dose,
// truth, raw); decisions, commands, RLLC lines, messages and events are kept.
bool isSensorStream(Stream s);
double recordTime(const Record& r);
// Approximate memory/disk size of a record in bytes (for the recorder's queue bound).
std::size_t recordBytes(const Record& r);

// The flight header, written once when the log is created.
struct FlightHeader {
    std::string start_wall_time;  // ISO 8601 UTC, e.g. "2026-12-14T17:05:12.250Z"
    double start_unix = 0;        // s since 1970-01-01 UTC at t = 0
    std::string daemon_version;
    std::string scenario;   // simulator scenario, "" for a real flight
    std::int64_t seed = 0;  // simulator seed
    std::string config;     // the daemon's effective configuration, as text
    // Format 2: the log's number in its daemon run (1 = the log opened at start-up; one log per
    // flight, BLACKBOX.md §1.1); 0 = not known (a version-1 log, or a log not written by it).
    std::int64_t log_index = 0;
    // Format 3: "" when the devices' raw bytes were not recorded; with --record-raw, what a
    // replay of the `raw` stream needs to know, as space-separated key=value words: the devices
    // and their drivers ("lidar=scip2 imu=xbus sonar=srf02") and the LiDAR driver's settings
    // that shape its scans ("lidar.upside_down=0 lidar.yaw=0 lidar.extra_latency_s=0",
    // rad and s). Written as meta raw_devices.
    std::string raw_devices = {};  // (initialised: aggregate initialisers may leave it out)
    // Where the LiDAR sits on the body: its origin x, y, z (m, body frame) and the yaw of its
    // zero bearing from body +x (rad), as kestrel/sensors/frames.h's LidarMount; a reader
    // projects the `lidar` records with it. Written as meta lidar_mount ("x y z yaw"); zero for
    // a log without it (older recorders).
    std::array<double, 4> lidar_mount = {0, 0, 0, 0};
};

// Calls f(field) for every field of R, in order.
template <class R, class F>
void forEachField(F&& f) {
    std::apply([&](const auto&... fs) { (f(fs), ...); }, R::fields());
}

template <class R>
constexpr std::size_t fieldCount() {
    return std::tuple_size_v<decltype(R::fields())>;
}

}  // namespace kestrel::protocol::blackbox
