// kestrel-tool export / log-info: black-box logs to CSV, and a log's summary.
//
// CSV (RFC 4180): one file per stream, DIR/<stream>.csv, a header row of the field names whose
// first column is t (s since the flight's start), rows in recording order, CRLF line ends,
// numbers with 17 significant digits (they read back exactly), NaN as an empty field, booleans
// 0/1, text quoted when it holds a comma, quote, CR or LF (quotes doubled). LiDAR scans: one row
// per scan, t, first_bearing, bearing_step, n, r0 ... r(N-1), N the most beams of any scan
// (rows with fewer beams leave the rest empty). Raw chunks (--record-raw): raw.csv has each chunk
// as hex; DIR/raw-<device>.bin has each device's received bytes, concatenated in recording order
// — the byte stream the driver read, which `kestrel-tool decode` reads like any capture.
#include "export.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <string>
#include <type_traits>
#include <variant>

#include "command_line.h"
#include "kestrel/blackbox/raw_replay.h"
#include "kestrel/protocol/blackbox/log_finish.h"
#include "kestrel/protocol/blackbox/log_format.h"
#include "kestrel/protocol/blackbox/log_reader.h"

namespace kestrel::tool {

namespace bb = protocol::blackbox;

namespace {

std::unique_ptr<CLI::App> exportApp(std::string& log, std::string& dir) {
    auto app = commandApp(
        "export",
        "Writes one CSV file per stream of the black-box log LOG into DIR (created if missing):\n"
        "DIR/imu.csv, DIR/lidar.csv, ... Each has a header row whose first column is t (seconds\n"
        "since the flight's start). NaN is an empty field; text is quoted as in RFC 4180. LiDAR:\n"
        "one row per scan: t, first_bearing, bearing_step, n, r0 ... (metres). Raw device bytes\n"
        "(kestrel-onboard --record-raw): raw.csv (one chunk per row, bytes as hex) and, per "
        "device,\nDIR/raw-lidar.bin, raw-imu.bin, raw-sonar.bin: every byte the driver read, in "
        "order, for\nkestrel-tool decode scip2|xbus|srf02 FILE. A damaged log is exported as far "
        "as it can be\nread, and what was lost is reported on stderr.\n");
    app->add_option("LOG", log, "the black-box log (.kbb)")->type_name("FILE")->required();
    app->add_option("--csv", dir, "the folder the CSV files go to")->type_name("DIR")->required();
    return app;
}

std::unique_ptr<CLI::App> logInfoApp(std::string& log, bool& repair) {
    auto app = commandApp(
        "log-info",
        "Prints the flight header of the black-box log LOG, the record count and time span of "
        "each\nstream, and whether the log is complete or what a crash or cut lost.\n");
    app->add_option("LOG", log, "the black-box log (.kbb)")->type_name("FILE")->required();
    app->add_flag(
        "--repair", repair,
        "first makes a log a crash left as two files (LOG and LOG-wal) one file, with\n"
        "every complete transaction, and says what was recovered. WAL bytes that cannot\n"
        "be used are kept in LOG-wal.unrecovered. What cannot be made whole without loss\n"
        "is left as it is (exit 1). A log being recorded is refused.");
    return app;
}

}  // namespace

std::string exportUsage() {
    std::string log, dir;
    return exportApp(log, dir)->help();
}

std::string logInfoUsage() {
    std::string log;
    bool repair = false;
    return logInfoApp(log, repair)->help();
}

namespace {

// The shortest text that reads back to exactly v (std::to_chars): 0.08, not
// 0.080000000000000002. NaN: an empty field.
std::string number(double v) {
    if (std::isnan(v)) return "";
    char buf[40];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

std::string csvText(const std::string& s) {
    if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) {
        if (c == '"') q += '"';
        q += c;
    }
    return q + "\"";
}

// A raw chunk in the CSV: two lower-case hex digits per byte (raw-<device>.bin has the bytes).
std::string hexText(const std::vector<std::uint8_t>& bytes) {
    static constexpr char kDigits[] = "0123456789abcdef";
    std::string s;
    s.reserve(bytes.size() * 2);
    for (const std::uint8_t b : bytes) {
        s += kDigits[b >> 4];
        s += kDigits[b & 0xF];
    }
    return s;
}

template <class T>
std::string cell(const T& v) {
    if constexpr (std::is_same_v<T, double>)
        return number(v);
    else if constexpr (std::is_same_v<T, bool>)
        return v ? "1" : "0";
    else if constexpr (std::is_same_v<T, std::int64_t>)
        return std::to_string(v);
    else if constexpr (std::is_same_v<T, std::vector<std::uint8_t>>)
        return hexText(v);
    else
        return csvText(v);
}

constexpr const char* kEol = "\r\n";

// Writes R's stream to `file`; returns the number of rows, or -1 when the file cannot be written.
template <class R>
long long exportStream(bb::LogReader& reader, const std::string& file) {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    if (!out) return -1;
    long long rows = 0;
    if constexpr (std::is_same_v<R, bb::LidarRecord>) {
        std::size_t beams = 0;
        reader.forEach<R>([&](const R& r) { beams = std::max(beams, r.ranges.size()); });
        out << "t,first_bearing,bearing_step,n";
        for (std::size_t i = 0; i < beams; ++i)
            out << ",r" << i;
        out << kEol;
        reader.forEach<R>([&](const R& r) {
            out << number(r.t) << ',' << number(r.first_bearing) << ',' << number(r.bearing_step)
                << ',' << r.ranges.size();
            for (std::size_t i = 0; i < beams; ++i)
                out << ',' << (i < r.ranges.size() ? number(r.ranges[i]) : "");
            out << kEol;
            ++rows;
        });
    } else {
        bool first = true;
        bb::forEachField<R>([&](const auto& f) {
            out << (first ? "" : ",") << f.name;
            first = false;
        });
        out << kEol;
        reader.forEach<R>([&](const R& r) {
            bool first_cell = true;
            bb::forEachField<R>([&](const auto& f) {
                out << (first_cell ? "" : ",") << cell(r.*(f.member));
                first_cell = false;
            });
            out << kEol;
            ++rows;
        });
    }
    out.flush();
    return out ? rows : -1;
}

template <std::size_t... I>
bool exportAll(bb::LogReader& reader, const std::string& dir, std::ostream& out, std::ostream& err,
               std::index_sequence<I...>) {
    bool ok = true;
    auto one = [&](auto tag) {
        using R = typename decltype(tag)::type;
        const std::string file =
            (std::filesystem::path(dir) / (std::string(R::kStream) + ".csv")).string();
        const long long rows = exportStream<R>(reader, file);
        if (rows < 0) {
            err << "kestrel-tool export: cannot write " << file << "\n";
            ok = false;
        } else {
            out << file << "\t" << rows << " rows\n";
        }
    };
    (one(std::type_identity<std::variant_alternative_t<I, bb::Record>>{}), ...);
    return ok;
}

std::unique_ptr<bb::LogReader> openLog(const std::string& path, const char* cmd,
                                       std::ostream& err) {
    std::string error;
    auto reader = bb::LogReader::open(path, &error);
    if (!reader) err << "kestrel-tool " << cmd << ": " << error << "\n";
    return reader;
}

}  // namespace

int runExport(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    std::string log, dir;
    const auto app = exportApp(log, dir);
    if (const auto status = parseCommandLine(*app, args, out, err)) return *status;
    auto reader = openLog(log, "export", err);
    if (!reader) return 1;
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) {
        err << "kestrel-tool export: cannot create " << dir << ": " << ec.message() << "\n";
        return 1;
    }
    bool ok = exportAll(*reader, dir, out, err, std::make_index_sequence<bb::kStreamCount>{});
    if (reader->summary(bb::Stream::Raw).count > 0) {
        for (const char* device : {"lidar", "imu", "sonar"}) {
            const auto bytes = blackbox::receivedBytes(*reader, device);
            if (bytes.empty()) continue;
            const std::string file =
                (std::filesystem::path(dir) / ("raw-" + std::string(device) + ".bin")).string();
            std::ofstream bin(file, std::ios::binary | std::ios::trunc);
            bin.write(reinterpret_cast<const char*>(bytes.data()),
                      static_cast<std::streamsize>(bytes.size()));
            bin.flush();
            if (!bin) {
                err << "kestrel-tool export: cannot write " << file << "\n";
                ok = false;
            } else {
                out << file << "\t" << bytes.size() << " bytes\n";
            }
        }
    }
    if (!reader->endedCleanly() || !reader->problems().empty())
        err << "kestrel-tool export: " << log << ": " << reader->damageReport() << "\n";
    return ok ? 0 : 1;
}

namespace {

// log-info --repair: the pair made one file (log_finish.h), what was recovered on `out`.
bool repairLog(const std::string& log, std::ostream& out, std::ostream& err) {
    const bb::FinishReport r = bb::finishLog(log);
    if (!r.ok()) {
        err << "kestrel-tool log-info: " << r.message << "\n";
        return false;
    }
    out << "repair         " << r.message << "\n";
    if (r.outcome == bb::FinishReport::Outcome::Finished)
        out << "recovered      " << r.records << " records: " << r.perStreamText() << "\n";
    out << "\n";
    return true;
}

}  // namespace

int runLogInfo(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    bool repair = false;
    std::string log;
    const auto app = logInfoApp(log, repair);
    if (const auto status = parseCommandLine(*app, args, out, err)) return *status;
    if (repair && !repairLog(log, out, err)) return 1;
    auto reader = openLog(log, "log-info", err);
    if (!reader) return 1;
    const auto& h = reader->header();
    out << "log            " << log << "\n"
        << "format         " << reader->formatVersion() << "\n"
        << "start          " << h.start_wall_time << " (unix " << number(h.start_unix) << ")\n"
        << "daemon         " << h.daemon_version << "\n"
        << "scenario       " << (h.scenario.empty() ? "(real flight)" : h.scenario) << "\n"
        << "seed           " << h.seed << "\n"
        << "log index      "
        << (h.log_index > 0
                ? std::to_string(h.log_index) + " of its daemon run (one log per flight)"
                : std::string("not recorded (format 1)"))
        << "\n"
        << "raw bytes      "
        << (h.raw_devices.empty() ? std::string("not recorded") : "recorded: " + h.raw_devices)
        << "\n"
        << "config         " << h.config.size() << " bytes\n"
        << "files          "
        << (std::filesystem::exists(bb::walPath(log))
                ? "two (LOG and LOG-wal: being recorded, or left by a crash; --repair makes it one)"
                : "one")
        << "\n"
        << "\nstream         records       t first     t last\n";
    for (std::size_t i = 0; i < bb::kStreamCount; ++i) {
        const auto s = static_cast<bb::Stream>(i);
        const auto& sum = reader->summary(s);
        char line[128];
        if (sum.count)
            std::snprintf(line, sizeof line, "%-12s %9llu %12.3f %10.3f\n", bb::streamName(s),
                          static_cast<unsigned long long>(sum.count), sum.t_first, sum.t_last);
        else
            std::snprintf(line, sizeof line, "%-12s %9d %12s %10s\n", bb::streamName(s), 0, "-",
                          "-");
        out << line;
    }
    out << "\n" << reader->damageReport() << "\n";
    return 0;
}

}  // namespace kestrel::tool
