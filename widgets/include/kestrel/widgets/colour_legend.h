// ColourLegend: the colour bar under a colour-mapped view (the inspector's height or dose
// colouring): a title, a horizontal ramp from `low` (left) to `high` (right) with both values and
// the unit as labels, and optionally a swatch for "no value" (e.g. points with no dose sample
// within reach). The ramp is given as evenly spaced colour stops (≥ 2), drawn linearly between
// them — the caller passes the same ramp its view uses, so legend and view cannot disagree.
// Categorical colourings (CloudView's Label mode) give entries instead: a swatch and a name each,
// drawn in a row after the title in place of the ramp.
// QPainter only (renders on the offscreen platform). GUI thread only.
#pragma once

#include <QColor>
#include <QRgb>
#include <QString>
#include <QWidget>
#include <vector>

namespace kestrel::widgets {

class ColourLegend : public QWidget {
    Q_OBJECT
  public:
    explicit ColourLegend(QWidget* parent = nullptr);

    // False (and nothing changed) with fewer than two stops.
    bool setStops(const std::vector<QRgb>& stops);
    // False (and nothing changed) unless low < high, both finite.
    bool setRange(double low, double high, const QString& unit, int decimals = 1);
    void setTitle(const QString& title);
    // Empty text: no swatch.
    void setNoValue(const QColor& colour, const QString& text);

    struct Entry {
        QColor colour;
        QString text;
    };
    // Non-empty: the legend shows these swatches and names instead of the ramp (and the range
    // and "no value" swatch are not drawn); empty: the ramp again.
    void setEntries(const std::vector<Entry>& entries);
    const std::vector<Entry>& entries() const { return entries_; }
    bool categorical() const { return !entries_.empty(); }
    // Where entry i's swatch is drawn, in widget coordinates (empty when there is none).
    QRect entrySwatchRect(int i) const;

    double low() const { return low_; }
    double high() const { return high_; }
    QString title() const { return title_; }
    // The ramp's colour at fraction t in [0, 1] (clamped), as drawn.
    QRgb colourAt(double t) const;
    // Where the bar is drawn, in widget coordinates (for tests probing it).
    QRect barRect() const;

    QSize sizeHint() const override;

  protected:
    void paintEvent(QPaintEvent* event) override;

  private:
    std::vector<QRgb> stops_{qRgb(0, 0, 0), qRgb(255, 255, 255)};
    double low_ = 0, high_ = 1;
    int decimals_ = 1;
    QString unit_, title_, no_value_text_;
    QColor no_value_colour_;
    std::vector<Entry> entries_;
};

}  // namespace kestrel::widgets
