#include "kestrel/sim/devices/srf02_model.h"

#include <algorithm>
#include <cmath>

namespace kestrel::sim::devices {
using drivers::srf02::Command;
using drivers::srf02::Unit;
namespace {

constexpr double kSpeedOfSound = 343.0;  // m/s, dry air at 20 °C

std::vector<std::uint8_t> twoBytes(std::uint16_t v) {
    return {static_cast<std::uint8_t>(v >> 8), static_cast<std::uint8_t>(v & 0xFF)};
}

}  // namespace

Srf02Model::Srf02Model(Srf02Config config) : config_(config) {}

void Srf02Model::setRange(const sensors::SonarSample& sample) {
    range_ = sample.range;
}

std::uint16_t Srf02Model::inUnit(double metres, Unit unit) const {
    if (!std::isfinite(metres) || metres <= 0) return 0;  // no lock: no echo heard
    double v = 0;
    switch (unit) {
        case Unit::Inches:
            v = std::round(metres * 100.0) / 2.54;
            break;
        case Unit::Centimetres:
            v = metres * 100.0;
            break;
        case Unit::Microseconds:
            v = 2.0 * metres / kSpeedOfSound * 1e6;
            break;
    }
    return static_cast<std::uint16_t>(std::clamp(std::round(v), 0.0, 65535.0));
}

std::vector<std::uint8_t> Srf02Model::receive(std::span<const std::uint8_t> host_bytes, double t) {
    std::vector<std::uint8_t> out;
    for (const std::uint8_t b : host_bytes) {
        if (first_ && t - first_t_ > config_.pair_timeout) first_.reset();
        if (!first_) {
            first_ = b;
            first_t_ = t;
            continue;
        }
        const std::uint8_t address = *first_;
        first_.reset();
        if (address != config_.address) continue;
        ++commands_;
        const auto reply = handle(b, t);
        out.insert(out.end(), reply.begin(), reply.end());
    }
    return out;
}

std::vector<std::uint8_t> Srf02Model::handle(std::uint8_t command, double t) {
    // The address change: A0, AA, A5, then the new address, with nothing in between.
    if (change_step_ == 3) {
        change_step_ = 0;
        if (command <= drivers::srf02::kMaxAddress) config_.address = command;
        return {};
    }
    const auto c = static_cast<Command>(command);
    if (c == Command::ChangeAddress1) {
        change_step_ = 1;
        return {};
    }
    if (c == Command::ChangeAddress2 && change_step_ == 1) {
        change_step_ = 2;
        return {};
    }
    if (c == Command::ChangeAddress3 && change_step_ == 2) {
        change_step_ = 3;
        return {};
    }
    change_step_ = 0;
    if (command >= 0x50 && command <= 0x5B) {
        const int k = command - 0x50;
        Ranging r;
        r.done = t + config_.ranging_time;
        r.unit = static_cast<Unit>(k % 3);
        r.auto_tx = (k / 3) % 2 == 1;
        r.fake = k >= 6;
        ranging_ = r;
        return {};
    }
    switch (c) {
        case Command::GetVersion:
            return {config_.version};
        case Command::GetRange:
            return twoBytes(result_);
        case Command::GetMinimum:
            return twoBytes(inUnit(config_.minimum_cm / 100.0, result_unit_));
        default:
            return {};  // BurstOnly, ForceAutotune, unknown: nothing to send
    }
}

std::vector<std::uint8_t> Srf02Model::due(double t) {
    if (!ranging_ || t < ranging_->done) return {};
    const Ranging r = *ranging_;
    ranging_.reset();
    result_ = r.fake ? 0 : inUnit(range_, r.unit);
    result_unit_ = r.unit;
    ++rangings_;
    if (!r.auto_tx) return {};
    return twoBytes(result_);
}

}  // namespace kestrel::sim::devices
