#include "kestrel/widgets/height_slider.h"

#include <QEvent>

#include <QDoubleSpinBox>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPushButton>
#include <QSignalBlocker>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

namespace kestrel::widgets {

namespace {
constexpr double kPadTop = 22, kPadBottom = 10;  // px, room for the numbers
}

// The drawn scale: paints through its HeightSlider and turns mouse input into proposals.
class HeightScale : public QWidget {
  public:
    explicit HeightScale(HeightSlider* owner) : QWidget(owner), owner_(owner) {
        setMinimumSize(60, 120);
        setCursor(Qt::SizeVerCursor);
        setFocusPolicy(Qt::ClickFocus);
    }

  protected:
    void paintEvent(QPaintEvent*) override {
        QPainter p(this);
        owner_->paintScale(p, rect());
    }
    void mousePressEvent(QMouseEvent* e) override {
        if (e->button() != Qt::LeftButton) return;
        dragging_ = true;
        owner_->propose(owner_->heightAtScaleY(e->position().y()));
    }
    void mouseMoveEvent(QMouseEvent* e) override {
        if (dragging_) owner_->propose(owner_->heightAtScaleY(e->position().y()));
    }
    void mouseReleaseEvent(QMouseEvent* e) override {
        if (e->button() != Qt::LeftButton || !dragging_) return;
        dragging_ = false;
        owner_->propose(owner_->heightAtScaleY(e->position().y()));
    }
    void keyPressEvent(QKeyEvent* e) override { owner_->keyPressEvent(e); }

  private:
    HeightSlider* owner_;
    bool dragging_ = false;
};

void HeightSlider::retranslate() {
    spin_->setSuffix(tr(" m"));
    spin_->setToolTip(tr("New target height; Enter confirms, Esc cancels"));
    confirm_->setText(tr("Set height"));
    confirm_->setToolTip(tr("Send the proposed target height"));
    update();
}

void HeightSlider::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslate();
    QWidget::changeEvent(event);
}

HeightSlider::HeightSlider(QWidget* parent) : QWidget(parent) {
    auto* column = new QVBoxLayout(this);
    column->setContentsMargins(2, 2, 2, 2);
    scale_ = new HeightScale(this);
    column->addWidget(scale_, 1);
    spin_ = new QDoubleSpinBox(this);
    spin_->setDecimals(2);
    spin_->setSingleStep(0.1);
    spin_->setSuffix(tr(" m"));  // retranslate() sets these again on a language change
    spin_->setRange(min_, max_);
    spin_->setToolTip(tr("New target height; Enter confirms, Esc cancels"));
    spin_->installEventFilter(this);
    column->addWidget(spin_);
    confirm_ = new QPushButton(tr("Set height"), this);
    confirm_->setToolTip(tr("Send the proposed target height"));
    confirm_->setEnabled(false);
    column->addWidget(confirm_);
    // Typing proposes without writing back into the spin box (that would fight the typist).
    connect(spin_, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        proposal_ = clamp(v);
        confirm_->setEnabled(true);
        scale_->update();
    });
    connect(confirm_, &QPushButton::clicked, this, &HeightSlider::confirm);
}

double HeightSlider::clamp(double h) const {
    return std::clamp(h, min_, max_);
}

bool HeightSlider::setLimits(double min_m, double max_m) {
    if (!std::isfinite(min_m) || !std::isfinite(max_m) || !(min_m < max_m)) return false;
    min_ = min_m;
    max_ = max_m;
    {
        const QSignalBlocker block(spin_);
        spin_->setRange(min_, max_);
    }
    if (proposal_) proposal_ = clamp(*proposal_);
    update();
    scale_->update();
    return true;
}

void HeightSlider::setHeight(double metres) {
    if (!std::isfinite(metres)) return;
    height_ = metres;  // shown as is (the bar clamps at the ends; the number tells the truth)
    scale_->update();
}

void HeightSlider::setTarget(double metres) {
    if (!std::isfinite(metres)) return;
    target_ = metres;
    if (!proposal_) {
        const QSignalBlocker block(spin_);
        spin_->setValue(clamp(metres));
    }
    scale_->update();
}

void HeightSlider::propose(double metres) {
    if (!std::isfinite(metres)) return;
    proposal_ = clamp(metres);
    {
        const QSignalBlocker block(spin_);
        spin_->setValue(*proposal_);
    }
    confirm_->setEnabled(true);
    scale_->update();
}

void HeightSlider::confirm() {
    if (!proposal_) return;
    const double h = *proposal_;
    proposal_.reset();
    confirm_->setEnabled(false);
    scale_->update();
    emit targetHeightRequested(h);
}

void HeightSlider::cancel() {
    proposal_.reset();
    confirm_->setEnabled(false);
    {
        const QSignalBlocker block(spin_);
        spin_->setValue(clamp(target_.value_or(height_)));
    }
    scale_->update();
}

bool HeightSlider::eventFilter(QObject* watched, QEvent* event) {
    if (watched == spin_ && event->type() == QEvent::KeyPress) {
        auto* key = static_cast<QKeyEvent*>(event);
        if (key->key() == Qt::Key_Return || key->key() == Qt::Key_Enter) {
            spin_->interpretText();  // take what was typed, not the last stepped value
            propose(spin_->value());
            confirm();
            return true;
        }
        if (key->key() == Qt::Key_Escape) {
            cancel();
            return true;
        }
    }
    return QWidget::eventFilter(watched, event);
}

void HeightSlider::keyPressEvent(QKeyEvent* event) {
    switch (event->key()) {
        case Qt::Key_Return:
        case Qt::Key_Enter:
            confirm();
            return;
        case Qt::Key_Escape:
            cancel();
            return;
        default:
            QWidget::keyPressEvent(event);
    }
}

QRectF HeightSlider::barArea() const {
    const QRectF r = scale_->rect();
    return {r.width() / 2.0 - 12, kPadTop, 24, std::max(1.0, r.height() - kPadTop - kPadBottom)};
}

QPointF HeightSlider::scalePointFor(double h) const {
    const QRectF bar = barArea();
    const double t = (clamp(h) - min_) / (max_ - min_);
    return {bar.center().x(), bar.bottom() - t * bar.height()};
}

double HeightSlider::heightAtScaleY(double y) const {
    const QRectF bar = barArea();
    return clamp(min_ + (bar.bottom() - y) / bar.height() * (max_ - min_));
}

void HeightSlider::paintScale(QPainter& p, const QRectF& area) const {
    p.fillRect(area, palette().window());
    p.setRenderHint(QPainter::Antialiasing);
    const QRectF bar = barArea();
    p.setPen(QPen(palette().windowText().color(), 1));
    p.setBrush(QColor(40, 40, 40));
    p.drawRect(bar);

    // Ticks every "nice" step (about 8 over the range), labelled on the left.
    const double span = max_ - min_;
    const double raw = span / 8.0;
    const double e = std::pow(10.0, std::floor(std::log10(raw)));
    double step = 10 * e;
    for (double m : {1.0, 2.0, 5.0}) {
        if (m * e >= raw) {
            step = m * e;
            break;
        }
    }
    QFont f = font();
    f.setPixelSize(10);
    p.setFont(f);
    for (double h = std::ceil(min_ / step) * step; h <= max_ + 1e-9; h += step) {
        const double y = scalePointFor(h).y();
        p.drawLine(QPointF(bar.left() - 5, y), QPointF(bar.left(), y));
        p.drawText(QRectF(0, y - 6, bar.left() - 7, 12), Qt::AlignRight | Qt::AlignVCenter,
                   QString::number(h, 'f', step < 1.0 ? 1 : 0));
    }

    // Current height: a filled bar from the bottom, its number on top.
    const double y_h = scalePointFor(height_).y();
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(70, 170, 255));
    p.drawRect(QRectF(bar.left() + 3, y_h, bar.width() - 6, bar.bottom() - y_h));
    p.setPen(palette().windowText().color());
    p.drawText(QRectF(0, 2, area.width(), kPadTop - 6), Qt::AlignCenter,
               tr("%1 m").arg(height_, 0, 'f', 2));

    // Target: a solid orange marker across the bar; its number on the right.
    auto marker = [&](double h, bool solid) {
        const double y = scalePointFor(h).y();
        const QPointF tri[3] = {QPointF(bar.right() + 1, y), QPointF(bar.right() + 9, y - 6),
                                QPointF(bar.right() + 9, y + 6)};
        p.setPen(QPen(kTargetColour, 2, solid ? Qt::SolidLine : Qt::DashLine));
        p.drawLine(QPointF(bar.left() - 2, y), QPointF(bar.right() + 2, y));
        p.setBrush(solid ? QBrush(kTargetColour) : QBrush(Qt::NoBrush));
        p.drawPolygon(tri, 3);
        p.setPen(kTargetColour);
        p.drawText(QRectF(bar.right() + 10, y - 7, area.width() - bar.right() - 10, 14),
                   Qt::AlignLeft | Qt::AlignVCenter, QString::number(h, 'f', 2));
    };
    if (target_) marker(*target_, true);
    if (proposal_) marker(*proposal_, false);
}

}  // namespace kestrel::widgets
