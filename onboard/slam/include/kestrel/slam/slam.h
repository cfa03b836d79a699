// The SLAM engines' common interface: one scan in, one fix out.
//
//   auto slam = kestrel::slam::makeSlam("kestrel", config);   // or "thesis"
//   SlamFix fix = slam->process(input);                       // once per LiDAR sweep
//
// Modes (slamModes()):
//   thesis   the seed's algorithm (thesis §5.4.3, Appendix B), faithfully: translation-only ICP,
//            heading taken from the orientation sensor. The reference baseline. thesis_slam.h.
//   kestrel  the default: x-y-yaw Gauss-Newton point-to-line/plane ICP with a robust kernel and an
//            adaptive threshold against a bounded voxel hash map. kestrel_slam.h.
//
// Frames and units: world frame of kestrel/sensors/samples.h (z up); metres, radians, seconds.
// The world frame's x-y origin is the body position of the first scan; z is the height input as
// given (the engines estimate x, y and — kestrel — yaw, never z); the frame's yaw is the first
// scan's heading input, so the map is aligned with the orientation sensor
// (or, in CARMEN logs, with the odometry).
//
// Threads: an engine is not thread-safe; one thread calls process() (the daemon's SLAM thread).
// The core does no I/O. SlamFix::time_ms is the only clock read (a steady-clock measurement of
// process() for reports; no decision depends on it).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "kestrel/sensors/samples.h"
#include "kestrel/slam/imu_velocity.h"
#include "kestrel/slam/loop_closure.h"
#include "kestrel/slam/pose2d.h"
#include "kestrel/slam/projection.h"

namespace kestrel::slam {

// Parameters of mode `thesis`; the defaults are the seed's (Appendix B).
struct ThesisConfig {
    int point_step = 5;             // use every n-th beam (1080 → 216)
    int iterations = 14;            // fixed ICP iterations
    double max_jump = 1.0;          // m; skip the scan when the ICP moves further than this
    double max_error_ratio = 1.05;  // skip the scan when error after / error before exceeds this
    double insert_lateral = 0.5;    // m of x-y movement since the last insertion → insert
    double insert_height = 0.2;     // m of height change since the last insertion → insert
    int kdtree_trees = 1;           // FLANN randomised kd-trees
    int kdtree_checks = 256;        // FLANN leaves checked per query
};

// Parameters of mode `kestrel` (kestrel_slam.h explains each step).
struct KestrelConfig {
    double scan_voxel = 0.05;  // m; scan decimation: one point per cell of this size
    // The bounded-cost path (kestrel_slam.h, step 2): a decimated scan with more points than
    // max_register_points (0 = never) registers a geometric subsample — one point per cell of
    // register_voxel m, the cell grown ×1.4 until it fits — and refits its lines/planes only
    // after reassociate_motion (below). The map still gets the whole scan_voxel cloud.
    int max_register_points = 300;
    double register_voxel = 0.2;      // m
    double map_voxel = 0.5;           // m; voxel hash map cell size (also the largest threshold)
    int max_points_per_voxel = 20;    // points kept per map voxel
    double min_point_spacing = 0.04;  // m; a new point this close to a voxel's point is not stored
    double map_radius = 100;          // m; voxels farther than this from the vehicle are removed
    // Matching happens in a space whose z is multiplied by this (0 < s <= 1): a wall seen from
    // 1 m higher than where it was mapped is then 1·s m away. Smaller values keep a climbing
    // vehicle matched against walls mapped lower down, but match geometry that changes with
    // height (the seed's auditorium) across heights, so the degeneracy flag no longer catches
    // it: measured on the simulated arena take-off, 1 → no match from 1.4 m up without
    // vertical_extension; 0.05 → within 1.5 cm, but the ramp/tiered-room degeneracy tests fail.
    // Default 1 (plain 3D distances); climbs are handled by vertical_extension.
    double vertical_scale = 1.0;
    // m; a scan that finds no map at all and is more than this above or below the last scan
    // that matched is inserted at the predicted pose (the map grows into new heights).
    double vertical_extension = 0.15;
    int neighbours = 6;              // map points used to fit the local line/plane
    double initial_threshold = 0.5;  // m; correspondence distance before any motion statistics
    double min_threshold = 0.1;      // m; smallest adaptive correspondence distance
    // m; a scan that fails (min_correspondences / min_inlier_ratio) at the adaptive threshold is
    // registered once more from the prediction with this threshold (≤ map_voxel; 0 = never):
    // a vehicle that accelerates or climbs outruns the constant-velocity prediction by more than
    // the adaptive threshold, and without a retry the prediction itself becomes the pose.
    double retry_threshold = 0.5;
    double min_motion = 0.01;     // m; prior errors below this do not update the threshold
    double reference_range = 10;  // m; lever arm converting a yaw error into metres
    int max_iterations = 30;      // Gauss-Newton cap
    // Gauss-Newton cap on the bounded-cost path. Measured (onboard/slam/README.md): at 30,
    // 38 % of the arena's 1080-beam scans ran to it — each refit after converging moves the
    // estimate a few mm (correspondences switch), so "converged within 1 mm of the fits" is rarely
    // met — while capping at 10 leaves the ATE unchanged (0.0088 → 0.0086 m) at 0.59× the time.
    int bounded_max_iterations = 10;
    double converged_translation = 1e-4;  // m; stop when the increment is below both
    double converged_yaw = 1e-5;          // rad
    // m; on the bounded-cost path, the neighbour search and line/plane fits are redone only when
    // the estimate has moved this much (x-y plus reference_range × yaw) since they were last
    // done; in between, Gauss-Newton iterates on the cached lines/planes. Convergence counts only
    // on fits made within a tenth of this of the final estimate. 0 = refit every iteration.
    double reassociate_motion = 0.01;
    // On the bounded-cost path, correspondences come from the voxel map's per-voxel plane cache
    // (voxel_map.h: each voxel's plane fitted to all its points, refitted when it gains one):
    // the nearest such plane within the threshold, instead of a k-nearest search and a fit per
    // scan point. Measured (README): most of the engine's time went to that search and fit.
    // A voxel needs plane_min_points points whose RMS distance from their plane is at most
    // plane_max_rms m (a voxel holding a corner or clutter has no plane). Smaller scans (the
    // 180-beam CARMEN logs) never take the bounded path and always use the k-nearest fit.
    bool voxel_planes = true;
    int plane_min_points = 5;
    double plane_max_rms = 0.05;  // m
    // Constant-velocity prediction (no odometry): the velocity is an exponential average of the
    // per-scan increments with this weight on the newest (1 = the last increment alone); after
    // a degenerate fix it is multiplied by degenerate_velocity_decay instead. Measured (README):
    // the seed-1 mission's slide came from one noisy increment; with 0.8 the hall's corridor
    // (x unobservable) still slid 0.2-0.5 m at hover, 0 (the prior assumes hover during a
    // degenerate stretch) fixed that and changed nothing else measured.
    double velocity_smoothing = 0.3;
    double degenerate_velocity_decay = 0.0;
    double prior_sigma_xy = 0;   // m; > 0: the motion prior also enters as a soft constraint
    double prior_sigma_yaw = 0;  // rad; > 0: likewise for yaw
    // Degeneracy (kestrel_slam.h, steps 4-5; Zhang, Kaess & Singh 2016): an eigen-direction of
    // the normalised Hessian (eigenvalues in [0, 1]: the mean squared normal component along it)
    // whose eigenvalue is below this is degenerate. Measured (README): the scans that slid on the
    // seed-1 mission and in the auditorium lie at 0.02-0.08, a healthy arena flight's at 0.1-0.6.
    double degeneracy_threshold = 0.02;
    // 1: solution remapping — Gauss-Newton moves only along the well-constrained directions; the
    // degenerate ones keep the motion prior, and the covariance there is the prior's. 0: solve
    // the full system (the degenerate direction is then free to slide; the flag still fires).
    bool remap_degenerate = true;
    // 1: a degenerate fix is inserted into the map like any other (default). 0: it is not —
    // measured (onboard/slam/README.md): in the hall's corridor the take-off scans are all
    // degenerate, so the map never grows (ATE 0.9-1.7 m on seeds 1-5); kept as a switch for
    // experiments.
    bool insert_degenerate = true;
    // Yaw prediction without odometry (step 3): 0 = last yaw + the heading input's increment
    // (its error: two samples' noise plus the last fix's error); > 0 = heading input +
    // an offset (scan yaw − heading input) averaged over well-constrained fixes with this weight
    // on the newest. The offset changes only with the sensor's drift; the sensor's noise is per
    // sample. A degenerate fix keeps this prediction along a yaw-like degenerate direction.
    // Measured (onboard/slam/README.md): hall seeds 1-5 ATE 0.034/0.028/0.060/0.75/0.12 m at 0 →
    // 0.041/0.031/0.056/0.041/0.028 m at 0.1; 0.05 and 0.2 are more chaotic (one seed ≥ 0.16 m).
    double heading_offset_smoothing = 0.1;
    // The inertial prior (step 3; ScanInput::imu_velocity: the accelerometer's horizontal
    // velocity integral and the gyro's heading integral). When a scan carries it, a Kalman filter
    // over (x, y, vx, vy) propagates the pose with the integrated acceleration (process noise
    // imu_accel_noise, m/s per √s), and the yaw with the gyro's heading increment (process noise
    // imu_gyro_noise, rad per √s; 0 = yaw predicted as without it); the prediction enters the
    // registration as a soft prior with the filter's covariance, and the scan's information
    // (its Hessian, the other states marginalised, / (κ²·imu_scan_noise_scale): correspondences
    // are not independent) updates the filter. Along a degenerate direction the scan adds
    // nothing (remapping), so the pose follows the inertial prediction instead of assuming hover
    // (the hall's corridor) — and its uncertainty grows there until a scan constrains it again.
    // Measured (onboard/slam/README.md): hall seeds 1-30 all ≤ 0.05 m and ≤ 0.5° with these
    // defaults. false: imu_velocity is ignored (the constant-velocity prior alone).
    bool imu_prior = true;
    // m/s/√s, the integrated acceleration's random walk: a quiet MTi measures ~0.01; motor
    // vibration (the honest model's 0.5 m/s² per axis at hover, half its power broadband,
    // white at 100 Hz) alone is σ·√Δt = 0.35 m/s² · √0.01 s = 0.035 (0.05 were it all
    // broadband); with margin for the rotor tone and the bias estimate's own error. Measured
    // (slam-eval --sim, seeds 1-10): 0.04 → 0.08 takes the honest arena from 0.030 to 0.023 m
    // and the honest hall's median from 0.26 to 0.06 m; the simple sensors' figures move by
    // under 0.003 m.
    double imu_accel_noise = 0.08;
    double imu_gyro_noise = 0.001;    // rad/√s
    double imu_scan_noise_scale = 4;  // ≥ 1
    // The accelerometer's horizontal bias as two more filter states (body frame, subtracted
    // from every sample: ImuVelocity::heading_integral). Uncorrected, a 0.02 m/s² bias — the
    // MTi's specified bias stability — integrates to a velocity error that grows 0.02 m/s every
    // second, and along a weakly constrained direction (a corridor's axis) the map slides with
    // the pose. imu_accel_bias_sigma: its initial 1σ (m/s²; the turn-on bias, 0.02, plus the
    // attitude output's misalignment leaking gravity, ~0.2° · g = 0.034); 0 = no bias states.
    // imu_accel_bias_walk: its random walk (m/s²/√s): the in-run drift the simulator's honest
    // IMU assumes (7.7e-3 m/s² over 4 min, under the turn-on figure). Measured (slam-eval
    // --sim hall, simple sensors, seeds 1-30): worst ATE 0.030 m at 5e-4, 0.089 m at 1e-3 — a
    // bias free to wander absorbs what the corridor's axis does not constrain.
    double imu_accel_bias_sigma = 0.05;
    double imu_accel_bias_walk = 5e-4;
    // imu_filter = false: a simpler inertial prior instead — velocity corrected by
    // imu_velocity_gain (1/s) × the fix's deviation from the prediction, the prediction a soft
    // x-y prior of imu_prior_sigma_xy m, yaw as without the IMU. Kept for comparison (README).
    bool imu_filter = true;
    double imu_velocity_gain = 1.0;     // 1/s
    double imu_prior_sigma_xy = 0.003;  // m
    // With the gyro's yaw, the map frame's yaw would stay the first heading input's forever
    // (one sample: ±0.2° noise). After this many well-constrained fixes the map, pose and filter
    // are rotated once by the mean of (heading input − estimated yaw) over them: the frame is
    // aligned with the orientation sensor's average instead of one sample. 0 = never.
    int frame_heading_scans = 40;
    int min_correspondences = 20;   // fewer → the fix is rejected
    double min_inlier_ratio = 0.2;  // fewer inliers / scan points → the fix is rejected
};

struct SlamConfig {
    ProjectionConfig projection;
    ThesisConfig thesis;
    KestrelConfig kestrel;
    LoopClosureConfig loop;  // offline back end (loop_closure.h): slam-eval, postprocess
};

// Sets one field by its name ("section.field", e.g. "kestrel.map_voxel", units as above). Empty
// on success, else why not (unknown key, not a number, not whole). Does not validate().
std::string setConfigValue(SlamConfig& config, const std::string& key, const std::string& value);

// Empty if usable, else what is wrong (e.g. "kestrel.map_voxel (0 m) must be > 0").
std::string validate(const SlamConfig& config);

// One sweep and what the other sensors said at its time.
struct ScanInput {
    double t = 0;                // s
    sensors::LidarScan scan;     // used when body_points is empty
    PointCloud body_points;      // optional: points already in the body frame (then scan is unused)
    double roll = 0, pitch = 0;  // rad, orientation sensor (Z-Y-X, projection.h)
    double heading = 0;          // rad, orientation sensor yaw (may drift)
    double height = 0;           // m, z of the body origin (sonar / baro)
    // Optional wheel/visual odometry pose in its own frame; only the increment between consecutive
    // scans is used (as the motion prior in place of the heading increments).
    std::optional<Pose2D> odometry;
    // Optional: the accelerometer's horizontal velocity integral at the scan's time (m/s, the
    // heading input's frame; imu_velocity.h: ImuVelocityIntegrator::at). Mode kestrel takes the
    // difference from the previous scan's (same epoch) as the velocity change between them and
    // propagates its velocity prior with it (KestrelConfig::imu_prior); absent here or at the
    // previous scan, or another epoch (a gap in the samples) = the constant-velocity prior for
    // that scan. Not used with odometry, nor by mode thesis.
    std::optional<ImuVelocity> imu_velocity;
};

struct SlamFix {
    double t = 0;                         // s, the input's time
    double x = 0, y = 0, z = 0, yaw = 0;  // m, rad: body pose in the world frame
    // Covariance of (x, y, yaw) (m², m·rad, rad²) from the Gauss-Newton Hessian; NaN where the
    // mode does not estimate it (thesis).
    Eigen::Matrix3d covariance =
        Eigen::Matrix3d::Constant(std::numeric_limits<double>::quiet_NaN());
    int scan_points = 0;      // points of the scan that took part
    int correspondences = 0;  // of those, matched to the map
    double inlier_ratio = 0;  // inliers / scan_points
    double rms = 0;           // m, RMS residual of the inliers
    int iterations = 0;
    int retries = 0;          // kestrel: registrations repeated with a wider threshold
    bool degenerate = false;  // geometry leaves a direction (x, y or yaw) unconstrained
    // kestrel: the degeneracy analysis behind `degenerate` (kestrel_slam.h, step 5). The scan's
    // normalised Hessian in scaled coordinates u = (x, y, lever_arm·yaw) (m, m, m): eigenvalues
    // ascending in [0, 1] (`constraint`), their unit eigenvectors as columns in u space
    // (`constraint_directions`), and how many of the first ones are below the threshold
    // (`degenerate_directions`; along those the pose is the motion prior's and the covariance
    // the prior's uncertainty). NaN / 0 in mode thesis.
    Eigen::Vector3d constraint =
        Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
    Eigen::Matrix3d constraint_directions = Eigen::Matrix3d::Identity();
    int degenerate_directions = 0;
    double lever_arm = 0;   // m, RMS horizontal distance of the matched points from the body
    bool accepted = false;  // false: the scan was skipped; the pose is the prior's
    bool inserted = false;  // the scan was added to the map
    std::size_t map_points = 0;
    double time_ms = 0;    // wall time of process(), informational
    double insert_ms = 0;  // of which the map insertion (thesis: with the index rebuild)
};

class SlamEngine {
  public:
    virtual ~SlamEngine() = default;
    virtual std::string_view mode() const = 0;
    // Localise one sweep against the map and update the map. The first call starts the map.
    virtual SlamFix process(const ScanInput& input) = 0;
    virtual std::size_t mapSize() const = 0;   // points
    virtual PointCloud mapPoints() const = 0;  // world frame, a copy
    // Heap bytes the map's own containers hold (points, hash table / kd-tree index), counted
    // from their sizes and capacities — not the process's RSS. For memory reports.
    virtual std::size_t mapBytes() const = 0;
    // Forget the map and the pose; the next scan starts a new map (Table 5.2: "a new map").
    virtual void reset() = 0;
};

// The mode names makeSlam() accepts.
std::vector<std::string> slamModes();
// An engine by name; throws std::invalid_argument for an unknown mode or an invalid config.
std::unique_ptr<SlamEngine> makeSlam(std::string_view mode, const SlamConfig& config = {});

}  // namespace kestrel::slam
