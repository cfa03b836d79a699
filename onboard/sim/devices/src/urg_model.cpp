#include "kestrel/sim/devices/urg_model.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "kestrel/drivers/scip2/responder.h"

namespace kestrel::sim::devices {
namespace scip2 = drivers::scip2;
namespace {

constexpr std::size_t kMaxLineBytes = 64;  // the longest legal command is 13 + 16 + symbol
constexpr std::uint32_t kNoObject = 1;     // UTM-30LX error codes (scan.h)
constexpr std::uint32_t kTooNear = 2;
constexpr std::uint32_t kMax2Char = 4095;  // the largest value two characters carry

// The echo of a command line as a sensor sends it back: the line as received.
std::string echoOf(const scip2::HostCommand& c) {
    std::string e = c.symbol;
    if (c.is_scan) {
        char buf[32];
        const auto& s = c.scan;
        if (c.symbol[0] == 'M')
            std::snprintf(buf, sizeof buf, "%04d%04d%02d%01d%02d", s.start_step, s.end_step,
                          s.cluster_count, s.scan_interval, s.num_scans);
        else
            std::snprintf(buf, sizeof buf, "%04d%04d%02d", s.start_step, s.end_step,
                          s.cluster_count);
        e += buf;
    }
    if (!c.tag.empty()) e += ";" + c.tag;
    return e;
}

}  // namespace

scip2::ScanGeometry geometryFor(const sim::LidarConfig& c) {
    scip2::ScanGeometry g;
    g.model = "UTM-30LX";
    g.dmin_mm = 23;
    g.dmax_mm = 60000;
    g.ares = static_cast<int>(std::lround(2.0 * std::numbers::pi / c.bearing_step));
    g.amin = 0;
    g.amax = c.beams - 1;
    g.afrt = static_cast<int>(std::lround(-c.first_bearing / c.bearing_step));
    g.scan_rpm = static_cast<int>(std::lround(c.rate_hz * 60.0));
    return g;
}

UrgModel::UrgModel(UrgIdentity id, scip2::ScanGeometry g, UrgOptions options)
    : id_(std::move(id)), geometry_(std::move(g)), options_(options) {}

std::uint32_t UrgModel::timerAt(double t) const {
    const std::int64_t ms = std::llround(t * 1000.0) + options_.timer_offset_ms;
    constexpr std::int64_t kWrap = std::int64_t{1} << 24;
    return static_cast<std::uint32_t>(((ms % kWrap) + kWrap) % kWrap);
}

std::string UrgModel::receive(std::string_view host_bytes, double t) {
    std::string out;
    for (const char c : host_bytes) {
        if (c == '\n' || c == '\r') {
            // CR LF leaves an empty line after the CR: a terminator, not a command.
            if (!discarding_ && !line_.empty()) out += handleLine(line_, t);
            line_.clear();
            discarding_ = false;
            continue;
        }
        if (discarding_) continue;
        if (line_.size() >= kMaxLineBytes) {
            // No legal command is this long: drop it (a sensor's buffer would overflow too).
            line_.clear();
            discarding_ = true;
            continue;
        }
        line_ += c;
    }
    return out;
}

std::string UrgModel::handleLine(const std::string& line, double t) {
    ++commands_;
    const auto parse = scip2::parseHostCommand(line, geometry_.amax);
    if (!parse.ok) return scip2::encodeStatusReply(line, parse.status);
    const scip2::HostCommand& c = parse.command;
    const std::string echo = echoOf(c);
    const std::string& sym = c.symbol;
    // 0E: already in SCIP 2.0, what a sensor running SCIP 2.0 answers (00 is the switch from
    // SCIP 1.1; the driver's handshake and urg_library accept both).
    if (sym == "SCIP2.0") return scip2::encodeStatusReply(echo, "0E");
    if (sym == "VV")
        return scip2::encodeVersionReply(
            {id_.vendor, id_.product, id_.firmware, id_.protocol, id_.serial, {}}, c.tag);
    if (sym == "PP") return scip2::encodeParametersReply(geometry_, c.tag);
    if (sym == "II") {
        scip2::SensorState s;
        s.model = geometry_.model;
        s.laser = laser_on_ ? "ON" : "OFF";
        s.motor_speed = "Initial(" + std::to_string(geometry_.scan_rpm) + "[rpm])";
        s.mode = multi_ ? "Measuring by Sensitive Mode" : "IDLE";
        s.bit_rate = "USB only";
        char time[16];
        std::snprintf(time, sizeof time, "%06X", timerAt(t));
        s.time = time;
        s.diagnosis = "Sensor works well.";
        return scip2::encodeStateReply(s, c.tag);
    }
    if (sym == "BM") {
        const bool was_on = laser_on_;
        laser_on_ = true;
        return scip2::encodeStatusReply(echo, was_on ? "02" : "00");
    }
    if (sym == "QT" || sym == "RS") {
        // Both stop the measurement and switch the laser off; replies not yet sent are lost.
        laser_on_ = false;
        multi_.reset();
        pending_.clear();
        return scip2::encodeStatusReply(echo, "00");
    }
    if (c.symbol[0] == 'M') {
        laser_on_ = true;
        multi_ = c;
        remaining_ = c.scan.num_scans;
        skipped_ = c.scan.scan_interval;  // the next scan is sent
        pending_.clear();
        return scip2::encodeStatusReply(echo, "00");
    }
    // GD/GS/GE
    if (!laser_on_) return scip2::encodeStatusReply(echo, "10");
    if (!last_) return scip2::encodeStatusReply(echo, "0A");  // no scan measured yet
    double stamp = 0;
    ++scans_sent_;
    return scip2::encodeScanReply(buildScan(c, *last_, &stamp));
}

std::uint32_t UrgModel::encodeRange(float range_m, scip2::ScanEncoding encoding) const {
    if (std::isnan(range_m)) return kNoObject;
    const long mm = std::lround(static_cast<double>(range_m) * 1000.0);
    if (mm < geometry_.dmin_mm) return kTooNear;
    if (mm > geometry_.dmax_mm) return kNoObject;
    if (encoding == scip2::ScanEncoding::Range2 && mm > static_cast<long>(kMax2Char))
        return kNoObject;
    return static_cast<std::uint32_t>(mm);
}

scip2::Scan UrgModel::buildScan(const scip2::HostCommand& c, const sensors::LidarScan& sweep,
                                double* stamp_time) const {
    scip2::Scan s;
    s.command = c.symbol;
    s.encoding = c.encoding;
    s.start_step = c.scan.start_step;
    s.end_step = c.scan.end_step;
    s.cluster_count = c.scan.cluster_count;
    s.scan_interval = c.scan.scan_interval;
    s.remaining_scans = remaining_;
    s.tag = c.tag;
    *stamp_time = sweep.t - scip2::midSweepOffset(s, geometry_);
    s.timestamp_ms = timerAt(*stamp_time);
    const int per = s.stepsPerValue();
    for (int first = s.start_step; first <= s.end_step; first += per) {
        const int last = std::min(first + per - 1, s.end_step);
        std::uint32_t best = std::numeric_limits<std::uint32_t>::max();
        std::uint32_t first_code = kNoObject;
        for (int k = first; k <= last; ++k) {
            const auto i = static_cast<std::size_t>(k - geometry_.amin);
            const float r =
                i < sweep.range.size() ? sweep.range[i] : std::numeric_limits<float>::quiet_NaN();
            const std::uint32_t v = encodeRange(r, c.encoding);
            if (k == first) first_code = v;
            if (v >= scip2::kMinValidRangeCode) best = std::min(best, v);
        }
        s.range_mm.push_back(best == std::numeric_limits<std::uint32_t>::max() ? first_code : best);
        if (c.encoding == scip2::ScanEncoding::RangeIntensity)
            s.intensity.push_back(options_.intensity);
    }
    return s;
}

void UrgModel::publish(const sensors::LidarScan& scan) {
    last_ = scan;
    if (!multi_) return;
    if (skipped_ < multi_->scan.scan_interval) {
        ++skipped_;
        return;
    }
    skipped_ = 0;
    if (multi_->scan.num_scans > 0) --remaining_;
    double stamp = 0;
    const scip2::Scan s = buildScan(*multi_, scan, &stamp);
    const double due_at =
        stamp + static_cast<double>(s.end_step) / geometry_.ares * geometry_.turnPeriod();
    pending_.push_back({due_at, scip2::encodeScanReply(s)});
    if (multi_->scan.num_scans > 0 && remaining_ <= 0) {
        // The last of N scans: the sensor switches the laser off (hokuyo_aist's note on MD/ME;
        // the next MD switches it on again).
        multi_.reset();
        laser_on_ = false;
    }
}

std::string UrgModel::due(double t) {
    std::string out;
    // Replies are queued in publish order, and their due times grow with it.
    auto it = pending_.begin();
    for (; it != pending_.end() && it->due <= t; ++it) {
        out += it->bytes;
        ++scans_sent_;
    }
    pending_.erase(pending_.begin(), it);
    return out;
}

}  // namespace kestrel::sim::devices
