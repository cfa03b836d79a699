#include <charconv>
#include <cmath>

#include "kestrel/slam/slam.h"

namespace kestrel::slam {

namespace {

template <class Integer>
std::string setLoopValue(LoopClosureConfig& l, const std::string& key, double v, Integer integer) {
    if (key == "loop.enabled") {
        if (v != 0 && v != 1) return key + " must be 0 or 1";
        l.enabled = v != 0;
    } else if (key == "loop.keyframe_distance")
        l.keyframe_distance = v;
    else if (key == "loop.keyframe_angle")
        l.keyframe_angle = v;
    else if (key == "loop.submap_keyframes")
        return integer(l.submap_keyframes);
    else if (key == "loop.submap_radius")
        l.submap_radius = v;
    else if (key == "loop.grid_resolution")
        l.grid_resolution = v;
    else if (key == "loop.grid_blur")
        l.grid_blur = v;
    else if (key == "loop.linear_window")
        l.search.linear_window = v;
    else if (key == "loop.angular_window")
        l.search.angular_window = v;
    else if (key == "loop.window_min")
        l.window_min = v;
    else if (key == "loop.window_per_m")
        l.window_per_m = v;
    else if (key == "loop.angle_window_min")
        l.angle_window_min = v;
    else if (key == "loop.angle_window_per_m")
        l.angle_window_per_m = v;
    else if (key == "loop.ambiguity_ratio")
        l.search.ambiguity_ratio = v;
    else if (key == "loop.min_score")
        l.search.min_score = v;
    else if (key == "loop.search_every")
        return integer(l.search_every);
    else if (key == "loop.min_submap_gap")
        return integer(l.min_submap_gap);
    else if (key == "loop.max_search_distance")
        l.max_search_distance = v;
    else if (key == "loop.min_inlier_ratio")
        l.min_inlier_ratio = v;
    else if (key == "loop.max_rms")
        l.max_rms = v;
    else if (key == "loop.min_constraint")
        l.min_constraint = v;
    else if (key == "loop.loop_sigma_xy")
        l.loop_sigma_xy = v;
    else if (key == "loop.loop_sigma_yaw")
        l.loop_sigma_yaw = v;
    else if (key == "loop.odom_sigma_xy_per_m")
        l.odom_sigma_xy_per_m = v;
    else if (key == "loop.odom_sigma_yaw_per_rad")
        l.odom_sigma_yaw_per_rad = v;
    else if (key == "loop.huber_scale")
        l.graph.huber_scale = v;
    else if (key == "loop.optimise_every")
        return integer(l.optimise_every);
    else
        return "unknown SLAM config key '" + key + "'";
    return {};
}

}  // namespace

std::string setConfigValue(SlamConfig& c, const std::string& key, const std::string& value) {
    double v = 0;
    const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
    if (ec != std::errc() || end != value.data() + value.size() || !std::isfinite(v))
        return "bad number '" + value + "' for " + key;
    const auto integer = [&](int& field) -> std::string {
        if (v != std::floor(v) || std::abs(v) > 1e9) return key + " must be a whole number";
        field = static_cast<int>(v);
        return {};
    };
    auto& p = c.projection;
    auto& t = c.thesis;
    auto& k = c.kestrel;
    if (key == "projection.min_range")
        p.min_range = v;
    else if (key == "projection.max_range")
        p.max_range = v;
    else if (key == "projection.mount_yaw")
        p.mount_yaw = v;
    else if (key == "projection.veil_angle")
        p.veil_angle = v;
    else if (key == "thesis.point_step")
        return integer(t.point_step);
    else if (key == "thesis.iterations")
        return integer(t.iterations);
    else if (key == "thesis.max_jump")
        t.max_jump = v;
    else if (key == "thesis.max_error_ratio")
        t.max_error_ratio = v;
    else if (key == "thesis.insert_lateral")
        t.insert_lateral = v;
    else if (key == "thesis.insert_height")
        t.insert_height = v;
    else if (key == "thesis.kdtree_trees")
        return integer(t.kdtree_trees);
    else if (key == "thesis.kdtree_checks")
        return integer(t.kdtree_checks);
    else if (key == "kestrel.scan_voxel")
        k.scan_voxel = v;
    else if (key == "kestrel.map_voxel")
        k.map_voxel = v;
    else if (key == "kestrel.max_points_per_voxel")
        return integer(k.max_points_per_voxel);
    else if (key == "kestrel.min_point_spacing")
        k.min_point_spacing = v;
    else if (key == "kestrel.map_radius")
        k.map_radius = v;
    else if (key == "kestrel.vertical_scale")
        k.vertical_scale = v;
    else if (key == "kestrel.vertical_extension")
        k.vertical_extension = v;
    else if (key == "kestrel.neighbours")
        return integer(k.neighbours);
    else if (key == "kestrel.initial_threshold")
        k.initial_threshold = v;
    else if (key == "kestrel.min_threshold")
        k.min_threshold = v;
    else if (key == "kestrel.min_motion")
        k.min_motion = v;
    else if (key == "kestrel.reference_range")
        k.reference_range = v;
    else if (key == "kestrel.max_iterations")
        return integer(k.max_iterations);
    else if (key == "kestrel.bounded_max_iterations")
        return integer(k.bounded_max_iterations);
    else if (key == "kestrel.converged_translation")
        k.converged_translation = v;
    else if (key == "kestrel.converged_yaw")
        k.converged_yaw = v;
    else if (key == "kestrel.reassociate_motion")
        k.reassociate_motion = v;
    else if (key == "kestrel.voxel_planes") {
        if (v != 0 && v != 1) return key + " must be 0 or 1";
        k.voxel_planes = v != 0;
    } else if (key == "kestrel.plane_min_points")
        return integer(k.plane_min_points);
    else if (key == "kestrel.plane_max_rms")
        k.plane_max_rms = v;
    else if (key == "kestrel.retry_threshold")
        k.retry_threshold = v;
    else if (key == "kestrel.max_register_points")
        return integer(k.max_register_points);
    else if (key == "kestrel.register_voxel")
        k.register_voxel = v;
    else if (key == "kestrel.velocity_smoothing")
        k.velocity_smoothing = v;
    else if (key == "kestrel.degenerate_velocity_decay")
        k.degenerate_velocity_decay = v;
    else if (key == "kestrel.heading_offset_smoothing")
        k.heading_offset_smoothing = v;
    else if (key == "kestrel.imu_filter") {
        if (v != 0 && v != 1) return key + " must be 0 or 1";
        k.imu_filter = v != 0;
    } else if (key == "kestrel.frame_heading_scans")
        return integer(k.frame_heading_scans);
    else if (key == "kestrel.imu_gyro_noise")
        k.imu_gyro_noise = v;
    else if (key == "kestrel.imu_accel_noise")
        k.imu_accel_noise = v;
    else if (key == "kestrel.imu_scan_noise_scale")
        k.imu_scan_noise_scale = v;
    else if (key == "kestrel.imu_accel_bias_sigma")
        k.imu_accel_bias_sigma = v;
    else if (key == "kestrel.imu_accel_bias_walk")
        k.imu_accel_bias_walk = v;
    else if (key == "kestrel.imu_prior_sigma_xy")
        k.imu_prior_sigma_xy = v;
    else if (key == "kestrel.imu_velocity_gain")
        k.imu_velocity_gain = v;
    else if (key == "kestrel.imu_prior") {
        if (v != 0 && v != 1) return key + " must be 0 or 1";
        k.imu_prior = v != 0;
    } else if (key == "kestrel.prior_sigma_xy")
        k.prior_sigma_xy = v;
    else if (key == "kestrel.prior_sigma_yaw")
        k.prior_sigma_yaw = v;
    else if (key == "kestrel.degeneracy_threshold")
        k.degeneracy_threshold = v;
    else if (key == "kestrel.remap_degenerate") {
        if (v != 0 && v != 1) return key + " must be 0 or 1";
        k.remap_degenerate = v != 0;
    } else if (key == "kestrel.insert_degenerate") {
        if (v != 0 && v != 1) return key + " must be 0 or 1";
        k.insert_degenerate = v != 0;
    } else if (key == "kestrel.min_correspondences")
        return integer(k.min_correspondences);
    else if (key == "kestrel.min_inlier_ratio")
        k.min_inlier_ratio = v;
    else if (key.rfind("loop.", 0) == 0)
        return setLoopValue(c.loop, key, v, integer);
    else
        return "unknown SLAM config key '" + key + "'";
    return {};
}

}  // namespace kestrel::slam
