#include "kestrel/station/logs/mission_report.h"

#include <QChart>
#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFontMetricsF>
#include <QGraphicsScene>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLegend>
#include <QLineF>
#include <QLineSeries>
#include <QPainter>
#include <QPolarChart>
#include <QScatterSeries>
#include <QTextStream>
#include <QValueAxis>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "kestrel/station/logs/label_placement.h"
#include "report_pdf.h"

namespace kestrel::station {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kMaxLinePoints = 4000;  // per series: more than a figure's pixels across

QString num(double v, int decimals = 2) {
    return std::isfinite(v) ? QString::number(v, 'f', decimals) : QStringLiteral("n/a");
}

// CSV: the shortest text that reads back to exactly v.
QString shortest(double v) {
    return QString::number(v, 'g', QLocale::FloatingPointShortest);
}

QString duration(double s) {
    if (!std::isfinite(s)) return QStringLiteral("n/a");
    const int total = static_cast<int>(std::lround(s));
    return QStringLiteral("%1 min %2 s").arg(total / 60).arg(total % 60);
}

// Adds every k-th sample so that a series holds at most kMaxLinePoints.
template <class S, class F>
void addDecimated(QXYSeries* series, const std::vector<S>& samples, F value) {
    const std::size_t step = std::max<std::size_t>(1, samples.size() / kMaxLinePoints);
    QList<QPointF> points;
    points.reserve(static_cast<qsizetype>(samples.size() / step + 1));
    for (std::size_t i = 0; i < samples.size(); i += step)
        points.append(value(samples[i]));
    series->replace(points);
}

QLineSeries* line(const QString& name, const QColor& colour, qreal width = 1.5) {
    auto* s = new QLineSeries;
    s->setName(name);
    QPen pen(colour);
    pen.setWidthF(width);
    s->setPen(pen);
    return s;
}

QValueAxis* axis(const QString& title, double lo, double hi) {
    auto* a = new QValueAxis;
    a->setTitleText(title);
    if (!(hi > lo)) {
        lo -= 0.5;
        hi += 0.5;
    }
    a->setRange(lo, hi);
    a->applyNiceNumbers();
    return a;
}

void attach(QChart* chart, QAbstractSeries* s, QAbstractAxis* x, QAbstractAxis* y) {
    chart->addSeries(s);
    s->attachAxis(x);
    s->attachAxis(y);
}

QChart* newChart(const QString& title) {
    auto* c = new QChart;
    c->setTitle(title);
    c->setAnimationOptions(QChart::NoAnimation);
    c->legend()->setAlignment(Qt::AlignRight);
    c->setBackgroundRoundness(0);
    return c;
}

struct Range {
    double lo = std::numeric_limits<double>::infinity();
    double hi = -std::numeric_limits<double>::infinity();
    void add(double v) {
        if (!std::isfinite(v)) return;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
    bool valid() const { return lo <= hi; }
};

// What a figure paints under its charts once they are laid out (scene coordinates), e.g. a
// point cloud: Qt Charts makes one graphics item per scatter point, far too slow for 10⁵ points.
using Underlay = std::function<void(QPainter& painter)>;
// A figure: charts laid out in a scene of the given size; returns its underlay (may be empty).
using FigureBuilder = std::function<Underlay(QGraphicsScene& scene, const QSizeF& size)>;

struct Figure {
    QString file;
    FigureBuilder build;
    QString caption;  // the PDF's, under "Figure N."
};

void stack(QGraphicsScene& scene, const QSizeF& size, const std::vector<QChart*>& charts) {
    const qreal h = size.height() / static_cast<qreal>(charts.size());
    for (std::size_t i = 0; i < charts.size(); ++i) {
        scene.addItem(charts[i]);
        charts[i]->setGeometry(QRectF(0, h * static_cast<qreal>(i), size.width(), h));
    }
}

void renderFigure(const Figure& f, QPainter& painter, const QRectF& target, const QSizeF& size) {
    QGraphicsScene scene;
    scene.setSceneRect(QRectF(QPointF(0, 0), size));
    const Underlay underlay = f.build(scene, size);
    // Charts lay out their axes and legend on posted events.
    QCoreApplication::processEvents();
    if (underlay) {
        painter.save();
        painter.translate(target.topLeft());
        painter.scale(target.width() / size.width(), target.height() / size.height());
        painter.setClipRect(QRectF(QPointF(0, 0), size));
        underlay(painter);
        painter.restore();
    }
    scene.render(&painter, target, scene.sceneRect());
}

// ---- the figures ----

FigureBuilder positionFigure(const FlightAnalysis& a) {
    return [&a](QGraphicsScene& scene, const QSizeF& size) -> Underlay {
        const char* names[] = {"X", "Y", "Height"};
        std::vector<QChart*> charts;
        for (int k = 0; k < 3; ++k) {
            auto pick = [k](const Vec3& p) { return k == 0 ? p.x : k == 1 ? p.y : p.z; };
            QChart* c = newChart(QStringLiteral("Target position vs actual position (%1)")
                                     .arg(QLatin1String(names[k])));
            Range t, v;
            for (const auto* series : {&a.target, &a.actual, &a.estimate})
                for (const PoseSample& s : *series) {
                    t.add(s.t);
                    v.add(pick(s.p));
                }
            auto* ax = axis(QStringLiteral("t (s)"), t.lo, t.hi);
            auto* ay = axis(QStringLiteral("%1 (m)").arg(QLatin1String(names[k])), v.lo, v.hi);
            c->addAxis(ax, Qt::AlignBottom);
            c->addAxis(ay, Qt::AlignLeft);
            auto* target = line(QStringLiteral("target"), QColor(230, 120, 0), 2.0);
            addDecimated(target, a.target,
                         [&](const PoseSample& s) { return QPointF(s.t, pick(s.p)); });
            attach(c, target, ax, ay);
            auto* est = line(QStringLiteral("estimate"), QColor(30, 90, 200));
            addDecimated(est, a.estimate,
                         [&](const PoseSample& s) { return QPointF(s.t, pick(s.p)); });
            attach(c, est, ax, ay);
            if (!a.truth.empty()) {
                auto* truth = line(QStringLiteral("truth"), QColor(40, 150, 60));
                addDecimated(truth, a.truth,
                             [&](const PoseSample& s) { return QPointF(s.t, pick(s.p)); });
                attach(c, truth, ax, ay);
            }
            charts.push_back(c);
        }
        stack(scene, size, charts);
        return Underlay{};
    };
}

// Equal-aspect plan axes around `r` (x) and `q` (y) for a plot of roughly `size`.
void equalAspect(Range& rx, Range& ry, const QSizeF& size) {
    const double pad = 0.5;
    rx.lo -= pad, rx.hi += pad, ry.lo -= pad, ry.hi += pad;
    const double plot_w = size.width() * 0.8, plot_h = size.height() * 0.8;  // minus margins
    const double sx = (rx.hi - rx.lo) / plot_w, sy = (ry.hi - ry.lo) / plot_h;
    if (sx > sy) {
        const double grow = (sx * plot_h - (ry.hi - ry.lo)) / 2;
        ry.lo -= grow, ry.hi += grow;
    } else {
        const double grow = (sy * plot_w - (rx.hi - rx.lo)) / 2;
        rx.lo -= grow, rx.hi += grow;
    }
}

QColor rampColour(double u) {  // 0..1 → blue … yellow (viridis-like endpoints)
    u = std::clamp(u, 0.0, 1.0);
    return QColor::fromHsvF(static_cast<float>(0.70 - 0.55 * u), 0.85f,
                            static_cast<float>(0.55 + 0.4 * u));
}

// Plan view: the cloud by height band (floor points dropped, so walls and objects stand out),
// the actual and target path, take-off and landing.
FigureBuilder planFigure(const FlightAnalysis& a, bool dose) {
    return [&a, dose](QGraphicsScene& scene, const QSizeF& size) -> Underlay {
        QChart* c = newChart(dose ? QStringLiteral("Dose rate along the path (µSv/h)")
                                  : QStringLiteral("Plan view of the path over the point cloud"));
        Range rx, ry, rz;
        for (const PoseSample& s : a.actual) {
            rx.add(s.p.x), ry.add(s.p.y), rz.add(s.p.z);
        }
        for (const PoseSample& s : a.target)
            rx.add(s.p.x), ry.add(s.p.y);
        const double z_floor = 0.15;
        const double z_top = rz.valid() ? rz.hi + 3.0 : 10.0;
        for (const CloudPoint& p : a.cloud)
            if (p.z > z_floor && p.z < z_top) rx.add(p.x), ry.add(p.y);
        if (!rx.valid()) rx.add(0), ry.add(0);
        equalAspect(rx, ry, size);
        auto* ax = axis(QStringLiteral("x (m)"), rx.lo, rx.hi);
        auto* ay = axis(QStringLiteral("y (m)"), ry.lo, ry.hi);
        c->addAxis(ax, Qt::AlignBottom);
        c->addAxis(ay, Qt::AlignLeft);

        // The cloud by height band: an empty series per band gives the legend its colour; the
        // points themselves are painted by the underlay.
        constexpr int kBands = 5;
        std::vector<QColor> band_colour;
        for (int b = 0; b < kBands; ++b) {
            const QColor col = dose ? QColor(170, 170, 170) : rampColour((b + 0.5) / kBands);
            band_colour.push_back(col);
            if (dose && b > 0) continue;  // one grey layer under the dose
            auto* s = new QScatterSeries;
            const double lo = z_floor + (z_top - z_floor) * b / kBands;
            const double hi = z_floor + (z_top - z_floor) * (b + 1) / kBands;
            s->setName(dose ? QStringLiteral("cloud")
                            : QStringLiteral("cloud z %1–%2 m").arg(num(lo, 1), num(hi, 1)));
            s->setColor(col);
            s->setBorderColor(col);
            s->setMarkerSize(6.0);
            attach(c, s, ax, ay);
        }
        c->setBackgroundVisible(false);  // the underlay shows through
        auto* target = line(QStringLiteral("target path"), QColor(230, 120, 0), 2.0);
        addDecimated(target, a.target, [](const PoseSample& s) { return QPointF(s.p.x, s.p.y); });
        attach(c, target, ax, ay);
        if (!dose) {
            auto* actual = line(a.truth.empty() ? QStringLiteral("path (estimate)")
                                                : QStringLiteral("path (truth)"),
                                QColor(20, 20, 20), 1.5);
            addDecimated(actual, a.actual,
                         [](const PoseSample& s) { return QPointF(s.p.x, s.p.y); });
            attach(c, actual, ax, ay);
        } else {
            // Dose in five bands of the flight's own range.
            double lo = std::numeric_limits<double>::infinity(), hi = 0;
            for (const DoseSpot& d : a.dose)
                lo = std::min(lo, d.rate), hi = std::max(hi, d.rate);
            if (!(hi > lo)) hi = lo + 1;
            std::vector<QList<QPointF>> db(kBands);
            for (const DoseSpot& d : a.dose) {
                const int b =
                    std::clamp(static_cast<int>((d.rate - lo) / (hi - lo) * kBands), 0, kBands - 1);
                db[static_cast<std::size_t>(b)].append(QPointF(d.p.x, d.p.y));
            }
            for (int b = 0; b < kBands; ++b) {
                auto* s = new QScatterSeries;
                s->setName(QStringLiteral("%1–%2").arg(num(lo + (hi - lo) * b / kBands, 2),
                                                       num(lo + (hi - lo) * (b + 1) / kBands, 2)));
                const QColor col =
                    QColor::fromHsvF(static_cast<float>(0.33 * (1.0 - b / 4.0)), 0.9f, 0.9f);
                s->setColor(col);
                s->setBorderColor(col);
                s->setMarkerSize(6.0);
                s->replace(db[static_cast<std::size_t>(b)]);
                attach(c, s, ax, ay);
            }
            auto* hot = new QScatterSeries;
            hot->setName(QStringLiteral("hottest spots"));
            hot->setMarkerShape(QScatterSeries::MarkerShapeRectangle);
            hot->setMarkerSize(14.0);
            hot->setColor(Qt::transparent);
            hot->setBorderColor(Qt::black);
            for (const DoseSpot& h : a.hot_spots)
                hot->append(h.p.x, h.p.y);
            attach(c, hot, ax, ay);
        }
        if (!a.actual.empty()) {
            auto* ends = new QScatterSeries;
            ends->setName(QStringLiteral("take-off / landing"));
            ends->setMarkerShape(QScatterSeries::MarkerShapeRectangle);
            ends->setMarkerSize(10.0);
            ends->setColor(QColor(230, 200, 0));
            ends->append(a.actual.front().p.x, a.actual.front().p.y);
            ends->append(a.actual.back().p.x, a.actual.back().p.y);
            attach(c, ends, ax, ay);
        }
        stack(scene, size, {c});
        QAbstractSeries* anchor = c->series().first();
        return [&a, c, anchor, band_colour, z_floor, z_top, rx, ry, dose](QPainter& painter) {
            // Data → scene is affine: take it from two mapped corners.
            const QPointF p0 = c->mapToPosition(QPointF(rx.lo, ry.lo), anchor);
            const QPointF p1 = c->mapToPosition(QPointF(rx.hi, ry.hi), anchor);
            const double kx = (p1.x() - p0.x()) / (rx.hi - rx.lo);
            const double ky = (p1.y() - p0.y()) / (ry.hi - ry.lo);
            painter.setClipRect(c->plotArea());
            std::vector<QList<QPointF>> bands(band_colour.size());
            for (const CloudPoint& p : a.cloud) {
                if (!(p.z > z_floor && p.z < z_top)) continue;
                const double u = (p.z - z_floor) / (z_top - z_floor);
                const int b = std::clamp(static_cast<int>(u * static_cast<double>(bands.size())), 0,
                                         static_cast<int>(bands.size()) - 1);
                bands[static_cast<std::size_t>(b)].append(
                    QPointF(p0.x() + (p.x - rx.lo) * kx, p0.y() + (p.y - ry.lo) * ky));
            }
            for (std::size_t b = 0; b < bands.size(); ++b) {
                QPen pen(band_colour[b]);
                pen.setWidthF(2.0);
                painter.setPen(pen);
                painter.drawPoints(bands[b].constData(), static_cast<int>(bands[b].size()));
            }
            if (!dose) return;
            // The hottest spots' rank and rate beside their marker, placed so that no two
            // labels overlap and none covers a marker (label_placement.h; summary.txt lists
            // them too).
            painter.setClipping(false);
            painter.setPen(Qt::black);
            const QFontMetricsF metrics(painter.font());
            std::vector<LabelRequest> requests;
            std::vector<QRectF> markers;
            std::vector<QString> texts;
            for (std::size_t i = 0; i < a.hot_spots.size(); ++i) {
                const DoseSpot& h = a.hot_spots[i];
                const QPointF at(p0.x() + (h.p.x - rx.lo) * kx, p0.y() + (h.p.y - ry.lo) * ky);
                texts.push_back(QStringLiteral("#%1 %2").arg(i + 1).arg(num(h.rate, 2)));
                const QRectF box = metrics.boundingRect(texts.back());
                requests.push_back({at, QSizeF(box.width() + 4, box.height())});
                markers.push_back(QRectF(at.x() - 8, at.y() - 8, 16, 16));
            }
            const std::vector<QRectF> placed = placeLabels(requests, markers, c->plotArea());
            for (std::size_t i = 0; i < placed.size(); ++i) {
                const QRectF& r = placed[i];
                const QPointF& at = requests[i].anchor;
                const QPointF near(std::clamp(at.x(), r.left(), r.right()),
                                   std::clamp(at.y(), r.top(), r.bottom()));
                if (QLineF(at, near).length() > 12) painter.drawLine(at, near);
                painter.drawText(r, Qt::AlignCenter, texts[i]);
            }
        };
    };
}

// Polar plot of the lateral deviation: angle = direction of (actual − target) in the world x-y
// plane (0° = +x, anticlockwise), radius = its length.
FigureBuilder deviationFigure(const FlightAnalysis& a) {
    return [&a](QGraphicsScene& scene, const QSizeF& size) -> Underlay {
        auto* c = new QPolarChart;
        c->setTitle(
            QStringLiteral("Deviation of the actual from the target position (lateral, m) — "
                           "plan view: right = +x, up = +y"));
        c->setAnimationOptions(QChart::NoAnimation);
        c->legend()->setAlignment(Qt::AlignRight);
        auto* angle = new QValueAxis;
        angle->setRange(0, 360);
        angle->setTickCount(9);
        angle->setLabelsVisible(false);  // Qt's angles run clockwise from the top: see title
        c->addAxis(angle, QPolarChart::PolarOrientationAngular);
        double rmax = 0;
        QList<QPointF> pts;
        const std::size_t step = std::max<std::size_t>(1, a.deviation.size() / 2000);
        for (std::size_t i = 0; i < a.deviation.size(); i += step) {
            const DeviationSample& d = a.deviation[i];
            const double r = std::hypot(d.dx, d.dy);
            // Qt's polar angle: clockwise from the top. Top = +y, right = +x, as in plan.png.
            double deg = 90.0 - std::atan2(d.dy, d.dx) * 180.0 / kPi;
            if (deg < 0) deg += 360.0;
            if (deg >= 360.0) deg -= 360.0;
            rmax = std::max(rmax, r);
            pts.append(QPointF(deg, r));
        }
        auto* radial = new QValueAxis;
        radial->setRange(0, rmax > 0 ? rmax * 1.05 : 1.0);
        radial->applyNiceNumbers();
        radial->setTitleText(QStringLiteral("m"));
        c->addAxis(radial, QPolarChart::PolarOrientationRadial);
        auto* s = new QScatterSeries;
        s->setName(QStringLiteral("actual − target"));
        s->setMarkerSize(3.0);
        s->setColor(QColor(30, 90, 200));
        s->setBorderColor(QColor(30, 90, 200));
        s->replace(pts);
        attach(c, s, angle, radial);
        stack(scene, size, {c});
        return Underlay{};
    };
}

FigureBuilder slamFigure(const FlightAnalysis& a) {
    return [&a](QGraphicsScene& scene, const QSizeF& size) -> Underlay {
        // The update time per fix (black-box format 2) when the log has it; older logs did not
        // record it, which the title says, and only the time between fixes is drawn.
        const bool recorded = a.summary.slam_update_recorded > 0;
        QChart* top = newChart(
            recorded ? QStringLiteral("SLAM update time per fix and time between fixes (ms)")
                     : QStringLiteral("Time between SLAM fixes (ms) — SLAM update time per fix: "
                                      "not recorded in this log"));
        QChart* bottom =
            newChart(QStringLiteral("SLAM match residual (RMS, mm) and degenerate fixes"));
        Range t, iv, rms;
        for (const FixSample& f : a.fixes) {
            t.add(f.t);
            if (f.interval_s > 0) iv.add(f.interval_s * 1e3);
            if (std::isfinite(f.update_ms)) iv.add(f.update_ms);
            rms.add(f.rms * 1e3);
        }
        if (!t.valid()) t.add(0), iv.add(0), rms.add(0);
        auto* ax1 = axis(QStringLiteral("t (s)"), t.lo, t.hi);
        auto* ay1 = axis(QStringLiteral("ms"), 0, std::max(iv.hi, 1.0) * 1.1);
        top->addAxis(ax1, Qt::AlignBottom);
        top->addAxis(ay1, Qt::AlignLeft);
        auto* s1 = new QScatterSeries;
        s1->setName(QStringLiteral("interval"));
        s1->setMarkerSize(4.0);
        s1->setColor(QColor(30, 90, 200));
        s1->setBorderColor(QColor(30, 90, 200));
        addDecimated(s1, a.fixes,
                     [](const FixSample& f) { return QPointF(f.t, f.interval_s * 1e3); });
        attach(top, s1, ax1, ay1);
        if (recorded) {
            auto* s3 = new QScatterSeries;
            s3->setName(QStringLiteral("update time (median %1, p99 %2)")
                            .arg(a.summary.slam_update_median_ms, 0, 'f', 1)
                            .arg(a.summary.slam_update_p99_ms, 0, 'f', 1));
            s3->setMarkerSize(4.0);
            s3->setColor(QColor(220, 120, 0));
            s3->setBorderColor(QColor(220, 120, 0));
            const std::size_t step = std::max<std::size_t>(1, a.fixes.size() / 4000);
            for (std::size_t i = 0; i < a.fixes.size(); i += step)
                if (std::isfinite(a.fixes[i].update_ms))
                    s3->append(a.fixes[i].t, a.fixes[i].update_ms);
            attach(top, s3, ax1, ay1);
        }
        auto* ax2 = axis(QStringLiteral("t (s)"), t.lo, t.hi);
        auto* ay2 = axis(QStringLiteral("mm"), 0, std::max(rms.hi, 1.0) * 1.1);
        bottom->addAxis(ax2, Qt::AlignBottom);
        bottom->addAxis(ay2, Qt::AlignLeft);
        auto* s2 = line(QStringLiteral("residual"), QColor(30, 90, 200), 1.0);
        addDecimated(s2, a.fixes, [](const FixSample& f) { return QPointF(f.t, f.rms * 1e3); });
        attach(bottom, s2, ax2, ay2);
        auto* deg = new QScatterSeries;
        deg->setName(QStringLiteral("degenerate"));
        deg->setColor(QColor(200, 30, 30));
        deg->setMarkerSize(6.0);
        for (const FixSample& f : a.fixes)
            if (f.degenerate) deg->append(f.t, f.rms * 1e3);
        attach(bottom, deg, ax2, ay2);
        stack(scene, size, {top, bottom});
        return Underlay{};
    };
}

FigureBuilder velocityFigure(const FlightAnalysis& a) {
    return [&a](QGraphicsScene& scene, const QSizeF& size) -> Underlay {
        std::vector<QChart*> charts;
        for (int k = 0; k < 2; ++k) {
            auto pick = [k](const VelocitySample& v) { return k == 0 ? v.vx : v.vy; };
            QChart* c = newChart(QStringLiteral("Velocity estimator output (%1)")
                                     .arg(k == 0 ? QStringLiteral("vx") : QStringLiteral("vy")));
            Range t, v;
            for (const auto& s : a.velocity_estimate)
                t.add(s.t), v.add(pick(s));
            for (const auto& s : a.velocity_raw)
                t.add(s.t), v.add(pick(s));
            if (!t.valid()) t.add(0), v.add(0);
            auto* ax = axis(QStringLiteral("t (s)"), t.lo, t.hi);
            auto* ay = axis(QStringLiteral("m/s"), std::max(v.lo, -3.0), std::min(v.hi, 3.0));
            c->addAxis(ax, Qt::AlignBottom);
            c->addAxis(ay, Qt::AlignLeft);
            auto* raw =
                line(QStringLiteral("raw (differentiated fixes)"), QColor(170, 170, 170), 1.0);
            addDecimated(raw, a.velocity_raw,
                         [&](const VelocitySample& s) { return QPointF(s.t, pick(s)); });
            attach(c, raw, ax, ay);
            auto* est = line(QStringLiteral("estimator"), QColor(30, 90, 200), 1.5);
            addDecimated(est, a.velocity_estimate,
                         [&](const VelocitySample& s) { return QPointF(s.t, pick(s)); });
            attach(c, est, ax, ay);
            charts.push_back(c);
        }
        stack(scene, size, charts);
        return Underlay{};
    };
}

std::vector<Figure> figures(const FlightAnalysis& a) {
    const QString actual = a.truth.empty() ? QStringLiteral("the estimate")
                                           : QStringLiteral("the ground truth (simulation)");
    std::vector<Figure> f{
        {QStringLiteral("position.png"), positionFigure(a),
         QStringLiteral("Target and actual (%1) position over time: x, y and height.").arg(actual)},
        {QStringLiteral("plan.png"), planFigure(a, false),
         QStringLiteral("Plan view: the target and actual path over the LiDAR cloud re-projected "
                        "with the estimated poses, coloured by height.")},
        {QStringLiteral("deviation.png"), deviationFigure(a),
         QStringLiteral("Lateral deviation of the actual from the target position while armed: "
                        "direction (0° = +x) and distance.")},
        {QStringLiteral("slam.png"), slamFigure(a),
         QStringLiteral("SLAM: the update time per fix, the time between fixes and each match's "
                        "residual.")},
        {QStringLiteral("velocity.png"), velocityFigure(a),
         QStringLiteral("Velocity: the estimator's output against the velocity differentiated "
                        "from the SLAM fixes.")}};
    if (a.summary.has_dose)
        f.push_back({QStringLiteral("radiation.png"), planFigure(a, true),
                     QStringLiteral("Dose rate along the path with the hottest readings "
                                    "numbered (the table in section 4 lists them).")});
    return f;
}

bool writeText(const QString& path, const QByteArray& data, QString* error) {
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate) || file.write(data) != data.size()) {
        if (error) *error = QStringLiteral("%1: %2").arg(path, file.errorString());
        return false;
    }
    return true;
}

}  // namespace

QString summaryText(const FlightAnalysis& a) {
    const FlightSummary& s = a.summary;
    QString out;
    QTextStream o(&out);
    o << "Kestrel mission report — " << QString::fromStdString(s.log_name) << "\n";
    o << "flight started " << QString::fromStdString(s.start_wall_time);
    if (!s.scenario.empty())
        o << ", simulated scenario " << QString::fromStdString(s.scenario) << " seed " << s.seed;
    o << ", " << QString::fromStdString(s.daemon_version) << "\n\n";
    o << "Table 7.1   flight time   RMSE from target (m)   max drift (m)\n";
    o << "            " << duration(s.flight_time_s).leftJustified(14) << num(s.rmse_target_m)
      << QString(21, ' ') << num(s.max_drift_m) << "\n\n";
    o << "actual position source: " << (s.has_truth ? "ground truth (simulation)" : "estimate")
      << "\n";
    o << "SLAM: " << s.slam_fixes << " fixes (" << s.slam_degenerate << " degenerate), " << s.scans
      << " scans, median time between fixes " << num(s.slam_fix_interval_median_ms, 1)
      << " ms, ATE RMSE " << num(s.slam_ate_rmse_m, 3) << " m\n";
    if (s.slam_update_recorded > 0)
        o << "SLAM update time per fix: median " << num(s.slam_update_median_ms, 2) << " ms, p99 "
          << num(s.slam_update_p99_ms, 2) << " ms (" << s.slam_update_recorded << " fixes)\n";
    else
        o << "SLAM update time per fix: not recorded in this log\n";
    o << "collision: " << (s.collided ? "yes" : "no")
      << ", battery at end: " << num(s.battery_end_percent, 1) << " %\n";
    o << "failsafes in flight: " << (s.failsafe_spans.empty() ? QStringLiteral("none") : QString())
      << "\n";
    for (const FailsafeSpan& f : s.failsafe_spans)
        o << "  " << QString::fromStdString(f.name) << " at t=" << num(f.t, 1) << " s"
          << (f.one_shot ? QString()
                         : QStringLiteral(" for %1 s%2")
                               .arg(num(f.duration_s, 1),
                                    f.open ? QStringLiteral(" (until the end)") : QString()))
          << "\n";
    o << "messages in flight: " << s.warnings << " warnings, " << s.errors << " errors, "
      << s.fatals << " fatal\n";
    for (const MessageLine& m : a.flight_problems)
        o << "  t=" << num(m.t, 1) << " s " << QString::fromStdString(m.level) << " ["
          << QString::fromStdString(m.source) << "] " << QString::fromStdString(m.text) << "\n";
    if (s.has_dose) {
        o << "dose rate: max " << num(s.dose_max, 2) << " µSv/h; hottest spots:\n";
        for (const DoseSpot& h : a.hot_spots)
            o << "  " << num(h.rate, 2) << " µSv/h at (" << num(h.p.x) << ", " << num(h.p.y) << ", "
              << num(h.p.z) << ") m, t=" << num(h.t, 1) << " s\n";
    } else {
        o << "dose rate: not recorded in this flight\n";
    }
    o << "log: " << QString::fromStdString(s.damage) << "\n";
    return out;
}

QByteArray summaryJson(const FlightAnalysis& a) {
    const FlightSummary& s = a.summary;
    auto numOrNull = [](double v) { return std::isfinite(v) ? QJsonValue(v) : QJsonValue(); };
    QJsonObject o;
    o[QStringLiteral("log")] = QString::fromStdString(s.log_name);
    o[QStringLiteral("start_wall_time")] = QString::fromStdString(s.start_wall_time);
    o[QStringLiteral("scenario")] = QString::fromStdString(s.scenario);
    o[QStringLiteral("seed")] = static_cast<qint64>(s.seed);
    o[QStringLiteral("daemon_version")] = QString::fromStdString(s.daemon_version);
    o[QStringLiteral("ended_cleanly")] = s.ended_cleanly;
    o[QStringLiteral("damage")] = QString::fromStdString(s.damage);
    o[QStringLiteral("has_truth")] = s.has_truth;
    o[QStringLiteral("log_span_s")] = s.log_span_s;
    o[QStringLiteral("flight_time_s")] = s.flight_time_s;
    o[QStringLiteral("rmse_target_m")] = numOrNull(s.rmse_target_m);
    o[QStringLiteral("max_drift_m")] = numOrNull(s.max_drift_m);
    o[QStringLiteral("slam_ate_rmse_m")] = numOrNull(s.slam_ate_rmse_m);
    o[QStringLiteral("slam_fixes")] = static_cast<qint64>(s.slam_fixes);
    o[QStringLiteral("slam_degenerate")] = static_cast<qint64>(s.slam_degenerate);
    o[QStringLiteral("slam_fix_interval_median_ms")] = numOrNull(s.slam_fix_interval_median_ms);
    o[QStringLiteral("slam_update_recorded")] = static_cast<qint64>(s.slam_update_recorded);
    o[QStringLiteral("slam_update_median_ms")] = numOrNull(s.slam_update_median_ms);
    o[QStringLiteral("slam_update_p99_ms")] = numOrNull(s.slam_update_p99_ms);
    o[QStringLiteral("scans")] = static_cast<qint64>(s.scans);
    o[QStringLiteral("collided")] = s.collided;
    o[QStringLiteral("battery_end_percent")] = numOrNull(s.battery_end_percent);
    QJsonArray fs;
    for (const auto& f : s.failsafes)
        fs.append(QString::fromStdString(f));
    o[QStringLiteral("failsafes")] = fs;
    QJsonArray spans;
    for (const FailsafeSpan& f : s.failsafe_spans)
        spans.append(QJsonObject{{QStringLiteral("name"), QString::fromStdString(f.name)},
                                 {QStringLiteral("t_s"), f.t},
                                 {QStringLiteral("duration_s"), f.duration_s},
                                 {QStringLiteral("one_shot"), f.one_shot},
                                 {QStringLiteral("open"), f.open}});
    o[QStringLiteral("failsafe_events")] = spans;
    o[QStringLiteral("warnings")] = static_cast<qint64>(s.warnings);
    o[QStringLiteral("errors")] = static_cast<qint64>(s.errors);
    o[QStringLiteral("fatals")] = static_cast<qint64>(s.fatals);
    o[QStringLiteral("has_dose")] = s.has_dose;
    o[QStringLiteral("dose_max_uSv_h")] = s.has_dose ? QJsonValue(s.dose_max) : QJsonValue();
    QJsonArray spots;
    for (const DoseSpot& h : a.hot_spots)
        spots.append(QJsonObject{{QStringLiteral("t"), h.t},
                                 {QStringLiteral("x"), h.p.x},
                                 {QStringLiteral("y"), h.p.y},
                                 {QStringLiteral("z"), h.p.z},
                                 {QStringLiteral("rate_uSv_h"), h.rate}});
    o[QStringLiteral("hot_spots")] = spots;
    o[QStringLiteral("cloud_points")] = static_cast<qint64>(a.cloud.size());
    return QJsonDocument(o).toJson(QJsonDocument::Indented);
}

bool writeMissionReport(const FlightAnalysis& a, const QString& dir, const ReportOptions& options,
                        QStringList* written, QString* error) {
    if (!QDir().mkpath(dir)) {
        if (error) *error = QStringLiteral("%1: cannot create the folder").arg(dir);
        return false;
    }
    const QDir out(dir);
    auto done = [&](const QString& name) {
        if (written) written->append(out.filePath(name));
    };
    if (!writeText(out.filePath(QStringLiteral("summary.txt")), summaryText(a).toUtf8(), error))
        return false;
    done(QStringLiteral("summary.txt"));
    if (!writeText(out.filePath(QStringLiteral("summary.json")), summaryJson(a), error))
        return false;
    done(QStringLiteral("summary.json"));
    if (a.summary.has_dose) {
        QByteArray csv("t,x,y,z,rate_uSv_h\r\n");
        for (const DoseSpot& h : a.hot_spots)
            csv += QStringList{shortest(h.t), shortest(h.p.x), shortest(h.p.y), shortest(h.p.z),
                               shortest(h.rate)}
                       .join(QLatin1Char(','))
                       .toUtf8() +
                   "\r\n";
        if (!writeText(out.filePath(QStringLiteral("dose_spots.csv")), csv, error)) return false;
        done(QStringLiteral("dose_spots.csv"));
    }

    const std::vector<Figure> figs = figures(a);
    const QSizeF size(options.figure_size);
    for (const Figure& f : figs) {
        QImage image(options.figure_size, QImage::Format_ARGB32_Premultiplied);
        image.fill(Qt::white);
        {
            QPainter painter(&image);
            painter.setRenderHint(QPainter::Antialiasing);
            renderFigure(f, painter, QRectF(QPointF(0, 0), size), size);
        }
        const QString path = out.filePath(f.file);
        if (!image.save(path, "PNG")) {
            if (error) *error = QStringLiteral("%1: cannot write the PNG").arg(path);
            return false;
        }
        done(f.file);
    }

    // The PDF: the title block and the summary tables, then one vector figure per page.
    std::vector<PdfFigure> pdf_figures;
    for (const Figure& f : figs)
        pdf_figures.push_back({f.caption, [&f, size](QPainter& painter, const QRectF& target) {
                                   renderFigure(f, painter, target, size);
                               }});
    const QString pdf_path = out.filePath(QStringLiteral("report.pdf"));
    if (!writeReportPdf(a, options, pdf_figures, pdf_path, error)) return false;
    done(QStringLiteral("report.pdf"));
    return true;
}

}  // namespace kestrel::station
