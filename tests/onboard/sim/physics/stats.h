// Running mean and standard deviation for the noise-statistics tests.
#pragma once

#include <cmath>
#include <cstddef>

namespace kestrel::sim::test {

struct Stats {
    std::size_t n = 0;
    double sum = 0, sum2 = 0;
    void add(double x) {
        ++n;
        sum += x;
        sum2 += x * x;
    }
    double mean() const { return sum / static_cast<double>(n); }
    double sigma() const {
        const double m = mean();
        return std::sqrt(std::max(0.0, sum2 / static_cast<double>(n) - m * m));
    }
};

}  // namespace kestrel::sim::test
