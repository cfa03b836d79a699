// SCIP 2.0 (onboard/drivers/scip2): bytes from a LiDAR's serial line or socket. Any input must
// decode to replies or precise errors, never crash or throw; the decoder's memory stays within
// its limits; every decoded scan has the announced number of values and ranges that are finite
// and non-negative or NaN; the clock aligner's estimates stay finite; the sensor-side command
// parser refuses with a 2-character status; the driver's handshake (QT .. MD) streams only what a
// geometry it accepted allows.
#include <cmath>
#include <string_view>

#include "fuzz_target.h"
#include "kestrel/drivers/scip2/command_parser.h"
#include "kestrel/drivers/scip2/handshake.h"
#include "kestrel/drivers/scip2/info.h"
#include "kestrel/drivers/scip2/scan.h"
#include "kestrel/drivers/scip2/stream_decoder.h"
#include "kestrel/drivers/scip2/time_filter.h"

namespace scip2 = kestrel::drivers::scip2;

namespace {

void checkScan(const scip2::Scan& scan, const scip2::ScanGeometry& geometry, double t) {
    fuzzCheck(scan.range_mm.size() == scan.expectedValues(), "scan value count");
    fuzzCheck(scan.intensity.empty() || scan.intensity.size() == scan.range_mm.size(),
              "intensity count");
    const auto out = scip2::toLidarScan(scan, geometry, t);
    fuzzCheck(std::isfinite(out.scan.first_bearing) && std::isfinite(out.scan.bearing_step),
              "non-finite bearings");
    fuzzCheck(std::isfinite(out.scan.t), "non-finite scan time");
    for (const float range : out.scan.range)
        fuzzCheck(std::isnan(range) || (std::isfinite(range) && range >= 0),
                  "a range neither finite and >= 0 nor NaN");
}

// The scan decoder alone, past the sums that random bytes almost never get right: the input's
// lines become echo and data lines of a reply whose status says "scan".
void fuzzScanDecoder(std::string_view bytes, const scip2::ScanGeometry& geometry) {
    scip2::Response r;
    std::size_t pos = 0;
    bool first = true;
    while (pos <= bytes.size() && r.data.size() < 256) {
        const auto lf = bytes.find('\n', pos);
        const auto line = bytes.substr(pos, lf == std::string_view::npos ? lf : lf - pos);
        if (first) {
            if (!scip2::parseEcho(line, r)) return;
            first = false;
        } else {
            r.data.emplace_back(line);
        }
        if (lf == std::string_view::npos) break;
        pos = lf + 1;
    }
    r.status = !r.command.empty() && r.command[0] == 'M' ? "99" : "00";
    if (const auto scan = scip2::decodeScan(r)) checkScan(*scan, geometry, 0);
}

// The driver's handshake (handshake.h) fed replies made from the input past the sums: blocks
// separated by an empty line, each an echo, a status and KEY:VALUE data lines — so that a
// garbled or hostile sensor reaches PP, MD and the stream. Whatever it answers, the handshake
// writes whole command lines, fails with a reason, and streams only a request within AMIN..AMAX
// of a geometry it accepted.
void fuzzHandshake(std::string_view bytes) {
    scip2::HandshakeConfig config;
    config.cluster = bytes.empty() ? 1 : bytes[0] % 4;
    scip2::Handshake h(config);
    double now = 0;
    auto check = [&](const scip2::HandshakeOutput& out) {
        fuzzCheck(out.write.empty() || out.write.back() == '\n', "a command without its LF");
        if (out.failed) fuzzCheck(h.failure() && !h.failure()->empty(), "a failure without text");
        if (h.streaming()) {
            const scip2::ScanGeometry& g = h.geometry();
            fuzzCheck(g.ares > 0 && g.scan_rpm > 0 && g.amin <= g.amax, "streaming on bad PP");
            fuzzCheck(h.request().start_step >= g.amin && h.request().end_step <= g.amax &&
                          h.request().start_step <= h.request().end_step,
                      "a scan request outside AMIN..AMAX");
            const double latency = scip2::dataLatency(g, h.request().end_step);
            fuzzCheck(std::isfinite(latency) && latency >= 0, "a bad data latency");
        }
    };
    check(h.start(now));
    std::size_t pos = 0;
    while (pos < bytes.size() && !h.streaming() && h.step() != scip2::HandshakeStep::Failed) {
        auto end = bytes.find("\n\n", pos);
        if (end == std::string_view::npos) end = bytes.size();
        const std::string_view block = bytes.substr(pos, end - pos);
        pos = end + 2;
        scip2::Response r;
        std::size_t line_start = 0;
        int line = 0;
        while (line_start <= block.size()) {
            const auto lf = block.find('\n', line_start);
            const auto text =
                block.substr(line_start, lf == std::string_view::npos ? lf : lf - line_start);
            if (line == 0) {
                if (!scip2::parseEcho(text, r)) break;
            } else if (line == 1) {
                r.status = std::string(text.substr(0, 2));
            } else {
                r.data.emplace_back(text);
            }
            ++line;
            if (lf == std::string_view::npos) break;
            line_start = lf + 1;
        }
        if (line < 2 || r.status.size() != 2) {
            now += 0.6;  // a reply that never comes: the step's timeout
            check(h.onTime(now));
            continue;
        }
        now += 0.01;
        check(h.onResponse(r, now));
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    scip2::DecoderLimits limits;
    limits.max_line_bytes = 128;
    limits.max_response_bytes = 4096;
    scip2::StreamDecoder decoder(limits);
    scip2::ClockAligner aligner;
    scip2::ScanGeometry geometry;
    geometry.ares = 1440;
    geometry.amax = 1080;
    geometry.afrt = 540;
    geometry.scan_rpm = 2400;
    geometry.dmin_mm = 23;
    geometry.dmax_mm = 60000;
    // Feed in chunks whose sizes come from the input itself, so that splits are explored too.
    const std::size_t chunk = size == 0 ? 1 : 1 + data[0] % 61;
    double host = 0;
    for (std::size_t pos = 0; pos < size; pos += chunk) {
        const auto events = decoder.feed(bytes.substr(pos, chunk));
        fuzzCheck(decoder.bufferedBytes() <= limits.max_response_bytes + limits.max_line_bytes,
                  "decoder buffer beyond its limits");
        for (const auto& e : events) {
            const auto* r = std::get_if<scip2::Response>(&e);
            if (!r) {
                fuzzCheck(!std::get<scip2::DecodeError>(e).message.empty(), "error without text");
                continue;
            }
            fuzzCheck(r->status.size() == 2, "a reply without a 2-character status");
            (void)scip2::parseVersion(*r);
            (void)scip2::parseState(*r);
            if (const auto g = scip2::parseParameters(*r)) {
                fuzzCheck(g->ares > 0 && g->scan_rpm > 0, "PP accepted a non-positive ARES/SCAN");
                fuzzCheck(std::isfinite(g->bearingOfStep(g->amax)), "PP gave a non-finite bearing");
            }
            const auto scan = scip2::decodeScan(*r);
            if (!scan) continue;
            host += 0.025;
            const double t = aligner.update(scan->timestamp_ms, host);
            fuzzCheck(std::isfinite(t), "non-finite aligned time");
            checkScan(*scan, geometry, t);
        }
    }
    fuzzScanDecoder(bytes, geometry);
    fuzzHandshake(bytes);
    // The sensor-side command parser (device emulator) on the first line.
    const auto p = scip2::parseHostCommand(bytes.substr(0, bytes.find('\n')), 1080);
    fuzzCheck(p.ok || p.status.size() == 2, "a refused command without a 2-character status");
    return 0;
}
