#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "kestrel/slam/kestrel_slam.h"
#include "kestrel/slam/slam.h"
#include "kestrel/slam/thesis_slam.h"

namespace kestrel::slam {

std::string validate(const SlamConfig& config) {
    std::ostringstream e;
    const auto positive = [&](const char* name, double v, const char* unit) {
        if (!(v > 0) && e.tellp() == 0) e << name << " (" << v << unit << ") must be > 0";
    };
    const auto& p = config.projection;
    if (!(p.min_range >= 0 && p.min_range < p.max_range) && e.tellp() == 0)
        e << "projection.min_range (" << p.min_range << " m) must be >= 0 and below "
          << "projection.max_range (" << p.max_range << " m)";
    if (!(p.veil_angle >= 0 && p.veil_angle < 1.5707963267948966) && e.tellp() == 0)
        e << "projection.veil_angle (" << p.veil_angle << " rad) must be >= 0 and below pi/2";
    const auto& t = config.thesis;
    positive("thesis.point_step", t.point_step, "");
    positive("thesis.iterations", t.iterations, "");
    positive("thesis.max_jump", t.max_jump, " m");
    positive("thesis.max_error_ratio", t.max_error_ratio, "");
    positive("thesis.kdtree_trees", t.kdtree_trees, "");
    positive("thesis.kdtree_checks", t.kdtree_checks, "");
    if ((t.insert_lateral < 0 || t.insert_height < 0) && e.tellp() == 0)
        e << "thesis.insert_lateral and thesis.insert_height must be >= 0";
    const auto& k = config.kestrel;
    positive("kestrel.map_voxel", k.map_voxel, " m");
    positive("kestrel.max_points_per_voxel", k.max_points_per_voxel, "");
    positive("kestrel.map_radius", k.map_radius, " m");
    positive("kestrel.vertical_scale", k.vertical_scale, "");
    if (k.vertical_scale > 1 && e.tellp() == 0) e << "kestrel.vertical_scale must be <= 1";
    positive("kestrel.initial_threshold", k.initial_threshold, " m");
    positive("kestrel.min_threshold", k.min_threshold, " m");
    positive("kestrel.max_iterations", k.max_iterations, "");
    positive("kestrel.bounded_max_iterations", k.bounded_max_iterations, "");
    positive("kestrel.reference_range", k.reference_range, " m");
    if ((k.neighbours < 3 || k.neighbours > 16) && e.tellp() == 0)
        e << "kestrel.neighbours (" << k.neighbours << ") must be in 3..16";
    if (k.min_threshold > k.map_voxel && e.tellp() == 0)
        e << "kestrel.min_threshold (" << k.min_threshold
          << " m) must not exceed kestrel.map_voxel (" << k.map_voxel
          << " m): neighbours are searched in the adjacent voxels only";
    if ((k.scan_voxel < 0 || k.register_voxel < 0 || k.max_register_points < 0 ||
         k.retry_threshold < 0 || k.reassociate_motion < 0 || k.min_point_spacing < 0 ||
         k.prior_sigma_xy < 0 || k.prior_sigma_yaw < 0 || k.degeneracy_threshold < 0 ||
         k.min_inlier_ratio < 0) &&
        e.tellp() == 0)
        e << "kestrel: scan_voxel, register_voxel, max_register_points, retry_threshold, "
             "reassociate_motion, "
             "min_point_spacing, prior "
             "sigmas, degeneracy_threshold and "
             "min_inlier_ratio must be >= 0";
    positive("kestrel.plane_max_rms", k.plane_max_rms, " m");
    if (k.plane_min_points < 3 && e.tellp() == 0)
        e << "kestrel.plane_min_points (" << k.plane_min_points << ") must be >= 3";
    if (!(k.velocity_smoothing > 0 && k.velocity_smoothing <= 1) && e.tellp() == 0)
        e << "kestrel.velocity_smoothing (" << k.velocity_smoothing << ") must be in (0, 1]";
    if (!(k.degenerate_velocity_decay >= 0 && k.degenerate_velocity_decay <= 1) && e.tellp() == 0)
        e << "kestrel.degenerate_velocity_decay (" << k.degenerate_velocity_decay
          << ") must be in [0, 1]";
    if (!(k.heading_offset_smoothing >= 0 && k.heading_offset_smoothing <= 1) && e.tellp() == 0)
        e << "kestrel.heading_offset_smoothing (" << k.heading_offset_smoothing
          << ") must be in [0, 1]";
    if (!(k.imu_velocity_gain >= 0 && k.imu_velocity_gain <= 100) && e.tellp() == 0)
        e << "kestrel.imu_velocity_gain (" << k.imu_velocity_gain << " 1/s) must be in [0, 100]";
    if (!(k.imu_accel_noise > 0) && e.tellp() == 0)
        e << "kestrel.imu_accel_noise (" << k.imu_accel_noise << " m/s/√s) must be > 0";
    if (!(k.imu_gyro_noise >= 0) && e.tellp() == 0)
        e << "kestrel.imu_gyro_noise (" << k.imu_gyro_noise << " rad/√s) must be >= 0";
    if (!(k.imu_scan_noise_scale >= 1) && e.tellp() == 0)
        e << "kestrel.imu_scan_noise_scale (" << k.imu_scan_noise_scale << ") must be >= 1";
    if (!(k.imu_accel_bias_sigma >= 0) && e.tellp() == 0)
        e << "kestrel.imu_accel_bias_sigma (" << k.imu_accel_bias_sigma << " m/s²) must be >= 0";
    if (!(k.imu_accel_bias_walk >= 0) && e.tellp() == 0)
        e << "kestrel.imu_accel_bias_walk (" << k.imu_accel_bias_walk << " m/s²/√s) must be >= 0";
    if (k.frame_heading_scans < 0 && e.tellp() == 0)
        e << "kestrel.frame_heading_scans (" << k.frame_heading_scans << ") must be >= 0";
    if (!(k.imu_prior_sigma_xy >= 0) && e.tellp() == 0)
        e << "kestrel.imu_prior_sigma_xy (" << k.imu_prior_sigma_xy << " m) must be >= 0";
    const auto& l = config.loop;
    positive("loop.keyframe_distance", l.keyframe_distance, " m");
    positive("loop.keyframe_angle", l.keyframe_angle, " rad");
    positive("loop.submap_keyframes", l.submap_keyframes, "");
    positive("loop.submap_radius", l.submap_radius, " m");
    positive("loop.grid_resolution", l.grid_resolution, " m");
    positive("loop.linear_window", l.search.linear_window, " m");
    positive("loop.angular_window", l.search.angular_window, " rad");
    positive("loop.search_every", l.search_every, "");
    positive("loop.max_search_distance", l.max_search_distance, " m");
    positive("loop.loop_sigma_xy", l.loop_sigma_xy, " m");
    positive("loop.loop_sigma_yaw", l.loop_sigma_yaw, " rad");
    positive("loop.huber_scale", l.graph.huber_scale, "");
    positive("loop.optimise_every", l.optimise_every, "");
    if (!(l.search.min_score > 0 && l.search.min_score < 1) && e.tellp() == 0)
        e << "loop.min_score (" << l.search.min_score << ") must be in (0, 1)";
    if ((l.grid_blur < 0 || l.min_submap_gap < 0 || l.min_inlier_ratio < 0 || l.max_rms < 0 ||
         l.min_constraint < 0 || l.odom_sigma_xy_per_m < 0 || l.odom_sigma_yaw_per_rad < 0) &&
        e.tellp() == 0)
        e << "loop: grid_blur, min_submap_gap, min_inlier_ratio, max_rms, min_constraint and the "
             "odometry sigmas must be >= 0";
    return e.str();
}

std::vector<std::string> slamModes() {
    return {"kestrel", "thesis"};
}

std::unique_ptr<SlamEngine> makeSlam(std::string_view mode, const SlamConfig& config) {
    if (const std::string error = validate(config); !error.empty())
        throw std::invalid_argument("bad SLAM config: " + error);
    if (mode == "kestrel") return std::make_unique<KestrelSlam>(config);
    if (mode == "thesis") return std::make_unique<ThesisSlam>(config);
    throw std::invalid_argument("unknown SLAM mode '" + std::string(mode) +
                                "' (modes: kestrel, thesis)");
}

}  // namespace kestrel::slam
