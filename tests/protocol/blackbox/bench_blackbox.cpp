// Figures behind the format decision in protocol/BLACKBOX.md (not a test; prints numbers).
// Writes FLIGHT_S seconds of a typical flight's records (40 Hz 1080-beam scans, 100 Hz IMU,
// commands, estimator, setpoint, truth, 4 control loops, 40 Hz SLAM fixes, 25 Hz baro, 10 Hz
// sonar, 25 Hz TEL lines) as fast as possible, one transaction per 100 ms of flight, with:
//   - the SQLite WAL writer (page sizes 1024..16384, synchronous NORMAL and FULL);
//   - an append-only framed file (u32 length + u32 CRC32 + payload), fdatasync per 100 ms.
// For each: wall time per flight second (how far below real time it stays), CPU time, and bytes on
// disk per flight second.
//   usage: bench_blackbox [FLIGHT_S=20] [DIR=/tmp]
#include <fcntl.h>
#include <sys/resource.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "blackbox_test_support.h"
#include "kestrel/protocol/blackbox/log_format.h"
#include "kestrel/protocol/blackbox/log_reader.h"
#include "kestrel/protocol/blackbox/log_writer.h"

namespace bb = kestrel::protocol::blackbox;
namespace fs = std::filesystem;

namespace {

// Records of one 100 ms period starting at t (rates as in the header comment).
std::vector<bb::Record> period(double t, int k) {
    std::vector<bb::Record> v;
    auto add = [&](bb::Stream s, int per_period) {
        for (int i = 0; i < per_period; ++i)
            v.push_back(bb::test::makeRecord(s, t + 0.1 * i / per_period, k + i));
    };
    add(bb::Stream::Lidar, 4);
    add(bb::Stream::SlamFix, 4);
    add(bb::Stream::Imu, 10);
    add(bb::Stream::Command, 10);
    add(bb::Stream::Estimator, 10);
    add(bb::Stream::Setpoint, 10);
    add(bb::Stream::Truth, 10);
    add(bb::Stream::Control, 40);
    add(bb::Stream::Baro, 3);
    add(bb::Stream::Sonar, 1);
    add(bb::Stream::Rllc, 3);
    return v;
}

double cpuSeconds() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
           1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

std::uint32_t crc32(const unsigned char* p, std::size_t n) {
    static const auto table = [] {
        std::array<std::uint32_t, 256> t{};
        for (std::uint32_t i = 0; i < 256; ++i) {
            std::uint32_t c = i;
            for (int j = 0; j < 8; ++j)
                c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
            t[i] = c;
        }
        return t;
    }();
    std::uint32_t c = 0xFFFFFFFFu;
    for (std::size_t i = 0; i < n; ++i)
        c = table[(c ^ p[i]) & 0xFF] ^ (c >> 8);
    return c ^ 0xFFFFFFFFu;
}

// Field-by-field binary serialisation (what a framed format would store).
void serialize(const bb::Record& r, std::vector<unsigned char>& out) {
    out.clear();
    out.push_back(static_cast<unsigned char>(r.index()));
    std::visit(
        [&](const auto& x) {
            using R = std::decay_t<decltype(x)>;
            bb::forEachField<R>([&](const auto& f) {
                const auto& v = x.*(f.member);
                using T = std::decay_t<decltype(v)>;
                auto put = [&](const void* p, std::size_t n) {
                    const auto* b = static_cast<const unsigned char*>(p);
                    out.insert(out.end(), b, b + n);
                };
                if constexpr (std::is_same_v<T, std::string>) {
                    const auto n = static_cast<std::uint32_t>(v.size());
                    put(&n, 4);
                    put(v.data(), v.size());
                } else if constexpr (std::is_same_v<T, std::vector<float>>) {
                    const auto n = static_cast<std::uint32_t>(v.size());
                    put(&n, 4);
                    put(v.data(), v.size() * 4);
                } else {
                    put(&v, sizeof v);
                }
            });
        },
        r);
}

struct Figures {
    double wall_per_s, cpu_per_s, bytes_per_s;
};

// Opening a log (copy + WAL recovery) and reading every record, per flight second.
void benchReader(const std::string& path, int flight_s) {
    const auto w0 = std::chrono::steady_clock::now();
    std::string error;
    auto r = bb::LogReader::open(path, &error);
    if (!r) {
        std::fprintf(stderr, "%s\n", error.c_str());
        return;
    }
    const double open_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
    std::size_t n = 0;
    r->forEach<bb::LidarRecord>([&](const bb::LidarRecord&) { ++n; });
    r->forEach<bb::ImuRecord>([&](const bb::ImuRecord&) { ++n; });
    r->forEach<bb::ControlRecord>([&](const bb::ControlRecord&) { ++n; });
    const double all_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
    std::printf(
        "reader: open %.1f ms, open + read lidar/imu/control (%zu records) %.1f ms, for %d s of "
        "flight\n",
        1000 * open_s, n, 1000 * all_s, flight_s);
}

Figures benchSqlite(const std::string& dir, int flight_s, int page_size, bb::SyncMode sync,
                    bool read_back = false) {
    const std::string path = dir + "/bench.kbb";
    fs::remove(path);
    fs::remove(path + "-wal");
    bb::WriterOptions o;
    o.page_size = page_size;
    o.sync = sync;
    std::string error;
    const double c0 = cpuSeconds();
    const auto w0 = std::chrono::steady_clock::now();
    auto w = bb::LogWriter::create(path, {}, o, &error);
    if (!w) {
        std::fprintf(stderr, "%s\n", error.c_str());
        return {};
    }
    for (int p = 0; p < flight_s * 10; ++p) {
        for (const auto& r : period(0.1 * p, p))
            w->append(r);
        w->commit();
    }
    w->close(flight_s);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
    const double cpu = cpuSeconds() - c0;
    const double bytes = static_cast<double>(fs::file_size(path) + fs::file_size(path + "-wal"));
    if (read_back) benchReader(path, flight_s);
    fs::remove(path);
    fs::remove(path + "-wal");
    return {wall / flight_s, cpu / flight_s, bytes / flight_s};
}

Figures benchFramed(const std::string& dir, int flight_s) {
    const std::string path = dir + "/bench.kbf";
    const double c0 = cpuSeconds();
    const auto w0 = std::chrono::steady_clock::now();
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    std::vector<unsigned char> payload, buf;
    for (int p = 0; p < flight_s * 10; ++p) {
        buf.clear();
        for (const auto& r : period(0.1 * p, p)) {
            serialize(r, payload);
            const auto n = static_cast<std::uint32_t>(payload.size());
            const std::uint32_t c = crc32(payload.data(), payload.size());
            buf.insert(buf.end(), reinterpret_cast<const unsigned char*>(&n),
                       reinterpret_cast<const unsigned char*>(&n) + 4);
            buf.insert(buf.end(), reinterpret_cast<const unsigned char*>(&c),
                       reinterpret_cast<const unsigned char*>(&c) + 4);
            buf.insert(buf.end(), payload.begin(), payload.end());
        }
        if (::write(fd, buf.data(), buf.size()) != static_cast<ssize_t>(buf.size())) break;
        ::fdatasync(fd);
    }
    ::close(fd);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
    const double cpu = cpuSeconds() - c0;
    const double bytes = static_cast<double>(fs::file_size(path));
    fs::remove(path);
    return {wall / flight_s, cpu / flight_s, bytes / flight_s};
}

void print(const char* what, const Figures& f) {
    std::printf("%-34s %8.2f ms %8.2f ms %10.0f kB\n", what, 1000 * f.wall_per_s,
                1000 * f.cpu_per_s, f.bytes_per_s / 1000);
}

}  // namespace

int main(int argc, char** argv) {
    const int flight_s = argc > 1 ? std::atoi(argv[1]) : 20;
    const std::string dir = argc > 2 ? argv[2] : fs::temp_directory_path().string();
    std::size_t raw = 0;
    for (int p = 0; p < 10; ++p)
        for (const auto& r : period(0.1 * p, p))
            raw += bb::recordBytes(r);
    std::printf("flight of %d s, %zu records/s, ≈ %.0f kB/s of record data, in %s\n", flight_s,
                period(0, 0).size() * 10, raw / 1000.0, dir.c_str());
    std::printf("%-34s %11s %11s %13s\n", "per flight second:", "wall", "cpu", "on disk");
    for (int ps : {1024, 4096, 8192, 16384}) {
        for (auto sync : {bb::SyncMode::Normal, bb::SyncMode::Full}) {
            char label[64];
            std::snprintf(label, sizeof label, "sqlite wal page %5d sync %s", ps,
                          sync == bb::SyncMode::Full ? "FULL" : "NORMAL");
            print(label, benchSqlite(dir, flight_s, ps, sync));
        }
    }
    print("framed file + fdatasync/100 ms", benchFramed(dir, flight_s));
    benchSqlite(dir, flight_s, 1024, bb::SyncMode::Full, true);
    return 0;
}
