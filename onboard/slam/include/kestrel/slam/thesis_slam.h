// Mode `thesis`: the seed's SLAM algorithm (thesis §5.4.3, Appendix B: AlignmentThread.java and
// ICPFlann.java), reproduced rule for rule as the reference baseline. Per scan:
//   1. every point_step-th beam, projected with roll, pitch AND heading from the orientation
//      sensor (the ICP never rotates) and the height input in z;
//   2. start from the last absolute translation plus the previous scan's last increment
//      (ICPFlann.sett() adds to t, it does not set it);
//   3. `iterations` times: nearest neighbours in the world cloud (FLANN randomised kd-tree,
//      kdtree_trees trees, kdtree_checks checks), t = mean(matches) − mean(scan), t.z = 0; move the
//      scan by t; if the accumulated translation (before this step) has moved more than max_jump
//      from where this scan started, roll back and skip the scan; accumulate t;
//   4. error = mean ||s_i − (w_i + t)||² (squared, t = the increment of that iteration) after the
//      first iteration ("before") and after the last ("after"); skip the scan when after/before
//      < 0 or > max_error_ratio — the seed keeps the accumulated translation in that case;
//   5. an accepted scan is moved by the last increment once more (the seed's applytransform()
//      before updateLidarXYZ) and, after insert_lateral m of x-y or insert_height m of height
//      movement since the last insertion, appended to the world cloud; the kd-tree is rebuilt.
// No motion prior besides the heading: ScanInput::odometry is ignored. No covariance (NaN).
#pragma once

#include <memory>

#include "kestrel/slam/slam.h"

namespace kestrel::slam {

class ThesisSlam final : public SlamEngine {
  public:
    explicit ThesisSlam(SlamConfig config);
    ~ThesisSlam() override;
    std::string_view mode() const override { return "thesis"; }
    SlamFix process(const ScanInput& input) override;
    std::size_t mapSize() const override;
    PointCloud mapPoints() const override;
    std::size_t mapBytes() const override;  // the world cloud + FLANN's usedMemory()
    void reset() override;

  private:
    struct Index;
    SlamConfig config_;
    std::vector<float> world_;  // x, y, z per point
    std::unique_ptr<Index> index_;
    Eigen::Vector3d abs_t_ = Eigen::Vector3d::Zero();  // the seed's absolutet
    Eigen::Vector3d t_ = Eigen::Vector3d::Zero();      // the seed's t (last increment)
    Eigen::Vector2d last_insert_xy_ = Eigen::Vector2d::Zero();
    double last_insert_height_ = 0;
    bool has_world_ = false;
};

}  // namespace kestrel::slam
