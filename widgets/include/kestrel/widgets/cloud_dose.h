// Dose rate on the inspection cloud (issue 8 §1, §4): the dosimeter flies on the vehicle, so each
// sample is a rate measured at one point of the path. DoseField spreads those samples onto the
// cloud by nearest neighbour: a cloud point (or a path vertex) takes the rate of the nearest
// sample within `reach_m`, and has no rate (NaN) farther away — the view shows such points grey
// rather than inventing a value where the vehicle never measured. This is what was measured
// near the point, not a model of the field at the surface.
// The colour ramp is the upper three quarters of matplotlib's "inferno" (dark red-purple → orange
// → pale yellow, monotonic in lightness); its darkest quarter is left out because it vanishes on
// the view's dark background. It is deliberately not viridis, so dose and height never look alike.
// Units: metres (world frame), µSv/h. Pure (no Qt, no GL); a built DoseField is read-only and may
// be queried from any thread.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

namespace kestrel::widgets {

struct DoseSample {
    Eigen::Vector3d position = Eigen::Vector3d::Zero();  // m, where the vehicle was
    double rate = 0;                                     // µSv/h
};

class DoseField {
  public:
    static constexpr double kDefaultReachM = 3.0;

    // Samples with a non-finite position or rate are left out. reach_m > 0 (else the default).
    explicit DoseField(const std::vector<DoseSample>& samples = {},
                       double reach_m = kDefaultReachM);
    ~DoseField();
    DoseField(DoseField&&) noexcept;
    DoseField& operator=(DoseField&&) noexcept;

    bool empty() const { return samples_.empty(); }
    std::size_t size() const { return samples_.size(); }
    double reach() const { return reach_; }
    double minRate() const { return min_; }  // NaN when empty
    double maxRate() const { return max_; }  // NaN when empty
    // The rate of the nearest sample within reach (µSv/h); NaN when none is (or p is not finite).
    double rateAt(const Eigen::Vector3d& p) const;

  private:
    struct Index;
    std::vector<DoseSample> samples_;
    double reach_;
    double min_, max_;
    std::unique_ptr<Index> index_;
};

// The dose ramp at fraction t (clamped to [0, 1]; NaN gives t = 0): r, g, b in 0…255.
std::array<std::uint8_t, 3> doseRampRgb(double t);
// The automatic colour range's top for rates up to `max_rate`: the smallest 1, 2 or 5 × 10^k
// µSv/h that is ≥ max_rate, at least kMinAutoDoseHigh (so background levels do not fill the
// ramp with noise); kMinAutoDoseHigh for a NaN, infinite or non-positive max_rate. The range's
// bottom is 0: a rate's colour then reads as a fraction of the top.
inline constexpr double kMinAutoDoseHigh = 0.1;  // µSv/h
double autoDoseHigh(double max_rate);

// The hottest spots among `samples`: up to `count` samples, hottest first (the earlier of equal
// rates), each at least `separation_m` from every hotter one kept — so one source is marked
// once, not by every sample near it. Non-finite samples are left out.
std::vector<DoseSample> hottestSpots(const std::vector<DoseSample>& samples, std::size_t count,
                                     double separation_m);

// Where `rate` lies in [low, high] as a fraction, clamped to [0, 1]; NaN for a NaN rate or a bad
// range (low ≥ high).
double doseFraction(double rate, double low, double high);

}  // namespace kestrel::widgets
