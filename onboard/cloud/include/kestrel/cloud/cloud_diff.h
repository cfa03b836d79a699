// Comparing two inspections of the same place (issue 8 §5): cloud B (the newer) is aligned onto
// cloud A (the reference) — an automatic initial alignment, then ICP — and the differences beyond
// a threshold are found and grouped:
//   - appeared:    points of B (in A's frame) with no point of A within `threshold_m`;
//   - disappeared: points of A with no point of B (aligned) within `threshold_m`.
// Candidates come from PCL's octree change detector (voxels of `threshold_m` occupied in one cloud
// and not the other), confirmed by an exact nearest-neighbour distance, so a surface sampled
// differently in the two flights does not count as a change. Each set is clustered (Euclidean
// clustering); a moved object shows as one disappeared cluster where it was and one appeared
// cluster where it is now; findMoves (cluster_moves.h) pairs those up by shape.
//
// Automatic initial alignment: candidate starts are identity and "centroid onto centroid", each
// turned by 0°, 90°, 180° and 270° about z (the clouds share the vertical: both are gravity
// aligned); a coarse ICP from each (clouds voxel-filtered to 2·icp_voxel_m), scored by the share
// of B's points that land near A — the best wins, and a start that puts 80 % of B near A ends
// the search. A fine ICP (icp_voxel_m, correspondences within 3·threshold) refines it.
// Quick manual initial alignment (DiffConfig::initial): when the operator gives a rough B→A
// transform — a translation and a yaw (manualAlignment), or three or more picked point pairs
// (alignmentFromPointPairs) — the automatic search is skipped: the coarse ICP starts from it
// and the fine ICP refines as above. For clouds whose offset or turn the automatic starts do not
// cover (e.g. 45° apart, or shifted by more than the coarse ICP's reach).
// Visibility (diffFlights, issue 23 §3): with each flight's LiDAR sweeps (visibility_map.h), a
// candidate is a change only where the other flight's beams crossed its voxel as free space; a
// candidate the other flight never looked at (occluded, out of its coverage) is "not observed",
// and one in a voxel where the other flight has a return is the same surface (dropped). B's sweeps
// are moved with the B→A alignment found on the clouds. Without sweeps (diffClouds) every
// candidate is a change, as it cannot be told what the other flight did not see.
// Units: metres, radians, A's frame. Pure computation, any thread; seconds for ~10⁵ points (and
// seconds per 10⁶ beams cast).
#pragma once

#include <Eigen/Core>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "kestrel/cloud/cloud_io.h"
#include "kestrel/cloud/cluster_moves.h"
#include "kestrel/cloud/visibility_map.h"

namespace kestrel::cloud {

struct DiffConfig {
    double threshold_m = 0.10;              // a change is farther than this from the other cloud
    bool align = true;                      // false: compare as given (clouds already registered)
    double icp_voxel_m = 0.10;              // both clouds are voxel-filtered to this for ICP only
    double icp_max_correspondence_m = 1.0;  // coarse ICP pass; the fine one uses 3·threshold
    int icp_iterations = 60;                // per pass
    double cluster_tolerance_m = 0.0;  // neighbours within this join a cluster; 0: 3·threshold
    int min_cluster_points = 15;       // smaller groups are noise, not reported as clusters
    // Rough B→A transform to start the ICP from instead of the automatic search (align only).
    std::optional<Eigen::Matrix4d> initial;
    VisibilityConfig visibility;  // diffFlights only
};

// B→A as "turn B by yaw_rad about z (anticlockwise seen from above), then shift it by (x, y, z)".
Eigen::Matrix4d manualAlignment(double x, double y, double z, double yaw_rad);

// The rigid B→A transform (rotation + translation, no scale; Eigen's Umeyama least squares) that
// best maps each pair's B point onto its A point. nullopt with *error for fewer than 3 pairs,
// non-finite coordinates, or points (nearly) on one line, which leave the turn undetermined.
struct PointPair {
    Eigen::Vector3d a, b;  // the same feature picked in A and in B
};
std::optional<Eigen::Matrix4d> alignmentFromPointPairs(const std::vector<PointPair>& pairs,
                                                       std::string* error);

// NotObserved (diffFlights only): a candidate of either flight where the other never looked.
enum class ChangeKind { Appeared, Disappeared, NotObserved };
const char* toString(ChangeKind kind);

struct ChangeCluster {
    ChangeKind kind = ChangeKind::Appeared;
    std::size_t points = 0;
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    Eigen::Vector3d min = Eigen::Vector3d::Zero(), max = Eigen::Vector3d::Zero();  // bounds
    Eigen::Vector3d size() const { return max - min; }
};

struct DiffResult {
    Eigen::Matrix4d b_to_a = Eigen::Matrix4d::Identity();  // applied to B
    // ICP's mean squared correspondence distance after alignment; NaN without alignment (not
    // measured: null in `kestrel-tool diff --json`, not 0).
    double fitness_m2 = std::numeric_limits<double>::quiet_NaN();
    bool converged = true;
    Points appeared;     // in A's frame
    Points disappeared;  // in A's frame
    // diffFlights: candidates of A or B the other flight never observed (A's frame); their
    // clusters are NotObserved, never paired into moves. Empty and unchecked for diffClouds.
    Points not_observed;
    bool visibility_checked = false;  // true: diffFlights, the three kinds are meaningful
    // diffFlights: candidates dropped because the other flight has a return in their voxel.
    std::size_t same_surface_points = 0;
    // Clusters, largest first; points in no cluster (noise) stay in appeared / disappeared.
    std::vector<ChangeCluster> clusters;
    // Disappeared/appeared pairs of the same shape: objects that moved (cluster_moves.h).
    std::vector<ClusterMove> moves;
};

// The steps of diffClouds, in order, for a progress report (kestrel-tool diff --progress). Align
// (the initial alignment: the automatic search or the operator's start) and Refine (the fine ICP)
// are skipped when config.align is false; Visibility (casting both flights' beams and classifying
// the candidates) is diffFlights' only.
enum class DiffStage { Align, Refine, Detect, Visibility, Cluster };
inline constexpr int kDiffStages = 4;          // diffClouds
inline constexpr int kDiffStagesWithRays = 5;  // diffFlights
const char* toString(DiffStage stage);
// Called on diffClouds' thread as each stage begins.
using DiffStageCallback = std::function<void(DiffStage)>;

// nullopt with *error for an empty cloud or a non-positive threshold; a failed ICP is not an error
// (converged = false: the differences are then those of the best start found).
std::optional<DiffResult> diffClouds(const Points& a, const Points& b, const DiffConfig& config,
                                     std::string* error, const DiffStageCallback& on_stage = {});

// The same comparison, visibility-aware: `a_sweeps` in A's frame, `b_sweeps` in B's (the frames of
// the clouds `a` and `b`). nullopt with *error as diffClouds, or when a flight has no sweeps.
std::optional<DiffResult> diffFlights(const Points& a, const Sweeps& a_sweeps, const Points& b,
                                      const Sweeps& b_sweeps, const DiffConfig& config,
                                      std::string* error, const DiffStageCallback& on_stage = {});

}  // namespace kestrel::cloud
