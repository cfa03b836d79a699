#include "kestrel/station/inspector/dose_sources_overlay.h"

#include <cmath>

#include "kestrel/station/inspector/tool_job.h"
#include "kestrel/widgets/cloud_view.h"

namespace kestrel::station {
namespace {

Eigen::Vector3d vec(const std::array<double, 3>& a) {
    return {a[0], a[1], a[2]};
}

QString activityText(const DoseSourceEstimate& s) {
    return std::isfinite(s.activity_sigma)
               ? DoseSourcesOverlay::tr("%1 ± %2 µSv/h at 1 m")
                     .arg(s.activity, 0, 'f', 1)
                     .arg(s.activity_sigma, 0, 'f', 1)
               : DoseSourcesOverlay::tr("%1 µSv/h at 1 m").arg(s.activity, 0, 'f', 1);
}

}  // namespace

QColor DoseSourcesOverlay::colour() {
    return QColor(255, 215, 0);  // gold: apart from the dose ramp's reds and the path's cyan
}

std::vector<widgets::CloudMarker> doseSourceMarkers(const DoseSourcesResult& r) {
    std::vector<widgets::CloudMarker> out;
    for (std::size_t k = 0; k < r.sources.size(); ++k) {
        const DoseSourceEstimate& s = r.sources[k];
        widgets::CloudMarker m;
        m.position = vec(s.position);
        m.text = DoseSourcesOverlay::tr("source %1\n%2").arg(k + 1).arg(activityText(s));
        m.colour = DoseSourcesOverlay::colour();
        m.highlighted = k == 0;
        out.push_back(m);
    }
    return out;
}

std::vector<widgets::CloudEllipsoid> doseSourceEllipsoids(const DoseSourcesResult& r) {
    std::vector<widgets::CloudEllipsoid> out;
    for (const DoseSourceEstimate& s : r.sources) {
        widgets::CloudEllipsoid e;
        e.centre = vec(s.position);
        e.semi_axes = vec(s.semi_axes_95);
        for (int j = 0; j < 3; ++j)
            e.axes.col(j) = vec(s.axes[static_cast<std::size_t>(j)]);
        // No ellipsoid given (the covariance failed: null, read as zeros): a marker only.
        const bool unit_axes =
            (e.axes.transpose() * e.axes - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() <
            1e-3;
        if (!e.centre.allFinite() || !(e.semi_axes.maxCoeff() > 0) || !unit_axes) continue;
        out.push_back(e);
    }
    return out;
}

DoseSourcesOverlay::DoseSourcesOverlay(widgets::CloudView* view, QObject* parent)
    : QObject(parent), view_(view) {}

DoseSourcesOverlay::~DoseSourcesOverlay() = default;

bool DoseSourcesOverlay::running() const {
    return job_ && job_->running();
}

void DoseSourcesOverlay::start(const QString& tool, const QString& log) {
    run(tool, {QStringLiteral("dose-sources"), log, QStringLiteral("--json")});
}

void DoseSourcesOverlay::run(const QString& tool, const QStringList& args, bool keep_shown) {
    if (keep_shown) {
        delete job_;
        job_ = nullptr;
    } else {
        clear();
    }
    // A job per run: the previous one, killed with its child, can report nothing more.
    job_ = new ToolJob(this);
    connect(job_, &ToolJob::finished, this, &DoseSourcesOverlay::onFinished);
    connect(job_, &ToolJob::failed, this, [this](const QString& why) {
        result_.reset();
        show();
        setState(State::Failed, why);
    });
    setState(State::Locating);
    // On failure ToolJob emits failed() at once, which sets the status.
    job_->start(tool, args);
}

void DoseSourcesOverlay::clear() {
    delete job_;  // kills a child still running; its signals die with it
    job_ = nullptr;
    result_.reset();
    show();
    setState(State::None);
}

void DoseSourcesOverlay::onFinished() {
    QString error;
    auto r = parseDoseSourcesJson(job_->output().toUtf8(), &error);
    if (!r) {
        result_.reset();
        show();
        setState(State::Unreadable, error);
        return;
    }
    result_ = std::move(*r);
    show();
    setState(State::Estimated);
}

QString DoseSourcesOverlay::status() const {
    switch (state_) {
        case State::None:
            return QString();
        case State::Locating:
            if (result_) return estimateText() + QLatin1Char(' ') + tr("(updating…)");
            return tr("Radiation sources: locating…");
        case State::Failed:
            return tr("Radiation sources: not estimated (%1)").arg(reason_);
        case State::Unreadable:
            return tr("Radiation sources: not estimated (the tool's output: %1)").arg(reason_);
        case State::Estimated:
            break;
    }
    return estimateText();
}

QString DoseSourcesOverlay::estimateText() const {
    if (result_->sources.empty())
        return tr("Radiation sources: none (the readings are the background, %1 µSv/h)")
            .arg(result_->background, 0, 'f', 3);
    return tr("Radiation sources: %n found (model chosen by %1)", nullptr,
              static_cast<int>(result_->sources.size()))
        .arg(result_->criterion);
}

void DoseSourcesOverlay::show() {
    if (!view_) return;
    const DoseSourcesResult none;
    const DoseSourcesResult& r = result_ ? *result_ : none;
    view_->setMarkers(QLatin1String(kMarkerSet), doseSourceMarkers(r));
    view_->setEllipsoids(doseSourceEllipsoids(r), colour());
}

void DoseSourcesOverlay::setState(State state, const QString& reason) {
    state_ = state;
    reason_ = reason;
    emit changed();
}

}  // namespace kestrel::station
