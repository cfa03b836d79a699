// Percentiles of a sample: the one definition behind every median and p99 that Kestrel reports
// (the daemon's flight report, STATUS and loop timing, the tools' benchmarks, the station's
// mission report), so that the same flight gives the same figures wherever they are read.
//
// Definition: nearest rank. The p-th percentile of n values is the smallest value with at least
// p % of the values at or below it: the value of rank ceil(p/100 · n) in ascending order (rank 1
// for p = 0). No interpolation, so every figure is a value that was measured. The median is
// percentile 50: the lower of the two middle values for an even count.
//
// NaN values are not part of the sample (a figure that was not measured). A sample with no values
// gives NaN: a figure without samples is null in JSON, never 0. Pure; O(n) per call.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace kestrel::protocol {

// p in [0, 100]; values outside are clamped.
inline double percentile(std::vector<double> values, double p) {
    values.erase(
        std::remove_if(values.begin(), values.end(), [](double v) { return std::isnan(v); }),
        values.end());
    if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
    const double n = static_cast<double>(values.size());
    const double rank = std::clamp(std::ceil(std::clamp(p, 0.0, 100.0) / 100.0 * n), 1.0, n);
    const auto k = values.begin() + static_cast<std::ptrdiff_t>(rank) - 1;
    std::nth_element(values.begin(), k, values.end());
    return *k;
}

inline double median(std::vector<double> values) {
    return percentile(std::move(values), 50);
}

}  // namespace kestrel::protocol
