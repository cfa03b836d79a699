#include "kestrel/drivers/scip2/handshake.h"

#include "kestrel/drivers/asio_time.h"

#include <cstdio>

#include "kestrel/drivers/scip2/status.h"

namespace kestrel::drivers::scip2 {
namespace {

using drivers::secondsText;

std::string statusWords(std::string_view command, std::string_view status) {
    return "status " + std::string(status) + " (" + statusText(command, status) + ")";
}

}  // namespace

const char* stepName(HandshakeStep step) {
    switch (step) {
        case HandshakeStep::Idle:
            return "Idle";
        case HandshakeStep::Quit:
            return "QT";
        case HandshakeStep::Scip20:
            return "SCIP2.0";
        case HandshakeStep::Version:
            return "VV";
        case HandshakeStep::Parameters:
            return "PP";
        case HandshakeStep::State:
            return "II";
        case HandshakeStep::LaserOn:
            return "BM";
        case HandshakeStep::StartScan:
            return "MD/ME";
        case HandshakeStep::Streaming:
            return "Streaming";
        case HandshakeStep::Failed:
            return "Failed";
    }
    return "Unknown";
}

double dataLatency(const ScanGeometry& geometry, int end_step) {
    if (geometry.ares <= 0 || geometry.scan_rpm <= 0) return 0;
    return end_step * geometry.turnPeriod() / geometry.ares;
}

Handshake::Handshake(HandshakeConfig config) : config_(std::move(config)) {}

HandshakeOutput Handshake::start(double now) {
    HandshakeOutput out;
    version_ = {};
    geometry_ = {};
    state_.reset();
    request_ = {};
    failure_.reset();
    enter(HandshakeStep::Quit, now, out);
    return out;
}

const char* Handshake::expectedCommand() const {
    switch (step_) {
        case HandshakeStep::Quit:
            return "QT";
        case HandshakeStep::Scip20:
            return "SCIP2.0";
        case HandshakeStep::Version:
            return "VV";
        case HandshakeStep::Parameters:
            return "PP";
        case HandshakeStep::State:
            return "II";
        case HandshakeStep::LaserOn:
            return "BM";
        case HandshakeStep::StartScan:
            return scanCommand();
        default:
            return "";
    }
}

void Handshake::enter(HandshakeStep step, double now, HandshakeOutput& out) {
    step_ = step;
    deadline_ = now + config_.reply_timeout;
    Result<std::string> command = Result<std::string>::failure("no command");
    switch (step) {
        case HandshakeStep::Quit:
            command = encodeQT();
            break;
        case HandshakeStep::Scip20:
            command = encodeScip20();
            break;
        case HandshakeStep::Version:
            command = encodeVV();
            break;
        case HandshakeStep::Parameters:
            command = encodePP();
            break;
        case HandshakeStep::State:
            command = encodeII();
            break;
        case HandshakeStep::LaserOn:
            command = encodeBM();
            break;
        case HandshakeStep::StartScan:
            command = encodeMultiScan(encoding(), request_);
            break;
        case HandshakeStep::Streaming:
            out.configured = true;
            return;
        default:
            return;
    }
    if (!command) {
        fail(std::string(expectedCommand()) + " cannot be encoded: " + command.error(), out);
        return;
    }
    out.write += *command;
}

void Handshake::fail(std::string why, HandshakeOutput& out) {
    step_ = HandshakeStep::Failed;
    failure_ = std::move(why);
    out.failed = true;
}

std::optional<double> Handshake::nextDeadline() const {
    if (step_ == HandshakeStep::Idle || step_ == HandshakeStep::Streaming ||
        step_ == HandshakeStep::Failed)
        return std::nullopt;
    return deadline_;
}

HandshakeOutput Handshake::onTime(double now) {
    HandshakeOutput out;
    const auto deadline = nextDeadline();
    if (!deadline || now < *deadline) return out;
    const std::string what = std::string("no reply to ") + expectedCommand() + " within " +
                             secondsText(config_.reply_timeout);
    if (step_ == HandshakeStep::State) {
        out.warnings.push_back(what + " (sensor state unknown)");
        enter(HandshakeStep::LaserOn, now, out);
        return out;
    }
    fail(what, out);
    return out;
}

HandshakeOutput Handshake::onResponse(const Response& r, double now) {
    HandshakeOutput out;
    if (step_ == HandshakeStep::Idle || step_ == HandshakeStep::Streaming ||
        step_ == HandshakeStep::Failed)
        return out;
    if (r.command != expectedCommand()) {
        // Before QT's reply: the old stream's scans (or anything else a previous session left).
        ++(step_ == HandshakeStep::Quit ? flushed_ : ignored_);
        return out;
    }
    const std::string& s = r.status;
    switch (step_) {
        case HandshakeStep::Quit:
            // Whatever QT's status, the stream is stopped (a sensor that did not stream
            // answers 00 too); the next step checks that it speaks SCIP 2.0.
            enter(HandshakeStep::Scip20, now, out);
            break;
        case HandshakeStep::Scip20:
            if (s != "00" && s != "0E") {
                fail("SCIP2.0 refused: " + statusWords(r.command, s), out);
                break;
            }
            enter(HandshakeStep::Version, now, out);
            break;
        case HandshakeStep::Version: {
            if (s != "00") {
                fail("VV refused: " + statusWords(r.command, s), out);
                break;
            }
            auto v = parseVersion(r);
            if (!v) {
                fail("VV reply unusable: " + v.error(), out);
                break;
            }
            version_ = std::move(v).value();
            enter(HandshakeStep::Parameters, now, out);
            break;
        }
        case HandshakeStep::Parameters: {
            if (s != "00") {
                fail("PP refused: " + statusWords(r.command, s), out);
                break;
            }
            auto p = parseParameters(r);
            if (!p) {
                fail("PP reply unusable: " + p.error(), out);
                break;
            }
            geometry_ = std::move(p).value();
            const int lo = geometry_.amin, hi = geometry_.amax;
            const std::string range = "AMIN..AMAX " + std::to_string(lo) + ".." +
                                      std::to_string(hi) + " of the " + geometry_.model;
            request_.start_step = config_.start_step.value_or(lo);
            request_.end_step = config_.end_step.value_or(hi);
            request_.cluster_count = config_.cluster;
            request_.scan_interval = 0;
            request_.num_scans = 0;
            if (request_.start_step < lo || request_.start_step > hi) {
                fail("start step " + std::to_string(request_.start_step) + " outside " + range,
                     out);
                break;
            }
            if (request_.end_step < lo || request_.end_step > hi) {
                fail("end step " + std::to_string(request_.end_step) + " outside " + range, out);
                break;
            }
            if (request_.end_step < request_.start_step) {
                fail("end step " + std::to_string(request_.end_step) + " before start step " +
                         std::to_string(request_.start_step),
                     out);
                break;
            }
            enter(HandshakeStep::State, now, out);
            break;
        }
        case HandshakeStep::State: {
            if (s != "00") {
                out.warnings.push_back("II refused: " + statusWords(r.command, s) +
                                       " (sensor state unknown)");
            } else if (auto st = parseState(r); !st) {
                out.warnings.push_back("II reply unusable: " + st.error() +
                                       " (sensor state unknown)");
            } else {
                state_ = std::move(st).value();
            }
            enter(HandshakeStep::LaserOn, now, out);
            break;
        }
        case HandshakeStep::LaserOn:
            if (s != "00" && s != "02") {
                fail("BM (laser on) refused: " + statusWords(r.command, s), out);
                break;
            }
            enter(HandshakeStep::StartScan, now, out);
            break;
        case HandshakeStep::StartScan:
            if (s == "99") {
                // A scan before the acknowledgement cannot be ours; keep waiting.
                ++ignored_;
                break;
            }
            if (s != "00") {
                fail(std::string(scanCommand()) + " refused by the " + geometry_.model + ": " +
                         statusWords(r.command, s),
                     out);
                break;
            }
            enter(HandshakeStep::Streaming, now, out);
            break;
        default:
            break;
    }
    return out;
}

}  // namespace kestrel::drivers::scip2
