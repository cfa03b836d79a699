// kestrel-tool postprocess LOG -o FILE.ply|FILE.pcd [--voxel m] [--sor-k N] [--sor-std S]
// [--smooth m] [--progress]: the dense inspection cloud of a logged flight (issue 4 §4). --progress prints
// `progress DONE TOTAL` before each sweep and `stage filter` before step 4, flushed, on stdout —
// the station's post-processing progress bar (app/include/kestrel/station/inspector/tool_job.h).
//   1. read the black-box log (kestrel/protocol/blackbox/log_reader.h): every LiDAR sweep, the
//      orientation sensor's attitude (latest sample at or before the sweep) and the height the
//      live SLAM used for it (its slam_fix record's z, same t);
//   2. re-run the kestrel engine with every point: no scan decimation (scan_voxel 0), a map that
//      keeps up to 64 points per voxel 1 cm apart, and exact k-nearest neighbours within the
//      threshold (the voxel map's search is exhaustive over the voxels the ball touches);
//   3. every return of every accepted sweep, at the re-estimated pose (with the LiDAR mount the
//      log's header recorded), joins the cloud — steps 1-3 are flight_reprocess.h, shared with
//      diff;
//   4. PCL StatisticalOutlierRemoval (k neighbours, std multiplier), then VoxelGrid (--voxel),
//      then MovingLeastSquares (--smooth radius, 2nd order: every point onto the surface fitted
//      to its neighbours, against the range noise) and VoxelGrid again;
//   5. write PLY (binary) or PCD (binary) with PCL's writers, by the output's extension.
// Prints the counts at each stage. The filters and writers are postprocess_pcl.h (PCL stays in
// kestrel_tool_pcl).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace kestrel::tool {

int runPostprocess(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
std::string postprocessUsage();  // generated from its options (command_line.h)

}  // namespace kestrel::tool
