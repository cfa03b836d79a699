// Mode `kestrel` (the default). Per scan, in this order:
//   1. Project: body points (full resolution) → levelled with roll/pitch from the IMU.
//   2. Decimate by geometry: one point per scan_voxel cell (dense near returns thin out, sparse
//      far returns are all kept) — not every n-th beam.
//   3. Predict: last pose ∘ odometry increment when odometry is given; otherwise yaw = heading
//      input + its offset from the scans' yaw, averaged over well-constrained fixes
//      (heading_offset_smoothing; 0 = the heading input's increment) and x-y at constant velocity —
//      a velocity smoothed over scans (velocity_smoothing), not updated by degenerate fixes but
//      decayed towards hover (degenerate_velocity_decay): one scan's error must not be repeated by
//      every prediction along a direction nothing corrects. z is the height input. With the
//      inertial input (ScanInput::imu_velocity: accelerometer and gyro integrals, differenced
//      between consecutive scans) a Kalman filter over (x, y, vx, vy) predicts instead:
//      x-y = last + (v + Δv/2)·dt with Δv rotated from the heading input's frame into the map's
//      (by yaw prior − heading input), yaw = last + the gyro's heading increment; its covariance
//      is the soft prior of step 4, and the scan's Hessian (other states marginalised) updates
//      it afterwards. Along a degenerate direction the scan adds nothing, so the pose follows the
//      inertial prediction there. After frame_heading_scans well-constrained fixes the map and
//      the state are rotated once by the mean (heading input − yaw): the frame follows the
//      orientation sensor's average, not its first sample. (imu_filter = false: the fixed-gain
//      variant, slam.h.)
//   4. Register: Gauss-Newton over (x, y, yaw). Each scan point q finds its `neighbours` nearest
//      map points within the adaptive threshold τ; they give a line (all at one height: 2D) or a
//      plane (3D, its horizontal part must be ≥ 0.2 to constrain x-y) with normal n (on the
//      bounded-cost path with voxel_planes: the nearest cached plane of the map voxels within τ
//      instead, voxel_map.h; the same fit rule, surface_fit.h); residual
//      r = n·(q − mean), weighted by Geman-McClure w = κ⁴/(κ² + r²)², κ = σ/3, τ = 3σ, where σ is
//      KISS-ICP's adaptive threshold (RMS of the prior's past errors). Optional soft prior.
//      Each step is solved only along the well-constrained eigen-directions of the normalised
//      Hessian (step 5; solution remapping, Zhang, Kaess & Singh 2016): along degenerate ones
//      the estimate keeps the prior. Stop when the increment is below converged_translation and
//      converged_yaw, or at max_iterations.
//   5. Quality: inliers (|r| < 3κ and matched) / scan points, their RMS, and degeneracy: each
//      eigenvalue of H normalised by the weight sum and the points' RMS lever arm
//      (diag(1, 1, 1/L)·H·diag(1, 1, 1/L) / Σw) below degeneracy_threshold marks a degenerate
//      direction — a corridor (x along it unconstrained), a ramp (a weak horizontal normal), a
//      round room (yaw unconstrained); SlamFix reports the spectrum. Covariance of (x, y, yaw):
//      s²·H⁻¹ restricted to the constrained directions, plus, along each degenerate one, the
//      prediction's variance σ² (σ as in step 4) times the number of consecutive degenerate fixes.
//   6. Accept when there are min_correspondences and min_inlier_ratio; otherwise keep the
//      prediction and do not touch the map.
//   7. Map: insert the decimated scan (world frame) into the voxel map; remove voxels farther than
//      map_radius (done whenever the vehicle has moved one voxel since the last removal).
#pragma once

#include "kestrel/slam/slam.h"
#include "kestrel/slam/surface_fit.h"
#include "kestrel/slam/voxel_map.h"

#include <chrono>
#include <cstdint>
#include <vector>

namespace kestrel::slam {

class KestrelSlam final : public SlamEngine {
  public:
    explicit KestrelSlam(SlamConfig config);
    std::string_view mode() const override { return "kestrel"; }
    SlamFix process(const ScanInput& input) override;
    std::size_t mapSize() const override { return map_.pointCount(); }
    PointCloud mapPoints() const override;
    std::size_t mapBytes() const override { return map_.bytes(); }
    void reset() override;
    const VoxelMap& map() const { return map_; }

  private:
    // A scan point's cached line/plane (step 4): unit normal and the neighbours' mean.
    struct Match {
        Surface surface;
        bool valid = false;
    };
    // What selectRegistrationPoints() hands to registration: the levelled body-frame points that
    // register and how their correspondences are found.
    struct RegistrationPoints {
        const PointCloud* points = nullptr;  // src_, or on the bounded-cost path reg_
        bool bounded = false;                // the bounded-cost path (a 1080-beam sweep)
        double reassociate = 0;     // m of motion before the surfaces are refitted; 0: always
        bool voxel_planes = false;  // surfaces from the map's plane cache, not k-nearest
    };
    // What predict() hands on: the motion prior and how it was made, for registration and for the
    // motion state's update afterwards.
    struct Prediction {
        Pose2D prior;           // world frame (the map's)
        double dt = 0;          // s since the previous scan
        bool odometry = false;  // the prior is the odometry increment's
        bool gap = false;       // dt outside (0, 0.5 s]: the motion models say nothing across it
        bool use_imu = false;   // x-y (and with the gyro, yaw) from the inertial propagation
        bool filter = false;    // use_imu with imu_filter: imu_cov_ was propagated
        bool bias = false;      // the filter carries the accelerometer bias
        Eigen::Vector2d imu_velocity_predicted = Eigen::Vector2d::Zero();  // m/s, world frame
        Eigen::Matrix2d filter_info = Eigen::Matrix2d::Zero();  // filter: P_pp⁻¹ (1/m²), else 0
    };
    // One linearisation of the scan's point-to-surface residuals at an estimate: the normal
    // equations of (x, y, yaw) without any prior, and the statistics of the matched points.
    struct ScanSystem {
        Eigen::Matrix3d h = Eigen::Matrix3d::Zero();  // Σ w·j·jᵀ
        Eigen::Vector3d g = Eigen::Vector3d::Zero();  // Σ w·j·r
        double weight_sum = 0;                        // Σ w
        double lever2_sum = 0;                        // Σ w·(horizontal lever arm)², m²
        double inlier_r2 = 0;                         // Σ r² over the inliers (|r| < 3κ), m²
        double wr2_sum = 0;                           // Σ w·r², m²
        int inliers = 0;
        int matched = 0;  // points with a surface within τ
    };
    // What registerScan() hands on: the estimate and its last linearisation.
    struct Registration {
        Pose2D est;         // world frame; the prior where registration did not run
        ScanSystem scan;    // at the last iteration (all zero when none ran)
        double sigma = 0;   // m, the adaptive threshold's σ this scan started from
        double kappa2 = 0;  // m², the robust kernel's κ² of the last attempt
        int iterations = 0;
        int retries = 0;
    };
    using Clock = std::chrono::steady_clock;

    // The steps of process(), in its order (kestrel_slam.cpp, kestrel_slam_predict.cpp,
    // kestrel_slam_register.cpp; each definition states its contract).
    void projectAndDecimate(const ScanInput& input);
    RegistrationPoints selectRegistrationPoints();
    void startMap(const ScanInput& input, SlamFix& fix);
    Prediction predict(const ScanInput& input);
    Registration registerScan(const ScanInput& input, const RegistrationPoints& scan,
                              const Prediction& prediction);
    void gaussNewton(const ScanInput& input, const RegistrationPoints& scan,
                     const Prediction& prediction, double sigma_xy, double tau, double kappa,
                     Registration& r);
    void fitSurfaces(const RegistrationPoints& scan, double tau);
    ScanSystem linearise(const PointCloud& reg, const Pose2D& est, double tau, double kappa,
                         double kappa2) const;
    Eigen::Vector3d solveStep(const ScanSystem& s, const Pose2D& est, const Prediction& prediction,
                              double sigma_xy, double kappa2) const;
    void assessQuality(const RegistrationPoints& scan, const Registration& r, SlamFix& fix);
    void updateMotion(const ScanInput& input, const Prediction& prediction, const Registration& r,
                      const SlamFix& fix);
    void updateVelocity(const Prediction& prediction, const Registration& r, const SlamFix& fix);
    void updateImuVelocity(const Prediction& prediction, const Registration& r, const SlamFix& fix);
    void coast(const ScanInput& input, const Pose2D& prior, int matched, SlamFix& fix);
    void adopt(const ScanInput& input, const Pose2D& prior, const Pose2D& est);
    void updateMap(const ScanInput& input, const Prediction& prediction, SlamFix& fix);
    void alignFrame(double d);
    void pruneMap(double height, SlamFix& fix);
    void insertScan(double height, SlamFix& fix);
    void toWorld(const Pose2D& p, double height, const PointCloud& from, PointCloud& out) const;
    SlamFix finish(const ScanInput& input, Clock::time_point start, SlamFix& fix);

    SlamConfig config_;
    VoxelMap map_;
    bool started_ = false;
    Pose2D pose_, previous_pose_;
    double last_heading_ = 0;
    std::optional<Pose2D> last_odometry_;
    Eigen::Vector2d last_prune_ = Eigen::Vector2d::Zero();
    double matched_height_ = 0;  // m, height of the last scan that matched the map
    double sse_ = 0;             // adaptive threshold statistics
    int samples_ = 0;
    int degenerate_run_ = 0;                              // consecutive degenerate fixes
    Eigen::Vector2d velocity_ = Eigen::Vector2d::Zero();  // m per scan, body frame of pose_
    double heading_offset_ = 0;  // rad, scan yaw − heading input, smoothed (step 3)
    // The accelerometer prior's velocity (step 3): m/s, world frame; valid while every scan
    // since it was set carried a velocity change (else it restarts from velocity_).
    Eigen::Vector2d imu_velocity_ = Eigen::Vector2d::Zero();
    bool imu_velocity_valid_ = false;
    // imu_filter: the covariance of (x, y, vx, vy, bx, by); b is the accelerometer's horizontal
    // bias (m/s², body frame), kept across restarts of the velocity: it belongs to the sensor.
    Eigen::Matrix<double, 6, 6> imu_cov_ = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Vector2d accel_bias_ = Eigen::Vector2d::Zero();
    bool accel_bias_started_ = false;
    double imu_yaw_var_ = 0;  // rad², imu_filter: yaw
    double frame_sum_ = 0;    // rad, Σ (heading input − yaw) for frame_heading_scans
    int frame_count_ = 0;     // fixes summed; -1 once the frame was re-aligned
    std::optional<ImuVelocity> last_imu_;  // the previous scan's ScanInput::imu_velocity
    double last_t_ = 0;                    // s, the previous scan's time
    // Per-scan working buffers, kept to avoid allocating on every scan.
    PointCloud body_, level_, src_, reg_, world_;
    std::vector<Match> matches_;
    std::vector<std::uint64_t> cells_;  // decimation scratch
};

// Decimation: the first point in every cell of `voxel` m (order kept).
PointCloud voxelDownsample(const PointCloud& points, double voxel);

}  // namespace kestrel::slam
