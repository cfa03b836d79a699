// Test support for black-box logs: a temporary folder, records of every type with awkward values
// (NaN, text needing CSV quoting, UTF-8), and NaN-aware equality. Shared by the protocol and
// onboard black-box tests.
#pragma once

#include <cmath>
#include <cstring>
#include <filesystem>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#include "kestrel/protocol/blackbox/records.h"
#include "temp_dir.h"

namespace kestrel::protocol::blackbox::test {

// The shared temporary folder (tests/support/temp_dir.h), its path as a string: what these
// tests hand to the log API and join file names to.
class TempDir {
  public:
    const std::string& path() const { return path_; }
    std::string file(const std::string& name) const { return dir_.file(name); }

  private:
    kestrel::testing::TempDir dir_{"kestrel-bb-test"};
    std::string path_ = dir_.path().string();
};

inline bool sameDouble(double a, double b) {
    return (std::isnan(a) && std::isnan(b)) || a == b;
}

// Field-by-field equality; NaN equals NaN; float vectors compare bit for bit.
template <class R>
bool sameRecord(const R& a, const R& b) {
    bool same = true;
    forEachField<R>([&](const auto& f) {
        const auto& x = a.*(f.member);
        const auto& y = b.*(f.member);
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, double>)
            same = same && sameDouble(x, y);
        else if constexpr (std::is_same_v<T, std::vector<float>>)
            same = same && x.size() == y.size() &&
                   (x.empty() || std::memcmp(x.data(), y.data(), x.size() * sizeof(float)) == 0);
        else
            same = same && x == y;
    });
    return same;
}

inline bool sameRecord(const Record& a, const Record& b) {
    if (a.index() != b.index()) return false;
    return std::visit(
        [&](const auto& x) {
            using R = std::decay_t<decltype(x)>;
            return sameRecord(x, std::get<R>(b));
        },
        a);
}

// A record of stream s at time t with values derived from `k` (distinct per call).
inline Record makeRecord(Stream s, double t, int k) {
    const double v = k * 0.001 + 0.25;
    switch (s) {
        case Stream::Lidar: {
            LidarRecord r{t, -2.356194490192345, 0.004363323129985824, {}};
            r.ranges.resize(1080);
            for (std::size_t i = 0; i < r.ranges.size(); ++i)
                r.ranges[i] =
                    (i % 97 == 0) ? std::nanf("") : static_cast<float>(0.1 + i * 0.01 + v);
            return r;
        }
        case Stream::Imu:
            return ImuRecord{t, v, -v, 3.1, 0.1, -0.2, 9.81 + v, 0.01, 0.02, -0.03};
        case Stream::Sonar:
            return SonarRecord{t, k % 5 == 0 ? std::nan("") : 1.0 + v};
        case Stream::Baro:
            return BaroRecord{t, 1.5 + v};
        case Stream::Dose:
            return DoseRecord{t, 0.12 + v};
        case Stream::SlamFix:
            return SlamFixRecord{
                t,    1 + v, 2,       0.5,  0.1,        1e-4,
                1e-6, 0,     1e-6,    2e-4, 0,          0,
                0,    1e-5,  400 + k, 0.02, k % 2 == 0, k % 7 == 0 ? std::nan("") : 3.25 + v};
        case Stream::Estimator:
            return EstimatorRecord{t, 1, 2 + v, 1.5, 0.1, 0.2, -0.05, 0.01, 0.02, 0.3};
        case Stream::Setpoint:
            return SetpointRecord{t, 3, 4, 1.5 + v, 0.5, 0, 0, 1.57};
        case Stream::Control:
            return ControlRecord{t, k % 2 ? "pos_x" : "height", 0.1 * v, 0.01, -0.02, 0.09};
        case Stream::Command:
            return CommandRecord{t, 0.01, -0.02, 0.1, 0.55 + v / 10, k % 3 != 0};
        case Stream::Rllc:
            return RllcRecord{t, 3 + k % 2, k % 2 ? "out" : "in",
                              "MSG warning safety \"quoted, with comma\" #" + std::to_string(k)};
        case Stream::Message:
            return MessageRecord{t, "warning", "safety",
                                 "line one\nline two, \"q\" Grüße µSv/h " + std::to_string(k)};
        case Stream::Event:
            return EventRecord{t, "state", "flight_state", "HOVER -> LANDING"};
        case Stream::Truth:
            return TruthRecord{t,    1,    2,    1.5 + v, 0.1,  0.2,  0.3,
                               0.01, 0.02, 0.03, 87.5,    11.9, false};
        case Stream::Raw: {
            // Every byte value (0x00 and 0xFF included), of a length that changes with k.
            RawRecord r{
                t, k % 3 == 0 ? "lidar" : (k % 3 == 1 ? "imu" : "sonar"), k % 2 ? "tx" : "rx", {}};
            for (int i = 0; i < 256 + k; ++i)
                r.bytes.push_back(static_cast<std::uint8_t>((i * 7 + k) & 0xFF));
            return r;
        }
    }
    return ImuRecord{};
}

}  // namespace kestrel::protocol::blackbox::test
