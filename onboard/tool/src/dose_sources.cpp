// kestrel-tool dose-sources: see dose_sources.h.
#include "dose_sources.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <optional>
#include <ostream>
#include <sstream>

#include "command_line.h"
#include "kestrel/dose/source_fit.h"
#include "kestrel/onboard/json_figure.h"
#include "kestrel/protocol/blackbox/log_reader.h"
#include "kestrel/sensors/frames.h"
#include "kestrel/slam/projection.h"

namespace kestrel::tool {

namespace bb = kestrel::protocol::blackbox;

namespace {

struct DoseSourcesArguments {
    std::string log;
    std::string readings_csv, shield_points;  // instead of a log (the station's live estimate)
    bool json = false;
    dose::SourceFitConfig fit;
    double exposure_s = 0;  // 0: the readings' median spacing
    std::string shield_map_out;
    dose::ShieldMapConfig map;
};

std::unique_ptr<CLI::App> doseSourcesApp(DoseSourcesArguments& a) {
    auto app = commandApp(
        "dose-sources",
        "Locates point radiation sources from the dose readings of the black-box log LOG and the\n"
        "vehicle's estimated poses: a maximum-likelihood fit (Poisson counts) of the inverse-"
        "square\nlaw, a background and a transmission per surface crossed in the geometry the "
        "flight's LiDAR\nmapped, for 0 to N sources, the number chosen by QBIC. Prints each "
        "source's position (m),\nactivity (uSv/h at 1 m, unshielded) with their 1-sigma and "
        "95 % uncertainty, the background\n(uSv/h) and the model choice "
        "(onboard/dose/README.md).\n");
    auto* log = app->add_option("LOG", a.log, "the black-box log (.kbb)")->type_name("FILE");
    auto* readings =
        app->add_option("--readings", a.readings_csv,
                        "instead of LOG: the readings as CSV, a header 't,x,y,z,rate' then one\n"
                        "reading a line (s, m in the world frame, uSv/h), in time order")
            ->type_name("FILE.csv")
            ->excludes(log);
    app->add_option("--shield-points", a.shield_points,
                    "with --readings: the mapped surfaces, one 'x y z' (m) a line, each point\n"
                    "one return (without it nothing shields)")
        ->type_name("FILE.xyz")
        ->needs(readings);
    app->add_option("--min-hits", a.map.min_hits,
                    "returns before a shield map cell is a surface (default 3; 1 for a map\n"
                    "that keeps one point per cell)")
        ->type_name("N")
        ->check(number([](double n) { return n >= 1 && n == std::floor(n); },
                       "must be a whole number >= 1"));
    app->add_flag("--json", a.json, "one JSON object on one line; a figure not measured is null");
    app->add_option("--max-sources", a.fit.max_sources, "the most sources tried (default 3)")
        ->type_name("N")
        ->check(wholeNumber());
    app->add_option("--sensitivity", a.fit.model.sensitivity,
                    "the dosimeter's counts per second per uSv/h (default 100)")
        ->type_name("C")
        ->check(number([](double c) { return c > 0; }, "must be > 0"));
    app->add_option("--exposure", a.exposure_s,
                    "each reading's integration window in s (default: the readings' median "
                    "spacing)")
        ->type_name("S")
        ->check(number([](double s) { return s > 0; }, "must be > 0"));
    app->add_option("--relative-error", a.fit.relative_error,
                    "each reading's relative model error beyond counting, a fraction (0: "
                    "counting alone; default: estimated from the readings)")
        ->type_name("K")
        ->check(number([](double k) { return k >= 0; }, "must be >= 0"));
    app->add_option("--cell", a.map.cell_m, "the shield map's cell in m (default 0.05)")
        ->type_name("M")
        ->check(number([](double m) { return m > 0; }, "must be > 0"));
    app->callback([&a, log, readings] {
        if (log->count() == 0 && readings->count() == 0)
            throw CLI::RequiredError("LOG or --readings");
    });
    app->add_option("--shield-map", a.shield_map_out,
                    "also write the shield map's solid cells as text, one 'x y top' (m) a line")
        ->type_name("FILE.xyz");
    return app;
}

// The estimated position at t, linear between the samples around it; nullopt when no sample
// lies within 0.1 s.
std::optional<Eigen::Vector3d> positionAt(const std::vector<bb::EstimatorRecord>& e, double t) {
    const auto it = std::lower_bound(
        e.begin(), e.end(), t, [](const bb::EstimatorRecord& r, double v) { return r.t < v; });
    const auto pos = [](const bb::EstimatorRecord& r) { return Eigen::Vector3d(r.x, r.y, r.z); };
    if (it == e.end()) {
        if (e.empty() || t - e.back().t > 0.1) return std::nullopt;
        return pos(e.back());
    }
    if (it == e.begin()) {
        if (it->t - t > 0.1) return std::nullopt;
        return pos(*it);
    }
    const auto& a = *std::prev(it);
    const auto& b = *it;
    if (b.t - a.t > 0.2) return std::nullopt;
    const double u = b.t > a.t ? (t - a.t) / (b.t - a.t) : 0.0;
    return pos(a) + u * (pos(b) - pos(a));
}

// Step 3: every return of every sweep at the estimated pose nearest the sweep.
dose::ShieldMap shieldMap(bb::LogReader& reader, const std::vector<bb::EstimatorRecord>& e,
                          const dose::ShieldMapConfig& config, std::size_t& sweeps) {
    dose::ShieldMap map(config);
    const auto& m = reader.header().lidar_mount;
    const frames::LidarMount mount{Eigen::Vector3d(m[0], m[1], m[2]), m[3]};
    reader.forEach<bb::LidarRecord>([&](const bb::LidarRecord& scan) {
        if (e.empty()) return;
        auto it = std::lower_bound(e.begin(), e.end(), scan.t,
                                   [](const bb::EstimatorRecord& r, double v) { return r.t < v; });
        if (it == e.end() || (it != e.begin() && scan.t - std::prev(it)->t < it->t - scan.t))
            it = std::prev(it);
        if (std::abs(it->t - scan.t) > 0.1) return;
        const Eigen::Matrix3d R = frames::bodyToWorld(it->roll, it->pitch, it->yaw);
        const Eigen::Vector3d p(it->x, it->y, it->z);
        sensors::LidarScan s;
        s.t = scan.t;
        s.first_bearing = scan.first_bearing;
        s.bearing_step = scan.bearing_step;
        s.range = scan.ranges;
        // The projection's range limits (nearer is the vehicle's own frame, farther unreliable)
        // and no veiling return (a merged echo floating in free space would read as a shield):
        // slam/projection.h, with the 10° the obstacle memory and the free-space map use.
        slam::ProjectionConfig projection;
        projection.veil_angle = 10 * std::numbers::pi / 180;
        const std::vector<bool> keep = slam::dropVeilingReturns(s, projection);
        for (std::size_t k = 0; k < scan.ranges.size(); ++k) {
            if (!keep[k]) continue;
            const double r = scan.ranges[k];
            const double bearing = scan.first_bearing + static_cast<double>(k) * scan.bearing_step;
            map.insert(p + R * frames::beamInBody(mount, r, bearing));
        }
        ++sweeps;
    });
    return map;
}

// --readings: 't,x,y,z,rate' after its header; nullopt and *error "FILE:LINE: why" for anything
// else (a reading out of time order included).
struct CsvReading {
    double t;
    Eigen::Vector3d x;
    double rate;
};
std::optional<std::vector<CsvReading>> readReadingsCsv(const std::string& path,
                                                       std::string* error) {
    std::ifstream in(path);
    if (!in) {
        *error = path + ": cannot be opened";
        return std::nullopt;
    }
    std::string line;
    std::size_t n = 0;
    std::vector<CsvReading> out;
    while (std::getline(in, line)) {
        ++n;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        const auto fail = [&](const std::string& why) {
            *error = path + ":" + std::to_string(n) + ": " + why;
            return std::nullopt;
        };
        if (n == 1) {
            if (line != "t,x,y,z,rate") return fail("the header must be 't,x,y,z,rate'");
            continue;
        }
        if (line.empty()) continue;
        double v[5];
        std::size_t from = 0;
        for (int k = 0; k < 5; ++k) {
            const std::size_t comma = line.find(',', from);
            if ((k < 4) != (comma != std::string::npos))
                return fail("not 5 comma-separated numbers");
            const std::string field = line.substr(from, comma - from);
            char* end = nullptr;
            v[k] = std::strtod(field.c_str(), &end);
            if (field.empty() || end != field.c_str() + field.size() || !std::isfinite(v[k]))
                return fail("'" + field + "' is not a number");
            from = comma + 1;
        }
        if (v[4] < 0) return fail("a negative dose rate");
        if (!out.empty() && v[0] < out.back().t) return fail("out of time order");
        out.push_back({v[0], Eigen::Vector3d(v[1], v[2], v[3]), v[4]});
    }
    if (out.empty()) {
        *error = path + ": holds no reading";
        return std::nullopt;
    }
    return out;
}

// --shield-points: 'x y z' a line (the station's .xyz); every point one return.
bool readShieldPoints(const std::string& path, dose::ShieldMap& map, std::string* error) {
    std::ifstream in(path);
    if (!in) {
        *error = path + ": cannot be opened";
        return false;
    }
    std::string line;
    for (std::size_t n = 1; std::getline(in, line); ++n) {
        std::istringstream ss(line);
        double x, y, z;
        std::string rest;
        if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
        if (!(ss >> x >> y >> z) || (ss >> rest) || !std::isfinite(x) || !std::isfinite(y) ||
            !std::isfinite(z)) {
            *error = path + ":" + std::to_string(n) + ": not 'x y z'";
            return false;
        }
        map.insert({x, y, z});
    }
    return true;
}

double medianGap(const std::vector<double>& t) {
    std::vector<double> gaps;
    for (std::size_t i = 1; i < t.size(); ++i)
        gaps.push_back(t[i] - t[i - 1]);
    if (gaps.empty()) return 1.0;
    std::nth_element(gaps.begin(), gaps.begin() + static_cast<std::ptrdiff_t>(gaps.size() / 2),
                     gaps.end());
    return gaps[gaps.size() / 2];
}

int fitAndPrint(const DoseSourcesArguments& a, const std::vector<dose::DoseObservation>& readings,
                const dose::ShieldMap& map, std::size_t sweeps, double exposure, std::ostream& out,
                std::ostream& err);

onboard::Json vec(const Eigen::Vector3d& v, int decimals) {
    return onboard::Json::array({onboard::figure(v.x(), decimals), onboard::figure(v.y(), decimals),
                                 onboard::figure(v.z(), decimals)});
}

void printJson(std::ostream& out, const dose::SourceFit& f, std::size_t sweeps,
               std::size_t solid_cells, double exposure_s) {
    onboard::Json sources = onboard::Json::array();
    for (const auto& s : f.sources) {
        onboard::Json axes = onboard::Json::array();
        for (int j = 0; j < 3; ++j)
            axes.push_back(vec(s.axes.col(j), 4));
        const Eigen::Vector3d sigma = s.position_cov.diagonal().cwiseSqrt();
        sources.push_back({{"position_m", vec(s.source.position, 3)},
                           {"position_sigma_m", vec(sigma, 3)},
                           {"ellipsoid_1sigma_m", vec(s.semi_axes_1sigma, 3)},
                           {"ellipsoid_95_m", vec(s.semi_axes_95, 3)},
                           {"ellipsoid_axes", axes},
                           {"activity_usvh_1m", onboard::figure(s.source.activity, 2)},
                           {"activity_sigma_usvh_1m", onboard::figure(s.activity_sigma, 2)},
                           {"activity_95_usvh_1m",
                            onboard::Json::array({onboard::figure(s.activity_95_low, 2),
                                                  onboard::figure(s.activity_95_high, 2)})},
                           {"shielded_readings", s.shielded_readings}});
    }
    onboard::Json faint = onboard::Json::array();
    for (const auto& s : f.faint_sources)
        faint.push_back({{"position_m", vec(s.source.position, 3)},
                         {"position_sigma_m", vec(s.position_cov.diagonal().cwiseSqrt(), 3)},
                         {"ellipsoid_95_m", vec(s.semi_axes_95, 3)},
                         {"activity_usvh_1m", onboard::figure(s.source.activity, 2)},
                         {"activity_sigma_usvh_1m", onboard::figure(s.activity_sigma, 2)},
                         {"sigmas", onboard::figure(s.source.activity / s.activity_sigma, 2)}});
    onboard::Json candidates = onboard::Json::array();
    for (const auto& c : f.candidates)
        candidates.push_back({{"sources", c.sources},
                              {"parameters", c.parameters},
                              {"deviance", onboard::figure(c.deviance, 2)},
                              {"bic", onboard::figure(c.bic, 2)},
                              {"qbic", onboard::figure(c.qbic, 2)}});
    const onboard::Json j{{"readings", f.readings},
                          {"exposure_s", onboard::figure(exposure_s, 3)},
                          {"sweeps", sweeps},
                          {"shield_cells", solid_cells},
                          {"criterion", "QBIC"},
                          {"dispersion", onboard::figure(f.dispersion, 3)},
                          {"relative_error", onboard::figure(f.relative_error, 4)},
                          {"detection_sigmas", onboard::figure(f.detection_sigmas, 3)},
                          {"model_sources", f.sources.size()},
                          {"models", candidates},
                          {"background_usvh", onboard::figure(f.background, 4)},
                          {"background_sigma_usvh", onboard::figure(f.background_sigma, 4)},
                          {"transmission_per_surface", onboard::figure(f.transmission, 4)},
                          {"transmission_sigma", onboard::figure(f.transmission_sigma, 4)},
                          {"transmission_fitted", f.transmission_fitted},
                          {"deviance_per_dof", onboard::figure(f.deviance_per_dof, 3)},
                          {"downweighted_readings", f.downweighted},
                          {"sources", sources},
                          {"faint_sources", faint}};
    out << onboard::dump(j) << "\n";
}

void printTable(std::ostream& out, const dose::SourceFit& f, std::size_t sweeps,
                std::size_t solid_cells, double exposure_s) {
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "readings: %zu (%.3g s each), shield map: %zu cells from %zu sweeps\n",
                  f.readings, exposure_s, solid_cells, sweeps);
    out << buf << "model (QBIC, lowest wins):";
    std::size_t lowest = 0;
    for (std::size_t i = 1; i < f.candidates.size(); ++i)
        if (f.candidates[i].qbic < f.candidates[lowest].qbic) lowest = i;
    for (std::size_t i = 0; i < f.candidates.size(); ++i) {
        const bool chosen = static_cast<int>(i) == f.chosen;
        std::snprintf(
            buf, sizeof buf, "%s %d source%s %.1f%s", i ? "," : "", f.candidates[i].sources,
            f.candidates[i].sources == 1 ? "" : "s", f.candidates[i].qbic,
            chosen ? " (chosen)"
                   : (i == lowest ? " (lowest, but a source under the threshold below)" : ""));
        out << buf;
    }
    std::snprintf(buf, sizeof buf,
                  "\nrelative error %.1f %% per reading beyond counting (each reading's "
                  "variance: counts + (error x counts)^2); a source is reported at %.2f sigma "
                  "or more (95 %% over the volume searched)\n"
                  "dispersion %.3f (1: the readings scatter as that variance says; it divides "
                  "the objectives and scales the variances)\n"
                  "background: %.4f ± %.4f uSv/h; deviance per dof %.3f (1: counting noise "
                  "alone), %d readings missed by over 6 sigma (down-weighted)\n",
                  100 * f.relative_error, f.detection_sigmas, f.dispersion, f.background,
                  f.background_sigma, f.deviance_per_dof, f.downweighted);
    out << buf;
    for (const auto& s : f.faint_sources) {
        std::snprintf(buf, sizeof buf,
                      "faint (told from none where it was found, not over the volume searched: "
                      "survey there again): position (%.2f, %.2f, %.2f) m, activity %.2f ± %.2f "
                      "uSv/h at 1 m (%.1f sigma)\n",
                      s.source.position.x(), s.source.position.y(), s.source.position.z(),
                      s.source.activity, s.activity_sigma, s.source.activity / s.activity_sigma);
        out << buf;
    }
    if (f.sources.empty()) {
        out << "no source: the readings are explained by the background alone\n";
        return;
    }
    if (f.transmission_fitted)
        std::snprintf(buf, sizeof buf, "transmission per mapped surface: %.3f ± %.3f (fitted)\n",
                      f.transmission, f.transmission_sigma);
    else
        std::snprintf(buf, sizeof buf,
                      "transmission per mapped surface: %.3f (assumed: no reading is shielded by "
                      "the map)\n",
                      f.transmission);
    out << buf;
    for (std::size_t k = 0; k < f.sources.size(); ++k) {
        const auto& s = f.sources[k];
        const Eigen::Vector3d sigma = s.position_cov.diagonal().cwiseSqrt();
        std::snprintf(buf, sizeof buf,
                      "source %zu: position (%.2f, %.2f, %.2f) m ± (%.2f, %.2f, %.2f) m, 95 %% "
                      "ellipsoid semi-axes %.2f %.2f %.2f m\n",
                      k + 1, s.source.position.x(), s.source.position.y(), s.source.position.z(),
                      sigma.x(), sigma.y(), sigma.z(), s.semi_axes_95[0], s.semi_axes_95[1],
                      s.semi_axes_95[2]);
        out << buf;
        std::snprintf(buf, sizeof buf,
                      "          activity %.1f ± %.1f uSv/h at 1 m (95 %% %.1f … %.1f), %d of %zu "
                      "readings shielded by the map\n",
                      s.source.activity, s.activity_sigma, s.activity_95_low, s.activity_95_high,
                      s.shielded_readings, f.readings);
        out << buf;
    }
    if (f.covariance_error) out << "uncertainty: " << *f.covariance_error << "\n";
}

}  // namespace

std::string doseSourcesUsage() {
    DoseSourcesArguments unused;
    return doseSourcesApp(unused)->help();
}

int runDoseSources(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    DoseSourcesArguments a;
    const auto app = doseSourcesApp(a);
    if (const auto status = parseCommandLine(*app, args, out, err)) return *status;

    std::string error;
    if (!a.readings_csv.empty()) {  // the readings as given, the map from the given points
        const auto csv = readReadingsCsv(a.readings_csv, &error);
        dose::ShieldMap map(a.map);
        if (!csv || (!a.shield_points.empty() && !readShieldPoints(a.shield_points, map, &error))) {
            err << "kestrel-tool dose-sources: " << error << "\n";
            return 1;
        }
        std::vector<double> times;
        for (const auto& r : *csv)
            times.push_back(r.t);
        const double exposure = a.exposure_s > 0 ? a.exposure_s : medianGap(times);
        std::vector<dose::DoseObservation> readings;
        for (const auto& r : *csv)
            readings.push_back({r.x, r.rate, exposure});
        return fitAndPrint(a, readings, map, 0, exposure, out, err);
    }

    // Step 1.
    const auto reader = bb::LogReader::open(a.log, &error);
    if (!reader) {
        err << "kestrel-tool dose-sources: " << error << "\n";
        return 1;
    }
    const std::vector<bb::DoseRecord> dose = reader->read<bb::DoseRecord>();
    const std::vector<bb::EstimatorRecord> poses = reader->read<bb::EstimatorRecord>();
    if (!reader->endedCleanly() || !reader->problems().empty())
        err << "kestrel-tool dose-sources: note: " << a.log << ": " << reader->damageReport()
            << "\n";
    if (dose.empty()) {
        err << "kestrel-tool dose-sources: '" << a.log
            << "' holds no dose readings (the flight had no dosimeter, or the log was cut "
               "before its first reading)\n";
        return 1;
    }

    // Step 2.
    std::vector<double> times;
    for (const auto& d : dose)
        times.push_back(d.t);
    const double exposure = a.exposure_s > 0 ? a.exposure_s : medianGap(times);
    std::vector<dose::DoseObservation> readings;
    for (const auto& d : dose) {
        const auto p = positionAt(poses, d.t);
        if (p && std::isfinite(d.rate)) readings.push_back({*p, d.rate, exposure});
    }
    if (readings.empty()) {
        err << "kestrel-tool dose-sources: '" << a.log << "' holds " << dose.size()
            << " dose readings but no estimated pose at their times (" << poses.size()
            << " estimator records)\n";
        return 1;
    }

    // Steps 3-4.
    std::size_t sweeps = 0;
    const dose::ShieldMap map = shieldMap(*reader, poses, a.map, sweeps);
    return fitAndPrint(a, readings, map, sweeps, exposure, out, err);
}

namespace {

int fitAndPrint(const DoseSourcesArguments& a, const std::vector<dose::DoseObservation>& readings,
                const dose::ShieldMap& map, std::size_t sweeps, double exposure, std::ostream& out,
                std::ostream& err) {
    if (!a.shield_map_out.empty()) {
        std::ofstream xyz(a.shield_map_out);
        for (const auto& c : map.solidColumns())
            xyz << c.x() << ' ' << c.y() << ' ' << c.z() << '\n';
        if (!xyz.flush()) {
            err << "kestrel-tool dose-sources: cannot write " << a.shield_map_out << "\n";
            return 1;
        }
    }
    std::string error;
    const auto fit = dose::fitSources(readings, map, a.fit, &error);
    if (!fit) {
        err << "kestrel-tool dose-sources: " << error << "\n";
        return 1;
    }
    if (a.json)
        printJson(out, *fit, sweeps, map.solidCells(), exposure);
    else
        printTable(out, *fit, sweeps, map.solidCells(), exposure);
    return 0;
}

}  // namespace

}  // namespace kestrel::tool
