// kestrel-tool export LOG --csv DIR: one CSV per stream whose rows parse back (RFC 4180) into
// exactly the records written; kestrel-tool log-info: header, counts and damage.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "blackbox_test_support.h"
#include "kestrel/protocol/blackbox/log_reader.h"
#include "kestrel/protocol/blackbox/log_writer.h"

namespace bb = kestrel::protocol::blackbox;
using kestrel::protocol::blackbox::test::TempDir;

#ifdef KESTREL_TOOL

namespace {

struct Run {
    int status = -1;
    std::string out;
};

Run run(const std::string& args) {
    Run r;
    const std::string cmd = std::string(KESTREL_TOOL) + " " + args + " 2>&1";
    FILE* p = ::popen(cmd.c_str(), "r");
    if (!p) return r;
    std::array<char, 4096> buf{};
    std::size_t n;
    while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0)
        r.out.append(buf.data(), n);
    const int st = ::pclose(p);
    r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    return r;
}

// RFC 4180: fields separated by commas, records by CRLF, quoted fields may hold , " CR LF.
std::vector<std::vector<std::string>> parseCsv(const std::string& text) {
    std::vector<std::vector<std::string>> rows;
    std::vector<std::string> row;
    std::string field;
    bool quoted = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (quoted) {
            if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
                field += '"';
                ++i;
            } else if (c == '"') {
                quoted = false;
            } else {
                field += c;
            }
        } else if (c == '"') {
            quoted = true;
        } else if (c == ',') {
            row.push_back(field);
            field.clear();
        } else if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') {
            row.push_back(field);
            field.clear();
            rows.push_back(row);
            row.clear();
            ++i;
        } else {
            field += c;
        }
    }
    return rows;
}

std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

double num(const std::string& s) {
    return s.empty() ? std::nan("") : std::stod(s);
}

template <class R>
R fromRow(const std::vector<std::string>& row) {
    R r;
    std::size_t i = 0;
    bb::forEachField<R>([&](const auto& f) {
        auto& v = r.*(f.member);
        using T = std::decay_t<decltype(v)>;
        const std::string& s = row.at(i++);
        if constexpr (std::is_same_v<T, double>)
            v = num(s);
        else if constexpr (std::is_same_v<T, bool>)
            v = s == "1";
        else if constexpr (std::is_same_v<T, std::int64_t>)
            v = std::stoll(s);
        else if constexpr (std::is_same_v<T, std::string>)
            v = s;
        else if constexpr (std::is_same_v<T, std::vector<std::uint8_t>>)
            for (std::size_t b = 0; b + 1 < s.size(); b += 2)  // raw bytes: hex digits
                v.push_back(static_cast<std::uint8_t>(std::stoul(s.substr(b, 2), nullptr, 16)));
    });
    return r;
}

template <class R>
void expectCsv(const std::string& dir, const std::vector<bb::Record>& written) {
    std::vector<R> expected;
    for (const auto& w : written) {
        if (std::holds_alternative<R>(w)) expected.push_back(std::get<R>(w));
    }
    const auto rows = parseCsv(slurp(dir + "/" + R::kStream + ".csv"));
    ASSERT_FALSE(rows.empty()) << R::kStream;
    EXPECT_EQ(rows[0].at(0), "t") << R::kStream;
    ASSERT_EQ(rows.size(), expected.size() + 1) << R::kStream;
    for (std::size_t k = 0; k < expected.size(); ++k) {
        const auto& row = rows[k + 1];
        ASSERT_EQ(row.size(), rows[0].size()) << R::kStream << " row " << k;
        R got;
        if constexpr (std::is_same_v<R, bb::LidarRecord>) {
            got.t = num(row[0]);
            got.first_bearing = num(row[1]);
            got.bearing_step = num(row[2]);
            const auto n = std::stoul(row[3]);
            for (std::size_t b = 0; b < n; ++b)
                got.ranges.push_back(row[4 + b].empty() ? std::nanf("") : std::stof(row[4 + b]));
        } else {
            got = fromRow<R>(row);
        }
        EXPECT_TRUE(bb::test::sameRecord(got, expected[k])) << R::kStream << " row " << k;
    }
}

template <std::size_t... I>
void expectAllCsv(const std::string& dir, const std::vector<bb::Record>& written,
                  std::index_sequence<I...>) {
    (expectCsv<std::variant_alternative_t<I, bb::Record>>(dir, written), ...);
}

std::string writeLog(const TempDir& dir, std::vector<bb::Record>& written, bool close) {
    const std::string path = dir.file("flight.kbb");
    std::string error;
    auto w = bb::LogWriter::create(
        path, {"2026-12-14T17:05:12.000Z", 1797267912, "kestrel 0.1", "hall", 3, "x = 1", 2, ""},
        {}, &error);
    EXPECT_TRUE(w) << error;
    for (int k = 0; k < 12; ++k) {
        for (std::size_t s = 0; s < bb::kStreamCount; ++s) {
            written.push_back(bb::test::makeRecord(static_cast<bb::Stream>(s), 0.05 * k, k));
            EXPECT_TRUE(w->append(written.back()));
        }
        EXPECT_TRUE(w->commit());
    }
    if (close) {
        EXPECT_TRUE(w->close(0.6));
    }
    return path;
}

}  // namespace

TEST(BlackboxExport, CsvRoundTripOfEveryStream) {
    TempDir dir;
    std::vector<bb::Record> written;
    const auto log = writeLog(dir, written, true);
    const auto r = run("export " + log + " --csv " + dir.file("csv"));
    ASSERT_EQ(r.status, 0) << r.out;
    expectAllCsv(dir.file("csv"), written, std::make_index_sequence<bb::kStreamCount>{});
    // Scans: t, first_bearing, bearing_step, n, then one column per beam.
    const auto lidar = parseCsv(slurp(dir.file("csv/lidar.csv")));
    EXPECT_EQ(lidar[0].size(), 4u + 1080u);
    EXPECT_EQ(lidar[0][4], "r0");
    // Numbers are the shortest text that reads back exactly: 0.05, not 0.050000000000000003.
    EXPECT_EQ(lidar[2][0], "0.05");
}

TEST(BlackboxExport, LogInfoShowsHeaderCountsAndDamage) {
    TempDir dir;
    std::vector<bb::Record> written;
    const auto log = writeLog(dir, written, false);  // as a crash leaves it
    const auto r = run("log-info " + log);
    ASSERT_EQ(r.status, 0) << r.out;
    EXPECT_NE(r.out.find("2026-12-14T17:05:12.000Z"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("hall"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("log index      2 of its daemon run"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("imu                 12"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("did not end cleanly"), std::string::npos) << r.out;
    // A damaged log still exports, with the damage on stderr.
    const auto e = run("export " + log + " --csv " + dir.file("csv"));
    EXPECT_EQ(e.status, 0) << e.out;
    EXPECT_NE(e.out.find("did not end cleanly"), std::string::npos) << e.out;
}

TEST(BlackboxExport, BadUsageAndMissingLog) {
    TempDir dir;
    EXPECT_EQ(run("export").status, 2);
    EXPECT_EQ(run("export a.kbb").status, 2);
    EXPECT_EQ(run("export a.kbb --csv d --bogus").status, 2);
    const auto r = run("export " + dir.file("none.kbb") + " --csv " + dir.file("d"));
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.out.find("no such log"), std::string::npos) << r.out;
    EXPECT_EQ(run("log-info").status, 2);
    EXPECT_EQ(run("log-info " + dir.file("none.kbb")).status, 1);
}

// The command lines are CLI11's (command_line.h): the first line names the option, then the help.
TEST(BlackboxExport, UsageErrorsNameTheOption) {
    auto first_line = [](const auto& r) { return r.out.substr(0, r.out.find('\n')); };
    EXPECT_EQ(first_line(run("export")), "kestrel-tool export: LOG is required");
    EXPECT_EQ(first_line(run("export a.kbb")), "kestrel-tool export: --csv is required");
    EXPECT_EQ(first_line(run("export a.kbb --csv d --bogus")),
              "kestrel-tool export: unknown option '--bogus' (see --help)");
    EXPECT_EQ(first_line(run("export a.kbb --cvs d")),
              "kestrel-tool export: unknown option '--cvs': did you mean --csv? (see --help)");
    EXPECT_EQ(first_line(run("export a.kbb b.kbb --csv d")),
              "kestrel-tool export: unexpected argument 'b.kbb' (see --help)");
    EXPECT_EQ(first_line(run("log-info --repiar a.kbb")),
              "kestrel-tool log-info: unknown option '--repiar': did you mean --repair? (see "
              "--help)");
    const auto help = run("log-info --help");
    EXPECT_EQ(help.status, 0);
    EXPECT_NE(help.out.find("Usage: kestrel-tool log-info [OPTIONS] LOG"), std::string::npos)
        << help.out;
    EXPECT_NE(help.out.find("  --repair"), std::string::npos) << help.out;
}

#endif  // KESTREL_TOOL
