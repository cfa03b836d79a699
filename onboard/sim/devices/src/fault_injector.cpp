#include "kestrel/sim/devices/fault_injector.h"

#include <algorithm>

namespace kestrel::sim::devices {
namespace {

constexpr std::uint8_t kLf = 0x0A;
constexpr std::uint8_t kPreamble = 0xFA;

}  // namespace

const char* faultName(FaultKind kind) {
    switch (kind) {
        case FaultKind::Corrupt:
            return "corrupt";
        case FaultKind::Split:
            return "split";
        case FaultKind::Merge:
            return "merge";
        case FaultKind::Stop:
            return "stop";
        case FaultKind::Garbage:
            return "garbage";
        case FaultKind::WrongBaud:
            return "wrong-baud";
        case FaultKind::Unplug:
            return "unplug";
    }
    return "unknown";
}

std::optional<FaultKind> parseFaultKind(std::string_view name, std::string* error) {
    for (const auto k : {FaultKind::Corrupt, FaultKind::Split, FaultKind::Merge, FaultKind::Stop,
                         FaultKind::Garbage, FaultKind::WrongBaud, FaultKind::Unplug})
        if (name == faultName(k)) return k;
    if (name == "wrongbaud" || name == "wrong_baud") return FaultKind::WrongBaud;
    if (error)
        *error = "unknown fault '" + std::string(name) +
                 "' (corrupt, split, merge, stop, garbage, wrong-baud, unplug)";
    return std::nullopt;
}

std::uint8_t garbleByte(std::uint8_t b) {
    // An odd multiplier makes it a bijection; b·0x35 + 0x5B = b would need b·0x34 = 0xA5
    // (mod 256), even = odd: no byte maps to itself.
    return static_cast<std::uint8_t>(b * 0x35u + 0x5Bu);
}

FaultInjector::FaultInjector(std::uint64_t seed) : rng_(seed) {}

void FaultInjector::set(FaultKind kind, double start, double duration) {
    if (!(duration > 0)) return;
    windows_.push_back({kind, start, start + duration});
}

void FaultInjector::clear() {
    windows_.clear();
}

bool FaultInjector::active(FaultKind kind, double t) const {
    return std::any_of(windows_.begin(), windows_.end(), [&](const Window& w) {
        return w.kind == kind && t >= w.start && t < w.end;
    });
}

std::vector<std::vector<std::uint8_t>> FaultInjector::apply(std::span<const std::uint8_t> bytes,
                                                            double t) {
    std::erase_if(windows_, [&](const Window& w) { return t >= w.end; });
    if (bytes.empty()) return poll(t);
    if (active(FaultKind::Stop, t)) {
        dropped_ += bytes.size();
        return poll(t);
    }
    std::vector<std::uint8_t> b(bytes.begin(), bytes.end());
    if (active(FaultKind::WrongBaud, t))
        for (auto& x : b)
            x = garbleByte(x);
    if (active(FaultKind::Corrupt, t)) {
        std::size_t i = b.size() >= 3 ? b.size() - 3 : 0;
        while (i > 0 && (b[i] == kLf || b[i] == kPreamble))
            --i;
        b[i] ^= 0x01;
    }
    if (active(FaultKind::Garbage, t)) {
        std::uniform_int_distribution<int> count(1, 8), value(0, 255);
        std::vector<std::uint8_t> noise;
        for (int n = count(rng_); n > 0; --n) {
            auto v = static_cast<std::uint8_t>(value(rng_));
            if (v == kLf || v == kPreamble) v = 0x7F;
            noise.push_back(v);
        }
        b.insert(b.begin(), noise.begin(), noise.end());
    }
    if (active(FaultKind::Merge, t) || !held_.empty()) {
        if (held_.empty()) held_since_ = t;
        held_.insert(held_.end(), b.begin(), b.end());
        return poll(t);
    }
    return release(std::move(b), t);
}

std::vector<std::vector<std::uint8_t>> FaultInjector::poll(double t) {
    if (held_.empty()) return {};
    // Held until 50 ms have passed, or until the fault ends (then at once).
    if (t - held_since_ < kMergeHold - 1e-9 && active(FaultKind::Merge, t)) return {};
    std::vector<std::uint8_t> b;
    b.swap(held_);
    return release(std::move(b), t);
}

std::vector<std::vector<std::uint8_t>> FaultInjector::release(std::vector<std::uint8_t> b,
                                                              double t) {
    std::vector<std::vector<std::uint8_t>> out;
    if (b.empty()) return out;
    if (!active(FaultKind::Split, t)) {
        out.push_back(std::move(b));
        return out;
    }
    std::uniform_int_distribution<std::size_t> size(1, 3);
    for (std::size_t pos = 0; pos < b.size();) {
        const std::size_t n = std::min(size(rng_), b.size() - pos);
        out.emplace_back(b.begin() + static_cast<std::ptrdiff_t>(pos),
                         b.begin() + static_cast<std::ptrdiff_t>(pos + n));
        pos += n;
    }
    return out;
}

}  // namespace kestrel::sim::devices
