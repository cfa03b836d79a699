// drivers_bench: what the device drivers cost the vehicle (issue: "decode cost per frame next to
// the per-scan SLAM time; end-to-end latency from the emulated device's write to the stack's
// SensorFrame"). Not a test: figures only, nothing asserted.
//
// 1. Decode cost, this thread's CPU time (CLOCK_THREAD_CPUTIME_ID: not inflated when other
//    processes share the core), median and p99:
//    - SCIP 2.0 `MD` 1081-step scan (UTM-30LX geometry: steps 0..1080): the bytes the emulator's
//      UrgModel sends for the arena scans of a recorded simulated flight, each reply fed whole
//      through StreamDecoder::feed, decodeScan, ClockAligner::update and toLidarScan — what
//      Scip2Device does per reply. Timed per frame.
//    - Xbus MTData2 (the driver's output configuration: counter, fine time, status word, Euler
//      angles, acceleration, rate of turn, float32): MtiModel::sample's frames through
//      xbus::StreamDecoder::feed (one frame per call, as reads arrive), parseMtData2 and
//      toImuSample. One frame costs about as much as reading the CPU clock twice, so the clock
//      is read around batches of kXbusBatch frames and the figure is the batch time / batch size
//      (median and p99 over the batches).
//    - SRF02: decodeRange of a 2-byte reply, batches of kSrf02Batch, as above.
//    Each is also given as a fraction of its sensor's period (LiDAR 25 ms, IMU 10 ms, sonar
//    70 ms) and as a ratio to the baseline measured in the same run: the kestrel SLAM engine's
//    per-scan CPU time (SlamEngine::process) on the same recorded flight's scans (the flight of
//    `kestrel-tool bench-slam`, shorter: --seconds, default 10 s = 400 scans).
// 2. End-to-end latency, wall clock (steady_clock, one process): the emulator's models
//    (UrgModel, MtiModel, Srf02Model) behind PtyPorts, serviced every 2.5 ms by their own thread
//    as EmulatedDevices is, at the real rates (LiDAR 40 Hz, IMU 100 Hz, the sonar polled by its
//    driver every 70 ms); the real drivers (Scip2Device, XbusSerialDevice, Srf02SerialDevice)
//    on one io_context run by a second thread. Latency = the driver's sample callback (what
//    DeviceSensors queues for the SensorFrame) minus the instant just before the emulator's
//    PtyPort::write of the bytes that carried it. Each sample is matched to its write by its
//    content (a sequence number in LiDAR beam 0's range, the IMU's ax, the sonar's range), so a
//    sample lost during a handshake cannot shift the pairing. Not included: the wait of
//    DeviceSensors::poll() in the flight loop (up to one control step, 2.5 ms) — the daemon's
//    loop takes queued samples at its next step.
//
// Usage: drivers_bench [--seconds N (latency, default 10)] [--slam-seconds N (default 10)]
//                      [--frames N (decode frames per device, default 20000)]
#include <time.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <numbers>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/io_context.hpp>

#include "kestrel/drivers/scip2/device.h"
#include "kestrel/drivers/scip2/handshake.h"
#include "kestrel/drivers/scip2/scan.h"
#include "kestrel/drivers/scip2/stream_decoder.h"
#include "kestrel/drivers/scip2/time_filter.h"
#include "kestrel/drivers/srf02/reply.h"
#include "kestrel/drivers/srf02/serial_device.h"
#include "kestrel/drivers/xbus/config_sequencer.h"
#include "kestrel/drivers/xbus/encoder.h"
#include "kestrel/drivers/xbus/imu_conversion.h"
#include "kestrel/drivers/xbus/mtdata2.h"
#include "kestrel/drivers/xbus/serial_device.h"
#include "kestrel/drivers/xbus/stream_decoder.h"
#include "kestrel/protocol/percentile.h"
#include "kestrel/sim/devices/mti_model.h"
#include "kestrel/sim/devices/pty_port.h"
#include "kestrel/sim/devices/srf02_model.h"
#include "kestrel/sim/devices/urg_model.h"
#include "kestrel/slam/slam.h"
#include "slam_eval_flight.h"

namespace {

using namespace kestrel;
namespace scip2 = drivers::scip2;
namespace xbus = drivers::xbus;
namespace srf02 = drivers::srf02;
namespace devices = sim::devices;

constexpr double kLidarPeriod = 0.025, kImuPeriod = 0.010, kSonarPeriod = 0.070;  // s
constexpr std::size_t kXbusBatch = 100, kSrf02Batch = 1000;

double threadCpuUs() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) * 1e6 + static_cast<double>(ts.tv_nsec) * 1e-3;
}

using kestrel::protocol::percentile;

struct Figure {
    double median_us = 0, p99_us = 0, max_us = 0;
    std::size_t n = 0;
};

Figure figure(const std::vector<double>& us) {
    Figure f;
    f.n = us.size();
    f.median_us = percentile(us, 50);
    f.p99_us = percentile(us, 99);
    f.max_us = us.empty() ? std::nan("") : *std::max_element(us.begin(), us.end());
    return f;
}

// The sim's LiDAR with one more beam: the UTM-30LX's 1081 steps (0..1080, AFRT 540, ARES 1440),
// which geometryFor maps onto AMIN 0, AMAX 1080.
sim::LidarConfig utm30lx() {
    sim::LidarConfig c;
    c.beams = 1081;
    return c;
}

// ---------------------------------------------------------------------------------------------
// 1. Decode cost.

// The kestrel engine's CPU time per process() call over the recorded flight.
std::vector<double> slamCpuUs(const tool::SimFlight& flight) {
    struct Timed final : slam::SlamEngine {
        slam::SlamEngine& inner;
        std::vector<double> us;
        explicit Timed(slam::SlamEngine& e) : inner(e) {}
        std::string_view mode() const override { return inner.mode(); }
        slam::SlamFix process(const slam::ScanInput& in) override {
            const double t0 = threadCpuUs();
            slam::SlamFix f = inner.process(in);
            us.push_back(threadCpuUs() - t0);
            return f;
        }
        std::size_t mapSize() const override { return inner.mapSize(); }
        slam::PointCloud mapPoints() const override { return inner.mapPoints(); }
        std::size_t mapBytes() const override { return inner.mapBytes(); }
        void reset() override { inner.reset(); }
    };
    const auto engine = slam::makeSlam("kestrel");
    Timed timed(*engine);
    tool::runSimFlight(flight, timed);
    return timed.us;
}

// The UrgModel's MD replies for the flight's scans (1080 sim beams; step 1080 goes as "no
// object", as the model sends a missing beam), with their sweep instants.
std::vector<std::pair<std::string, double>> scipFrames(const tool::SimFlight& flight,
                                                       const scip2::ScanGeometry& g) {
    devices::UrgModel urg({}, g);
    urg.receive("MD0000108001000\n", 0.0);  // all steps, cluster 1, every scan, until QT
    urg.due(0.0);                           // the "00" acknowledgement
    std::vector<std::pair<std::string, double>> out;
    for (const auto& s : flight.scans) {
        urg.publish(s.input.scan);
        std::string bytes = urg.due(s.input.scan.t + 1.0);
        if (!bytes.empty()) out.emplace_back(std::move(bytes), s.input.scan.t);
    }
    return out;
}

Figure scipDecode(const std::vector<std::pair<std::string, double>>& frames,
                  const scip2::ScanGeometry& g, std::size_t count, std::size_t* beams) {
    scip2::StreamDecoder decoder;
    scip2::AlignerConfig ac;
    ac.fixed_latency_s = scip2::dataLatency(g, g.amax);
    scip2::ClockAligner aligner(ac);
    std::vector<double> us;
    us.reserve(count);
    double t_offset = 0;  // the flight is replayed; host time keeps increasing
    const double flight_span = frames.back().second - frames.front().second + kLidarPeriod;
    for (std::size_t i = 0; i < count; ++i) {
        const auto& [bytes, t] = frames[i % frames.size()];
        if (i > 0 && i % frames.size() == 0) t_offset += flight_span;
        // The reply arrives a sweep's worth after the stamp plus a little transfer time.
        const double arrival = t + t_offset + 0.0094 + 0.0005;
        const double t0 = threadCpuUs();
        auto events = decoder.feed(std::string_view(bytes));
        std::optional<scip2::DecodedScan> out;
        for (auto& e : events) {
            const auto* r = std::get_if<scip2::Response>(&e);
            if (!r || !scip2::carriesScan(*r)) continue;
            auto scan = scip2::decodeScan(*r);
            if (!scan) continue;
            const double stamp = aligner.update(scan->timestamp_ms, arrival);
            out = scip2::toLidarScan(*scan, g, stamp);
        }
        us.push_back(threadCpuUs() - t0);
        if (!out) {
            std::fprintf(stderr, "drivers_bench: a SCIP frame did not decode\n");
            std::exit(1);
        }
        *beams = out->scan.range.size();
    }
    return figure(us);
}

// An MtiModel in measurement with the driver's own output configuration.
devices::MtiModel measuringMti() {
    devices::MtiModel mti;
    const auto entries = xbus::kestrelOutputConfiguration(xbus::SequencerConfig{});
    mti.receive(xbus::encodeGoToConfig(), 0.0);
    mti.receive(xbus::encodeSetOutputConfiguration(entries), 0.0);
    mti.receive(xbus::encodeGoToMeasurement(), 0.0);
    if (!mti.measuring()) {
        std::fprintf(stderr, "drivers_bench: the MtiModel did not go to measurement\n");
        std::exit(1);
    }
    return mti;
}

Figure xbusDecode(const tool::SimFlight& flight, std::size_t count, std::size_t* frame_bytes) {
    devices::MtiModel mti = measuringMti();
    // 100 Hz samples with the flight's attitude (one per scan, at 10 ms spacing: the values only
    // need to be realistic, not a real trajectory).
    std::vector<std::vector<std::uint8_t>> frames;
    for (std::size_t i = 0; frames.size() < 1000; ++i) {
        const auto& in = flight.scans[i % flight.scans.size()].input;
        sensors::ImuSample s;
        s.t = 0.01 * static_cast<double>(i);
        s.roll = in.roll;
        s.pitch = in.pitch;
        s.yaw = in.heading;
        s.ax = 0.1 * std::sin(s.t);
        s.ay = 0.1 * std::cos(s.t);
        s.az = 9.81;
        s.gz = 0.05;
        auto f = mti.sample(s);
        if (!f.empty()) frames.push_back(std::move(f));
    }
    *frame_bytes = frames.front().size();
    xbus::StreamDecoder decoder;
    std::vector<xbus::Message> messages;
    std::vector<double> us;
    std::size_t samples = 0;
    for (std::size_t done = 0; done < count; done += kXbusBatch) {
        const double t0 = threadCpuUs();
        for (std::size_t k = 0; k < kXbusBatch; ++k) {
            messages.clear();
            decoder.feed(frames[(done + k) % frames.size()], messages);
            for (const auto& m : messages) {
                if (m.mid != xbus::mid::kMtData2) continue;
                const auto parsed = xbus::parseMtData2(m.data);
                if (!parsed.data) continue;
                const auto conv = xbus::toImuSample(*parsed.data, 1e-2 * static_cast<double>(k));
                samples += conv.sample.has_value();
            }
        }
        us.push_back((threadCpuUs() - t0) / kXbusBatch);
    }
    if (samples != us.size() * kXbusBatch) {
        std::fprintf(stderr, "drivers_bench: %zu of %zu MTData2 frames converted\n", samples,
                     us.size() * kXbusBatch);
        std::exit(1);
    }
    return figure(us);
}

Figure srf02Decode(std::size_t count) {
    std::vector<std::array<std::uint8_t, 2>> replies;
    for (int cm = 16; cm < 616; ++cm)
        replies.push_back({static_cast<std::uint8_t>(cm >> 8), static_cast<std::uint8_t>(cm)});
    std::vector<double> us;
    double sink = 0;  // keeps the decodes from being optimised away
    for (std::size_t done = 0; done < count; done += kSrf02Batch) {
        const double t0 = threadCpuUs();
        for (std::size_t k = 0; k < kSrf02Batch; ++k) {
            const auto d = srf02::decodeRange(replies[(done + k) % replies.size()],
                                              srf02::Unit::Centimetres, 0.07 * k);
            if (d.lock) sink += d.sample->range;  // beyond 6 m: NaN (no lock)
        }
        us.push_back((threadCpuUs() - t0) / kSrf02Batch);
    }
    if (!(sink > 0)) std::fprintf(stderr, "drivers_bench: no sonar reply decoded\n");
    return figure(us);
}

// ---------------------------------------------------------------------------------------------
// 2. End-to-end latency.

double now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

// Write instants by content key, per device; the drivers' callbacks look them up.
struct Matcher {
    std::mutex mutex;
    std::map<long, double> written;
    std::vector<double> latency_us;
    std::size_t unmatched = 0;

    void wrote(long key, double t) {
        std::lock_guard lock(mutex);
        written[key] = t;
    }
    void arrived(long key, double t) {
        std::lock_guard lock(mutex);
        const auto it = written.find(key);
        if (it == written.end()) {
            ++unmatched;
            return;
        }
        latency_us.push_back((t - it->second) * 1e6);
        written.erase(it);
    }
};

struct LatencyResult {
    Figure lidar, imu, sonar;
    std::size_t lidar_unmatched = 0, imu_unmatched = 0, sonar_unmatched = 0;
    std::size_t lidar_written = 0, imu_written = 0, sonar_written = 0;
};

LatencyResult latency(double seconds) {
    const std::string dir = [] {
        std::string pattern =
            (std::filesystem::temp_directory_path() / "drivers-bench-XXXXXX").string();
        if (::mkdtemp(pattern.data()) == nullptr) {
            std::perror("mkdtemp");
            std::exit(1);
        }
        return pattern;
    }();
    devices::PtyPort lidar_port(dir, "lidar"), imu_port(dir, "imu"), sonar_port(dir, "sonar");
    const scip2::ScanGeometry g = devices::geometryFor(utm30lx());
    devices::UrgModel urg({}, g);
    devices::MtiModel mti;
    devices::Srf02Model sonar;
    Matcher m_lidar, m_imu, m_sonar;
    LatencyResult r;

    boost::asio::io_context io;
    auto work = boost::asio::make_work_guard(io);
    scip2::Scip2Config lc;
    lc.endpoint = lidar_port.linkPath();
    scip2::Scip2Callbacks lcb;
    lcb.on_scan = [&](const scip2::DecodedScan& s) {
        const double t = now();
        if (!s.scan.range.empty() && std::isfinite(s.scan.range[0]))
            m_lidar.arrived(std::lround(s.scan.range[0] * 1000.0), t);
    };
    xbus::XbusSerialConfig ic;
    ic.path = imu_port.linkPath();
    ic.baud = 921600;  // as the daemon configures the MTi (thesis Table 4.2)
    xbus::XbusCallbacks icb;
    icb.on_sample = [&](const sensors::ImuSample& s) {
        m_imu.arrived(std::lround(s.ax * 100.0), now());
    };
    srf02::Srf02SerialConfig sc;
    sc.path = sonar_port.linkPath();
    srf02::Srf02Callbacks scb;
    scb.on_sample = [&](const sensors::SonarSample& s) {
        const double t = now();
        if (std::isfinite(s.range)) m_sonar.arrived(std::lround(s.range * 100.0), t);
    };
    scip2::Scip2Device lidar_dev(io, lc, now, lcb);
    xbus::XbusSerialDevice imu_dev(io, ic, now, icb);
    srf02::Srf02SerialDevice sonar_dev(io, sc, now, scb);
    for (const auto& why : {lidar_dev.start(), imu_dev.start(), sonar_dev.start()})
        if (why) {
            std::fprintf(stderr, "drivers_bench: %s\n", why->c_str());
            std::exit(1);
        }
    std::thread io_thread([&io] { io.run(); });

    // The emulator's loop, as EmulatedDevices::service runs every simulator step (2.5 ms).
    const double start = now();
    long lidar_seq = 0, imu_seq = 0;
    int sonar_cm = 20;
    double next_lidar = start, next_imu = start;
    sensors::SonarSample range;
    range.range = sonar_cm / 100.0;
    sonar.setRange(range);
    auto next_step = std::chrono::steady_clock::now();
    auto write = [](devices::PtyPort& port, const auto& bytes) {
        port.write(std::span<const std::uint8_t>(
            reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()));
    };
    while (now() - start < seconds + 2.0) {  // 2 s more for the handshakes
        const double t = now() - start;      // the models' time: s since the start
        if (auto in = lidar_port.read(); !in.empty()) {
            const std::string reply = urg.receive(
                std::string_view(reinterpret_cast<const char*>(in.data()), in.size()), t);
            if (!reply.empty()) write(lidar_port, reply);
        }
        if (auto in = imu_port.read(); !in.empty()) {
            const auto reply = mti.receive(in, t);
            if (!reply.empty()) write(imu_port, reply);
        }
        if (auto in = sonar_port.read(); !in.empty()) {
            const auto reply = sonar.receive(in, t);
            if (!reply.empty()) write(sonar_port, reply);
        }
        const double wall = now();
        if (wall >= next_lidar) {
            next_lidar += kLidarPeriod;
            sensors::LidarScan s;
            s.t = t;
            s.first_bearing = -135.0 * std::numbers::pi / 180.0;
            s.bearing_step = 0.25 * std::numbers::pi / 180.0;
            s.range.assign(1081, 5.0f);
            // The key: beam 0's range in mm (1.000 m + seq mm), exact in SCIP's 1 mm unit.
            s.range[0] = static_cast<float>(1.0 + 0.001 * static_cast<double>(lidar_seq % 20000));
            urg.publish(s);
            ++lidar_seq;
        }
        if (const std::string out = urg.due(t); !out.empty()) {
            // One reply per due() call at these rates; its key is beam 0 of the scan it carries.
            scip2::StreamDecoder peek;
            for (auto& e : peek.feed(std::string_view(out))) {
                const auto* resp = std::get_if<scip2::Response>(&e);
                if (!resp || !scip2::carriesScan(*resp)) continue;
                if (auto sc = scip2::decodeScan(*resp); sc && !sc->range_mm.empty()) {
                    m_lidar.wrote(static_cast<long>(sc->range_mm[0]), now());
                    ++r.lidar_written;
                }
            }
            write(lidar_port, out);
        }
        if (wall >= next_imu) {
            next_imu += kImuPeriod;
            sensors::ImuSample s;
            // On the 10 ms grid, not the loop's 2.5 ms steps: the model drops a sample that comes
            // less than a period after the previous one.
            s.t = kImuPeriod * static_cast<double>(imu_seq);
            s.az = 9.81;
            s.ax = 0.01 * static_cast<double>(imu_seq % 2000);  // the key, in cm/s²
            const auto frame = mti.sample(s);
            if (!frame.empty()) {
                m_imu.wrote(imu_seq % 2000, now());
                ++r.imu_written;
                write(imu_port, frame);
            }
            ++imu_seq;
        }
        if (const auto out = sonar.due(t); out.size() == 2) {
            m_sonar.wrote((out[0] << 8) | out[1], now());
            ++r.sonar_written;
            write(sonar_port, out);
            sonar_cm = sonar_cm >= 419 ? 20 : sonar_cm + 1;  // the next reply's key
            range.range = sonar_cm / 100.0;
            sonar.setRange(range);
        }
        lidar_port.flush();
        imu_port.flush();
        sonar_port.flush();
        // The first 2 s are the handshakes: their samples are not counted.
        if (now() - start < 2.0) {
            std::lock_guard a(m_lidar.mutex), b(m_imu.mutex), c(m_sonar.mutex);
            m_lidar.latency_us.clear();
            m_imu.latency_us.clear();
            m_sonar.latency_us.clear();
        }
        next_step += std::chrono::microseconds(2500);
        std::this_thread::sleep_until(next_step);
    }
    // Let the last samples arrive, then stop the drivers on their thread.
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    lidar_dev.stop();
    imu_dev.stop();
    sonar_dev.stop();
    work.reset();
    io_thread.join();
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
    r.lidar = figure(m_lidar.latency_us);
    r.imu = figure(m_imu.latency_us);
    r.sonar = figure(m_sonar.latency_us);
    r.lidar_unmatched = m_lidar.unmatched;
    r.imu_unmatched = m_imu.unmatched;
    r.sonar_unmatched = m_sonar.unmatched;
    return r;
}

double argValue(int argc, char** argv, const char* name, double fallback) {
    for (int i = 1; i + 1 < argc; ++i)
        if (std::strcmp(argv[i], name) == 0) return std::atof(argv[i + 1]);
    return fallback;
}

}  // namespace

int main(int argc, char** argv) {
    const double latency_s = argValue(argc, argv, "--seconds", 10);
    const double slam_s = argValue(argc, argv, "--slam-seconds", 10);
    const auto frames = static_cast<std::size_t>(argValue(argc, argv, "--frames", 20000));

    tool::SimFlightPlan plan;
    plan.seconds = slam_s;
    tool::SimFlight flight;
    try {
        flight = tool::recordSimFlight(plan);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "drivers_bench: %s\n", e.what());
        return 1;
    }
    if (flight.scans.empty()) {
        std::fprintf(stderr, "drivers_bench: the flight recorded no scans\n");
        return 1;
    }

    // Baseline of the same run: the kestrel SLAM engine per scan.
    const Figure slam = figure(slamCpuUs(flight));
    const scip2::ScanGeometry g = devices::geometryFor(utm30lx());
    const auto scip = scipFrames(flight, g);
    std::size_t beams = 0, xbus_bytes = 0;
    const Figure md = scipDecode(scip, g, frames, &beams);
    const Figure mt = xbusDecode(flight, frames, &xbus_bytes);
    const Figure so = srf02Decode(frames * 10);

    std::printf(
        "Decode cost per frame, CPU time of this thread (arena: the %zu scans of a recorded "
        "flight, take-off and %.0f s after it):\n",
        flight.scans.size(), slam_s);
    std::printf("  %-34s %10s %10s   %-21s %s\n", "", "median", "p99", "of the period", "/ SLAM");
    auto row = [&](const char* what, const Figure& f, double period) {
        std::printf("  %-34s %7.3f us %7.3f us   %6.4f%% / %6.4f%%   %.5f / %.5f\n", what,
                    f.median_us, f.p99_us, 100.0 * f.median_us * 1e-6 / period,
                    100.0 * f.p99_us * 1e-6 / period, f.median_us / slam.median_us,
                    f.p99_us / slam.p99_us);
    };
    std::printf("  %-34s %7.1f us %7.1f us   (baseline, %zu scans)\n",
                "SLAM kestrel, per 1080-beam scan", slam.median_us, slam.p99_us, slam.n);
    char what[64];
    std::snprintf(what, sizeof what, "SCIP MD %zu steps (%zu B)", beams, scip.front().first.size());
    row(what, md, kLidarPeriod);
    std::snprintf(what, sizeof what, "Xbus MTData2 (%zu B), batch %zu", xbus_bytes, kXbusBatch);
    row(what, mt, kImuPeriod);
    std::snprintf(what, sizeof what, "SRF02 reply (2 B), batch %zu", kSrf02Batch);
    row(what, so, kSonarPeriod);
    std::printf(
        "  (periods: LiDAR 25 ms, IMU 10 ms, sonar 70 ms; / SLAM: median / median, "
        "p99 / p99)\n");
    std::printf(
        "  all three per second at their rates: %.3f ms of CPU per s (SLAM at 40 Hz: "
        "%.2f ms per s)\n",
        (md.median_us * 40 + mt.median_us * 100 + so.median_us / kSonarPeriod) * 1e-3,
        slam.median_us * 40 * 1e-3);

    std::printf(
        "\nEnd-to-end latency, emulator's PtyPort::write -> the driver's sample callback "
        "(wall clock, %.0f s at the real rates, after 2 s of handshakes):\n",
        latency_s);
    const LatencyResult lat = latency(latency_s);
    auto lrow = [](const char* what, const Figure& f, std::size_t written, std::size_t unmatched) {
        std::printf(
            "  %-28s median %7.1f us  p99 %7.1f us  max %7.1f us  (%zu samples; %zu "
            "written in all, %zu callbacks unmatched)\n",
            what, f.median_us, f.p99_us, f.max_us, f.n, written, unmatched);
    };
    lrow("LiDAR (Scip2Device)", lat.lidar, lat.lidar_written, lat.lidar_unmatched);
    lrow("IMU (XbusSerialDevice)", lat.imu, lat.imu_written, lat.imu_unmatched);
    lrow("sonar (Srf02SerialDevice)", lat.sonar, lat.sonar_written, lat.sonar_unmatched);
    return 0;
}
