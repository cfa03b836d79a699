#include "kestrel/widgets/height_colour_ramp.h"

#include <algorithm>
#include <cmath>

namespace kestrel::widgets {

namespace {
// Viridis sampled at t = 0, 1/8, …, 1 (matplotlib's table); linear in between is close enough for
// a legend-backed map colouring.
constexpr std::array<std::array<int, 3>, 9> kViridis{{{68, 1, 84},
                                                      {71, 44, 122},
                                                      {59, 81, 139},
                                                      {44, 113, 142},
                                                      {33, 144, 141},
                                                      {39, 173, 129},
                                                      {92, 200, 99},
                                                      {170, 220, 50},
                                                      {253, 231, 37}}};
}  // namespace

HeightColourRamp::HeightColourRamp(double low, double high) : low_(0.0), high_(3.0) {
    if (!setRange(low, high)) setRange(0.0, 3.0);  // a bad range falls back to the defaults
}

bool HeightColourRamp::setRange(double low, double high) {
    if (!std::isfinite(low) || !std::isfinite(high) || !(low < high)) return false;
    low_ = low;
    high_ = high;
    for (int i = 0; i < kSteps; ++i)
        table_[static_cast<size_t>(i)] = viridis(i / (kSteps - 1.0));
    return true;
}

int HeightColourRamp::index(double h) const {
    if (!(h > low_)) return 0;  // also catches NaN
    if (h >= high_) return kSteps - 1;
    return static_cast<int>((h - low_) / (high_ - low_) * (kSteps - 1) + 0.5);
}

QRgb HeightColourRamp::viridis(double t) {
    t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0);
    const double f = t * (kViridis.size() - 1);
    const size_t i = std::min(static_cast<size_t>(f), kViridis.size() - 2);
    const double u = f - static_cast<double>(i);
    const auto& a = kViridis[i];
    const auto& b = kViridis[i + 1];
    auto mix = [u](int x, int y) { return static_cast<int>(std::lround(x + (y - x) * u)); };
    return qRgb(mix(a[0], b[0]), mix(a[1], b[1]), mix(a[2], b[2]));
}

}  // namespace kestrel::widgets
