// A black-box log (kestrel-onboard --blackbox, protocol/BLACKBOX.md) turned into a SimFlight for
// slam-eval --log: every LiDAR sweep that the live SLAM processed (it has a slam_fix record at
// the sweep's time), with the inputs the daemon gave it — the latest attitude sample at or
// before the sweep (roll, pitch, heading), the accelerometer's velocity integral (slam_eval_imu.h)
// and the height the fix records — and the ground truth
// of the log's truth stream (simulated flights only) at the sweep's time. So an engine replays a
// closed-loop flight offline, open loop, on the same inputs.
//
// from_raw (slam-eval --from-raw): the sweeps and attitude samples are decoded again from the
// log's raw device bytes (kestrel-onboard --record-raw; blackbox/raw_replay.h) instead of read
// from its lidar and imu streams — the same values when the drivers and the codecs agree.
// Units: SI, rad; the log's world frame. Threads: none; reads the file.
#pragma once

#include <string>

#include "slam_eval_flight.h"

namespace kestrel::tool {

// False + *error (unreadable log, no sweeps with attitude and fixes, no truth stream; with
// from_raw a log without raw bytes).
bool flightFromLog(const std::string& path, bool from_raw, SimFlight& flight, std::string* error);

}  // namespace kestrel::tool
