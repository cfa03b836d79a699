// fitSources (source_fit.h): the numbered steps of the header, one function each.
#include "kestrel/dose/source_fit.h"

#include <ceres/ceres.h>

#include <boost/math/distributions/normal.hpp>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>

namespace kestrel::dose {

namespace {

constexpr double kZ95 = 1.959963984540054;  // the standard normal's 97.5 % quantile

// A model's free parameters: the background, 4 per source, τ when fitted.
int parametersOf(int sources, bool transmission_fitted) {
    return 1 + 4 * sources + (transmission_fitted ? 1 : 0);
}

// A reading as the likelihood sees it: counts k ~ Poisson(scale · rate(x)).
struct Reading {
    Eigen::Vector3d x;
    double k = 0;      // counts
    double scale = 1;  // counts per µSv/h over this reading's exposure
};

struct Model {
    double background = 0;  // µSv/h
    double transmission = 0.5;
    std::vector<PointSource> sources;
    std::vector<std::vector<int>> crossings;  // [source][reading]
    bool transmission_fitted = false;
    double deviance = std::numeric_limits<double>::infinity();  // Poisson
    double cost = std::numeric_limits<double>::infinity();      // what the fit minimises
};

struct Volume {
    Eigen::Vector3d min, max;
};

double poissonDeviance(double k, double lambda) {
    lambda = std::max(lambda, 1e-12);
    return 2 * (lambda - k + (k > 0 ? k * std::log(k / lambda) : 0.0));
}

std::vector<int> crossingsOf(const Eigen::Vector3d& p, const std::vector<Reading>& r,
                             const ShieldMap& map) {
    std::vector<int> n(r.size());
    for (std::size_t i = 0; i < r.size(); ++i)
        n[i] = map.crossings(p, r[i].x);
    return n;
}

// Expected counts of reading i under the model.
double expectedCounts(const Model& m, const std::vector<Reading>& r, std::size_t i,
                      const DoseModelConstants& c) {
    double rate = m.background;
    for (std::size_t k = 0; k < m.sources.size(); ++k) {
        const double d = std::max(c.min_distance, (r[i].x - m.sources[k].position).norm());
        rate += m.sources[k].activity / (d * d) * std::pow(m.transmission, m.crossings[k][i]);
    }
    return r[i].scale * rate;
}

double devianceOf(const Model& m, const std::vector<Reading>& r, const DoseModelConstants& c) {
    double d = 0;
    for (std::size_t i = 0; i < r.size(); ++i)
        d += poissonDeviance(r[i].k, expectedCounts(m, r, i, c));
    return d;
}

// A reading's variance at expected counts λ: counting, λ, plus a relative model error κ
// (SourceFitConfig::relative_error), (κλ)².
double varianceOf(double lambda, double kappa) {
    const double l = std::max(lambda, 1.0);
    return l + kappa * kappa * l * l;
}

// Reading i's Pearson residual (k − λ)/√V(λ): its miss in σ.
double pearson(const Model& m, const std::vector<Reading>& r, std::size_t i,
               const SourceFitConfig& c) {
    const double l = std::max(expectedCounts(m, r, i, c.model), 1.0);
    return (r[i].k - l) / std::sqrt(varianceOf(l, c.relative_error));
}

// The objective: Σ ρ(pearson²), ρ Cauchy's c²·ln(1 + s/c²) (≈ s, the Poisson χ², for a reading
// the model explains; a reading it misses by many σ weighs ≈ ln of it), or the Poisson deviance
// when robust_scale is 0.
double costOf(const Model& m, const std::vector<Reading>& r, const SourceFitConfig& cfg) {
    if (!(cfg.robust_scale > 0)) return devianceOf(m, r, cfg.model);
    const double c2 = cfg.robust_scale * cfg.robust_scale;
    double cost = 0;
    for (std::size_t i = 0; i < r.size(); ++i) {
        const double p = pearson(m, r, i, cfg);
        cost += c2 * std::log1p(p * p / c2);
    }
    return cost;
}

// One reading's weighted residual (k − λ(θ))/√w with w = λ at the previous iterate: at the fixed
// point the normal equations are the Poisson score equations, and JᵀJ is the Fisher information.
// Parameter blocks: [background], [τ], then per source [position(3)], [activity].
struct ReadingResidual {
    Eigen::Vector3d x;
    double k, scale, inv_sqrt_w, min_d2;
    std::vector<int> n;  // crossings per source, fixed during one inner solve

    template <class T>
    bool operator()(T const* const* p, T* residual) const {
        T rate = p[0][0];
        for (std::size_t s = 0; s < n.size(); ++s) {
            const T* pos = p[2 + 2 * s];
            const T dx = T(x.x()) - pos[0], dy = T(x.y()) - pos[1], dz = T(x.z()) - pos[2];
            T d2 = dx * dx + dy * dy + dz * dz;
            if (d2 < T(min_d2)) d2 = T(min_d2);
            T term = p[3 + 2 * s][0] / d2;
            for (int j = 0; j < n[s]; ++j)
                term *= p[1][0];
            rate += term;
        }
        residual[0] = (T(k) - T(scale) * rate) * T(inv_sqrt_w);
        return true;
    }
};

// The parameters a Ceres problem works on, copied in and out of a Model.
struct Blocks {
    double background[1];
    double transmission[1];
    std::vector<std::array<double, 3>> position;
    std::vector<double> activity;

    explicit Blocks(const Model& m)
        : background{m.background},
          transmission{m.transmission},
          position(m.sources.size()),
          activity(m.sources.size()) {
        for (std::size_t s = 0; s < m.sources.size(); ++s) {
            for (int j = 0; j < 3; ++j)
                position[s][static_cast<std::size_t>(j)] = m.sources[s].position[j];
            activity[s] = m.sources[s].activity;
        }
    }
    void copyTo(Model& m) const {
        m.background = background[0];
        m.transmission = transmission[0];
        for (std::size_t s = 0; s < m.sources.size(); ++s) {
            m.sources[s].position = {position[s][0], position[s][1], position[s][2]};
            m.sources[s].activity = activity[s];
        }
    }
};

// The weighted least-squares problem at `m` (weights λ(m), crossings m.crossings).
void buildProblem(ceres::Problem& problem, Blocks& b, const Model& m, const std::vector<Reading>& r,
                  const Volume& v, const SourceFitConfig& cfg, bool fit_transmission) {
    const double min_d2 = cfg.model.min_distance * cfg.model.min_distance;
    for (std::size_t i = 0; i < r.size(); ++i) {
        auto* f = new ReadingResidual{
            r[i].x,
            r[i].k,
            r[i].scale,
            1 / std::sqrt(varianceOf(expectedCounts(m, r, i, cfg.model), cfg.relative_error)),
            min_d2,
            {}};
        for (std::size_t s = 0; s < m.sources.size(); ++s)
            f->n.push_back(m.crossings[s][i]);
        auto* cost = new ceres::DynamicAutoDiffCostFunction<ReadingResidual, 4>(f);
        std::vector<double*> blocks{b.background, b.transmission};
        cost->AddParameterBlock(1);
        cost->AddParameterBlock(1);
        for (std::size_t s = 0; s < m.sources.size(); ++s) {
            cost->AddParameterBlock(3);
            cost->AddParameterBlock(1);
            blocks.push_back(b.position[s].data());
            blocks.push_back(&b.activity[s]);
        }
        cost->SetNumResiduals(1);
        problem.AddResidualBlock(
            cost, cfg.robust_scale > 0 ? new ceres::CauchyLoss(cfg.robust_scale) : nullptr, blocks);
    }
    problem.SetParameterLowerBound(b.background, 0, 0.0);
    problem.SetParameterLowerBound(b.transmission, 0, cfg.min_transmission);
    problem.SetParameterUpperBound(b.transmission, 0, 1.0);
    if (!fit_transmission) problem.SetParameterBlockConstant(b.transmission);
    for (std::size_t s = 0; s < m.sources.size(); ++s) {
        problem.SetParameterLowerBound(&b.activity[s], 0, 0.0);
        for (int j = 0; j < 3; ++j) {
            problem.SetParameterLowerBound(b.position[s].data(), j, v.min[j]);
            problem.SetParameterUpperBound(b.position[s].data(), j, v.max[j]);
        }
    }
}

bool anyCrossing(const Model& m) {
    for (const auto& n : m.crossings)
        if (std::any_of(n.begin(), n.end(), [](int c) { return c > 0; })) return true;
    return false;
}

// Step 3's joint fit from `start`: reweight, recount the crossings, solve, until nothing moves.
Model jointFit(Model m, const std::vector<Reading>& r, const ShieldMap& map, const Volume& v,
               const SourceFitConfig& cfg) {
    m.crossings.assign(m.sources.size(), {});
    for (int it = 0; it < cfg.outer_iterations; ++it) {
        for (std::size_t s = 0; s < m.sources.size(); ++s)
            m.crossings[s] = crossingsOf(m.sources[s].position, r, map);
        const bool fit_tau = cfg.fit_transmission && anyCrossing(m);
        ceres::Problem::Options po;
        ceres::Problem problem(po);
        Blocks b(m);
        buildProblem(problem, b, m, r, v, cfg, fit_tau);
        ceres::Solver::Options so;
        so.linear_solver_type = ceres::DENSE_QR;
        so.max_num_iterations = 100;
        so.logging_type = ceres::SILENT;
        so.num_threads = 1;
        ceres::Solver::Summary summary;
        ceres::Solve(so, &problem, &summary);
        Model next = m;
        b.copyTo(next);
        next.transmission_fitted = fit_tau;
        double moved = std::abs(next.background - m.background) / std::max(m.background, 1e-6);
        for (std::size_t s = 0; s < m.sources.size(); ++s) {
            moved = std::max(moved, (next.sources[s].position - m.sources[s].position).norm());
            moved = std::max(moved, std::abs(next.sources[s].activity - m.sources[s].activity) /
                                        std::max(m.sources[s].activity, 1e-6));
        }
        moved = std::max(moved, std::abs(next.transmission - m.transmission));
        m = next;
        if (moved < 1e-5) break;
    }
    for (std::size_t s = 0; s < m.sources.size(); ++s)
        m.crossings[s] = crossingsOf(m.sources[s].position, r, map);
    m.deviance = devianceOf(m, r, cfg.model);
    m.cost = costOf(m, r, cfg);
    return m;
}

// Step 3's grid score of a new source at g added to `base` (its background refitted, the other
// sources fixed, shielding of the new one left out): the best background and activity by
// projected Newton on the Poisson log-likelihood; returns the deviance and sets `activity`.
double gridScore(const Eigen::Vector3d& g, const std::vector<Reading>& r,
                 const std::vector<double>& fixed_counts, double background0,
                 const DoseModelConstants& c, double& background, double& activity) {
    const std::size_t n = r.size();
    std::vector<double> u(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double d = std::max(c.min_distance, (r[i].x - g).norm());
        u[i] = r[i].scale / (d * d);
    }
    double b = background0, a = 0;
    auto nll = [&](double bb, double aa) {
        double v = 0;
        for (std::size_t i = 0; i < n; ++i) {
            const double l = std::max(fixed_counts[i] + r[i].scale * bb + aa * u[i], 1e-12);
            v += l - r[i].k * std::log(l);
        }
        return v;
    };
    // Start the activity at the value that explains the largest reading's excess.
    for (std::size_t i = 0; i < n; ++i) {
        const double excess = r[i].k - fixed_counts[i] - r[i].scale * b;
        if (excess > 0) a = std::max(a, 0.5 * excess / u[i]);
    }
    double f = nll(b, a);
    for (int it = 0; it < 30; ++it) {
        double gb = 0, ga = 0, hbb = 0, hba = 0, haa = 0;
        for (std::size_t i = 0; i < n; ++i) {
            const double l = std::max(fixed_counts[i] + r[i].scale * b + a * u[i], 1e-12);
            const double q = r[i].k / l;
            gb += r[i].scale * (1 - q);
            ga += u[i] * (1 - q);
            const double w = q / l;
            hbb += w * r[i].scale * r[i].scale;
            hba += w * r[i].scale * u[i];
            haa += w * u[i] * u[i];
        }
        const double det = hbb * haa - hba * hba;
        double db, da;
        if (det > 1e-300) {
            db = -(haa * gb - hba * ga) / det;
            da = -(hbb * ga - hba * gb) / det;
        } else {
            db = hbb > 0 ? -gb / hbb : 0;
            da = haa > 0 ? -ga / haa : 0;
        }
        double step = 1, fnew = f, nb = b, na = a;
        for (int ls = 0; ls < 30; ++ls, step *= 0.5) {
            nb = std::max(0.0, b + step * db);
            na = std::max(0.0, a + step * da);
            fnew = nll(nb, na);
            if (fnew <= f) break;
        }
        if (!(fnew <= f)) break;
        const bool done = f - fnew < 1e-9 * std::max(1.0, std::abs(f));
        b = nb;
        a = na;
        f = fnew;
        if (done) break;
    }
    background = b;
    activity = a;
    double dev = 0;
    for (std::size_t i = 0; i < n; ++i)
        dev += poissonDeviance(r[i].k, fixed_counts[i] + r[i].scale * b + a * u[i]);
    return dev;
}

// The vehicle flew within standoff_m of p: free space, where no source sits (it would be in
// matter: a drum, a pipe, a wall).
bool inFlownSpace(const Eigen::Vector3d& p, const std::vector<Reading>& r, double standoff) {
    return std::any_of(r.begin(), r.end(),
                       [&](const Reading& o) { return (o.x - p).norm() < standoff; });
}

bool anyInFlownSpace(const Model& m, const std::vector<Reading>& r, const SourceFitConfig& cfg) {
    return std::any_of(m.sources.begin(), m.sources.end(), [&](const PointSource& p) {
        return inFlownSpace(p.position, r, cfg.standoff_m);
    });
}

// A source whose activity the fit drove to (nearly) zero: below 10⁻³ of the strongest.
bool hasDeadSource(const Model& m) {
    double strongest = 0;
    for (const auto& s : m.sources)
        strongest = std::max(strongest, s.activity);
    return std::any_of(m.sources.begin(), m.sources.end(),
                       [&](const PointSource& s) { return s.activity <= 1e-3 * strongest; });
}

Model withoutDeadSources(const Model& m) {
    double strongest = 0;
    for (const auto& s : m.sources)
        strongest = std::max(strongest, s.activity);
    Model out = m;
    out.sources.clear();
    out.crossings.clear();
    for (const auto& s : m.sources)
        if (s.activity > 1e-3 * strongest) out.sources.push_back(s);
    return out;
}

struct Start {
    Eigen::Vector3d p;
    double background, activity, deviance;
};

std::vector<Start> gridStarts(const Model& base, const std::vector<Reading>& r, const Volume& v,
                              const SourceFitConfig& cfg) {
    // The K−1 fitted sources' counts, with their shielding.
    Model fixed = base;
    fixed.background = 0;
    std::vector<double> fixed_counts(r.size());
    for (std::size_t i = 0; i < r.size(); ++i)
        fixed_counts[i] = expectedCounts(fixed, r, i, cfg.model);
    std::vector<Start> all;
    const double h = cfg.grid_m;
    for (double x = v.min.x() + h / 2; x < v.max.x(); x += h)
        for (double y = v.min.y() + h / 2; y < v.max.y(); y += h)
            for (double z = v.min.z() + h / 2; z < v.max.z(); z += h) {
                Start s{{x, y, z}, 0, 0, 0};
                if (inFlownSpace(s.p, r, cfg.standoff_m)) continue;
                s.deviance = gridScore(s.p, r, fixed_counts, base.background, cfg.model,
                                       s.background, s.activity);
                if (s.activity > 0) all.push_back(s);
            }
    std::sort(all.begin(), all.end(),
              [](const Start& a, const Start& b) { return a.deviance < b.deviance; });
    std::vector<Start> chosen;
    for (const Start& s : all) {
        if (static_cast<int>(chosen.size()) >= cfg.starts) break;
        const bool near = std::any_of(chosen.begin(), chosen.end(), [&](const Start& c) {
            return (c.p - s.p).norm() < cfg.start_separation_m;
        });
        if (!near) chosen.push_back(s);
    }
    return chosen;
}

Volume searchVolume(const std::vector<Reading>& r, const ShieldMap& map,
                    const SourceFitConfig& cfg) {
    Volume v{r.front().x, r.front().x};
    for (const auto& o : r) {
        v.min = v.min.cwiseMin(o.x);
        v.max = v.max.cwiseMax(o.x);
    }
    Eigen::Vector3d lo, hi;
    if (map.bounds(lo, hi)) {
        v.min = v.min.cwiseMin(lo);
        v.max = v.max.cwiseMax(hi);
    }
    v.min.array() -= cfg.margin_m;
    v.max.array() += cfg.margin_m;
    v.min.z() = map.config().floor_z;
    v.max.z() = std::max(v.max.z() + cfg.margin_above_m - cfg.margin_m, v.min.z() + cfg.grid_m);
    return v;
}

// Step 5: the covariance of the chosen model, at its optimum.
// `scale` multiplies every variance (the dispersion ĉ: quasi-Poisson).
void uncertainty(const Model& m, const std::vector<Reading>& r, const Volume& v,
                 const SourceFitConfig& cfg, double scale, SourceFit& out) {
    ceres::Problem problem;
    Blocks b(m);
    buildProblem(problem, b, m, r, v, cfg, m.transmission_fitted);
    ceres::Covariance::Options co;
    co.algorithm_type = ceres::DENSE_SVD;
    co.null_space_rank = -1;  // a direction the readings leave unconstrained: its variance huge
    co.apply_loss_function = true;  // the information of the readings as they were weighed
    ceres::Covariance cov(co);
    std::vector<std::pair<const double*, const double*>> pairs{{b.background, b.background}};
    if (m.transmission_fitted) pairs.emplace_back(b.transmission, b.transmission);
    for (std::size_t s = 0; s < m.sources.size(); ++s) {
        pairs.emplace_back(b.position[s].data(), b.position[s].data());
        pairs.emplace_back(&b.activity[s], &b.activity[s]);
    }
    if (!cov.Compute(pairs, &problem)) {
        out.covariance_error = "the Fisher information is singular at the optimum";
        return;
    }
    double var = 0;
    cov.GetCovarianceBlock(b.background, b.background, &var);
    out.background_sigma = std::sqrt(var * scale);
    if (m.transmission_fitted) {
        cov.GetCovarianceBlock(b.transmission, b.transmission, &var);
        out.transmission_sigma = std::sqrt(var * scale);
    }
    constexpr double kChi2_3dof_95 = 7.814727903251178;  // 95 % quantile, 3 degrees of freedom
    for (std::size_t s = 0; s < m.sources.size(); ++s) {
        SourceEstimate& e = out.sources[s];
        double pc[9];
        cov.GetCovarianceBlock(b.position[s].data(), b.position[s].data(), pc);
        e.position_cov = scale * Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(pc);
        cov.GetCovarianceBlock(&b.activity[s], &b.activity[s], &var);
        e.activity_sigma = std::sqrt(var * scale);
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(e.position_cov);
        for (int j = 0; j < 3; ++j) {  // descending
            const double ev = std::max(0.0, eig.eigenvalues()[2 - j]);
            e.semi_axes_1sigma[j] = std::sqrt(ev);
            e.semi_axes_95[j] = std::sqrt(ev * kChi2_3dof_95);
            e.axes.col(j) = eig.eigenvectors().col(2 - j);
        }
        e.activity_95_low = std::max(0.0, e.source.activity - kZ95 * e.activity_sigma);
        e.activity_95_high = e.source.activity + kZ95 * e.activity_sigma;
    }
}

// The figures of one model, candidates[chosen], into `out`: its sources strongest first,
// background, τ, the readings it misses, and (step 5) the covariance, every variance times
// `scale` (ĉ or 1).
void finalise(const Model& chosen_model, std::size_t chosen, const std::vector<Reading>& r,
              const Volume& v, const SourceFitConfig& cfg, double sum_s, double scale,
              SourceFit& out) {
    out.chosen = static_cast<int>(chosen);
    Model m = chosen_model;
    // Strongest first (crossings move with their source).
    std::vector<std::size_t> order(m.sources.size());
    for (std::size_t i = 0; i < order.size(); ++i)
        order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return m.sources[a].activity > m.sources[b].activity;
    });
    Model sorted = m;
    for (std::size_t i = 0; i < order.size(); ++i) {
        sorted.sources[i] = m.sources[order[i]];
        sorted.crossings[i] = m.crossings[order[i]];
    }
    m = sorted;
    out.background = m.background;
    out.transmission = m.sources.empty() ? NAN : m.transmission;
    out.transmission_fitted = m.transmission_fitted;
    for (std::size_t s = 0; s < m.sources.size(); ++s) {
        SourceEstimate e;
        e.source = m.sources[s];
        e.shielded_readings = static_cast<int>(std::count_if(
            m.crossings[s].begin(), m.crossings[s].end(), [](int c) { return c > 0; }));
        out.sources.push_back(e);
    }
    for (std::size_t i = 0; i < r.size(); ++i)
        if (cfg.robust_scale > 0 && std::abs(pearson(m, r, i, cfg)) > 2 * cfg.robust_scale)
            ++out.downweighted;
    const int p = out.candidates[chosen].parameters;
    if (static_cast<int>(r.size()) > p)
        out.deviance_per_dof = m.deviance / static_cast<double>(static_cast<int>(r.size()) - p);

    // Step 5. Quasi-Poisson: readings that scatter ĉ times as much as counting does make every
    // variance ĉ times the Poisson one (McCullagh & Nelder, Generalized Linear Models, §4.5):
    // `scale`.
    if (m.sources.empty()) {
        out.background_sigma = std::sqrt(scale * m.background / sum_s);  // Poisson: b/Σs
    } else {
        uncertainty(m, r, v, cfg, scale, out);
    }
}

// Step 6's threshold: a source was searched for everywhere in the volume, so its activity must
// be told from none at 95 % family-wise over the volume's independent places (the look-elsewhere
// effect; Bonferroni over volume / detection_cell_m3 trials): z = Φ⁻¹(1 − 0.025 / trials), 1.96
// for one place.
double detectionSigmas(const Volume& v, const SourceFitConfig& cfg) {
    const Eigen::Vector3d size = (v.max - v.min).cwiseMax(0.0);
    const double trials = std::max(1.0, size.prod() / cfg.detection_cell_m3);
    return boost::math::quantile(
        boost::math::complement(boost::math::normal_distribution<double>(), 0.025 / trials));
}

// Steps 2 and 3 with cfg's κ: the models K = 0, 1, … fitted, their candidates into `out`.
std::vector<Model> searchModels(const std::vector<Reading>& r, const ShieldMap& map,
                                const Volume& v, const SourceFitConfig& cfg, SourceFit& out) {
    const double log_n = std::log(static_cast<double>(r.size()));
    // Step 2: the background alone, its MLE in closed form.
    Model best;
    double sum_k = 0, sum_s = 0;
    for (const auto& o : r) {
        sum_k += o.k;
        sum_s += o.scale;
    }
    best.background = sum_k / sum_s;
    best.transmission = cfg.transmission;
    best.deviance = devianceOf(best, r, cfg.model);
    best.cost = costOf(best, r, cfg);
    std::vector<Model> models{best};
    out.readings = r.size();
    out.candidates.push_back({0, 1, best.deviance, best.cost + log_n});

    // Step 3.
    int rises = 0;
    for (int k = 1; k <= cfg.max_sources && rises < 2; ++k) {
        const Model& base = models.back();
        Model model_k;
        for (const Start& s : gridStarts(base, r, v, cfg)) {
            Model start = base;
            start.crossings.clear();
            start.background = s.background;
            start.sources.push_back({s.p, s.activity});
            Model fitted = jointFit(start, r, map, v, cfg);
            if (hasDeadSource(fitted)) {
                // A source fitted to nothing: this start found a better model K−1, not a K-th
                // source. It replaces model K−1 when it beats it.
                Model fewer = withoutDeadSources(fitted);
                fewer = jointFit(fewer, r, map, v, cfg);
                Model& prev = models.back();
                if (!anyInFlownSpace(fewer, r, cfg) && !hasDeadSource(fewer) &&
                    fewer.cost < prev.cost) {
                    prev = fewer;
                    ModelCandidate& c = out.candidates.back();
                    c.parameters = parametersOf(k - 1, fewer.transmission_fitted);
                    c.deviance = fewer.deviance;
                    c.bic = fewer.cost + c.parameters * log_n;
                }
                continue;
            }
            if (!anyInFlownSpace(fitted, r, cfg) && fitted.cost < model_k.cost) model_k = fitted;
        }
        if (model_k.sources.empty()) break;  // no grid point adds anything
        const int p = parametersOf(k, model_k.transmission_fitted);
        out.candidates.push_back({k, p, model_k.deviance, model_k.cost + p * log_n});
        const auto& prev = out.candidates[out.candidates.size() - 2];
        rises = out.candidates.back().bic > prev.bic ? rises + 1 : 0;
        models.push_back(model_k);
    }

    return models;
}

// κ, the relative model error: the method of moments on the readings the model explains
// (within 2·robust_scale σ, the fit's own inliers, so a shield mapped wrong does not count),
// E[(k − λ)²] = λ + κ²λ², iterated with the inlier set; 0 when counting explains the scatter.
double estimateRelativeError(const Model& m, const std::vector<Reading>& r,
                             const SourceFitConfig& cfg) {
    const double gate = cfg.robust_scale > 0 ? 2 * cfg.robust_scale : 1e9;
    double kappa = 0;
    for (int it = 0; it < 5; ++it) {
        double excess = 0, weight = 0;
        for (std::size_t i = 0; i < r.size(); ++i) {
            const double l = std::max(expectedCounts(m, r, i, cfg.model), 1.0);
            const double e = r[i].k - l;
            if (std::abs(e) > gate * std::sqrt(varianceOf(l, kappa))) continue;
            excess += e * e - l;
            weight += l * l;
        }
        const double next = weight > 0 && excess > 0 ? std::sqrt(excess / weight) : 0.0;
        if (std::abs(next - kappa) < 1e-4) return next;
        kappa = next;
    }
    return kappa;
}

}  // namespace

std::optional<SourceFit> fitSources(const std::vector<DoseObservation>& readings,
                                    const ShieldMap& map, const SourceFitConfig& cfg,
                                    std::string* error) {
    std::vector<Reading> r;
    for (const auto& o : readings) {
        if (!o.position.allFinite() || !std::isfinite(o.rate) || !(o.exposure_s > 0)) continue;
        r.push_back(
            {o.position, readingCounts(o, cfg.model), cfg.model.sensitivity * o.exposure_s});
    }
    if (r.empty()) {
        if (error) *error = "no dose reading with a position to fit";
        return std::nullopt;
    }
    const double log_n = std::log(static_cast<double>(r.size()));
    // Step 1.
    const Volume v = searchVolume(r, map, cfg);

    // Steps 2-3, with the relative error κ: when it is to be estimated, the models are first
    // searched with κ = 0, κ estimated from the most complex of them, and each model refitted
    // with it from its optimum (the grid search is not repeated: κ reweighs the readings, it
    // does not move a source far).
    SourceFitConfig run = cfg;
    const bool estimate_kappa = !std::isfinite(cfg.relative_error);
    if (estimate_kappa) run.relative_error = 0;
    SourceFit out;
    std::vector<Model> models = searchModels(r, map, v, run, out);
    if (estimate_kappa) {
        run.relative_error = estimateRelativeError(models.back(), r, run);
        if (run.relative_error > 0) {
            for (std::size_t i = 0; i < models.size(); ++i) {
                ModelCandidate& c = out.candidates[i];
                models[i].cost = costOf(models[i], r, run);
                if (i > 0) {  // the refit from the optimum, unless it ends worse than it began
                    Model refit = jointFit(models[i], r, map, v, run);
                    if (refit.cost < models[i].cost) models[i] = refit;
                    c.parameters = parametersOf(c.sources, models[i].transmission_fitted);
                }
                c.deviance = models[i].deviance;
                c.bic = models[i].cost + c.parameters * log_n;
            }
        }
    }
    out.relative_error = run.relative_error;
    double sum_s = 0;
    for (const auto& o : r)
        sum_s += o.scale;

    // Step 4: QBIC. Readings that scatter more than counting does (a shield mapped wrong) make
    // the Poisson likelihood reward every extra source, so each objective is divided by the
    // dispersion ĉ of the most complex model fitted (Burnham & Anderson, Model Selection and
    // Multimodel Inference, §6.2), at least 1.
    {
        const ModelCandidate& global = out.candidates.back();
        const int dof = static_cast<int>(r.size()) - global.parameters;
        out.dispersion = dof > 0 ? models.back().cost / dof : NAN;
    }
    const double c_hat = std::isfinite(out.dispersion) ? std::max(1.0, out.dispersion) : 1.0;
    for (std::size_t i = 0; i < out.candidates.size(); ++i)
        out.candidates[i].qbic = models[i].cost / c_hat + out.candidates[i].parameters * log_n;
    std::size_t chosen = 0;
    for (std::size_t i = 1; i < out.candidates.size(); ++i)
        if (out.candidates[i].qbic < out.candidates[chosen].qbic) chosen = i;
    const double scale = cfg.scale_by_dispersion ? c_hat : 1.0;
    // Steps 5 and 6: the chosen model's figures; a model whose weakest source's activity is
    // not above zero at 95 % over the whole search (A < z σ: a source the readings cannot tell
    // from none, anywhere it could have been found) gives way to the best model with fewer
    // sources, its figures computed the same way.
    // A weak source that is still above zero at 95 % where it was found (A ≥ 1.96 σ) is kept
    // apart as faint: a place to look again, not a source.
    out.detection_sigmas = detectionSigmas(v, cfg);
    const SourceFit base = out;
    std::vector<SourceEstimate> faint;
    for (;;) {
        out = base;
        finalise(models[chosen], chosen, r, v, run, sum_s, scale, out);
        const double z = out.detection_sigmas;
        bool weak = false;
        for (const SourceEstimate& e : out.sources) {
            if (!(std::isfinite(e.activity_sigma) && e.source.activity < z * e.activity_sigma))
                continue;
            weak = true;
            const bool known = std::any_of(faint.begin(), faint.end(), [&](const auto& f) {
                return (f.source.position - e.source.position).norm() < cfg.start_separation_m;
            });
            if (!known && e.source.activity >= kZ95 * e.activity_sigma) faint.push_back(e);
        }
        out.faint_sources = faint;
        if (!weak || chosen == 0) break;
        std::size_t fewer = 0;
        for (std::size_t i = 1; i < chosen; ++i)
            if (out.candidates[i].qbic < out.candidates[fewer].qbic) fewer = i;
        chosen = fewer;
    }
    return out;
}

}  // namespace kestrel::dose
