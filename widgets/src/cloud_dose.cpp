#include "kestrel/widgets/cloud_dose.h"

#include <nanoflann.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace kestrel::widgets {

namespace {

// matplotlib's inferno at t = 0.25, 0.375, …, 1 (its table), linear in between.
constexpr std::array<std::array<int, 3>, 7> kInferno{{{85, 15, 109},
                                                      {136, 34, 106},
                                                      {186, 54, 85},
                                                      {227, 89, 51},
                                                      {249, 140, 10},
                                                      {249, 201, 50},
                                                      {252, 255, 164}}};

struct SampleCloud {
    const std::vector<DoseSample>* samples;
    std::size_t kdtree_get_point_count() const { return samples->size(); }
    double kdtree_get_pt(std::size_t i, std::size_t dim) const {
        return (*samples)[i].position[static_cast<Eigen::Index>(dim)];
    }
    template <class B>
    bool kdtree_get_bbox(B&) const {
        return false;
    }
};

using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, SampleCloud>,
                                                 SampleCloud, 3, std::size_t>;

}  // namespace

struct DoseField::Index {
    SampleCloud cloud;
    Tree tree;
    explicit Index(const std::vector<DoseSample>& s)
        : cloud{&s}, tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10)) {
        tree.buildIndex();
    }
};

DoseField::DoseField(const std::vector<DoseSample>& samples, double reach_m)
    : reach_(reach_m > 0 && std::isfinite(reach_m) ? reach_m : kDefaultReachM),
      min_(std::numeric_limits<double>::quiet_NaN()),
      max_(std::numeric_limits<double>::quiet_NaN()) {
    for (const DoseSample& s : samples)
        if (s.position.allFinite() && std::isfinite(s.rate)) samples_.push_back(s);
    if (samples_.empty()) return;
    const auto [lo, hi] = std::minmax_element(
        samples_.begin(), samples_.end(),
        [](const DoseSample& a, const DoseSample& b) { return a.rate < b.rate; });
    min_ = lo->rate;
    max_ = hi->rate;
    index_ = std::make_unique<Index>(samples_);
}

DoseField::~DoseField() = default;

// The index points at samples_, whose heap buffer moves with the vector: rebuild the pointer.
DoseField::DoseField(DoseField&& o) noexcept
    : samples_(std::move(o.samples_)),
      reach_(o.reach_),
      min_(o.min_),
      max_(o.max_),
      index_(std::move(o.index_)) {
    if (index_) index_->cloud.samples = &samples_;
}

DoseField& DoseField::operator=(DoseField&& o) noexcept {
    samples_ = std::move(o.samples_);
    reach_ = o.reach_;
    min_ = o.min_;
    max_ = o.max_;
    index_ = std::move(o.index_);
    if (index_) index_->cloud.samples = &samples_;
    return *this;
}

double DoseField::rateAt(const Eigen::Vector3d& p) const {
    if (!index_ || !p.allFinite()) return std::numeric_limits<double>::quiet_NaN();
    std::size_t idx = 0;
    double d2 = 0;
    if (index_->tree.knnSearch(p.data(), 1, &idx, &d2) == 0 || d2 > reach_ * reach_)
        return std::numeric_limits<double>::quiet_NaN();
    return samples_[idx].rate;
}

std::array<std::uint8_t, 3> doseRampRgb(double t) {
    t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0);
    const double f = t * (kInferno.size() - 1);
    const std::size_t i = std::min(static_cast<std::size_t>(f), kInferno.size() - 2);
    const double u = f - static_cast<double>(i);
    const auto& a = kInferno[i];
    const auto& b = kInferno[i + 1];
    auto mix = [u](int x, int y) {
        return static_cast<std::uint8_t>(std::lround(x + (y - x) * u));
    };
    return {mix(a[0], b[0]), mix(a[1], b[1]), mix(a[2], b[2])};
}

double doseFraction(double rate, double low, double high) {
    if (!std::isfinite(rate) || !std::isfinite(low) || !std::isfinite(high) || !(low < high))
        return std::numeric_limits<double>::quiet_NaN();
    return std::clamp((rate - low) / (high - low), 0.0, 1.0);
}

double autoDoseHigh(double max_rate) {
    if (!std::isfinite(max_rate) || max_rate <= kMinAutoDoseHigh) return kMinAutoDoseHigh;
    double decade = std::pow(10.0, std::floor(std::log10(max_rate)));
    for (;;) {
        for (double step : {1.0, 2.0, 5.0}) {
            // A relative tolerance: 2.0000000001 after a float round trip still tops out at 2.
            if (step * decade >= max_rate * (1 - 1e-9)) return step * decade;
        }
        decade *= 10;
    }
}

std::vector<DoseSample> hottestSpots(const std::vector<DoseSample>& samples, std::size_t count,
                                     double separation_m) {
    std::vector<std::size_t> order;
    order.reserve(samples.size());
    for (std::size_t i = 0; i < samples.size(); ++i)
        if (samples[i].position.allFinite() && std::isfinite(samples[i].rate)) order.push_back(i);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return samples[a].rate > samples[b].rate;
    });
    std::vector<DoseSample> out;
    for (std::size_t i : order) {
        if (out.size() >= count) break;
        const bool near = std::any_of(out.begin(), out.end(), [&](const DoseSample& h) {
            return (h.position - samples[i].position).norm() < separation_m;
        });
        if (!near) out.push_back(samples[i]);
    }
    return out;
}

}  // namespace kestrel::widgets
