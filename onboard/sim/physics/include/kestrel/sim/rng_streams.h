// Independent, reproducible random streams derived from the one simulation seed.
//
// Each consumer (wind, each sensor's noise, each sensor's fault garbage) draws from its own
// std::mt19937_64 seeded from (seed, stream name). Adding a sensor or drawing more numbers in one
// stream therefore never changes another stream's numbers.
#pragma once

#include <cstdint>
#include <random>
#include <string_view>

namespace kestrel::sim {

// 64-bit seed for the stream `name` of simulation seed `seed` (FNV-1a of the name mixed with the
// seed through SplitMix64). Pure function.
std::uint64_t streamSeed(std::uint64_t seed, std::string_view name);

inline std::mt19937_64 makeStream(std::uint64_t seed, std::string_view name) {
    return std::mt19937_64(streamSeed(seed, name));
}

}  // namespace kestrel::sim
