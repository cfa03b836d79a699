// The accelerometer prior in replays of a black-box log (slam-eval --log, postprocess): the log's
// IMU records fed to an ImuVelocityIntegrator (kestrel/slam/imu_velocity.h) the way the daemon
// feeds its SlamWorker (onboard/daemon/slam_worker.h): only the samples an ImuValidator accepts,
// every sample up to a sweep's time before the sweep. So a replay gives the engine the same
// ScanInput::imu_velocity as the live run.
//
// scanInputOf: a recorded sweep as the ScanInput the live SLAM was given.
// Units: s, m/s (imu_velocity.h). Threads: none. Header-only (the tool and its tests).
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "kestrel/control/imu_validator.h"
#include "kestrel/protocol/blackbox/records.h"
#include "kestrel/slam/imu_velocity.h"
#include "kestrel/slam/slam.h"

namespace kestrel::tool {

class LogImuVelocity {
  public:
    // `records` in time order (the log's imu stream); must outlive this.
    explicit LogImuVelocity(const std::vector<protocol::blackbox::ImuRecord>& records)
        : records_(records) {}

    // The integral at `t` (calls with non-decreasing t): feeds the records up to `t` first.
    std::optional<slam::ImuVelocity> at(double t) {
        for (; next_ < records_.size() && records_[next_].t <= t; ++next_) {
            const auto& r = records_[next_];
            sensors::ImuSample s;
            s.t = r.t;
            s.roll = r.roll;
            s.pitch = r.pitch;
            s.yaw = r.yaw;
            s.ax = r.ax;
            s.ay = r.ay;
            s.az = r.az;
            s.gx = r.gx;
            s.gy = r.gy;
            s.gz = r.gz;
            if (!validator_.check(s)) integrator_.add(s);
        }
        return integrator_.at(t);
    }

  private:
    const std::vector<protocol::blackbox::ImuRecord>& records_;
    std::size_t next_ = 0;
    control::ImuValidator validator_;
    slam::ImuVelocityIntegrator integrator_;
};

// What the live SLAM was given for the recorded sweep `s`: the sweep, the attitude record at or
// before it, the height of its live fix, and the accelerometer prior at its time.
inline slam::ScanInput scanInputOf(const protocol::blackbox::LidarRecord& s,
                                   const protocol::blackbox::ImuRecord& attitude, double height,
                                   LogImuVelocity& accelerometer) {
    slam::ScanInput in;
    in.t = s.t;
    in.scan.t = s.t;
    in.scan.first_bearing = s.first_bearing;
    in.scan.bearing_step = s.bearing_step;
    in.scan.range = s.ranges;
    in.roll = attitude.roll;
    in.pitch = attitude.pitch;
    in.heading = attitude.yaw;
    in.height = height;
    in.imu_velocity = accelerometer.at(s.t);
    return in;
}

}  // namespace kestrel::tool
