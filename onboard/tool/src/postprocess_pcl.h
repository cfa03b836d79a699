// postprocess's PCL half (kestrel_tool_pcl): outlier removal, voxel filtering, smoothing onto the
// surface, PLY/PCD output.
#pragma once

#include <cstddef>
#include <string>

#include "kestrel/slam/projection.h"

namespace kestrel::tool {

struct DenseFilter {
    int sor_k = 20;        // StatisticalOutlierRemoval: neighbours per point
    double sor_std = 2.0;  // remove points whose mean distance is beyond mean + sor_std·σ
    double voxel = 0.02;   // m, VoxelGrid leaf (0 = none)
    // m, search radius of the moving-least-squares smoothing (PCL MovingLeastSquares, 2nd-order
    // polynomial) that moves each point onto the surface fitted to its neighbours; 0 = none.
    // Why: a LiDAR return is off its surface by its range noise (the UTM-30LX's datasheet: 3 cm
    // to 10 m, 5 cm beyond), and a voxel grid only thins the noisy slab, it does not average
    // across it. The radius must be several times that noise for the fit to see a surface (a
    // 10 cm disc is 3-4 sigma wide) and small against the objects (corners within it are
    // rounded).
    double smooth = 0.1;
};

struct DenseResult {
    std::size_t after_outliers = 0, after_voxel = 0;  // after_voxel: the points written
};

// Filters `points` (world frame, m): outlier removal, voxel grid, smoothing, the voxel grid again
// (the smoothed points of one patch of surface coincide); the points kept.
slam::PointCloud filterDense(const slam::PointCloud& points, const DenseFilter& filter,
                             DenseResult& result);

// Filters `points` (world frame, m) as filterDense and writes them to `path` (.ply or .pcd,
// binary). False with *error ("PATH: reason") when the extension is neither or the writer fails.
bool filterAndWrite(const slam::PointCloud& points, const DenseFilter& filter,
                    const std::string& path, DenseResult& result, std::string* error);

}  // namespace kestrel::tool
