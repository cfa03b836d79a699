#include "kestrel/station/inspector/compare_result.h"

#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonParseError>
#include <cmath>
#include <limits>
#include <numbers>

#include <Eigen/Geometry>

namespace kestrel::station {

namespace {

bool fail(QString* error, const QString& why) {
    if (error) *error = why;
    return false;
}

bool readVector(const QJsonObject& o, const char* key, Eigen::Vector3d* v, QString* error) {
    const QJsonArray a = o.value(QLatin1String(key)).toArray();
    if (a.size() != 3) return fail(error, QStringLiteral("'%1' is not 3 numbers").arg(key));
    for (int i = 0; i < 3; ++i) {
        if (!a[i].isDouble()) return fail(error, QStringLiteral("'%1' is not 3 numbers").arg(key));
        (*v)[i] = a[i].toDouble();
    }
    return true;
}

bool readCount(const QJsonObject& o, const char* key, qint64* v, QString* error) {
    const QJsonValue j = o.value(QLatin1String(key));
    if (!j.isDouble() || j.toDouble() < 0 || j.toDouble() != std::floor(j.toDouble()))
        return fail(error, QStringLiteral("'%1' is not a count").arg(key));
    *v = static_cast<qint64>(j.toDouble());
    return true;
}

QString mm(double v) {
    return QString::number(v, 'f', 3);
}

}  // namespace

const CompareMove* CompareResult::moveOf(int index) const {
    for (const CompareMove& m : moves)
        if (m.from == index || m.to == index) return &m;
    return nullptr;
}

double CompareResult::yawDeg() const {
    return std::atan2(b_to_a(1, 0), b_to_a(0, 0)) * 180 / std::numbers::pi;
}

std::optional<CompareResult> parseDiffJson(const QByteArray& json, QString* error) {
    QJsonParseError pe;
    const QJsonDocument doc = QJsonDocument::fromJson(json.trimmed(), &pe);
    if (pe.error != QJsonParseError::NoError || !doc.isObject()) {
        fail(error, QStringLiteral("the comparison's output is not a JSON object (%1)")
                        .arg(pe.error != QJsonParseError::NoError ? pe.errorString()
                                                                  : QStringLiteral("no object")));
        return std::nullopt;
    }
    const QJsonObject o = doc.object();
    CompareResult r;
    const QJsonArray t = o.value(QLatin1String("transform")).toArray();
    if (t.size() != 16) {
        fail(error, QStringLiteral("'transform' is not 16 numbers"));
        return std::nullopt;
    }
    for (int i = 0; i < 16; ++i) {
        if (!t[i].isDouble() || !std::isfinite(t[i].toDouble())) {
            fail(error, QStringLiteral("'transform' is not 16 finite numbers"));
            return std::nullopt;
        }
        r.b_to_a(i / 4, i % 4) = t[i].toDouble();
    }
    const QJsonValue fit = o.value(QLatin1String("fitness_m2"));
    const QJsonValue conv = o.value(QLatin1String("converged"));
    // fitness_m2 is null when the tool did not align (--no-align): not measured, NaN here.
    if (!(fit.isDouble() || fit.isNull()) || !conv.isBool()) {
        fail(error, QStringLiteral("'fitness_m2' or 'converged' missing"));
        return std::nullopt;
    }
    r.fitness_m2 = fit.isNull() ? std::numeric_limits<double>::quiet_NaN() : fit.toDouble();
    r.converged = conv.toBool();
    if (!readCount(o, "appeared_points", &r.appeared_points, error) ||
        !readCount(o, "disappeared_points", &r.disappeared_points, error))
        return std::nullopt;
    // Absent or null without logs; with them, a count of the points seen by one flight only.
    const QJsonValue vis = o.value(QLatin1String("visibility_checked"));
    if (!(vis.isBool() || vis.isNull() || vis.isUndefined())) {
        fail(error, QStringLiteral("'visibility_checked' is not true, false or null"));
        return std::nullopt;
    }
    r.visibility_checked = vis.toBool(false);
    if (r.visibility_checked && !readCount(o, "not_observed_points", &r.not_observed_points, error))
        return std::nullopt;
    const QJsonValue clusters = o.value(QLatin1String("clusters"));
    if (!clusters.isArray()) {
        fail(error, QStringLiteral("'clusters' is not a list"));
        return std::nullopt;
    }
    for (const QJsonValue& v : clusters.toArray()) {
        const QJsonObject c = v.toObject();
        CompareCluster k;
        const QString kind = c.value(QLatin1String("kind")).toString();
        if (kind == QLatin1String("appeared")) {
            k.kind = CompareCluster::Kind::Appeared;
        } else if (kind == QLatin1String("disappeared")) {
            k.kind = CompareCluster::Kind::Disappeared;
        } else if (kind == QLatin1String("not_observed")) {
            k.kind = CompareCluster::Kind::NotObserved;
        } else {
            fail(error, QStringLiteral("unknown cluster kind '%1'").arg(kind));
            return std::nullopt;
        }
        if (!readCount(c, "points", &k.points, error) ||
            !readVector(c, "centroid", &k.centroid, error) ||
            !readVector(c, "size", &k.size, error) || !readVector(c, "min", &k.min, error) ||
            !readVector(c, "max", &k.max, error))
            return std::nullopt;
        r.clusters.push_back(k);
    }
    const QJsonValue moves = o.value(QLatin1String("moves"));
    if (!moves.isArray()) {
        fail(error, QStringLiteral("'moves' is not a list"));
        return std::nullopt;
    }
    const auto n = static_cast<qint64>(r.clusters.size());
    for (const QJsonValue& v : moves.toArray()) {
        const QJsonObject m = v.toObject();
        qint64 from = -1, to = -1;
        CompareMove move;
        if (!readCount(m, "from", &from, error) || !readCount(m, "to", &to, error) ||
            !readVector(m, "shift", &move.shift, error))
            return std::nullopt;
        if (from >= n || to >= n ||
            r.clusters[static_cast<std::size_t>(from)].kind != CompareCluster::Kind::Disappeared ||
            r.clusters[static_cast<std::size_t>(to)].kind != CompareCluster::Kind::Appeared ||
            r.moveOf(static_cast<int>(from)) || r.moveOf(static_cast<int>(to))) {
            fail(error, QStringLiteral("move %1 -> %2 is not a disappeared then an appeared "
                                       "cluster of its own")
                            .arg(from)
                            .arg(to));
            return std::nullopt;
        }
        move.from = static_cast<int>(from);
        move.to = static_cast<int>(to);
        r.moves.push_back(move);
    }
    return r;
}

bool isFlightLog(const QString& path) {
    return path.endsWith(QLatin1String(".kbb"), Qt::CaseInsensitive);
}

QStringList diffArguments(const CompareRequest& request, const QString& out_dir) {
    const QDir dir(out_dir);
    QStringList args{QStringLiteral("diff"),
                     request.a,
                     request.b,
                     QStringLiteral("-o"),
                     dir.filePath(QLatin1String(kDifferencesPly)),
                     QStringLiteral("-o"),
                     dir.filePath(QLatin1String(kDifferencesPcd)),
                     QStringLiteral("--appeared"),
                     dir.filePath(QLatin1String(kAppearedPcd)),
                     QStringLiteral("--disappeared"),
                     dir.filePath(QLatin1String(kDisappearedPcd))};
    if (request.logs())
        args << QStringLiteral("--not-observed") << dir.filePath(QLatin1String(kNotObservedPcd));
    args << QStringLiteral("--threshold") << QString::number(request.threshold_m, 'g', 9);
    if (request.init) {
        const auto& i = *request.init;
        args << QStringLiteral("--init")
             << QStringLiteral("%1,%2,%3,%4")
                    .arg(QString::number(i.x, 'g', 9), QString::number(i.y, 'g', 9),
                         QString::number(i.z, 'g', 9), QString::number(i.yaw_deg, 'g', 9));
    }
    args << QStringLiteral("--json") << QStringLiteral("--progress");
    return args;
}

QByteArray clustersCsv(const CompareResult& result) {
    QString out = QStringLiteral(
        "number,kind,points,centre_x,centre_y,centre_z,size_x,size_y,size_z,min_x,min_y,min_z,"
        "max_x,max_y,max_z,moved_with,moved_m\n");
    for (std::size_t i = 0; i < result.clusters.size(); ++i) {
        const CompareCluster& c = result.clusters[i];
        out += QString::number(i + 1) + QLatin1Char(',');
        out += c.kind == CompareCluster::Kind::Appeared      ? QStringLiteral("appeared")
               : c.kind == CompareCluster::Kind::Disappeared ? QStringLiteral("disappeared")
                                                             : QStringLiteral("not_observed");
        out += QLatin1Char(',') + QString::number(c.points);
        for (const Eigen::Vector3d* v : {&c.centroid, &c.size, &c.min, &c.max})
            for (int k = 0; k < 3; ++k)
                out += QLatin1Char(',') + mm((*v)[k]);
        if (const CompareMove* m = result.moveOf(static_cast<int>(i))) {
            const int other = m->from == static_cast<int>(i) ? m->to : m->from;
            out += QStringLiteral(",%1,%2").arg(other + 1).arg(mm(m->shift.norm()));
        } else {
            out += QStringLiteral(",,");
        }
        out += QLatin1Char('\n');
    }
    return out.toUtf8();
}

std::vector<ComparePoint> transformed(const std::vector<ComparePoint>& points,
                                      const Eigen::Matrix4d& b_to_a) {
    const Eigen::Matrix3d R = b_to_a.topLeftCorner<3, 3>();
    const Eigen::Vector3d t = b_to_a.topRightCorner<3, 1>();
    std::vector<ComparePoint> out;
    out.reserve(points.size());
    for (const ComparePoint& p : points) {
        const Eigen::Vector3d q = R * Eigen::Vector3d(p[0], p[1], p[2]) + t;
        out.push_back(
            {static_cast<float>(q.x()), static_cast<float>(q.y()), static_cast<float>(q.z())});
    }
    return out;
}

Eigen::Matrix4d manualTransform(const CompareRequest::Init& init) {
    const Eigen::Affine3d t =
        Eigen::Translation3d(init.x, init.y, init.z) *
        Eigen::AngleAxisd(init.yaw_deg * std::numbers::pi / 180, Eigen::Vector3d::UnitZ());
    return t.matrix();
}

std::vector<ComparePoint> pointsInCluster(const std::vector<ComparePoint>& set,
                                          const CompareCluster& cluster, double margin_m) {
    const Eigen::Vector3d lo = cluster.min.array() - margin_m, hi = cluster.max.array() + margin_m;
    std::vector<ComparePoint> out;
    for (const ComparePoint& p : set) {
        const Eigen::Vector3d q(p[0], p[1], p[2]);
        if ((q.array() >= lo.array()).all() && (q.array() <= hi.array()).all()) out.push_back(p);
    }
    return out;
}

}  // namespace kestrel::station
