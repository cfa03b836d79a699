#include "kestrel/widgets/warning_lights.h"

#include <QMouseEvent>
#include <QPainter>

namespace kestrel::widgets {

namespace {
constexpr std::array<MessageLevel, 3> kLevels{MessageLevel::Warning, MessageLevel::Error,
                                              MessageLevel::Fatal};
const QColor kDark(60, 60, 60);
const QColor kAmber(255, 176, 0);
const QColor kRed(230, 20, 20);
const QColor kMagenta(230, 0, 200);
}  // namespace

WarningLights::WarningLights(QWidget* parent) : QWidget(parent) {
    setMinimumWidth(110);  // room for "Warning (999)"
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
    ++counts_[static_cast<size_t>(s)];
    flashing_[static_cast<size_t>(s)] = true;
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
    const int d = std::max(8, std::min(h - 6, width() / 3));
    return {4, s * h + (h - d) / 2, d, d};
}

QString WarningLights::lightText(MessageLevel level) const {
    switch (level) {
        case MessageLevel::Warning:
            return tr("Warning (%1)").arg(count(level));
        case MessageLevel::Error:
            return tr("Error (%1)").arg(count(level));
        case MessageLevel::Fatal:
            return tr("Fatal (%1)").arg(count(level));
        case MessageLevel::Info:
            break;
    }
    return {};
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
        p.drawText(QRect(r.right() + 6, r.top(), width() - r.right() - 8, r.height()),
                   Qt::AlignLeft | Qt::AlignVCenter, lightText(level));
    }
}

}  // namespace kestrel::widgets
