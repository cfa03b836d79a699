#include "kestrel/dose/dose_model.h"

#include <algorithm>
#include <cmath>

namespace kestrel::dose {

double expectedRate(const Eigen::Vector3d& x, double background, const std::vector<PointSource>& s,
                    const std::vector<int>& n, double transmission, const DoseModelConstants& c) {
    double rate = background;
    for (std::size_t k = 0; k < s.size(); ++k) {
        const double d = std::max(c.min_distance, (x - s[k].position).norm());
        const int walls = k < n.size() ? n[k] : 0;
        rate += s[k].activity / (d * d) * std::pow(transmission, walls);
    }
    return rate;
}

double readingCounts(const DoseObservation& o, const DoseModelConstants& c) {
    return std::max(0.0, std::round(o.rate * c.sensitivity * o.exposure_s));
}

}  // namespace kestrel::dose
