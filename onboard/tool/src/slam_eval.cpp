// kestrel-tool slam-eval --carmen FILE.clf --relations FILE.relations [--mode M] [--scans N]
// [--json]. File I/O lives here; parsing, SLAM and scoring are kestrel_slam's.
#include "slam_eval.h"

#include <chrono>
#include <fstream>
#include <iomanip>
#include <limits>
#include <ostream>

#include "arguments.h"
#include "kestrel/onboard/json_figure.h"
#include "kestrel/protocol/percentile.h"
#include "kestrel/slam/carmen_eval.h"
#include "slam_eval_flight.h"
#include "slam_eval_log.h"

namespace kestrel::tool {

const char* const kSlamEvalUsage =
    "usage: kestrel-tool slam-eval --carmen FILE.clf --relations FILE.relations\n"
    "                              [--mode kestrel|thesis] [--scans N] [--set KEY=VALUE]... "
    "[--json]\n"
    "       kestrel-tool slam-eval --sim SCENARIO [--heading-drift DEG_PER_MIN] [--seconds N]\n"
    "                              [--seed N] [--mode M] [--set KEY=VALUE]... [--json]\n"
    "       kestrel-tool slam-eval --log FLIGHT.kbb [--from-raw] [--mode M] [--set KEY=VALUE]...\n"
    "                              [--json]\n"
    "\n"
    "--sim: flies a simulated flight (the scripted loop of bench-slam: simulator + flight stack,\n"
    "localised by a ground-truth stand-in, full 1080-beam scans; its legs clipped against the\n"
    "world's geometry with a 0.9 m clearance, so it flies collision-free) with the orientation "
    "sensor's\n"
    "heading drifting DEG_PER_MIN (default 3), runs the mode over the recorded sweeps and scores\n"
    "it against ground truth: ATE RMSE of x-y (origin aligned), final and largest absolute\n"
    "heading error, the same less the first heading input's error (aligned), degenerate fixes.\n"
    "  --seconds N flight length after take-off (default 60); --seed N simulator seed (1)\n"
    "  --json      one object: mode, scenario, heading_drift_deg_per_min, scans, accepted,\n"
    "              degenerate, ate_rmse_m, heading_err_deg, max_heading_err_deg,\n"
    "              frame_yaw_deg (first heading input − true yaw), heading_err_aligned_deg,\n"
    "              max_heading_err_aligned_deg (both less frame_yaw_deg), map_points,\n"
    "              seconds, slam_ms_median, flight_s, collided; with --sim also\n"
    "              min_clearance_m (true closest approach; null when never measured) and\n"
    "              clipped_legs. A figure not measured is null\n"
    "  --trace FILE (--sim, --log) one CSV line per scan: estimate, truth, quality\n"
    "\n"
    "--log: replays a simulated flight's black-box log (kestrel-onboard --blackbox) open loop:\n"
    "every sweep the live SLAM processed, with the attitude and height the daemon gave it, scored\n"
    "against the log's ground truth like --sim (same output).\n"
    "  --from-raw  the sweeps and attitude samples decoded again from the log's raw device bytes\n"
    "              (kestrel-onboard --record-raw) through the drivers' codecs and the SCIP clock\n"
    "              alignment, instead of the recorded lidar and imu streams\n"
    "\n"
    "--carmen:\n"
    "Runs a SLAM mode (default kestrel) over a CARMEN log (FLASER / ROBOTLASER1 / ODOM / PARAM\n"
    "lines), the log's odometry serving as the motion prior in place of the orientation sensor,\n"
    "and scores the estimated poses with the relation metric of Kümmerle et al. 2009: for each\n"
    "relation, the error of the estimated relative pose against the ground truth.\n"
    "  --scans N   only the first N scans (relations outside them count as missing)\n"
    "  By default the projection's maximum range is the log's sensor maximum.\n"
    "  --set K=V   override one SLAM config field, e.g. --set kestrel.map_voxel=0.3\n"
    "              (kestrel/slam/slam.h lists the fields; unknown keys are refused)\n"
    "  --json      one JSON object: relations, missing, trans_mean_m, trans_std_m, rot_mean_deg,\n"
    "              rot_std_deg, scans, accepted, degenerate, map_points, seconds, "
    "slam_ms_per_scan,\n"
    "              mode; the errors are null when no relation was scored\n";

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

int runSimEval(const SimFlightPlan& plan, const std::string& log_path, bool from_raw,
               const std::string& mode, const slam::SlamConfig& config, bool json,
               const std::string& trace_path, std::ostream& out, std::ostream& err) {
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
    }
    return 0;
}

}  // namespace

int runSlamEval(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    std::string carmen, relations_path, mode = "kestrel";
    bool json = false;
    slam::SlamConfig config;
    bool max_range_set = false;
    std::size_t max_scans = 0;
    std::string sim_scenario, log_path, trace_path;
    bool from_raw = false;
    SimFlightPlan plan;
    try {
        for (std::size_t i = 0; i < args.size(); ++i) {
            const auto value = [&]() -> const std::string& {
                if (i + 1 >= args.size()) throw UsageError(args[i] + " needs a value");
                return args[++i];
            };
            if (args[i] == "--carmen")
                carmen = value();
            else if (args[i] == "--relations")
                relations_path = value();
            else if (args[i] == "--mode")
                mode = value();
            else if (args[i] == "--scans")
                max_scans = parseUnsigned(value(), "--scans");
            else if (args[i] == "--json")
                json = true;
            else if (args[i] == "--sim")
                sim_scenario = value();
            else if (args[i] == "--log")
                log_path = value();
            else if (args[i] == "--from-raw")
                from_raw = true;
            else if (args[i] == "--trace")
                trace_path = value();
            else if (args[i] == "--heading-drift")
                plan.heading_drift_deg_per_min = parseDouble(value(), "--heading-drift");
            else if (args[i] == "--seconds")
                plan.seconds = parseDouble(value(), "--seconds");
            else if (args[i] == "--seed")
                plan.seed = parseUnsigned(value(), "--seed");
            else if (args[i] == "--set") {
                const std::string& kv = value();
                const auto eq = kv.find('=');
                if (eq == std::string::npos)
                    throw UsageError("--set needs KEY=VALUE, got '" + kv + "'");
                max_range_set |= kv.rfind("projection.max_range=", 0) == 0;
                if (const auto e =
                        slam::setConfigValue(config, kv.substr(0, eq), kv.substr(eq + 1));
                    !e.empty())
                    throw UsageError(e);
            } else
                throw UsageError("unexpected argument '" + args[i] + "'");
        }
        if ((!sim_scenario.empty()) + (!carmen.empty()) + (!log_path.empty()) > 1)
            throw UsageError("--sim, --log and --carmen exclude each other");
        if (sim_scenario.empty() && log_path.empty() && (carmen.empty() || relations_path.empty()))
            throw UsageError("--carmen and --relations (or --sim, or --log) are required");
        if (from_raw && log_path.empty())
            throw UsageError("--from-raw needs --log (it re-decodes a log's raw device bytes)");
        if (!trace_path.empty() && sim_scenario.empty() && log_path.empty())
            throw UsageError("--trace needs --sim or --log");
        if (!(plan.seconds > 0)) throw UsageError("--seconds must be > 0");
    } catch (const UsageError& e) {
        err << "kestrel-tool slam-eval: " << e.what() << "\n" << kSlamEvalUsage;
        return 2;
    }

    if (!sim_scenario.empty() || !log_path.empty()) {
        plan.scenario = sim_scenario;
        return runSimEval(plan, log_path, from_raw, mode, config, json, trace_path, out, err);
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
        out << onboard::dump(j) << "\n";  // one line, as before
    } else {
        out << std::fixed << std::setprecision(4) << "mode " << mode << ": " << run.scans
            << " scans (" << run.accepted << " accepted, " << run.degenerate << " degenerate), "
            << run.map_points << " map points, " << seconds << " s (" << per_scan
            << " ms/scan in SLAM)\n"
            << s.relations << " relations (" << s.missing << " missing): translation "
            << s.trans_mean << " ± " << s.trans_std << " m, rotation " << s.rot_mean << " ± "
            << s.rot_std << " deg\n";
    }
    return 0;
}

}  // namespace kestrel::tool
