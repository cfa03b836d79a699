#include "kestrel/widgets/colour_legend.h"

#include <QFontMetrics>
#include <QLocale>
#include <QPainter>
#include <algorithm>
#include <cmath>

namespace kestrel::widgets {

namespace {
constexpr int kBarWidth = 220, kBarHeight = 12, kMargin = 4, kSwatch = 12;
}

ColourLegend::ColourLegend(QWidget* parent) : QWidget(parent) {
    setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Fixed);
}

bool ColourLegend::setStops(const std::vector<QRgb>& stops) {
    if (stops.size() < 2) return false;
    stops_ = stops;
    update();
    return true;
}

bool ColourLegend::setRange(double low, double high, const QString& unit, int decimals) {
    if (!std::isfinite(low) || !std::isfinite(high) || !(low < high)) return false;
    low_ = low;
    high_ = high;
    unit_ = unit;
    decimals_ = std::clamp(decimals, 0, 6);
    update();
    return true;
}

void ColourLegend::setTitle(const QString& title) {
    title_ = title;
    updateGeometry();
    update();
}

void ColourLegend::setNoValue(const QColor& colour, const QString& text) {
    no_value_colour_ = colour;
    no_value_text_ = text;
    updateGeometry();
    update();
}

QRgb ColourLegend::colourAt(double t) const {
    t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0);
    const double f = t * static_cast<double>(stops_.size() - 1);
    const std::size_t i = std::min(static_cast<std::size_t>(f), stops_.size() - 2);
    const double u = f - static_cast<double>(i);
    const QRgb a = stops_[i], b = stops_[i + 1];
    auto mix = [u](int x, int y) { return static_cast<int>(std::lround(x + (y - x) * u)); };
    return qRgb(mix(qRed(a), qRed(b)), mix(qGreen(a), qGreen(b)), mix(qBlue(a), qBlue(b)));
}

QRect ColourLegend::barRect() const {
    const QFontMetrics fm(font());
    const int left = kMargin + fm.horizontalAdvance(title_) + (title_.isEmpty() ? 0 : 8) +
                     fm.horizontalAdvance(QLocale().toString(low_, 'f', decimals_)) + 6;
    return {left, (height() - kBarHeight) / 2, kBarWidth, kBarHeight};
}

void ColourLegend::setEntries(const std::vector<Entry>& entries) {
    entries_ = entries;
    updateGeometry();
    update();
}

QRect ColourLegend::entrySwatchRect(int i) const {
    if (i < 0 || i >= static_cast<int>(entries_.size())) return {};
    const QFontMetrics fm(font());
    int x = kMargin + (title_.isEmpty() ? 0 : fm.horizontalAdvance(title_) + 8);
    for (int k = 0; k < i; ++k)
        x += kSwatch + 4 + fm.horizontalAdvance(entries_[static_cast<std::size_t>(k)].text) + 14;
    return {x, height() / 2 - kSwatch / 2, kSwatch, kSwatch};
}

QSize ColourLegend::sizeHint() const {
    const QFontMetrics fm(font());
    if (categorical()) {
        int w = 2 * kMargin + (title_.isEmpty() ? 0 : fm.horizontalAdvance(title_) + 8);
        for (const Entry& e : entries_)
            w += kSwatch + 4 + fm.horizontalAdvance(e.text) + 14;
        return {w, std::max(kSwatch, fm.height()) + 2 * kMargin};
    }
    const int w =
        kMargin * 2 + fm.horizontalAdvance(title_) + 8 + kBarWidth + 12 +
        fm.horizontalAdvance(QStringLiteral("00000.0 ") + unit_) * 2 +
        (no_value_text_.isEmpty() ? 0 : kSwatch + 16 + fm.horizontalAdvance(no_value_text_));
    return {w, std::max(kBarHeight, fm.height()) + 2 * kMargin};
}

void ColourLegend::paintEvent(QPaintEvent*) {
    QPainter p(this);
    const QFontMetrics fm(font());
    const int mid = height() / 2;
    const int text_y = mid + (fm.ascent() - fm.descent()) / 2;
    p.setPen(palette().color(QPalette::WindowText));
    int x = kMargin;
    if (!title_.isEmpty()) {
        p.drawText(x, text_y, title_);
        x += fm.horizontalAdvance(title_) + 8;
    }
    if (categorical()) {
        for (int i = 0; i < static_cast<int>(entries_.size()); ++i) {
            const QRect sw = entrySwatchRect(i);
            p.fillRect(sw, entries_[static_cast<std::size_t>(i)].colour);
            p.drawText(sw.right() + 5, text_y, entries_[static_cast<std::size_t>(i)].text);
        }
        return;
    }
    const QString low = QLocale().toString(low_, 'f', decimals_);
    p.drawText(x, text_y, low);
    const QRect bar = barRect();
    for (int i = 0; i < bar.width(); ++i) {
        p.setPen(QColor::fromRgb(colourAt((i + 0.5) / bar.width())));
        p.drawLine(bar.left() + i, bar.top(), bar.left() + i, bar.bottom());
    }
    p.setPen(palette().color(QPalette::WindowText));
    x = bar.right() + 7;
    const QString high = QLocale().toString(high_, 'f', decimals_) + QLatin1Char(' ') + unit_;
    p.drawText(x, text_y, high);
    x += fm.horizontalAdvance(high) + 16;
    if (!no_value_text_.isEmpty()) {
        p.fillRect(QRect(x, mid - kSwatch / 2, kSwatch, kSwatch), no_value_colour_);
        p.drawText(x + kSwatch + 4, text_y, no_value_text_);
    }
}

}  // namespace kestrel::widgets
