#include "kestrel/drivers/scip2/scan_replay.h"

#include <algorithm>
#include <charconv>
#include <string_view>
#include <variant>

#include "kestrel/drivers/scip2/handshake.h"
#include "kestrel/drivers/scip2/info.h"

namespace kestrel::drivers::scip2 {

ScanReplay::ScanReplay(ScanReplayConfig config) : config_(config), aligner_(config.aligner) {}

void ScanReplay::sent(std::span<const std::uint8_t> bytes, double) {
    const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    if (!text.starts_with("QT\n")) return;
    // Scip2Device resets its decoder at every open, right before this QT (nothing is read in
    // between); the QT of stop() ends the link, so the reset changes nothing there.
    ++stats_.sessions;
    decoder_.reset();
    quit_seen_ = false;
    streaming_ = false;
    closed_ = false;
    geometry_.reset();
}

std::vector<DecodedScan> ScanReplay::received(std::span<const std::uint8_t> bytes, double t) {
    std::vector<DecodedScan> out;
    for (const DecodeEvent& e : decoder_.feed(bytes)) {
        if (closed_) break;  // the live driver stopped reading this link here
        if (const auto* r = std::get_if<Response>(&e)) handle(*r, t, out);
    }
    return out;
}

void ScanReplay::handle(const Response& r, double t, std::vector<DecodedScan>& out) {
    if (!streaming_) {
        ++stats_.ignored;
        if (r.command == "QT") {
            quit_seen_ = true;
        } else if (!quit_seen_) {
            return;  // a stale stream before this session's QT reply (Handshake flushes it)
        } else if (r.command == "PP") {
            if (auto g = parseParameters(r)) geometry_ = *g;
        } else if ((r.command == "MD" || r.command == "ME") && r.status == "00" && geometry_) {
            // The acknowledgement that ends the handshake: the echo is SSSSEEEECC... (steps).
            int end_step = geometry_->amax;
            if (r.params.size() >= 8)
                std::from_chars(r.params.data() + 4, r.params.data() + 8, end_step);
            AlignerConfig a = config_.aligner;
            a.fixed_latency_s = dataLatency(*geometry_, end_step) + config_.extra_latency_s;
            aligner_ = ClockAligner(a);
            command_ = r.command;
            streaming_ = true;
            ++stats_.streams;
            --stats_.ignored;
        }
        return;
    }
    if (r.command != command_) return;  // e.g. a late handshake reply
    if (r.status == "00" || r.status == "98") return;
    if (r.status != "99") {
        closed_ = true;  // the live driver fails and reconnects: a new session follows
        streaming_ = false;
        return;
    }
    const auto scan = decodeScan(r);
    if (!scan) {
        ++stats_.bad_scans;
        return;
    }
    const double stamp = aligner_.update(scan->timestamp_ms, t);
    DecodedScan d = toLidarScan(*scan, *geometry_, stamp, ConvertOptions{config_.mount, 0.0});
    d.scan.t = std::max(d.scan.t, last_t_);
    last_t_ = d.scan.t;
    ++stats_.scans;
    out.push_back(std::move(d));
}

}  // namespace kestrel::drivers::scip2
