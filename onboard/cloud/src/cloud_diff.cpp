#include "kestrel/cloud/cloud_diff.h"

#include <pcl/common/transforms.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/octree/octree_pointcloud_changedetector.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/icp.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

namespace kestrel::cloud {

namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

Cloud::Ptr toPcl(const Points& pts) {
    auto c = std::make_shared<Cloud>();
    c->resize(pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i)
        (*c)[i] = pcl::PointXYZ(pts[i][0], pts[i][1], pts[i][2]);
    c->width = static_cast<std::uint32_t>(pts.size());
    c->height = 1;
    return c;
}

Cloud::Ptr voxelFilter(const Cloud::Ptr& in, double leaf) {
    auto out = std::make_shared<Cloud>();
    pcl::VoxelGrid<pcl::PointXYZ> grid;
    grid.setInputCloud(in);
    const float l = static_cast<float>(leaf);
    grid.setLeafSize(l, l, l);
    grid.filter(*out);
    return out;
}

Eigen::Vector3d centroid(const Cloud& c) {
    Eigen::Vector3d s = Eigen::Vector3d::Zero();
    for (const auto& p : c.points)
        s += p.getVector3fMap().cast<double>();
    return c.empty() ? s : Eigen::Vector3d(s / static_cast<double>(c.size()));
}

struct Alignment {
    Eigen::Matrix4f transform = Eigen::Matrix4f::Identity();
    double fitness = std::numeric_limits<double>::infinity();
    bool converged = false;
};

Alignment icp(const Cloud::Ptr& a, const Cloud::Ptr& b, const Eigen::Matrix4f& guess,
              double max_corr, int iterations) {
    pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> reg;
    reg.setInputSource(b);
    reg.setInputTarget(a);
    reg.setMaxCorrespondenceDistance(max_corr);
    reg.setMaximumIterations(iterations);
    reg.setTransformationEpsilon(1e-10);
    reg.setEuclideanFitnessEpsilon(1e-10);
    Cloud aligned;
    reg.align(aligned, guess);
    Alignment out;
    out.transform = reg.getFinalTransformation();
    out.converged = reg.hasConverged();
    out.fitness = reg.getFitnessScore(max_corr);
    return out;
}

// A start whose coarse alignment puts this share of B within tolerance of A is taken without
// trying the others (changes between inspections are a small part of a building).
constexpr double kGoodInliers = 0.8;

// Share of `b`'s points, moved by `t`, that have a point of the tree's cloud within `tol`.
double inlierFraction(const pcl::KdTreeFLANN<pcl::PointXYZ>& tree, const Cloud& b,
                      const Eigen::Matrix4f& t, double tol) {
    if (b.empty()) return 0;
    std::vector<int> idx(1);
    std::vector<float> d2(1);
    std::size_t in = 0;
    const float t2 = static_cast<float>(tol * tol);
    for (const auto& p : b.points) {
        const Eigen::Vector4f q = t * Eigen::Vector4f(p.x, p.y, p.z, 1);
        if (tree.nearestKSearch(pcl::PointXYZ(q.x(), q.y(), q.z()), 1, idx, d2) > 0 && d2[0] <= t2)
            ++in;
    }
    return static_cast<double>(in) / static_cast<double>(b.size());
}

// Indices of `query` points with no `reference` point within `threshold`: octree change
// detection proposes (voxels occupied by query only), the kd-tree confirms.
std::vector<int> absentFrom(const Cloud::Ptr& reference, const Cloud::Ptr& query,
                            double threshold) {
    pcl::octree::OctreePointCloudChangeDetector<pcl::PointXYZ> octree(threshold);
    octree.setInputCloud(reference);
    octree.addPointsFromInputCloud();
    octree.switchBuffers();
    octree.setInputCloud(query);
    octree.addPointsFromInputCloud();
    std::vector<int> candidates;
    octree.getPointIndicesFromNewVoxels(candidates);

    pcl::KdTreeFLANN<pcl::PointXYZ> tree;
    tree.setInputCloud(reference);
    std::vector<int> idx(1);
    std::vector<float> d2(1);
    std::vector<int> out;
    const double t2 = threshold * threshold;
    for (int i : candidates) {
        if (tree.nearestKSearch((*query)[static_cast<std::size_t>(i)], 1, idx, d2) < 1 ||
            d2[0] > t2)
            out.push_back(i);
    }
    std::sort(out.begin(), out.end());
    return out;
}

void cluster(const Cloud::Ptr& pts, ChangeKind kind, const DiffConfig& cfg,
             std::vector<ChangeCluster>& out) {
    if (pts->empty()) return;
    auto tree = std::make_shared<pcl::search::KdTree<pcl::PointXYZ>>();
    tree->setInputCloud(pts);
    pcl::EuclideanClusterExtraction<pcl::PointXYZ> ec;
    const double tol = cfg.cluster_tolerance_m > 0 ? cfg.cluster_tolerance_m : 3 * cfg.threshold_m;
    ec.setClusterTolerance(tol);
    ec.setMinClusterSize(std::max(1, cfg.min_cluster_points));
    ec.setMaxClusterSize(std::numeric_limits<int>::max());
    ec.setSearchMethod(tree);
    ec.setInputCloud(pts);
    std::vector<pcl::PointIndices> groups;
    ec.extract(groups);
    for (const auto& g : groups) {
        ChangeCluster c;
        c.kind = kind;
        c.points = g.indices.size();
        c.min = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
        c.max = -c.min;
        for (int i : g.indices) {
            const Eigen::Vector3d p =
                (*pts)[static_cast<std::size_t>(i)].getVector3fMap().cast<double>();
            c.centroid += p;
            c.min = c.min.cwiseMin(p);
            c.max = c.max.cwiseMax(p);
        }
        c.centroid /= static_cast<double>(c.points);
        out.push_back(c);
    }
}

Points fromPcl(const Cloud& c, const std::vector<int>& indices) {
    Points out;
    out.reserve(indices.size());
    for (int i : indices) {
        const auto& p = c[static_cast<std::size_t>(i)];
        out.push_back({p.x, p.y, p.z});
    }
    return out;
}

}  // namespace

const char* toString(ChangeKind kind) {
    switch (kind) {
        case ChangeKind::Appeared:
            return "appeared";
        case ChangeKind::Disappeared:
            return "disappeared";
        case ChangeKind::NotObserved:
            return "not_observed";
    }
    return "?";
}

Eigen::Matrix4d manualAlignment(double x, double y, double z, double yaw_rad) {
    const Eigen::Affine3d t =
        Eigen::Translation3d(x, y, z) * Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ());
    return t.matrix();
}

std::optional<Eigen::Matrix4d> alignmentFromPointPairs(const std::vector<PointPair>& pairs,
                                                       std::string* error) {
    auto fail = [&](const std::string& why) -> std::optional<Eigen::Matrix4d> {
        if (error) *error = why;
        return std::nullopt;
    };
    if (pairs.size() < 3)
        return fail("at least 3 point pairs are needed (" + std::to_string(pairs.size()) +
                    " given)");
    const auto n = static_cast<Eigen::Index>(pairs.size());
    Eigen::Matrix3Xd src(3, n), dst(3, n);
    for (Eigen::Index i = 0; i < n; ++i) {
        const PointPair& p = pairs[static_cast<std::size_t>(i)];
        if (!p.a.allFinite() || !p.b.allFinite()) return fail("a point pair is not finite");
        src.col(i) = p.b;
        dst.col(i) = p.a;
    }
    // Collinear (or coincident) points fix no turn about their line: the second singular value
    // of the centred points is then ~0. 1 cm of spread is the least that a pick can mean.
    for (const Eigen::Matrix3Xd* m : {&src, &dst}) {
        const Eigen::Matrix3Xd centred = m->colwise() - m->rowwise().mean();
        const Eigen::Vector3d sv = Eigen::JacobiSVD<Eigen::Matrix3Xd>(centred).singularValues();
        if (sv(1) < 0.01) return fail("the picked points lie on one line: pick three spread out");
    }
    return Eigen::Matrix4d(Eigen::umeyama(src, dst, false));
}

const char* toString(DiffStage stage) {
    switch (stage) {
        case DiffStage::Align:
            return "align";
        case DiffStage::Refine:
            return "refine";
        case DiffStage::Detect:
            return "detect";
        case DiffStage::Visibility:
            return "visibility";
        case DiffStage::Cluster:
            return "cluster";
    }
    return "?";
}

namespace {

// Each candidate asked of the other flight's map: free there → kept as a change, a return there →
// dropped (the same surface), never looked at → moved to `unobserved`.
std::size_t sortByVisibility(Points& candidates, const VisibilityMap& other, Points& unobserved) {
    Points changes;
    std::size_t same_surface = 0;
    for (const Point& p : candidates) {
        switch (other.classify(Eigen::Vector3f(p[0], p[1], p[2]))) {
            case Visibility::Free:
                changes.push_back(p);
                break;
            case Visibility::Occupied:
                ++same_surface;
                break;
            case Visibility::Unknown:
                unobserved.push_back(p);
                break;
        }
    }
    candidates = std::move(changes);
    return same_surface;
}

std::optional<DiffResult> diffImpl(const Points& a_pts, const Sweeps* a_sweeps, const Points& b_pts,
                                   const Sweeps* b_sweeps, const DiffConfig& cfg,
                                   std::string* error, const DiffStageCallback& on_stage) {
    auto stage = [&](DiffStage s) {
        if (on_stage) on_stage(s);
    };
    auto fail = [&](const char* why) -> std::optional<DiffResult> {
        if (error) *error = why;
        return std::nullopt;
    };
    if (a_pts.empty() || b_pts.empty()) return fail("both clouds need points");
    if (!(cfg.threshold_m > 0)) return fail("the threshold must be positive");

    const Cloud::Ptr a = toPcl(a_pts);
    const Cloud::Ptr b = toPcl(b_pts);
    DiffResult result;
    if (cfg.align) {
        stage(DiffStage::Align);
        // Starts are tried on a coarse copy (twice the ICP voxel), scored by how many of B's
        // points land within the tolerance of A; the best is refined on the finer copy.
        const double coarse_voxel = 2 * cfg.icp_voxel_m;
        const Cloud::Ptr a_coarse = voxelFilter(a, coarse_voxel);
        const Cloud::Ptr b_coarse = voxelFilter(b, coarse_voxel);
        pcl::KdTreeFLANN<pcl::PointXYZ> a_tree;
        a_tree.setInputCloud(a_coarse);
        const double inlier_m = std::max(cfg.threshold_m, coarse_voxel);
        const Eigen::Vector3d ca = centroid(*a_coarse), cb = centroid(*b_coarse);
        Alignment best;
        if (cfg.initial) {
            // The operator's start replaces the search.
            best = icp(a_coarse, b_coarse, cfg.initial->cast<float>(), cfg.icp_max_correspondence_m,
                       cfg.icp_iterations / 2);
        } else {
            double best_inliers = -1;
            for (const bool centre : {false, true}) {
                for (const int quarter : {0, 1, 3, 2}) {
                    // Start: turn B about its centroid (or the origin) by quarter·90°, then
                    // shift.
                    const Eigen::Vector3d pivot = centre ? cb : Eigen::Vector3d::Zero();
                    const Eigen::Vector3d target = centre ? ca : Eigen::Vector3d::Zero();
                    const Eigen::Affine3d start = Eigen::Translation3d(target) *
                                                  Eigen::AngleAxisd(quarter * std::numbers::pi / 2,
                                                                    Eigen::Vector3d::UnitZ()) *
                                                  Eigen::Translation3d(-pivot);
                    const Alignment coarse =
                        icp(a_coarse, b_coarse, start.matrix().cast<float>(),
                            cfg.icp_max_correspondence_m, cfg.icp_iterations / 2);
                    const double inliers =
                        inlierFraction(a_tree, *b_coarse, coarse.transform, inlier_m);
                    if (inliers > best_inliers) {
                        best_inliers = inliers;
                        best = coarse;
                    }
                    if (best_inliers >= kGoodInliers) break;
                }
                if (best_inliers >= kGoodInliers) break;
            }
        }
        stage(DiffStage::Refine);
        const Cloud::Ptr a_fine = voxelFilter(a, cfg.icp_voxel_m);
        const Cloud::Ptr b_fine = voxelFilter(b, cfg.icp_voxel_m);
        const Alignment fine =
            icp(a_fine, b_fine, best.transform, std::max(3 * cfg.threshold_m, 2 * cfg.icp_voxel_m),
                cfg.icp_iterations);
        result.b_to_a = fine.transform.cast<double>();
        result.fitness_m2 = fine.fitness;
        result.converged = fine.converged;
    }
    stage(DiffStage::Detect);
    auto b_aligned = std::make_shared<Cloud>();
    pcl::transformPointCloud(*b, *b_aligned, result.b_to_a.cast<float>().eval());

    const std::vector<int> appeared = absentFrom(a, b_aligned, cfg.threshold_m);
    const std::vector<int> disappeared = absentFrom(b_aligned, a, cfg.threshold_m);
    result.appeared = fromPcl(*b_aligned, appeared);
    result.disappeared = fromPcl(*a, disappeared);
    if (a_sweeps && b_sweeps) {
        // Each flight's beams in A's frame; an appeared point (B's) is asked of A's map, a
        // disappeared one (A's) of B's.
        stage(DiffStage::Visibility);
        VisibilityMap seen_by_a(cfg.visibility), seen_by_b(cfg.visibility);
        for (const Sweep& s : *a_sweeps)
            seen_by_a.insert(s);
        for (const Sweep& s : *b_sweeps)
            seen_by_b.insert(s, result.b_to_a);
        result.same_surface_points =
            sortByVisibility(result.appeared, seen_by_a, result.not_observed) +
            sortByVisibility(result.disappeared, seen_by_b, result.not_observed);
        result.visibility_checked = true;
    }
    stage(DiffStage::Cluster);
    cluster(toPcl(result.appeared), ChangeKind::Appeared, cfg, result.clusters);
    cluster(toPcl(result.disappeared), ChangeKind::Disappeared, cfg, result.clusters);
    if (result.visibility_checked)
        cluster(toPcl(result.not_observed), ChangeKind::NotObserved, cfg, result.clusters);
    std::stable_sort(
        result.clusters.begin(), result.clusters.end(),
        [](const ChangeCluster& x, const ChangeCluster& y) { return x.points > y.points; });
    result.moves = findMoves(result.clusters, cfg.threshold_m);
    return result;
}

}  // namespace

std::optional<DiffResult> diffClouds(const Points& a, const Points& b, const DiffConfig& config,
                                     std::string* error, const DiffStageCallback& on_stage) {
    return diffImpl(a, nullptr, b, nullptr, config, error, on_stage);
}

std::optional<DiffResult> diffFlights(const Points& a, const Sweeps& a_sweeps, const Points& b,
                                      const Sweeps& b_sweeps, const DiffConfig& config,
                                      std::string* error, const DiffStageCallback& on_stage) {
    if (a_sweeps.empty() || b_sweeps.empty()) {
        if (error) *error = "both flights need LiDAR sweeps";
        return std::nullopt;
    }
    if (!(config.visibility.voxel_m > 0)) {
        if (error) *error = "the visibility voxel must be positive";
        return std::nullopt;
    }
    return diffImpl(a, &a_sweeps, b, &b_sweeps, config, error, on_stage);
}

}  // namespace kestrel::cloud
