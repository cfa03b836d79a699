// kestrel-tool slam-eval --carmen FILE.clf --relations FILE.relations [--mode M] [--scans N]
// [--json] (or --sim, or --log). The command line is CLI11's (command_line.h). File I/O lives here;
// parsing, SLAM and scoring are kestrel_slam's.
#include "slam_eval.h"

#include <charconv>
#include <chrono>
#include <fstream>
#include <iomanip>
#include <limits>
#include <ostream>

#include "arguments.h"
#include "command_line.h"
#include "kestrel/onboard/json_figure.h"
#include "kestrel/protocol/percentile.h"
#include "kestrel/slam/carmen_eval.h"
#include "slam_eval_flight.h"
#include "slam_eval_log.h"

namespace kestrel::tool {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();  // not measured: null

template <class T>
bool parseFile(const std::string& path, T (*parse)(std::istream&, const std::string&), T& result,
               std::ostream& err) {
    std::ifstream in(path);
    if (!in) {
        err << "kestrel-tool slam-eval: cannot open '" << path << "'\n";
        return false;
    }
    try {
        result = parse(in, path);
    } catch (const slam::CarmenError& e) {
        err << "kestrel-tool slam-eval: " << e.what() << "\n";
        return false;
    }
    return true;
}

slam::CarmenLog parseLog(std::istream& in, const std::string& name) {
    return slam::parseCarmen(in, name);
}

// The shortest text that reads back to exactly v (std::to_chars).
std::string num(double v) {
    char buf[40];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

// --poses: the estimated trajectory, one pose a line after a '#' header naming the columns, for
// any scorer (numbers the shortest that read back exactly). false and a message when it cannot
// be written.
bool writePoses(const std::string& path, const std::string& header,
                const std::vector<std::vector<double>>& rows, std::ostream& err) {
    std::ofstream f(path);
    f << "# " << header << "\n";
    for (const auto& row : rows) {
        for (std::size_t i = 0; i < row.size(); ++i)
            f << (i ? " " : "") << num(row[i]);
        f << '\n';
    }
    if (!f.flush()) {
        err << "kestrel-tool slam-eval: cannot write '" << path << "'\n";
        return false;
    }
    return true;
}

int runSimEval(const SimFlightPlan& plan, const std::string& log_path, bool from_raw,
               const std::string& mode, const slam::SlamConfig& config, bool json,
               const std::string& trace_path, const std::string& poses_path, std::ostream& out,
               std::ostream& err) {
    std::unique_ptr<slam::SlamEngine> engine;
    try {
        engine = slam::makeSlam(mode, config);
    } catch (const std::invalid_argument& e) {
        err << "kestrel-tool slam-eval: " << e.what() << "\n";
        return 2;
    }
    SimFlight flight;
    if (!log_path.empty()) {
        std::string error;
        if (!flightFromLog(log_path, from_raw, flight, &error)) {
            err << "kestrel-tool slam-eval: " << error << "\n";
            return 1;
        }
    } else {
        try {
            flight = recordSimFlight(plan);
        } catch (const std::exception& e) {
            err << "kestrel-tool slam-eval: " << e.what() << "\n";
            return 1;
        }
    }
    std::ofstream trace;
    if (!trace_path.empty()) {
        trace.open(trace_path);
        if (!trace) {
            err << "kestrel-tool slam-eval: cannot write '" << trace_path << "'\n";
            return 1;
        }
        trace << std::setprecision(9);
    }
    if (flight.scans.empty()) {
        err << "kestrel-tool slam-eval: the flight recorded no scans\n";
        return 1;
    }
    if (flight.collided) err << "kestrel-tool slam-eval: note: the flight ended in a collision\n";
    const auto start = std::chrono::steady_clock::now();
    const SimRunScore s = runSimFlight(flight, *engine, trace_path.empty() ? nullptr : &trace);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    // Loop closure behind the front end, scored against the truth (false loops counted); the
    // front end's own figures above stay as they were.
    const bool loops = mode == "kestrel" && config.loop.enabled;
    const SimLoopScore l = loops ? scoreLoopClosure(flight, s, config) : SimLoopScore{};
    if (!poses_path.empty()) {
        std::vector<std::vector<double>> rows;
        for (const auto& p : s.poses)
            rows.push_back({p.t, p.x, p.y, p.z, p.roll, p.pitch, p.yaw});
        if (!writePoses(poses_path,
                        "timestamp x y z roll pitch yaw (s; m, the simulator's world frame; rad, "
                        "Z-Y-X)",
                        rows, err))
            return 1;
    }
    if (json) {
        using onboard::figure;
        onboard::Json j{{"mode", mode},
                        {"scenario", log_path.empty() ? plan.scenario : log_path},
                        {"heading_drift_deg_per_min", figure(plan.heading_drift_deg_per_min)},
                        {"flight_s", figure(flight.flight_seconds)},
                        {"collided", flight.collided}};
        if (log_path.empty()) {
            j["min_clearance_m"] = figure(flight.min_clearance_m);
            j["clipped_legs"] = flight.clipped_legs;
        }
        j["scans"] = s.scans;
        j["accepted"] = s.accepted;
        j["degenerate"] = s.degenerate;
        j["ate_rmse_m"] = figure(s.ate_rmse_m);
        j["heading_err_deg"] = figure(s.final_heading_err_deg);
        j["max_heading_err_deg"] = figure(s.max_heading_err_deg);
        j["frame_yaw_deg"] = figure(s.frame_yaw_deg);
        j["heading_err_aligned_deg"] = figure(s.final_heading_err_aligned_deg);
        j["max_heading_err_aligned_deg"] = figure(s.max_heading_err_aligned_deg);
        j["map_points"] = s.map_points;
        j["seconds"] = figure(seconds);
        j["slam_ms_median"] = figure(protocol::median(s.scan_ms));
        j["loop_closure"] = loops;
        if (loops) {
            j["loop_ate_rmse_m"] = figure(l.ate_rmse_m);
            j["loops"] = onboard::Json{
                {"keyframes", l.stats.keyframes}, {"submaps", l.stats.submaps},
                {"searches", l.stats.searches},   {"accepted", l.stats.accepted},
                {"false", l.false_loops},         {"max_loop_error_m", figure(l.max_loop_error_m)},
                {"outlying", l.stats.outlying}};
        }
        out << onboard::dump(j) << "\n";  // one line, as before
    } else {
        out << std::fixed << std::setprecision(4) << "mode " << mode << " on "
            << (log_path.empty() ? "simulated " + plan.scenario : "log " + log_path) << " ("
            << flight.flight_seconds << " s"
            << (log_path.empty() ? ", heading drift " +
                                       std::to_string(plan.heading_drift_deg_per_min) + " deg/min"
                                 : std::string())
            << "): " << s.scans << " scans (" << s.accepted << " accepted, " << s.degenerate
            << " degenerate), ATE RMSE " << s.ate_rmse_m << " m, final heading error "
            << s.final_heading_err_deg << " deg (max " << s.max_heading_err_deg << "), "
            << s.map_points << " map points, " << protocol::median(s.scan_ms)
            << " ms median per scan\n";
        if (loops)
            out << "loop closure: ATE RMSE " << l.ate_rmse_m << " m; " << l.stats.keyframes
                << " keyframes, " << l.stats.submaps << " submaps, " << l.stats.accepted
                << " loops accepted, " << l.false_loops << " false (> 0.3 m or 0.05 rad from the "
                << "truth; worst " << l.max_loop_error_m << " m)\n";
    }
    return 0;
}

}  // namespace

namespace {

struct SlamEvalArguments {
    std::string carmen, relations_path, mode = "kestrel";
    bool json = false;
    slam::SlamConfig config;
    bool max_range_set = false;
    std::size_t max_scans = 0;
    std::string sim_scenario, log_path, trace_path, poses_path;
    bool from_raw = false;
    SimFlightPlan plan;
};

std::unique_ptr<CLI::App> slamEvalApp(SlamEvalArguments& a) {
    auto app = commandApp(
        "slam-eval",
        "Scores a SLAM mode on one of three inputs (they exclude each other):\n"
        "  kestrel-tool slam-eval --carmen FILE.clf --relations FILE.relations [--scans N]\n"
        "  kestrel-tool slam-eval --sim SCENARIO [--heading-drift DEG_PER_MIN] [--seconds N] "
        "[--seed N]\n"
        "  kestrel-tool slam-eval --log FLIGHT.kbb [--from-raw]\n"
        "each with [--mode M] [--set KEY=VALUE]... [--json].\n");
    const std::string sim = "--sim: a simulated flight";
    const std::string log = "--log: a black-box log";
    const std::string carmen = "--carmen: a CARMEN log";
    const std::string any = "Any input";
    app->add_option(
           "--sim", a.sim_scenario,
           "flies a simulated flight (the scripted loop of bench-slam: simulator + flight\n"
           "stack, localised by a ground-truth stand-in, full 1080-beam scans; its legs\n"
           "clipped against the world's geometry with a 0.9 m clearance, so it flies\n"
           "collision-free) with the orientation sensor's heading drifting DEG_PER_MIN\n"
           "(default 3), runs the mode over the recorded sweeps and scores it against\n"
           "ground truth: ATE RMSE of x-y (origin aligned), final and largest absolute\n"
           "heading error, the same less the first heading input's error (aligned),\n"
           "degenerate fixes")
        ->type_name("SCENARIO")
        ->group(sim);
    app->add_option("--heading-drift", a.plan.heading_drift_deg_per_min,
                    "the orientation sensor's heading drift, deg/min (default 3)")
        ->type_name("DEG_PER_MIN")
        ->check(number())
        ->group(sim);
    app->add_option("--seconds", a.plan.seconds, "flight length after take-off (default 60)")
        ->type_name("N")
        ->check(number([](double s) { return s > 0; }, "must be > 0"))
        ->group(sim);
    app->add_option("--seed", a.plan.seed, "simulator seed (default 1)")
        ->type_name("N")
        ->check(wholeNumber())
        ->group(sim);
    app->add_option("--log", a.log_path,
                    "replays a simulated flight's black-box log (kestrel-onboard --blackbox) open\n"
                    "loop: every sweep the live SLAM processed, with the attitude and height the\n"
                    "daemon gave it, scored against the log's ground truth like --sim (same\n"
                    "output)")
        ->type_name("FLIGHT.kbb")
        ->group(log);
    app->add_flag("--from-raw", a.from_raw,
                  "the sweeps and attitude samples decoded again from the log's raw device bytes\n"
                  "(kestrel-onboard --record-raw) through the drivers' codecs and the SCIP clock\n"
                  "alignment, instead of the recorded lidar and imu streams")
        ->group(log);
    app->add_option("--trace", a.trace_path,
                    "(--sim, --log) one CSV line per scan: estimate, truth, quality")
        ->type_name("FILE")
        ->group(log);
    app->add_option("--poses", a.poses_path,
                    "write the estimated trajectory, one pose a line after a '#' header:\n"
                    "'timestamp x y theta' (--carmen: s, m, rad, the SLAM's frame) or\n"
                    "'timestamp x y z roll pitch yaw' (--sim, --log: the simulator's frame; z,\n"
                    "roll and pitch the inputs the SLAM was given)")
        ->type_name("OUT")
        ->group(any);
    app->add_option("--carmen", a.carmen,
                    "runs the SLAM mode over a CARMEN log (FLASER / ROBOTLASER1 / ODOM / PARAM\n"
                    "lines), the log's odometry serving as the motion prior in place of the\n"
                    "orientation sensor, and scores the estimated poses with the relation metric\n"
                    "of Kümmerle et al. 2009: for each relation, the error of the estimated\n"
                    "relative pose against the ground truth. By default the projection's maximum\n"
                    "range is the log's sensor maximum. Mode kestrel closes loops (submaps,\n"
                    "branch-and-bound search, a pose graph: kestrel/slam/loop_closure.h) and\n"
                    "scores the optimised poses; --set loop.enabled=0 scores the front end alone")
        ->type_name("FILE.clf")
        ->group(carmen);
    app->add_option("--relations", a.relations_path, "the ground-truth relations (with --carmen)")
        ->type_name("FILE.relations")
        ->group(carmen);
    app->add_option("--scans", a.max_scans,
                    "only the first N scans (relations outside them count as missing)")
        ->type_name("N")
        ->check(wholeNumber())
        ->group(carmen);
    app->add_option("--mode", a.mode, "the SLAM mode: kestrel (default) or thesis")
        ->type_name("M")
        ->group(any);
    // Applied in command-line order, as given: on parse.
    app->add_option_function<std::string>(
           "--set",
           [&a](const std::string& kv) {
               const auto eq = kv.find('=');
               if (eq == std::string::npos)
                   throw CLI::ValidationError("--set needs KEY=VALUE, got '" + kv + "'");
               a.max_range_set |= kv.rfind("projection.max_range=", 0) == 0;
               if (const auto e =
                       slam::setConfigValue(a.config, kv.substr(0, eq), kv.substr(eq + 1));
                   !e.empty())
                   throw CLI::ValidationError(e);
           },
           "override one SLAM config field, e.g. --set kestrel.map_voxel=0.3\n"
           "(kestrel/slam/slam.h lists the fields; unknown keys are refused)")
        ->type_name("K=V")
        ->trigger_on_parse()
        ->group(any);
    app->add_flag(
           "--json", a.json,
           "one JSON object. --sim, --log: mode, scenario, heading_drift_deg_per_min,\n"
           "scans, accepted, degenerate, ate_rmse_m, heading_err_deg,\n"
           "max_heading_err_deg, frame_yaw_deg (first heading input − true yaw),\n"
           "heading_err_aligned_deg, max_heading_err_aligned_deg (both less\n"
           "frame_yaw_deg), map_points, seconds, slam_ms_median, flight_s, collided;\n"
           "with --sim also min_clearance_m (true closest approach; null when never\n"
           "measured) and clipped_legs; loop_closure (mode kestrel), with it loop_ate_rmse_m\n"
           "(loop closure behind the front end) and loops {keyframes, submaps, searches,\n"
           "accepted, false (> 0.3 m or 0.05 rad from the truth), max_loop_error_m,\n"
           "outlying}. --carmen: relations, missing, trans_mean_m,\n"
           "trans_std_m, rot_mean_deg, rot_std_deg, scans, accepted, degenerate,\n"
           "map_points, seconds, slam_ms_per_scan, mode, loop_closure,\n"
           "frontend_trans_mean_m, frontend_rot_mean_deg (the front end before loop\n"
           "closure) and loops {keyframes, submaps, searches, found, ambiguous,\n"
           "accepted, rejected, unconfirmed, outlying, optimisations, search_ms,\n"
           "optimise_ms, last_optimise_ms, max_optimise_ms}; the errors are null when no\n"
           "relation was scored. A figure not measured is null")
        ->group(any);
    return app;
}

}  // namespace

std::string slamEvalUsage() {
    SlamEvalArguments unused;
    return slamEvalApp(unused)->help();
}

int runSlamEval(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    SlamEvalArguments a;
    const auto app = slamEvalApp(a);
    if (const auto status = parseCommandLine(*app, args, out, err)) return *status;
    const std::string &carmen = a.carmen, &relations_path = a.relations_path, &mode = a.mode;
    const std::string &sim_scenario = a.sim_scenario, &log_path = a.log_path,
                      &trace_path = a.trace_path;
    const bool json = a.json, from_raw = a.from_raw, max_range_set = a.max_range_set;
    const std::size_t max_scans = a.max_scans;
    slam::SlamConfig& config = a.config;
    SimFlightPlan& plan = a.plan;
    // The rules between the options, after the parse.
    try {
        if ((!sim_scenario.empty()) + (!carmen.empty()) + (!log_path.empty()) > 1)
            throw UsageError("--sim, --log and --carmen exclude each other");
        if (sim_scenario.empty() && log_path.empty() && (carmen.empty() || relations_path.empty()))
            throw UsageError("--carmen and --relations (or --sim, or --log) are required");
        if (from_raw && log_path.empty())
            throw UsageError("--from-raw needs --log (it re-decodes a log's raw device bytes)");
        if (!trace_path.empty() && sim_scenario.empty() && log_path.empty())
            throw UsageError("--trace needs --sim or --log");
    } catch (const UsageError& e) {
        err << "kestrel-tool slam-eval: " << e.what() << "\n" << app->help();
        return 2;
    }

    if (!sim_scenario.empty() || !log_path.empty()) {
        plan.scenario = sim_scenario;
        return runSimEval(plan, log_path, from_raw, mode, config, json, trace_path, a.poses_path,
                          out, err);
    }

    slam::CarmenLog log;
    std::vector<slam::Relation> relations;
    if (!parseFile<slam::CarmenLog>(carmen, parseLog, log, err)) return 1;
    if (!parseFile<std::vector<slam::Relation>>(relations_path, slam::parseRelations, relations,
                                                err))
        return 1;
    if (log.scans.empty()) {
        err << "kestrel-tool slam-eval: '" << carmen << "' holds no FLASER or ROBOTLASER1 scans\n";
        return 1;
    }

    // The log marks no-returns itself (NaN after parsing): use every return the sensor gave.
    if (!max_range_set) config.projection.max_range = log.scans.front().max_range;

    slam::CarmenRun run;
    const auto start = std::chrono::steady_clock::now();
    try {
        run = slam::runCarmen(log, relations, mode, config, max_scans);
    } catch (const std::invalid_argument& e) {
        err << "kestrel-tool slam-eval: " << e.what() << "\n";
        return 2;
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!a.poses_path.empty()) {
        std::vector<std::vector<double>> rows;
        for (const auto& [t, p] : run.poses.all())
            rows.push_back({t, p.x, p.y, p.yaw});
        if (!writePoses(a.poses_path, "timestamp x y theta (s; m, rad: the SLAM's frame)", rows,
                        err))
            return 1;
    }
    const auto& s = run.stats;
    // Per scan: not measured (null) over no scans.
    const double per_scan = run.scans > 0 ? run.slam_ms / static_cast<double>(run.scans) : kNaN;
    if (json) {
        using onboard::figure;
        const bool scored = s.relations > 0;  // else the errors were not measured (null, not 0)
        const onboard::Json j{
            {"mode", mode},
            {"relations", s.relations},
            {"missing", s.missing},
            {"trans_mean_m", figure(scored ? s.trans_mean : kNaN)},
            {"trans_std_m", figure(scored ? s.trans_std : kNaN)},
            {"rot_mean_deg", figure(scored ? s.rot_mean : kNaN)},
            {"rot_std_deg", figure(scored ? s.rot_std : kNaN)},
            {"scans", run.scans},
            {"accepted", run.accepted},
            {"degenerate", run.degenerate},
            {"map_points", run.map_points},
            {"seconds", figure(seconds)},
            {"slam_ms_per_scan", figure(per_scan)},
            {"iterations_per_scan", figure(run.scans > 0 ? static_cast<double>(run.iterations) /
                                                               static_cast<double>(run.scans)
                                                         : kNaN)}};
        onboard::Json jj = j;
        const auto& f = run.frontend_stats;
        const auto& l = run.loops;
        jj["loop_closure"] = config.loop.enabled;
        jj["frontend_trans_mean_m"] = figure(f.relations > 0 ? f.trans_mean : kNaN);
        jj["frontend_rot_mean_deg"] = figure(f.relations > 0 ? f.rot_mean : kNaN);
        jj["loops"] = onboard::Json{{"keyframes", l.keyframes},
                                    {"submaps", l.submaps},
                                    {"searches", l.searches},
                                    {"found", l.found},
                                    {"ambiguous", l.ambiguous},
                                    {"accepted", l.accepted},
                                    {"rejected", l.rejected},
                                    {"unconfirmed", l.unconfirmed},
                                    {"outlying", l.outlying},
                                    {"optimisations", l.optimisations},
                                    {"search_ms", figure(l.search_ms)},
                                    {"optimise_ms", figure(l.optimise_ms)},
                                    {"last_optimise_ms", figure(l.last_optimise_ms)},
                                    {"max_optimise_ms", figure(l.max_optimise_ms)}};
        out << onboard::dump(jj) << "\n";  // one line, as before
    } else {
        out << std::fixed << std::setprecision(4) << "mode " << mode << ": " << run.scans
            << " scans (" << run.accepted << " accepted, " << run.degenerate << " degenerate), "
            << run.map_points << " map points, " << seconds << " s (" << per_scan
            << " ms/scan in SLAM)\n"
            << s.relations << " relations (" << s.missing << " missing): translation "
            << s.trans_mean << " ± " << s.trans_std << " m, rotation " << s.rot_mean << " ± "
            << s.rot_std << " deg\n";
        if (config.loop.enabled) {
            const auto& l = run.loops;
            const auto& f = run.frontend_stats;
            out << "loop closure: " << l.keyframes << " keyframes, " << l.submaps << " submaps, "
                << l.searches << " searches, " << l.found << " found, " << l.ambiguous
                << " ambiguous, " << l.accepted << " accepted, " << l.rejected << " rejected, "
                << l.unconfirmed << " unconfirmed, " << l.outlying
                << " outlying after optimisation; " << l.optimisations << " optimisations, "
                << l.optimise_ms << " ms (last " << l.last_optimise_ms << " ms), search "
                << l.search_ms << " ms\n"
                << "front end alone: translation " << f.trans_mean << " ± " << f.trans_std
                << " m, rotation " << f.rot_mean << " ± " << f.rot_std << " deg\n";
        }
    }
    return 0;
}

}  // namespace kestrel::tool
