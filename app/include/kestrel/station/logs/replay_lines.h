// ReplayLines: a black-box log's recorded streams (protocol/BLACKBOX.md §4) turned into the RLLC
// lines kestrel-onboard sends a station subscribed to everything (RLLC.md §5.3–5.6) — for the logs
// that hold no RLLC session to replay (a headless mission, a flight no station watched). The
// replay then feeds them through the live decoding like a recorded session's lines
// (replay_link.h), so instruments, map, console and messages run their live code.
//
// What each line is made of (every number through protocol/'s formatters, as the daemon writes):
//   TEL   every tel_period_s of `estimator` time (25 Hz, the daemon's rate): t, x y z, roll pitch
//         yaw (deg), vx vy vz from the estimate; tx ty tz and sx sy sz from the newest `setpoint`
//         (the log holds the motion planner's ramped setpoint, not the commanded target: the
//         target shown is the setpoint, as in the mission report); mode from the `flight_state`
//         events (`crashed` once `sim collided` is on, as the daemon's TEL; `unknown` before any),
//         height_src, est (localisation fixed → slam) and pie from their events, degenerate from
//         the newest `slam_fix`, ctl_<loop> from the newest `control` row of each loop, dose and
//         dose_seq from `dose`; in a simulated log gt_x gt_y gt_z gt_yaw gt_battery from `truth`,
//         and battery = the simulator's true charge (the battery monitor's estimate is not
//         recorded; without `truth` battery is 0).
//   SCAN  every scan_period_s of `lidar` time (10 Hz, the daemon's rate), with the estimate
//         nearest the scan (within pose_window_s, else the scan is left out) and the header's
//         lidar_mount, exactly as the daemon's SCAN: origin = position + R·mount offset, bearings
//         from the body's forward axis (mount yaw added), decimated to kMaxScanBeams.
//   MAP   the daemon's MAP stream is not recorded: the map is rebuilt from every recorded scan,
//         each return projected with the estimate nearest its scan and the mount (BeamProjection,
//         as the mission report's cloud), one point per map_cell_m cell (the daemon sends each
//         10 cm cell once), numbered from seq 0, sent with the SCAN lines. It is the estimate's
//         view of the scans, not SLAM's own map (its loop-closure corrections are not recorded).
//   MSG   every `message` row at its time.
// Not turned into lines: `command` (RLLC carries no vehicle command to the station), imu, sonar,
// baro, raw (TEL carries the estimate that was made of them). Not recorded, so absent: ROUTE
// lines, TEL's pie_slices, pie_src, pie_mode and pie_push (only the PieEye level is an event),
// battery_state.
// Lines come sorted by t (s since the log's start; equal times keep the order above).
// Pure: no Qt, no I/O (readReplayStreams reads a log into ReplayStreams); not thread-safe.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "kestrel/protocol/blackbox/records.h"
#include "kestrel/station/logs/replay_timeline.h"

namespace kestrel::protocol::blackbox {
class LogReader;
}

namespace kestrel::station {

// The streams a synthesised replay is made of, each sorted by t.
struct ReplayStreams {
    protocol::blackbox::FlightHeader header;
    std::vector<protocol::blackbox::EstimatorRecord> estimator;
    std::vector<protocol::blackbox::SetpointRecord> setpoint;
    std::vector<protocol::blackbox::ControlRecord> control;
    std::vector<protocol::blackbox::SlamFixRecord> slam_fix;
    std::vector<protocol::blackbox::DoseRecord> dose;
    std::vector<protocol::blackbox::EventRecord> event;
    std::vector<protocol::blackbox::MessageRecord> message;
    std::vector<protocol::blackbox::TruthRecord> truth;
    std::vector<protocol::blackbox::LidarRecord> lidar;
};

// Reads those streams of an open log.
ReplayStreams readReplayStreams(protocol::blackbox::LogReader& reader);

struct ReplayLinesOptions {
    double tel_period_s = 0.04;  // s between TEL lines (the daemon's 25 Hz)
    double scan_period_s = 0.1;  // s between SCAN lines (the daemon's 10 Hz)
    double map_cell_m = 0.10;    // m, one map point per cell (the daemon's 10 cm)
    double pose_window_s = 0.1;  // s, a scan needs an estimate at most this far from its time
};

struct ReplayLines {
    std::vector<ReplayTimeline::Line> lines;  // sorted by t
    std::size_t tel = 0, scans = 0, map_lines = 0, map_points = 0, messages = 0;
    // Records left out: scans without an estimate near them, and records whose values RLLC
    // cannot carry (a non-finite number, a message level or source that is no RLLC word).
    std::size_t skipped = 0;
};

ReplayLines synthesiseReplayLines(const ReplayStreams& streams,
                                  const ReplayLinesOptions& options = {});

}  // namespace kestrel::station
