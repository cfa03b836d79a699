// HeightColourRamp: colours map points by height with a perceptual ramp (viridis: dark purple =
// low, yellow = high, monotonic in lightness so it reads in grey-scale and for most colour-blind
// viewers). Heights in metres; values outside [low, high] clamp to the ends. Pure, any thread.
#pragma once

#include <QColor>
#include <QRgb>
#include <array>

namespace kestrel::widgets {

class HeightColourRamp {
  public:
    static constexpr int kSteps = 256;  // precomputed entries; lookups are table reads

    // `low` < `high` (metres); otherwise the range is left unchanged and false returned.
    explicit HeightColourRamp(double low = 0.0, double high = 3.0);
    bool setRange(double low, double high);
    double low() const { return low_; }
    double high() const { return high_; }

    QRgb rgb(double height_m) const { return table_[index(height_m)]; }
    QColor colour(double height_m) const { return QColor::fromRgb(rgb(height_m)); }
    // Ramp colour at fraction t in [0, 1] (for the legend).
    static QRgb viridis(double t);

  private:
    int index(double h) const;
    double low_, high_;
    std::array<QRgb, kSteps> table_{};
};

}  // namespace kestrel::widgets
