// HeightSlider: the seed's height instrument (Figure 5.18, item 2). A vertical scale spanning the
// configured limits shows the current height as a bar with its number, and the target height
// overlaid in orange. The operator proposes a new target by clicking/dragging on the scale or by
// typing into the spin box (both clamp to the limits); the proposal is drawn as a hollow orange
// marker. Enter or the Set button confirms → targetHeightRequested(metres); Escape cancels (the
// proposal falls back to the shown target). The widget does not move its own target on confirm:
// the owner calls setTarget() with what the vehicle reports.
// Heights in metres. GUI thread only.
#pragma once

#include <QWidget>
#include <optional>

class QDoubleSpinBox;
class QPushButton;

namespace kestrel::widgets {

class HeightSlider : public QWidget {
    Q_OBJECT
  public:
    static inline const QColor kTargetColour{255, 140, 0};  // the seed's orange

    explicit HeightSlider(QWidget* parent = nullptr);

    // min < max (metres), both finite; otherwise false and unchanged. Clamps the proposal into
    // the new range; height and target stay as reported (their markers stop at the ends).
    bool setLimits(double min_m, double max_m);
    double minimum() const { return min_; }
    double maximum() const { return max_; }

    double height() const { return height_; }
    std::optional<double> target() const { return target_; }
    std::optional<double> proposal() const { return proposal_; }  // being edited, unconfirmed

    QWidget* scale() const { return scale_; }  // the drawn scale (for tests and layout)
    QDoubleSpinBox* spinBox() const { return spin_; }
    QPushButton* confirmButton() const { return confirm_; }
    // Scale-widget coordinates of a height (centre line of the scale) and back.
    QPointF scalePointFor(double height_m) const;
    double heightAtScaleY(double y) const;

    QSize sizeHint() const override { return {110, 260}; }

  public slots:
    void setHeight(double metres);
    void setTarget(double metres);
    void propose(double metres);  // as if typed; clamped to the limits
    void confirm();               // emits targetHeightRequested(proposal) if there is one
    void cancel();

  signals:
    void targetHeightRequested(double metres);

  protected:
    void changeEvent(QEvent* event) override;
    bool eventFilter(QObject* watched, QEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;

  private:
    void retranslate();
    friend class HeightScale;
    void paintScale(QPainter& p, const QRectF& area) const;
    QRectF barArea() const;  // in scale coordinates
    double clamp(double h) const;

    double min_ = 0.0, max_ = 3.0;
    double height_ = 0.0;
    std::optional<double> target_;
    std::optional<double> proposal_;
    QWidget* scale_ = nullptr;
    QDoubleSpinBox* spin_ = nullptr;
    QPushButton* confirm_ = nullptr;
};

}  // namespace kestrel::widgets
