#include "bench_slam_pcl_icp.h"

#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/icp.h>
#include <pcl/search/kdtree.h>

#include <chrono>
#include <cmath>

namespace kestrel::tool {

namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

class PclIcpSlam final : public slam::SlamEngine {
  public:
    explicit PclIcpSlam(const slam::SlamConfig& config) : config_(config) {
        icp_.setMaxCorrespondenceDistance(kMaxCorrespondence);
        icp_.setMaximumIterations(kIterations);
        icp_.setTransformationEpsilon(kTranslationEpsilon * kTranslationEpsilon);
        icp_.setEuclideanFitnessEpsilon(kFitnessEpsilon);
        leaf_ = static_cast<float>(config_.kestrel.scan_voxel);
        reset();
    }
    std::string_view mode() const override { return "pcl_icp"; }
    std::size_t mapSize() const override { return map_->size(); }
    slam::PointCloud mapPoints() const override {
        slam::PointCloud out;
        out.reserve(map_->size());
        for (const auto& p : *map_)
            out.emplace_back(p.x, p.y, p.z);
        return out;
    }
    // The cloud's storage; PCL's kd-tree has no memory query and is not counted.
    std::size_t mapBytes() const override {
        return map_->points.capacity() * sizeof(pcl::PointXYZ);
    }
    void reset() override {
        map_.reset(new Cloud);
        started_ = false;
        pose_ = previous_ = {};
        last_heading_ = 0;
        last_insert_xy_.setZero();
        last_insert_height_ = 0;
    }

    slam::SlamFix process(const slam::ScanInput& input) override {
        const auto start = std::chrono::steady_clock::now();
        const auto ms_since = [](auto t0) {
            return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count();
        };
        slam::SlamFix fix;
        fix.t = input.t;
        fix.z = input.height;
        const slam::PointCloud body = input.body_points.empty()
                                          ? slam::scanToBody(input.scan, config_.projection)
                                          : input.body_points;
        const slam::PointCloud level = slam::levelPoints(body, input.roll, input.pitch);
        Cloud::Ptr full(new Cloud);
        full->reserve(level.size());
        for (const auto& p : level)
            full->push_back({p.x(), p.y(), p.z()});
        Cloud::Ptr scan(new Cloud);
        downsample(full, *scan);
        fix.scan_points = static_cast<int>(scan->size());

        const auto placed = [&](const slam::Pose2D& p) {  // the 4×4 guess ICP takes
            Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
            const float c = static_cast<float>(std::cos(p.yaw));
            const float s = static_cast<float>(std::sin(p.yaw));
            m(0, 0) = c;
            m(0, 1) = -s;
            m(1, 0) = s;
            m(1, 1) = c;
            m(0, 3) = static_cast<float>(p.x);
            m(1, 3) = static_cast<float>(p.y);
            m(2, 3) = static_cast<float>(input.height);
            return m;
        };
        const auto insert = [&](const slam::Pose2D& p) {
            const auto t0 = std::chrono::steady_clock::now();
            const float c = static_cast<float>(std::cos(p.yaw));
            const float s = static_cast<float>(std::sin(p.yaw));
            const float tx = static_cast<float>(p.x), ty = static_cast<float>(p.y);
            const float tz = static_cast<float>(input.height);
            for (const auto& q : *scan)
                map_->push_back(
                    pcl::PointXYZ(c * q.x - s * q.y + tx, s * q.x + c * q.y + ty, q.z + tz));
            // One point per voxel in the map too, as the scan: re-seen walls do not pile up.
            Cloud::Ptr thinned(new Cloud);
            downsample(map_, *thinned);
            map_ = thinned;
            // Build the target kd-tree here, so that its cost counts as insertion (ICP would
            // otherwise rebuild it lazily in the next align()).
            auto tree = std::make_shared<pcl::search::KdTree<pcl::PointXYZ>>();
            tree->setInputCloud(map_);
            icp_.setInputTarget(map_);
            icp_.setSearchMethodTarget(tree, true);
            last_insert_xy_ = Eigen::Vector2d(p.x, p.y);
            last_insert_height_ = input.height;
            fix.inserted = true;
            fix.insert_ms = ms_since(t0);
        };
        const auto finish = [&] {
            fix.x = pose_.x;
            fix.y = pose_.y;
            fix.yaw = pose_.yaw;
            fix.map_points = map_->size();
            last_heading_ = input.heading;
            fix.time_ms = ms_since(start);
            return fix;
        };
        if (scan->empty()) return finish();
        if (!started_) {
            pose_ = previous_ = {0, 0, input.heading};
            insert(pose_);
            started_ = true;
            fix.accepted = true;
            return finish();
        }

        const slam::Pose2D velocity = slam::between(previous_, pose_);
        slam::Pose2D prior = slam::compose(pose_, {velocity.x, velocity.y, 0.0});
        prior.yaw = slam::wrapAngle(pose_.yaw + (input.heading - last_heading_));
        icp_.setInputSource(scan);
        Cloud aligned;
        icp_.align(aligned, placed(prior));
        previous_ = pose_;
        fix.correspondences = static_cast<int>(scan->size());
        if (!icp_.hasConverged()) {
            pose_ = prior;
            return finish();
        }
        const Eigen::Matrix4f m = icp_.getFinalTransformation();
        pose_ = {m(0, 3), m(1, 3), std::atan2(m(1, 0), m(0, 0))};
        fix.accepted = true;
        const Eigen::Vector2d xy(pose_.x, pose_.y);
        if ((xy - last_insert_xy_).norm() > config_.thesis.insert_lateral ||
            std::abs(input.height - last_insert_height_) > config_.thesis.insert_height)
            insert(pose_);
        return finish();
    }

  private:
    static constexpr double kMaxCorrespondence = 0.5;    // m
    static constexpr int kIterations = 30;               //
    static constexpr double kTranslationEpsilon = 1e-3;  // m between two iterations: converged
    static constexpr double kFitnessEpsilon = 1e-6;      // m², change of the mean squared error

    void downsample(const Cloud::Ptr& in, Cloud& out) const {
        pcl::VoxelGrid<pcl::PointXYZ> grid;
        grid.setLeafSize(leaf_, leaf_, leaf_);
        grid.setInputCloud(in);
        grid.filter(out);
    }

    slam::SlamConfig config_;
    float leaf_ = 0.05f;
    Cloud::Ptr map_;
    pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> icp_;
    bool started_ = false;
    slam::Pose2D pose_, previous_;
    double last_heading_ = 0;
    Eigen::Vector2d last_insert_xy_ = Eigen::Vector2d::Zero();
    double last_insert_height_ = 0;
};

}  // namespace

std::unique_ptr<slam::SlamEngine> makePclIcpSlam(const slam::SlamConfig& config) {
    return std::make_unique<PclIcpSlam>(config);
}

}  // namespace kestrel::tool
