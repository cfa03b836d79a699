#include "kestrel/station/inspector/live_dose_sources.h"

#include <QSaveFile>
#include <QTemporaryDir>
#include <QTimer>

#include "kestrel/station/inspector/dose_sources_overlay.h"
#include "kestrel/station/inspector/inspector_feed.h"
#include "kestrel/station/inspector/tool_job.h"
#include "kestrel/widgets/cloud_view.h"

namespace kestrel::station {
namespace {

bool writeFile(const QString& path, const QByteArray& data, QString* error) {
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(data) != data.size() || !f.commit()) {
        *error = QStringLiteral("%1: %2").arg(path, f.errorString());
        return false;
    }
    return true;
}

// Shortest text that reads back the same double (the tool parses it with strtod).
QByteArray num(double v) {
    return QByteArray::number(v, 'g', 17);
}

}  // namespace

LiveDoseSources::LiveDoseSources(InspectorFeed* feed, widgets::CloudView* view, QObject* parent)
    : QObject(parent),
      feed_(feed),
      view_(view),
      overlay_(new DoseSourcesOverlay(view, this)),
      timer_(new QTimer(this)),
      tool_path_(ToolJob::defaultToolPath()) {
    timer_->setInterval(kDefaultPeriodMs);
    connect(timer_, &QTimer::timeout, this, &LiveDoseSources::onTick);
    timer_->start();
    connect(overlay_, &DoseSourcesOverlay::changed, this, &LiveDoseSources::changed);
    // The feed's samples start again on a new connection: so does the estimate.
    connect(feed_, &InspectorFeed::doseChanged, this, [this] {
        if (feed_->doseSamples().empty() && used_ > 0) {
            overlay_->clear();
            used_ = 0;
            emit changed();
        }
    });
}

LiveDoseSources::~LiveDoseSources() = default;

void LiveDoseSources::setPeriodMs(int ms) {
    timer_->setInterval(ms);
}

bool LiveDoseSources::running() const {
    return overlay_->running();
}

void LiveDoseSources::onTick() {
    if (running() || feed_->doseSamples().size() < kMinReadings ||
        feed_->doseSamples().size() == used_)
        return;
    QString error;
    estimateNow(&error);  // a failure shows in the status
}

bool LiveDoseSources::estimateNow(QString* error) {
    const auto& samples = feed_->doseSamples();
    const auto& times = feed_->doseTimes();
    if (running()) {
        *error = tr("A live estimate is already running.");
        return false;
    }
    if (samples.size() < kMinReadings) {
        *error = tr("%1 dose readings so far: at least %2 are needed for an estimate.")
                     .arg(samples.size())
                     .arg(kMinReadings);
        return false;
    }
    auto dir = std::make_unique<QTemporaryDir>();
    if (!dir->isValid()) {
        *error = tr("cannot create a temporary directory: %1").arg(dir->errorString());
        return false;
    }
    QByteArray csv = "t,x,y,z,rate\n";
    for (std::size_t i = 0; i < samples.size(); ++i) {
        const auto& s = samples[i];
        csv += num(times[i]) + ',' + num(s.position.x()) + ',' + num(s.position.y()) + ',' +
               num(s.position.z()) + ',' + num(s.rate) + '\n';
    }
    QByteArray xyz;
    for (const auto& p : view_->points())
        xyz += num(p[0]) + ' ' + num(p[1]) + ' ' + num(p[2]) + '\n';
    const QString readings = dir->filePath(QStringLiteral("readings.csv"));
    const QString map = dir->filePath(QStringLiteral("map.xyz"));
    if (!writeFile(readings, csv, error) || !writeFile(map, xyz, error)) return false;
    dir_ = std::move(dir);
    used_ = samples.size();
    overlay_->run(tool_path_,
                  {QStringLiteral("dose-sources"), QStringLiteral("--readings"), readings,
                   QStringLiteral("--shield-points"), map, QStringLiteral("--min-hits"),
                   QString::number(kMinVoxels), QStringLiteral("--cell"),
                   QString::number(kMapVoxelM), QStringLiteral("--json")},
                  true);
    emit changed();
    return true;
}

QString LiveDoseSources::status() const {
    if (used_ == 0 || overlay_->status().isEmpty()) return QString();
    return tr("Live, from %n dose readings: %1", nullptr, static_cast<int>(used_))
        .arg(overlay_->status());
}

}  // namespace kestrel::station
