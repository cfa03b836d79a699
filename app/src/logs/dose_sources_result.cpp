#include "kestrel/station/logs/dose_sources_result.h"

#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>

namespace kestrel::station {
namespace {

bool vec3(const QJsonValue& v, std::array<double, 3>& out) {
    const QJsonArray a = v.toArray();
    if (!v.isArray() || a.size() != 3) return false;
    for (int i = 0; i < 3; ++i) {
        if (!a[i].isDouble()) return false;
        out[static_cast<std::size_t>(i)] = a[i].toDouble();
    }
    return true;
}

double numberOrNaN(const QJsonValue& v) {
    return v.isDouble() ? v.toDouble() : NAN;
}

}  // namespace

std::optional<DoseSourcesResult> parseDoseSourcesJson(const QByteArray& json, QString* error) {
    auto fail = [&](const QString& why) -> std::optional<DoseSourcesResult> {
        if (error) *error = why;
        return std::nullopt;
    };
    QJsonParseError pe;
    const QJsonDocument doc = QJsonDocument::fromJson(json.trimmed(), &pe);
    if (pe.error != QJsonParseError::NoError || !doc.isObject())
        return fail(QStringLiteral("not a JSON object: %1").arg(pe.errorString()));
    const QJsonObject o = doc.object();
    if (!o.value(QStringLiteral("sources")).isArray())
        return fail(QStringLiteral("no \"sources\" array"));
    DoseSourcesResult r;
    r.estimated = true;
    r.criterion = o.value(QStringLiteral("criterion")).toString();
    r.background = numberOrNaN(o.value(QStringLiteral("background_usvh")));
    r.transmission = numberOrNaN(o.value(QStringLiteral("transmission_per_surface")));
    for (const QJsonValue& v : o.value(QStringLiteral("sources")).toArray()) {
        const QJsonObject s = v.toObject();
        DoseSourceEstimate e;
        if (!vec3(s.value(QStringLiteral("position_m")), e.position))
            return fail(QStringLiteral("a source without position_m [x, y, z]"));
        if (!s.value(QStringLiteral("activity_usvh_1m")).isDouble())
            return fail(QStringLiteral("a source without activity_usvh_1m"));
        e.activity = s.value(QStringLiteral("activity_usvh_1m")).toDouble();
        vec3(s.value(QStringLiteral("position_sigma_m")), e.position_sigma);
        vec3(s.value(QStringLiteral("ellipsoid_95_m")), e.semi_axes_95);
        const QJsonArray axes = s.value(QStringLiteral("ellipsoid_axes")).toArray();
        for (int j = 0; j < 3 && j < axes.size(); ++j)
            vec3(axes[j], e.axes[static_cast<std::size_t>(j)]);
        e.activity_sigma = numberOrNaN(s.value(QStringLiteral("activity_sigma_usvh_1m")));
        const QJsonArray a95 = s.value(QStringLiteral("activity_95_usvh_1m")).toArray();
        if (a95.size() == 2) {
            e.activity_95_low = numberOrNaN(a95[0]);
            e.activity_95_high = numberOrNaN(a95[1]);
        }
        r.sources.push_back(e);
    }
    return r;
}

DoseSourcesResult runDoseSources(const QString& tool, const QString& log, int timeout_ms) {
    DoseSourcesResult r;
    if (!QFileInfo(tool).isExecutable()) {
        r.reason =
            QStringLiteral("%1 not found (kestrel-tool is installed beside the station)").arg(tool);
        return r;
    }
    QProcess p;
    p.start(tool, {QStringLiteral("dose-sources"), log, QStringLiteral("--json")});
    if (!p.waitForStarted(10000)) {
        r.reason = QStringLiteral("%1 did not start: %2").arg(tool, p.errorString());
        return r;
    }
    if (!p.waitForFinished(timeout_ms)) {
        p.kill();
        p.waitForFinished(2000);
        r.reason = QStringLiteral("kestrel-tool dose-sources took longer than %1 s")
                       .arg(timeout_ms / 1000);
        return r;
    }
    if (p.exitStatus() != QProcess::NormalExit || p.exitCode() != 0) {
        const QList<QByteArray> lines = p.readAllStandardError().trimmed().split('\n');
        r.reason = QStringLiteral("kestrel-tool dose-sources failed: %1")
                       .arg(QString::fromUtf8(lines.isEmpty() ? QByteArray() : lines.last()));
        return r;
    }
    QString error;
    const std::optional<DoseSourcesResult> parsed =
        parseDoseSourcesJson(p.readAllStandardOutput(), &error);
    if (!parsed) {
        r.reason = QStringLiteral("kestrel-tool dose-sources: unreadable output (%1)").arg(error);
        return r;
    }
    return *parsed;
}

}  // namespace kestrel::station
