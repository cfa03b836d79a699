// kestrel-tool postprocess: see postprocess.h.
#include "postprocess.h"

#include <algorithm>
#include <ostream>

#include "command_line.h"
#include "flight_reprocess.h"
#include "postprocess_pcl.h"

namespace kestrel::tool {

namespace {

struct PostprocessArguments {
    std::string log_path, output;
    DenseFilter filter;
    bool progress = false;
};

std::unique_ptr<CLI::App> postprocessApp(PostprocessArguments& a) {
    auto app = commandApp(
        "postprocess",
        "Dense post-processing of a black-box log (kestrel-onboard --blackbox DIR): re-runs the\n"
        "kestrel SLAM engine over every logged LiDAR sweep with every point and exact nearest\n"
        "neighbours, puts every return at its re-estimated pose, removes outliers (PCL\n"
        "StatisticalOutlierRemoval), thins the cloud (PCL VoxelGrid), moves each point onto the\n"
        "surface fitted to its neighbours (PCL MovingLeastSquares), and writes the inspection\n"
        "cloud as binary PLY or PCD (by the extension).\n");
    app->add_option("LOG", a.log_path, "the black-box log (.kbb)")->type_name("FILE")->required();
    app->add_option("-o", a.output, "output, .ply or .pcd")->type_name("FILE")->required();
    app->add_option("--voxel", a.filter.voxel,
                    "VoxelGrid leaf in m (default 0.02; 0 = keep every inlier)")
        ->type_name("M")
        ->check(number([](double m) { return m >= 0; }, "must be >= 0"));
    app->add_option("--sor-k", a.filter.sor_k,
                    "outlier removal: neighbours per point (default 20; 0 = off)")
        ->type_name("N")
        ->check(wholeNumber());
    app->add_option("--sor-std", a.filter.sor_std,
                    "outlier removal: standard deviations (default 2)")
        ->type_name("S")
        ->check(number([](double s) { return s > 0; }, "must be > 0"));
    app->add_option("--smooth", a.filter.smooth,
                    "moving-least-squares radius in m: each point moved onto the surface\n"
                    "fitted to its neighbours, against the range noise (default 0.1; 0 = off)")
        ->type_name("M")
        ->check(number([](double m) { return m >= 0; }, "must be >= 0"));
    app->add_flag("--progress", a.progress,
                  "print `progress DONE TOTAL` (sweeps done so far) before each sweep and\n"
                  "`stage filter` before the filters, on stdout (for a progress bar)");
    return app;
}

}  // namespace

std::string postprocessUsage() {
    PostprocessArguments unused;
    return postprocessApp(unused)->help();
}

int runPostprocess(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    PostprocessArguments a;
    const auto app = postprocessApp(a);
    if (const auto status = parseCommandLine(*app, args, out, err)) return *status;
    const std::string& log_path = a.log_path;
    const std::string& output = a.output;
    const DenseFilter& filter = a.filter;
    const bool progress = a.progress;

    // Steps 1-3 (flight_reprocess.h). Flushed, so that a caller reading the pipe sees each step
    // as it happens.
    std::string error;
    std::vector<std::string> notes;
    const auto flight =
        reprocessFlight(log_path, &notes, &error, [&](std::size_t done, std::size_t total) {
            if (progress) out << "progress " << done << " " << total << std::endl;
        });
    for (const auto& n : notes)
        err << "kestrel-tool postprocess: note: " << n << "\n";
    if (!flight) {
        err << "kestrel-tool postprocess: " << error << "\n";
        return 1;
    }

    // Steps 4-5.
    if (progress) out << "stage filter" << std::endl;
    DenseResult result;
    if (!filterAndWrite(flight->points, filter, output, result, &error)) {
        err << "kestrel-tool postprocess: " << error << "\n";
        return 1;
    }
    out << "postprocess: " << flight->used << " sweeps (" << flight->accepted << " localised), "
        << flight->points.size() << " points, " << result.after_outliers
        << " after outlier removal, " << result.after_voxel << " after the " << filter.voxel
        << " m voxel grid" << (filter.smooth > 0 ? " and the smoothing" : "") << " → " << output
        << " (the dense engine's own map: " << flight->live_points << " points)\n";
    return 0;
}

}  // namespace kestrel::tool
