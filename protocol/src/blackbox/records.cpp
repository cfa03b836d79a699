#include "kestrel/protocol/blackbox/records.h"

#include <type_traits>

namespace kestrel::protocol::blackbox {

namespace {

template <std::size_t... I>
constexpr std::array<const char*, kStreamCount> makeNames(std::index_sequence<I...>) {
    return {std::variant_alternative_t<I, Record>::kStream...};
}
constexpr auto kNames = makeNames(std::make_index_sequence<kStreamCount>{});

}  // namespace

const char* streamName(Stream s) {
    const auto i = static_cast<std::size_t>(s);
    return i < kStreamCount ? kNames[i] : "?";
}

bool isSensorStream(Stream s) {
    switch (s) {
        case Stream::Lidar:
        case Stream::Imu:
        case Stream::Sonar:
        case Stream::Baro:
        case Stream::Dose:
        case Stream::Truth:
        case Stream::Raw:
            return true;
        default:
            return false;
    }
}

double recordTime(const Record& r) {
    return std::visit([](const auto& x) { return x.t; }, r);
}

std::size_t recordBytes(const Record& r) {
    return std::visit(
        [](const auto& x) {
            using R = std::decay_t<decltype(x)>;
            std::size_t n = sizeof(R);
            forEachField<R>([&](const auto& f) {
                using T = std::decay_t<decltype(x.*(f.member))>;
                if constexpr (std::is_same_v<T, std::string>)
                    n += (x.*(f.member)).size();
                else if constexpr (std::is_same_v<T, std::vector<float>>)
                    n += (x.*(f.member)).size() * sizeof(float);
                else if constexpr (std::is_same_v<T, std::vector<std::uint8_t>>)
                    n += (x.*(f.member)).size();
            });
            return n;
        },
        r);
}

}  // namespace kestrel::protocol::blackbox
