#include "postprocess_pcl.h"

#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/surface/mls.h>

#include <algorithm>
#include <cctype>

namespace kestrel::tool {

namespace {

std::string lowerExtension(const std::string& path) {
    const auto dot = path.rfind('.');
    if (dot == std::string::npos) return {};
    std::string ext = path.substr(dot);
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

// Steps 4 of postprocess.h: StatisticalOutlierRemoval, then VoxelGrid.
pcl::PointCloud<pcl::PointXYZ> filtered(const slam::PointCloud& points, const DenseFilter& filter,
                                        DenseResult& result) {
    pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
    cloud->reserve(points.size());
    for (const auto& p : points)
        cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));

    pcl::PointCloud<pcl::PointXYZ>::Ptr inliers(new pcl::PointCloud<pcl::PointXYZ>);
    if (filter.sor_k > 0 && cloud->size() > static_cast<std::size_t>(filter.sor_k)) {
        pcl::StatisticalOutlierRemoval<pcl::PointXYZ> sor;
        sor.setInputCloud(cloud);
        sor.setMeanK(filter.sor_k);
        sor.setStddevMulThresh(filter.sor_std);
        sor.filter(*inliers);
    } else {
        *inliers = *cloud;
    }
    result.after_outliers = inliers->size();

    auto voxelise = [&](const pcl::PointCloud<pcl::PointXYZ>::Ptr& in,
                        pcl::PointCloud<pcl::PointXYZ>& out) {
        if (filter.voxel > 0) {
            pcl::VoxelGrid<pcl::PointXYZ> grid;
            grid.setInputCloud(in);
            const float leaf = static_cast<float>(filter.voxel);
            grid.setLeafSize(leaf, leaf, leaf);
            grid.filter(out);
        } else {
            out = *in;
        }
    };
    pcl::PointCloud<pcl::PointXYZ> out;
    if (filter.smooth > 0) {
        pcl::PointCloud<pcl::PointXYZ>::Ptr thinned(new pcl::PointCloud<pcl::PointXYZ>);
        voxelise(inliers, *thinned);
        pcl::PointCloud<pcl::PointXYZ>::Ptr smoothed(new pcl::PointCloud<pcl::PointXYZ>);
        pcl::MovingLeastSquares<pcl::PointXYZ, pcl::PointXYZ> mls;
        mls.setInputCloud(thinned);
        mls.setSearchMethod(
            pcl::search::KdTree<pcl::PointXYZ>::Ptr(new pcl::search::KdTree<pcl::PointXYZ>));
        mls.setSearchRadius(filter.smooth);
        mls.setPolynomialOrder(2);
        mls.setComputeNormals(false);
        mls.process(*smoothed);
        voxelise(smoothed, out);
    } else {
        voxelise(inliers, out);
    }
    result.after_voxel = out.size();
    out.width = static_cast<std::uint32_t>(out.size());
    out.height = 1;
    out.is_dense = true;
    return out;
}

}  // namespace

slam::PointCloud filterDense(const slam::PointCloud& points, const DenseFilter& filter,
                             DenseResult& result) {
    const pcl::PointCloud<pcl::PointXYZ> out = filtered(points, filter, result);
    slam::PointCloud kept;
    kept.reserve(out.size());
    for (const auto& p : out.points)
        kept.emplace_back(p.x, p.y, p.z);
    return kept;
}

bool filterAndWrite(const slam::PointCloud& points, const DenseFilter& filter,
                    const std::string& path, DenseResult& result, std::string* error) {
    const std::string ext = lowerExtension(path);
    if (ext != ".ply" && ext != ".pcd") {
        if (error) *error = path + ": the output must end in .ply or .pcd";
        return false;
    }
    const pcl::PointCloud<pcl::PointXYZ> out = filtered(points, filter, result);
    if (out.empty()) {
        if (error) *error = path + ": no points left to write";
        return false;
    }
    // PLY without PCL's "camera" element, which other readers do not expect.
    const int rc = ext == ".ply" ? pcl::PLYWriter().write(path, out, true, false)
                                 : pcl::io::savePCDFileBinary(path, out);
    if (rc != 0) {
        if (error) *error = path + ": PCL could not write the file";
        return false;
    }
    return true;
}

}  // namespace kestrel::tool
