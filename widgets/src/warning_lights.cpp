#include "kestrel/widgets/warning_lights.h"

#include <QEvent>
#include <QMouseEvent>
#include <QPainter>

#include <algorithm>

namespace kestrel::widgets {

namespace {
constexpr std::array<MessageLevel, 3> kLevels{MessageLevel::Warning, MessageLevel::Error,
                                              MessageLevel::Fatal};
const QColor kDark(60, 60, 60);
const QColor kAmber(255, 176, 0);
const QColor kRed(230, 20, 20);
const QColor kMagenta(230, 0, 200);
constexpr int kMargin = 4;   // px, left of the lights and right of the labels
constexpr int kGap = 6;      // px, between a light and its label
constexpr int kSlotPad = 6;  // px, above and below a light (or a line of text) in its slot

int digits(int n) {
    return static_cast<int>(QString::number(n).size());
}
}  // namespace

WarningLights::WarningLights(QWidget* parent) : QWidget(parent) {
    timer_.setInterval(kPhaseMs);
    connect(&timer_, &QTimer::timeout, this, &WarningLights::advancePhase);
    timer_.start();
    setToolTip(tr("Click a light to show its messages and acknowledge it"));
}

int WarningLights::slot(MessageLevel level) {
    switch (level) {
        case MessageLevel::Warning:
            return 0;
        case MessageLevel::Error:
            return 1;
        case MessageLevel::Fatal:
            return 2;
        case MessageLevel::Info:
            break;
    }
    return -1;
}

bool WarningLights::report(MessageLevel level) {
    const int s = slot(level);
    if (s < 0) return false;
    const int n = ++counts_[static_cast<size_t>(s)];
    flashing_[static_cast<size_t>(s)] = true;
    if (n > 999 && digits(n) != digits(n - 1)) updateGeometry();  // "Warning (1000)": wider
    update();
    return true;
}

int WarningLights::count(MessageLevel level) const {
    const int s = slot(level);
    return s < 0 ? 0 : counts_[static_cast<size_t>(s)];
}

bool WarningLights::flashing(MessageLevel level) const {
    const int s = slot(level);
    return s >= 0 && flashing_[static_cast<size_t>(s)];
}

QColor WarningLights::currentColour(MessageLevel level) const {
    const int s = slot(level);
    if (s < 0 || counts_[static_cast<size_t>(s)] == 0) return kDark;
    const bool fl = flashing_[static_cast<size_t>(s)];
    switch (level) {
        case MessageLevel::Warning:  // 1 Hz: 4 phases on, 4 off
            return fl && (phase_ / 4) % 2 == 1 ? kDark : kAmber;
        case MessageLevel::Error:  // 2 Hz: 2 on, 2 off
            return fl && (phase_ / 2) % 2 == 1 ? kDark : kRed;
        case MessageLevel::Fatal:  // 4 Hz red/magenta, never dark
            return fl && phase_ % 2 == 1 ? kMagenta : kRed;
        case MessageLevel::Info:
            break;
    }
    return kDark;
}

QRect WarningLights::lightRect(MessageLevel level) const {
    const int s = slot(level);
    if (s < 0) return {};
    const int h = height() / 3;
    const int beside_label = width() - 2 * kMargin - kGap - labelWidth();
    const int d = std::max(8, std::min({h - kSlotPad, beside_label, kMaxLight}));
    return {kMargin, s * h + (h - d) / 2, d, d};
}

QRect WarningLights::labelRect(MessageLevel level) const {
    const int s = slot(level);
    if (s < 0) return {};
    const int h = height() / 3;
    const int left = lightRect(level).right() + 1 + kGap;
    return {left, s * h, width() - kMargin - left, h};
}

QString WarningLights::labelFor(MessageLevel level, int n) const {
    switch (level) {
        case MessageLevel::Warning:
            return tr("Warning (%1)").arg(n);
        case MessageLevel::Error:
            return tr("Error (%1)").arg(n);
        case MessageLevel::Fatal:
            return tr("Fatal (%1)").arg(n);
        case MessageLevel::Info:
            break;
    }
    return {};
}

QString WarningLights::lightText(MessageLevel level) const {
    return labelFor(level, count(level));
}

int WarningLights::labelWidth() const {
    const QFontMetrics fm = fontMetrics();
    int w = 0;
    for (MessageLevel level : kLevels) {
        // At least "(999)": the layout does not change with every message that comes in.
        w = std::max(w, fm.horizontalAdvance(labelFor(level, std::max(count(level), 999))));
    }
    return w;
}

QSize WarningLights::minimumSizeHint() const {
    const int row = std::max(fontMetrics().height(), kMinLight) + kSlotPad;
    return {2 * kMargin + kMinLight + kGap + labelWidth(), 3 * row};
}

QSize WarningLights::sizeHint() const {
    const int row = std::max(fontMetrics().height(), kHintLight) + kSlotPad;
    return {2 * kMargin + kHintLight + kGap + labelWidth(), std::max(150, 3 * row)};
}

void WarningLights::changeEvent(QEvent* event) {
    switch (event->type()) {
        case QEvent::LanguageChange:
        case QEvent::FontChange:
        case QEvent::StyleChange:
            updateGeometry();
            update();
            break;
        default:
            break;
    }
    QWidget::changeEvent(event);
}

void WarningLights::setFlashTimerEnabled(bool on) {
    if (on) {
        timer_.start();
    } else {
        timer_.stop();
    }
}

void WarningLights::acknowledge(MessageLevel level) {
    const int s = slot(level);
    if (s < 0) return;
    flashing_[static_cast<size_t>(s)] = false;
    update();
}

void WarningLights::acknowledgeAll() {
    flashing_ = {};
    update();
}

void WarningLights::reset() {
    counts_ = {};
    flashing_ = {};
    update();
}

void WarningLights::advancePhase() {
    phase_ = (phase_ + 1) % 8;
    if (flashing_[0] || flashing_[1] || flashing_[2]) update();
}

void WarningLights::mousePressEvent(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton) return;
    const int h = std::max(1, height() / 3);
    const int s = static_cast<int>(event->position().y()) / h;
    if (s < 0 || s > 2) return;
    const MessageLevel level = kLevels[static_cast<size_t>(s)];
    acknowledge(level);
    emit lightClicked(level);
}

void WarningLights::paintEvent(QPaintEvent* /*event*/) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    for (MessageLevel level : kLevels) {
        const QRect r = lightRect(level);
        const QColor c = currentColour(level);
        p.setPen(QPen(c.darker(180), 2));
        p.setBrush(c);
        p.drawEllipse(r);
        p.setPen(palette().windowText().color());
        p.drawText(labelRect(level), Qt::AlignLeft | Qt::AlignVCenter, lightText(level));
    }
}

}  // namespace kestrel::widgets
