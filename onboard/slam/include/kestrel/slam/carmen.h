// CARMEN log (.clf) and relations-file parsers, and the relation metric of Kümmerle et al. 2009
// ("On measuring the accuracy of SLAM algorithms"). Pure: they read from a std::istream the
// caller opened; `name` only labels errors.
//
// Log lines understood (anything else — other message kinds — is counted and skipped):
//   # …                                   comment
//   PARAM name value [hostname timestamp] robot_frontlaser_offset (m forward),
//                                         robot_frontlaser_side_offset (m left),
//                                         robot_frontlaser_angular_offset (rad),
//                                         robot_front_laser_max (m) are used; all are kept
//   FLASER n r1…rn x y θ odom_x odom_y odom_θ ipc_timestamp [hostname logger_timestamp]
//       beam i bearing −90° + i·180°/n (n even: 180, 360) or −90° + i·180°/(n−1) (n odd: 181,
//       361, both ends included); no-return at range >= robot_front_laser_max (PARAM) or, without
//       it, CarmenOptions::flaser_max_range; laser mount from the PARAM offsets.
//   ROBOTLASER1 type start_angle fov resolution max_range accuracy remission_mode n r1…rn
//       m e1…em laser_x laser_y laser_θ robot_x robot_y robot_θ tv rv fwd_safety side_safety
//       turn_axis timestamp [hostname logger_timestamp]
//       beam i bearing start_angle + i·resolution; no-return at range >= max_range; the laser
//       mount is laser pose relative to robot pose.
//   ODOM x y θ tv rv accel ipc_timestamp [hostname logger_timestamp]
// Ranges <= 0 are no-returns too. No-returns become NaN (kestrel/sensors/samples.h).
// Malformed lines throw CarmenError "name:line: reason".
//
// Relations file: "t1 t2 x y z roll pitch yaw" per line — the pose at t2 in the frame of the pose
// at t1 (m, rad; z, roll and pitch are ignored).
#pragma once

#include <cstddef>
#include <functional>
#include <iosfwd>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "kestrel/sensors/samples.h"
#include "kestrel/slam/pose2d.h"

namespace kestrel::slam {

struct CarmenError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct CarmenScan {
    double t = 0;             // s, ipc_timestamp (the key the relations use)
    sensors::LidarScan scan;  // bearings and ranges (NaN = no return); scan.t = t
    Pose2D odometry;          // the robot's odometry pose at the scan
    Pose2D laser_offset;      // the laser in the robot frame
    double max_range = 0;     // m, the sensor's no-return value
    int line = 0;             // 1-based line in the log
};

struct CarmenOdometry {
    double t = 0;
    Pose2D pose;
    double tv = 0, rv = 0;  // m/s, rad/s
};

struct CarmenLog {
    std::vector<CarmenScan> scans;  // in file order (timestamps need not be monotonic)
    std::vector<CarmenOdometry> odometry;
    std::map<std::string, std::string> params;
    std::size_t skipped_lines = 0;  // lines of other message kinds
};

struct CarmenOptions {
    double flaser_max_range = 50.0;  // m, for FLASER without a robot_front_laser_max PARAM
};

CarmenLog parseCarmen(std::istream& in, const std::string& name, const CarmenOptions& options = {});

struct Relation {
    double t1 = 0, t2 = 0;  // s, scan timestamps
    Pose2D delta;           // pose at t2 in the frame of the pose at t1
};

std::vector<Relation> parseRelations(std::istream& in, const std::string& name);

struct RelationStats {
    std::size_t relations = 0;             // scored
    std::size_t missing = 0;               // a timestamp had no estimated pose
    double trans_mean = 0, trans_std = 0;  // m
    double rot_mean = 0, rot_std = 0;      // degrees
};

// For each relation: E = (P(t1)⁻¹·P(t2))·δ⁻¹; translational error ‖E.t‖, rotational |angle(E)|;
// mean and population standard deviation over the relations whose both poses `pose_at` knows.
RelationStats evaluateRelations(const std::vector<Relation>& relations,
                                const std::function<std::optional<Pose2D>(double t)>& pose_at);

// Poses looked up by timestamp (not by file order), within a tolerance; the first pose added at a
// timestamp wins.
class PoseTimeline {
  public:
    void add(double t, const Pose2D& pose) { poses_.emplace(t, pose); }
    std::optional<Pose2D> at(double t, double tolerance = 1e-4) const;
    std::size_t size() const { return poses_.size(); }
    const std::map<double, Pose2D>& all() const { return poses_; }  // by time

  private:
    std::map<double, Pose2D> poses_;
};

}  // namespace kestrel::slam
