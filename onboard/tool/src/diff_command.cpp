#include "diff_command.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <ostream>
#include <string>
#include <utility>

#include "arguments.h"
#include "command_line.h"
#include "flight_reprocess.h"
#include "kestrel/cloud/cloud_diff.h"
#include "kestrel/onboard/json_figure.h"
#include "postprocess_pcl.h"

namespace kestrel::tool {

namespace {

std::string vec(const Eigen::Vector3d& v) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "[%.3f, %.3f, %.3f]", v.x(), v.y(), v.z());
    return buf;
}

// Coordinates to the millimetre (the table's precision); a non-finite one is null.
onboard::Json point(const Eigen::Vector3d& v) {
    return onboard::Json::array(
        {onboard::figure(v.x(), 3), onboard::figure(v.y(), 3), onboard::figure(v.z(), 3)});
}

void printJson(std::ostream& out, const cloud::DiffResult& r) {
    onboard::Json transform = onboard::Json::array();
    for (int i = 0; i < 16; ++i)
        transform.push_back(onboard::figure(r.b_to_a(i / 4, i % 4)));
    onboard::Json clusters = onboard::Json::array();
    for (const auto& c : r.clusters)
        clusters.push_back({{"kind", cloud::toString(c.kind)},
                            {"points", c.points},
                            {"centroid", point(c.centroid)},
                            {"size", point(c.size())},
                            {"min", point(c.min)},
                            {"max", point(c.max)}});
    onboard::Json moves = onboard::Json::array();
    for (const auto& m : r.moves)
        moves.push_back({{"from", m.from}, {"to", m.to}, {"shift", point(m.shift)}});
    const onboard::Json j{
        {"transform", transform},
        {"fitness_m2", onboard::figure(r.fitness_m2)},
        {"converged", r.converged},
        {"appeared_points", r.appeared.size()},
        {"disappeared_points", r.disappeared.size()},
        // Without the flights' rays nothing was checked: null, not 0.
        {"visibility_checked", r.visibility_checked},
        {"not_observed_points",
         r.visibility_checked ? onboard::Json(r.not_observed.size()) : onboard::Json()},
        {"same_surface_points",
         r.visibility_checked ? onboard::Json(r.same_surface_points) : onboard::Json()},
        {"clusters", clusters},
        {"moves", moves}};
    out << onboard::dump(j) << "\n";  // one line, as before
}

void printTable(std::ostream& out, const cloud::DiffResult& r) {
    char buf[200];
    const Eigen::Matrix3d R = r.b_to_a.topLeftCorner<3, 3>();
    const double yaw = std::atan2(R(1, 0), R(0, 0)) * 180 / 3.14159265358979323846;
    char fitness[48] = "n/a (not aligned)";  // NaN: null in the JSON
    if (std::isfinite(r.fitness_m2))
        std::snprintf(fitness, sizeof fitness, "%.4g m^2", r.fitness_m2);
    std::snprintf(buf, sizeof buf, "alignment: B→A translation %s m, yaw %.2f deg, fitness %s%s\n",
                  vec(r.b_to_a.topRightCorner<3, 1>()).c_str(), yaw, fitness,
                  r.converged ? "" : " (ICP did not converge)");
    out << buf;
    if (r.visibility_checked) {
        out << "visibility: checked with both flights' rays; not observed points: "
            << r.not_observed.size() << " (the other flight never looked there), on the same "
            << "surface: " << r.same_surface_points << "\n";
    } else {
        out << "visibility: not checked (clouds only): a surface the other flight never looked "
               "at cannot be told from a change; give the flights' logs (.kbb) for that\n";
    }
    out << "appeared points: " << r.appeared.size()
        << ", disappeared points: " << r.disappeared.size() << ", clusters: " << r.clusters.size()
        << "\n";
    if (r.clusters.empty()) return;
    out << "  #  kind         points  centroid x      y      z (m)   size x     y     z (m)\n";
    for (std::size_t i = 0; i < r.clusters.size(); ++i) {
        const auto& c = r.clusters[i];
        const Eigen::Vector3d s = c.size();
        std::snprintf(buf, sizeof buf, "%3zu  %-12s%7zu  %8.2f %6.2f %6.2f   %6.2f %5.2f %5.2f\n",
                      i + 1, cloud::toString(c.kind), c.points, c.centroid.x(), c.centroid.y(),
                      c.centroid.z(), s.x(), s.y(), s.z());
        out << buf;
    }
    for (const auto& m : r.moves) {
        std::snprintf(buf, sizeof buf, "moved: #%zu -> #%zu by %s m (%.2f m)\n", m.from + 1,
                      m.to + 1, vec(m.shift).c_str(), m.shift.norm());
        out << buf;
    }
}

}  // namespace

namespace {

struct DiffArguments {
    std::string a, b;
    std::vector<std::string> outputs;
    std::string appeared_out, disappeared_out, not_observed_out;
    bool json = false, progress = false;
    cloud::DiffConfig cfg;
};

std::unique_ptr<CLI::App> diffApp(DiffArguments& d) {
    auto app = commandApp(
        "diff",
        "Compares two clouds of the same place from different inspections (PLY, PCD or XYZ). B "
        "is\naligned onto A (automatic initial alignment, then ICP), then every point farther "
        "than the\nthreshold from the other cloud is a change: 'appeared' (in B, not in A) or "
        "'disappeared'\n(in A, not in B), grouped into clusters (Euclidean clustering) with size "
        "and centroid.\nGiven the two flights' black-box logs (.kbb) instead, each cloud is built "
        "as postprocess\nbuilds it and every LiDAR beam is cast from where it left: a change must "
        "then be where\nthe other flight's beams passed through free space; a point the other "
        "flight never looked\nat is 'not_observed' (label 3), not a change. Clouds alone cannot "
        "tell that.\n");
    app->add_option("A", d.a, "the earlier inspection's cloud, or its flight's log (.kbb)")
        ->type_name("CLOUD|LOG")
        ->required();
    app->add_option("B", d.b, "the later one, aligned onto A (a log if A is one)")
        ->type_name("CLOUD|LOG")
        ->required();
    app->add_option("-o,--output", d.outputs,
                    "the differences, .ply or .pcd: x y z label (1 appeared, 2 disappeared,\n"
                    "3 not observed: logs only), in A's frame; repeat -o to write several\n"
                    "files (e.g. both formats)")
        ->type_name("OUT")
        ->expected(1)
        ->allow_extra_args(false)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
        ->required();
    app->add_option("--threshold", d.cfg.threshold_m, "metres (default 0.10)")
        ->type_name("M")
        ->check(number([](double m) { return m > 0; }, "must be positive"));
    app->add_flag_callback(
        "--no-align", [&d] { d.cfg.align = false; },
        "the clouds are already in one frame: compare as given");
    app->add_option_function<std::string>(
           "--init",
           [&d](const std::string& v) {
               std::vector<double> n;
               try {
                   std::size_t from = 0;
                   while (true) {
                       const std::size_t comma = v.find(',', from);
                       n.push_back(parseDouble(v.substr(from, comma - from), "--init"));
                       if (comma == std::string::npos) break;
                       from = comma + 1;
                   }
               } catch (const UsageError& e) {
                   throw CLI::ValidationError(e.what());
               }
               if (n.size() != 4) throw CLI::ValidationError("--init needs X,Y,Z,YAW (4 numbers)");
               d.cfg.initial =
                   cloud::manualAlignment(n[0], n[1], n[2], n[3] * std::numbers::pi / 180);
           },
           "quick manual initial alignment instead of the automatic one: turn B\n"
           "by YAW degrees about z (anticlockwise), then shift it by X,Y,Z metres;\n"
           "ICP refines from there")
        ->type_name("X,Y,Z,YAW");
    app->add_option("--appeared", d.appeared_out,
                    "also write the appeared points alone (.ply or .pcd, same fields as OUT)")
        ->type_name("FILE");
    app->add_option("--disappeared", d.disappeared_out,
                    "also write the disappeared points alone (.ply or .pcd, same fields as OUT)")
        ->type_name("FILE");
    app->add_option("--not-observed", d.not_observed_out,
                    "also write the not observed points alone (logs only; .ply or .pcd)")
        ->type_name("FILE");
    app->add_option("--free-passes", d.cfg.visibility.min_free_passes,
                    "logs only: beams of the other flight that must cross a point's voxel\n"
                    "before it counts as free space (default 3)")
        ->type_name("N")
        ->check(number([](double n) { return n >= 1 && n == std::floor(n); },
                       "must be a whole number >= 1"));
    app->add_flag("--json", d.json,
                  "print one JSON object instead of the table: transform (B to A, 4x4 row\n"
                  "major), fitness_m2, converged, appeared_points, disappeared_points,\n"
                  "visibility_checked, not_observed_points and same_surface_points (null\n"
                  "without logs), clusters [{kind (appeared, disappeared, not_observed),\n"
                  "points, centroid [x,y,z], size [x,y,z], min, max}],\n"
                  "moves [{from, to, shift [x,y,z]}] (indices into clusters: the\n"
                  "disappeared and the appeared cluster of an object that moved)");
    app->add_flag("--progress", d.progress,
                  "before the result, report each step on stdout: 'stage NAME'\n"
                  "(load, align, refine, detect, [visibility: logs only,] cluster, write)\n"
                  "and 'progress DONE TOTAL'");
    return app;
}

bool isLog(const std::string& path) {
    std::string ext = path.size() >= 4 ? path.substr(path.size() - 4) : std::string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext == ".kbb";
}

// One side of the comparison: its cloud and, from a log, its sweeps (same frame).
struct Flight {
    cloud::Points cloud;
    cloud::Sweeps sweeps;
};

std::optional<Flight> loadCloudOnly(const std::string& path, std::string* error) {
    auto c = cloud::loadCloud(path, error);
    if (!c) return std::nullopt;
    return Flight{std::move(*c), {}};
}

// The log re-run as postprocess runs it (flight_reprocess.h), its cloud filtered with
// postprocess's default filter (what `postprocess LOG -o F` writes); the sweeps unfiltered: every
// beam is evidence of where space was free.
std::optional<Flight> loadFlight(const std::string& path, std::ostream& err, std::string* error) {
    std::vector<std::string> notes;
    const auto r = tool::reprocessFlight(path, &notes, error);
    for (const auto& n : notes)
        err << "kestrel-tool diff: note: " << path << ": " << n << "\n";
    if (!r) {
        *error = path + ": " + *error;
        return std::nullopt;
    }
    Flight f;
    DenseResult counts;
    for (const auto& p : filterDense(r->points, DenseFilter{}, counts))
        f.cloud.push_back({p.x(), p.y(), p.z()});
    f.sweeps.reserve(r->sweeps.size());
    for (const auto& s : r->sweeps) {
        cloud::Sweep sweep;
        sweep.origin = s.origin;
        sweep.returns.reserve(s.end - s.begin);
        for (std::size_t i = s.begin; i < s.end; ++i)
            sweep.returns.push_back({r->points[i].x(), r->points[i].y(), r->points[i].z()});
        f.sweeps.push_back(std::move(sweep));
    }
    return f;
}

}  // namespace

std::string diffUsage() {
    DiffArguments unused;
    return diffApp(unused)->help();
}

int runDiff(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    DiffArguments d;
    const auto app = diffApp(d);
    if (const auto status = parseCommandLine(*app, args, out, err)) return *status;
    // The rule between the options, after the parse.
    if (d.cfg.initial && !d.cfg.align) {
        err << "kestrel-tool diff: --init and --no-align exclude each other\n" << app->help();
        return 2;
    }
    const bool logs = isLog(d.a);
    if (logs != isLog(d.b)) {
        err << "kestrel-tool diff: A and B must both be clouds or both be logs (.kbb)\n"
            << app->help();
        return 2;
    }
    if (!logs && !d.not_observed_out.empty()) {
        err << "kestrel-tool diff: --not-observed needs the flights' logs (.kbb): clouds alone "
               "cannot tell what was not observed\n"
            << app->help();
        return 2;
    }
    const cloud::DiffConfig& cfg = d.cfg;

    // Steps for --progress: load, the diff's stages, write.
    const int total = (logs ? cloud::kDiffStagesWithRays : cloud::kDiffStages) + 2;
    int done = 0;
    auto report = [&](const char* name) {
        if (!d.progress) return;
        out << "stage " << name << "\nprogress " << done << " " << total << "\n" << std::flush;
        ++done;
    };
    std::string error;
    report("load");
    std::optional<Flight> a, b;
    for (auto [path, flight] : {std::pair{&d.a, &a}, std::pair{&d.b, &b}}) {
        *flight = logs ? loadFlight(*path, err, &error) : loadCloudOnly(*path, &error);
        if (!*flight) {
            err << "kestrel-tool diff: " << error << "\n";
            return 1;
        }
    }
    if (!cfg.align) done += 2;  // align and refine do not happen
    const auto on_stage = [&](cloud::DiffStage s) { report(cloud::toString(s)); };
    const auto result =
        logs ? cloud::diffFlights(a->cloud, a->sweeps, b->cloud, b->sweeps, cfg, &error, on_stage)
             : cloud::diffClouds(a->cloud, b->cloud, cfg, &error, on_stage);
    if (!result) {
        err << "kestrel-tool diff: " << error << "\n";
        return 1;
    }
    report("write");
    cloud::Points pts = result->appeared;
    pts.insert(pts.end(), result->disappeared.begin(), result->disappeared.end());
    pts.insert(pts.end(), result->not_observed.begin(), result->not_observed.end());
    std::vector<std::uint32_t> labels(result->appeared.size(), 1);
    labels.resize(result->appeared.size() + result->disappeared.size(), 2);
    labels.resize(pts.size(), 3);
    auto save = [&](const std::string& path, const cloud::Points& points, std::uint32_t label) {
        if (path.empty() ||
            cloud::saveLabelledCloud(path, points, std::vector<std::uint32_t>(points.size(), label),
                                     &error))
            return true;
        err << "kestrel-tool diff: " << error << "\n";
        return false;
    };
    for (const auto& o : d.outputs) {
        if (!cloud::saveLabelledCloud(o, pts, labels, &error)) {
            err << "kestrel-tool diff: " << error << "\n";
            return 1;
        }
    }
    if (!save(d.appeared_out, result->appeared, 1) ||
        !save(d.disappeared_out, result->disappeared, 2) ||
        !save(d.not_observed_out, result->not_observed, 3))
        return 1;
    if (d.progress) out << "progress " << total << " " << total << "\n";
    if (d.json) {
        printJson(out, *result);
    } else {
        printTable(out, *result);
    }
    return 0;
}

}  // namespace kestrel::tool
