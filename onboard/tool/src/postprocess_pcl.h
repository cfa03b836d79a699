// postprocess's PCL half (kestrel_tool_pcl): outlier removal, voxel filtering, PLY/PCD output.
#pragma once

#include <cstddef>
#include <string>

#include "kestrel/slam/projection.h"

namespace kestrel::tool {

struct DenseFilter {
    int sor_k = 20;        // StatisticalOutlierRemoval: neighbours per point
    double sor_std = 2.0;  // remove points whose mean distance is beyond mean + sor_std·σ
    double voxel = 0.02;   // m, VoxelGrid leaf (0 = none)
};

struct DenseResult {
    std::size_t after_outliers = 0, after_voxel = 0;
};

// Filters `points` (world frame, m): outlier removal, then the voxel grid; the points kept.
slam::PointCloud filterDense(const slam::PointCloud& points, const DenseFilter& filter,
                             DenseResult& result);

// Filters `points` (world frame, m) as filterDense and writes them to `path` (.ply or .pcd,
// binary). False with *error ("PATH: reason") when the extension is neither or the writer fails.
bool filterAndWrite(const slam::PointCloud& points, const DenseFilter& filter,
                    const std::string& path, DenseResult& result, std::string* error);

}  // namespace kestrel::tool
