// OffboardSession: the companion computer's side of the offboard link to a PX4 or ArduPilot
// flight controller, as a pure state machine — frames and commands in, messages to send out,
// time passed in (s, any monotonic scale). No I/O, no clock, no threads (not thread-safe: one
// owner thread).
//
// What it does:
//   - Our HEARTBEAT (MAV_TYPE_ONBOARD_CONTROLLER, MAV_AUTOPILOT_INVALID) every heartbeat_period.
//   - The flight controller's HEARTBEAT (from target_system / target_component, autopilot not
//     INVALID) is watched: none for heartbeat_timeout → link lost (linkUp() false, the reason in
//     status()). Autopilot (PX4 / ArduPilot), armed (MAV_MODE_FLAG_SAFETY_ARMED), mode name and
//     system status are read from it.
//   - Every VehicleCommand becomes one SET_ATTITUDE_TARGET (conversions.h), at the caller's rate
//     (the flight loop's, ≥ 50 Hz), disarmed or not: PX4 accepts OFFBOARD only while a setpoint
//     stream is already flowing, and leaves it when the stream stops for COM_OF_LOSS_T.
//   - Engaging (the command's `armed` turns true): PX4 — after px4_stream_lead s of setpoints,
//     COMMAND_LONG MAV_CMD_DO_SET_MODE (param1 1 = custom mode, param2 6 = OFFBOARD, param3 0);
//     ArduPilot — DO_SET_MODE with param2 20 (copter GUIDED_NOGPS); then
//     MAV_CMD_COMPONENT_ARM_DISARM param1 1. Each command waits for its COMMAND_ACK: no ack
//     within ack_timeout is resent (confirmation counting up) up to max_attempts in all;
//     TEMPORARILY_REJECTED is retried likewise; DENIED, UNSUPPORTED, FAILED, CANCELLED … end the
//     attempt with the result's name ("arming refused by the flight controller: DENIED");
//     IN_PROGRESS extends the wait. A failed attempt is not retried until `armed` goes false and
//     true again (a new TAKEOFF): a refusal is shown, never hammered.
//   - Engaged (armed and in the mode): the flight controller leaving the mode or disarming on its
//     own (its failsafe, the pilot's switch) is reported and not fought: Kestrel does not switch
//     back, the attempt has failed with that reason.
//   - Disengaging (`armed` turns false while the flight controller is armed): a normal disarm
//     (param2 0); if it is refused or not acknowledged within ack_timeout, a forced disarm
//     (param2 21196), which PX4 and ArduPilot honour in the air — the emergency stop. Kestrel's
//     stack commands motors off only when landed or on E-STOP, so the motors must stop either way.
//
// Health (status().ok): link up, no failed attempt, and either engaged or ready for take-off
// (readiness()). The pre-flight checklist refuses TAKEOFF while it is not ok, with the reason.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "kestrel/drivers/mavlink/conversions.h"
#include "kestrel/drivers/mavlink/frame.h"
#include "kestrel/drivers/mavlink/messages.h"
#include "kestrel/sensors/vehicle_command.h"

namespace kestrel::drivers::mavlink {

// MAV_AUTOPILOT values and the MAV_CMD / MAV_RESULT values the session uses.
inline constexpr std::uint8_t kAutopilotArdupilot = 3;
inline constexpr std::uint8_t kAutopilotInvalid = 8;
inline constexpr std::uint8_t kAutopilotPx4 = 12;
inline constexpr std::uint16_t kCmdDoSetMode = 176;
inline constexpr std::uint16_t kCmdComponentArmDisarm = 400;
inline constexpr float kForceDisarmMagic = 21196.0f;
inline constexpr std::uint8_t kModeFlagCustomModeEnabled = 1;
inline constexpr std::uint8_t kModeFlagSafetyArmed = 128;
inline constexpr std::uint32_t kPx4MainModeOffboard = 6;
inline constexpr std::uint32_t kArduCopterGuidedNoGps = 20;
inline constexpr std::uint32_t kSysStatusPrearmCheck = 0x10000000;  // MAV_SYS_STATUS_PREARM_CHECK

enum class Autopilot : std::uint8_t { Unknown, Px4, ArduPilot, Other };
const char* autopilotName(Autopilot a);
// "ACCEPTED", "TEMPORARILY_REJECTED", "DENIED", "UNSUPPORTED", "FAILED", "IN_PROGRESS",
// "CANCELLED", … ; "MAV_RESULT 42" for a value not in the definition.
std::string resultName(std::uint8_t result);
// PX4: "OFFBOARD", "POSCTL", "AUTO.LOITER", …; ArduPilot copter: "GUIDED_NOGPS", "LOITER", …;
// "custom mode N" otherwise, "no custom mode" without MAV_MODE_FLAG_CUSTOM_MODE_ENABLED.
std::string modeName(Autopilot a, std::uint8_t base_mode, std::uint32_t custom_mode);

struct OffboardSessionConfig {
    std::uint8_t system_id = 1;         // ours
    std::uint8_t component_id = 191;    // MAV_COMP_ID_ONBOARD_COMPUTER
    std::uint8_t target_system = 1;     // the flight controller's
    std::uint8_t target_component = 1;  // MAV_COMP_ID_AUTOPILOT1
    double heartbeat_period = 1.0;      // s, ours
    double heartbeat_timeout = 3.0;     // s without theirs → link lost
    double ack_timeout = 0.5;           // s to wait for a COMMAND_ACK before resending
    int max_attempts = 3;               // sends of one command in all
    double px4_stream_lead = 1.0;       // s of setpoints before asking PX4 for OFFBOARD (PX4 docs:
                                        // the stream must run > 1 s before arming or switching)
    double stream_gap = 0.3;            // s between commands that breaks the stream
};
// nullopt when usable, else why not.
std::optional<std::string> validate(const OffboardSessionConfig& c);

struct OffboardStatus {
    bool ok = false;       // commands reach the vehicle / it may take off (see above)
    std::string detail;    // why not ok; empty when ok
    bool seen = false;     // a HEARTBEAT has ever arrived
    bool link_up = false;  // the last one is younger than heartbeat_timeout
    Autopilot autopilot = Autopilot::Unknown;
    std::uint8_t system_status = 0;  // MAV_STATE
    bool armed = false;
    std::string mode;           // modeName() of the last HEARTBEAT
    bool engaged = false;       // armed, in the offboard mode, by our request
    std::string last_refusal;   // the last refusal or failure text (kept after the attempt)
    double last_heartbeat = 0;  // s, its arrival
};

class OffboardSession {
  public:
    explicit OffboardSession(OffboardSessionConfig config = {});

    // A frame from the link, stamped on arrival. Frames from other systems or components are
    // ignored (counted as foreign()). Messages the session does not use are ignored.
    void onFrame(const Frame& frame, double now);
    // The same for an already unpacked message from (sysid, compid).
    void onMessage(const AnyMessage& message, std::uint8_t sysid, std::uint8_t compid, double now);
    // One control tick's command: queues its SET_ATTITUDE_TARGET and advances engaging /
    // disengaging. `fc_yaw_ned`: the flight controller's latest ATTITUDE yaw (0 before any).
    void command(const sensors::VehicleCommand& command, double fc_yaw_ned, double now);
    // Timers: our heartbeat, the watchdog, ack timeouts. Call often (≥ 10 Hz).
    void tick(double now);

    // Messages to send, in order, since the last call.
    std::vector<AnyMessage> takeOutgoing();
    // Operator lines ("FC" source) since the last call: link up / lost, mode and arming changes,
    // refusals.
    std::vector<sensors::SourceEvent> takeEvents();

    const OffboardStatus& status() const { return status_; }
    // nullopt when a TAKEOFF may begin now; else the reason (link, autopilot, state, pre-arm
    // checks, a standing refusal).
    std::optional<std::string> readiness() const;
    std::uint64_t foreign() const { return foreign_; }

  private:
    enum class Phase : std::uint8_t { Idle, Engaging, Engaged, Failed, Disengaging };
    struct Pending {
        CommandLong message;
        std::string what;  // "OFFBOARD mode", "arming", "disarming", "forced disarm"
        double sent_at = 0;
        int attempts = 0;
        std::optional<std::uint8_t> last_result;  // TEMPORARILY_REJECTED, kept for the failure
    };
    void heartbeat(const Heartbeat& h, double now);
    void ack(const CommandAck& a, double now);
    void send(CommandLong c, std::string what, double now);
    void fail(std::string why);
    void forceDisarm(double now);
    void progress(double now);
    void refresh(double now);
    void event(sensors::SourceEventLevel level, std::string text);
    bool inTargetMode() const;
    std::uint32_t targetMode() const;
    const char* targetModeName() const;
    CommandLong commandLong(std::uint16_t command) const;

    OffboardSessionConfig config_;
    OffboardStatus status_;
    Phase phase_ = Phase::Idle;
    bool want_armed_ = false;
    bool have_command_ = false;
    std::optional<double> last_heartbeat_sent_;
    std::optional<double> stream_since_;
    double last_command_t_ = 0;
    std::optional<Pending> pending_;
    std::optional<double> mode_accepted_at_, arm_accepted_at_;  // ACCEPTED, not yet confirmed
    std::optional<double> disarm_accepted_at_;
    bool disarm_forced_ = false;  // this disengagement has sent the forced disarm
    bool attitude_seen_ = false;
    std::uint8_t base_mode_ = 0;
    std::uint32_t custom_mode_ = 0;
    std::optional<std::uint32_t> sensors_present_, sensors_health_;  // SYS_STATUS
    bool link_lost_reported_ = false;
    double started_ = 0;
    bool have_start_ = false;
    std::uint64_t foreign_ = 0;
    std::vector<AnyMessage> outgoing_;
    std::vector<sensors::SourceEvent> events_;
};

}  // namespace kestrel::drivers::mavlink
