#include "report_pdf.h"

#include <QFileInfo>
#include <QFont>
#include <QFontMetricsF>
#include <QPageSize>
#include <QPdfWriter>

#include <algorithm>
#include <cmath>

namespace kestrel::station {
namespace {

QString num(double v, int decimals) {
    return std::isfinite(v) ? QString::number(v, 'f', decimals) : QStringLiteral("n/a");
}

QString given(const QString& s) {
    return s.trimmed().isEmpty() ? QStringLiteral("not given") : s.trimmed();
}

// Lays out text blocks and tables top to bottom on a page, starting new pages as needed.
class PageWriter {
  public:
    PageWriter(QPdfWriter& pdf, QPainter& painter, QString footer_left)
        : pdf_(pdf), painter_(painter), footer_left_(std::move(footer_left)) {
        const double margin = 0.06 * pdf.width();
        body_ = QRectF(margin, margin * 0.8, pdf.width() - 2 * margin, pdf.height() - 1.8 * margin);
        y_ = body_.top();
    }

    QRectF body() const { return body_; }

    void newPage() {
        finishPage();
        pdf_.newPage();
        ++page_;
        y_ = body_.top();
    }

    void title(const QString& text) { block(text, 20, true, 0.4); }
    void heading(const QString& text) {
        need(3 * lineHeight(13));
        y_ += lineHeight(13) * 0.5;
        block(text, 13, true, 0.25);
    }
    void paragraph(const QString& text) { block(text, 10, false, 0.3); }

    // A table: a header row (bold, shaded) and rows; column widths as fractions of the body.
    // A cell's text wraps within its column (the row grows); with a header, numbers align right.
    void table(const QStringList& header, const std::vector<QStringList>& rows,
               const std::vector<double>& widths) {
        const double line = lineHeight(10);
        const double pad = line * 0.2;
        const bool data = !header.isEmpty();
        auto row = [&](const QStringList& cells, bool bold) {
            painter_.setFont(font(10, bold));
            const int n = std::min(static_cast<int>(cells.size()), static_cast<int>(widths.size()));
            double h = line * 1.35;
            for (int c = 0; c < n; ++c) {
                const double w = widths[static_cast<std::size_t>(c)] * body_.width() - 2 * pad;
                const QRectF b =
                    painter_.boundingRect(QRectF(0, 0, w, 1e6), Qt::TextWordWrap, cells[c]);
                h = std::max(h, b.height() + line * 0.35);
            }
            need(h);
            if (bold)
                painter_.fillRect(QRectF(body_.left(), y_, body_.width(), h),
                                  QColor(225, 230, 238));
            double x = body_.left();
            for (int c = 0; c < n; ++c) {
                const double w = widths[static_cast<std::size_t>(c)] * body_.width();
                const QRectF cell(x + pad, y_, w - 2 * pad, h);
                const bool numeric = data && c > 0 && !bold && !cells[c].isEmpty() &&
                                     (cells[c][0].isDigit() || cells[c][0] == QLatin1Char('-'));
                painter_.drawText(cell,
                                  Qt::AlignVCenter | Qt::TextWordWrap |
                                      (numeric ? Qt::AlignRight : Qt::AlignLeft),
                                  cells[c]);
                x += w;
            }
            painter_.setPen(QPen(QColor(160, 160, 160), 1));
            painter_.drawLine(QPointF(body_.left(), y_ + h), QPointF(body_.right(), y_ + h));
            painter_.setPen(Qt::black);
            y_ += h;
        };
        if (data) row(header, true);
        for (const QStringList& r : rows)
            row(r, false);
        y_ += line * 0.5;
    }

    // A figure filling the rest of a fresh page under its caption.
    void figure(int number, const PdfFigure& f) {
        newPage();
        block(QStringLiteral("Figure %1. %2").arg(number).arg(f.caption), 11, true, 0.3);
        const QRectF target(body_.left(), y_, body_.width(), body_.bottom() - y_);
        // The figures are drawn at their own pixel size and scaled into the target, keeping their
        // aspect ratio.
        const double aspect = 1400.0 / 900.0;
        QRectF fit = target;
        if (fit.width() / fit.height() > aspect)
            fit.setWidth(fit.height() * aspect);
        else
            fit.setHeight(fit.width() / aspect);
        fit.moveLeft(target.left() + (target.width() - fit.width()) / 2);
        painter_.save();
        f.render(painter_, fit);
        painter_.restore();
        y_ = body_.bottom();
    }

    // Page numbers: the total is known only at the end, so the caller counts the pages first
    // (pages()) and sets it before writing (setTotal()).
    void setTotal(int total) { total_ = total; }
    int page() const { return page_; }
    void finishPage() {
        painter_.save();
        painter_.setFont(font(8, false));
        painter_.setPen(QColor(90, 90, 90));
        const double y = pdf_.height() - 0.5 * (pdf_.height() - body_.bottom());
        const QRectF band(body_.left(), y - lineHeight(8), body_.width(), 2 * lineHeight(8));
        painter_.drawText(band, Qt::AlignLeft | Qt::AlignVCenter, footer_left_);
        painter_.drawText(band, Qt::AlignRight | Qt::AlignVCenter,
                          total_ > 0 ? QStringLiteral("page %1 of %2").arg(page_).arg(total_)
                                     : QStringLiteral("page %1").arg(page_));
        painter_.restore();
    }

  private:
    QFont font(double points, bool bold) const {
        QFont f(QStringLiteral("Sans Serif"));
        f.setStyleHint(QFont::SansSerif);
        f.setPointSizeF(points);
        f.setBold(bold);
        return f;
    }
    double lineHeight(double points) const {
        return QFontMetricsF(font(points, false), &pdf_).lineSpacing();
    }
    void need(double h) {
        if (y_ + h > body_.bottom()) newPage();
    }
    void block(const QString& text, double points, bool bold, double gap_lines) {
        painter_.setFont(font(points, bold));
        const QRectF bound = painter_.boundingRect(QRectF(body_.left(), y_, body_.width(), 1e6),
                                                   Qt::TextWordWrap, text);
        need(bound.height());
        painter_.drawText(QRectF(body_.left(), y_, body_.width(), bound.height()), Qt::TextWordWrap,
                          text);
        y_ += bound.height() + gap_lines * lineHeight(points);
    }

    QPdfWriter& pdf_;
    QPainter& painter_;
    QString footer_left_;
    QRectF body_;
    double y_ = 0;
    int page_ = 1;
    int total_ = 0;
};

QString vehicleText(const FlightSummary& s) {
    QString v = QString::fromStdString(s.daemon_version);  // "kestrel-onboard 0.x"
    if (v.isEmpty()) v = QStringLiteral("not recorded");
    if (!s.scenario.empty())
        v += QStringLiteral(", simulated in scenario %1 (seed %2)")
                 .arg(QString::fromStdString(s.scenario))
                 .arg(s.seed);
    return v;
}

void writeContent(PageWriter& w, const FlightAnalysis& a, const ReportOptions& o,
                  const std::vector<PdfFigure>& figures) {
    const FlightSummary& s = a.summary;
    w.title(QStringLiteral("Kestrel mission report"));
    w.table({},
            {{QStringLiteral("Site"), given(o.site)},
             {QStringLiteral("Date (UTC)"), QString::fromStdString(s.start_wall_time)},
             {QStringLiteral("Vehicle"), vehicleText(s)},
             {QStringLiteral("Operator"), given(o.operator_name)},
             {QStringLiteral("Flight log"), QString::fromStdString(s.log_name)}},
            {0.18, 0.82});

    w.heading(QStringLiteral("1  Summary (the thesis' Table 7.1, with Kestrel's figures)"));
    const QString actual =
        s.has_truth ? QStringLiteral("ground truth (simulation)") : QStringLiteral("estimate");
    std::vector<QStringList> rows{
        {QStringLiteral("Flight time (armed)"), num(s.flight_time_s, 1), QStringLiteral("s")},
        {QStringLiteral("RMSE from target (actual: %1)").arg(actual), num(s.rmse_target_m, 3),
         QStringLiteral("m")},
        {QStringLiteral("Maximum drift from target"), num(s.max_drift_m, 3), QStringLiteral("m")},
        {QStringLiteral("SLAM fixes (degenerate)"),
         QStringLiteral("%1 (%2)").arg(s.slam_fixes).arg(s.slam_degenerate), QString()},
        {QStringLiteral("SLAM ATE RMSE against the truth"), num(s.slam_ate_rmse_m, 3),
         QStringLiteral("m")},
        {QStringLiteral("SLAM update per fix, median / p99"),
         s.slam_update_recorded > 0 ? QStringLiteral("%1 / %2").arg(num(s.slam_update_median_ms, 2),
                                                                    num(s.slam_update_p99_ms, 2))
                                    : QStringLiteral("not recorded"),
         QStringLiteral("ms")},
        {QStringLiteral("Time between fixes, median"), num(s.slam_fix_interval_median_ms, 1),
         QStringLiteral("ms")},
        {QStringLiteral("Collision"), s.collided ? QStringLiteral("yes") : QStringLiteral("no"),
         QString()},
        {QStringLiteral("Battery at the end"), num(s.battery_end_percent, 1), QStringLiteral("%")},
        {QStringLiteral("Dose rate, maximum"),
         s.has_dose ? num(s.dose_max, 2) : QStringLiteral("not recorded"),
         QStringLiteral("µSv/h")}};
    w.table({QStringLiteral("Quantity"), QStringLiteral("Value"), QStringLiteral("Unit")}, rows,
            {0.6, 0.25, 0.15});

    w.heading(QStringLiteral("2  Failsafes in flight"));
    if (s.failsafe_spans.empty()) {
        w.paragraph(
            QStringLiteral("None: no failsafe became active while the vehicle was armed "
                           "or airborne."));
    } else {
        std::vector<QStringList> fs;
        for (const FailsafeSpan& f : s.failsafe_spans)
            fs.push_back({QString::fromStdString(f.name), num(f.t, 1),
                          f.one_shot
                              ? QStringLiteral("event")
                              : num(f.duration_s, 1) +
                                    (f.open ? QStringLiteral(" (until the end)") : QString())});
        w.table({QStringLiteral("Failsafe"), QStringLiteral("Began at t (s)"),
                 QStringLiteral("Lasted (s)")},
                fs, {0.5, 0.25, 0.25});
    }
    w.heading(QStringLiteral("3  Warnings and errors in flight"));
    if (a.flight_problems.empty()) {
        w.paragraph(QStringLiteral("None."));
    } else {
        std::vector<QStringList> ms;
        for (const MessageLine& m : a.flight_problems)
            ms.push_back({num(m.t, 1), QString::fromStdString(m.level),
                          QString::fromStdString(m.source), QString::fromStdString(m.text)});
        w.table({QStringLiteral("t (s)"), QStringLiteral("Level"), QStringLiteral("Source"),
                 QStringLiteral("Message")},
                ms, {0.1, 0.1, 0.15, 0.65});
    }
    w.heading(QStringLiteral("4  Radiation"));
    if (!s.has_dose) {
        w.paragraph(QStringLiteral("No dose rate was recorded in this flight."));
    } else {
        std::vector<QStringList> hs;
        for (std::size_t i = 0; i < a.hot_spots.size(); ++i) {
            const DoseSpot& h = a.hot_spots[i];
            hs.push_back({QStringLiteral("#%1").arg(i + 1), num(h.rate, 2), num(h.p.x, 2),
                          num(h.p.y, 2), num(h.p.z, 2), num(h.t, 1)});
        }
        w.paragraph(
            QStringLiteral("The highest readings along the path, at least 1 m apart: "
                           "where the vehicle measured them, not where a source is."));
        w.table({QStringLiteral("Spot"), QStringLiteral("Rate (µSv/h)"), QStringLiteral("x (m)"),
                 QStringLiteral("y (m)"), QStringLiteral("z (m)"), QStringLiteral("t (s)")},
                hs, {0.12, 0.2, 0.17, 0.17, 0.17, 0.17});
    }
    w.heading(QStringLiteral("5  The log"));
    w.paragraph(QString::fromStdString(s.damage));
    for (std::size_t i = 0; i < figures.size(); ++i)
        w.figure(static_cast<int>(i) + 1, figures[i]);
    w.finishPage();
}

}  // namespace

bool writeReportPdf(const FlightAnalysis& a, const ReportOptions& options,
                    const std::vector<PdfFigure>& figures, const QString& path, QString* error) {
    const QString footer = QStringLiteral("Kestrel mission report — %1")
                               .arg(QString::fromStdString(a.summary.log_name));
    auto write = [&](int total, int* pages) -> bool {
        QPdfWriter pdf(path);
        pdf.setPageSize(QPageSize(QPageSize::A4));
        pdf.setPageOrientation(QPageLayout::Landscape);
        pdf.setResolution(150);
        pdf.setTitle(QStringLiteral("Kestrel mission report %1")
                         .arg(QString::fromStdString(a.summary.log_name)));
        pdf.setCreator(QStringLiteral("kestrel-station"));
        QPainter painter;
        if (!painter.begin(&pdf)) return false;
        PageWriter w(pdf, painter, footer);
        w.setTotal(total);
        // The counting pass draws no figures (they cost seconds); each takes one page.
        std::vector<PdfFigure> figs = figures;
        if (total == 0)
            for (PdfFigure& f : figs)
                f.render = [](QPainter&, const QRectF&) {};
        writeContent(w, a, options, figs);
        *pages = w.page();
        return painter.end();
    };
    int pages = 0;
    if (!write(0, &pages) || !write(pages, &pages)) {
        if (error) *error = QStringLiteral("%1: cannot write the PDF").arg(path);
        return false;
    }
    if (!QFileInfo(path).exists() || QFileInfo(path).size() == 0) {
        if (error) *error = QStringLiteral("%1: cannot write the PDF").arg(path);
        return false;
    }
    return true;
}

}  // namespace kestrel::station
