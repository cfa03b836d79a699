#include "kestrel/widgets/connection_indicator.h"

#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QPainter>

namespace kestrel::widgets {

namespace {
constexpr int kDot = 12;  // px, diameter of the state dot
}

ConnectionIndicator::ConnectionIndicator(QWidget* parent) : QWidget(parent) {
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(kDot + 10, 2, 4, 2);
    label_ = new QLabel(this);
    label_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(label_);
    tick_.setInterval(250);
    connect(&tick_, &QTimer::timeout, this, &ConnectionIndicator::refresh);
    refresh();
}

void ConnectionIndicator::setState(State state, const QString& detail, int retry_in_ms) {
    state_ = state;
    detail_ = detail;
    counting_ = retry_in_ms >= 0;
    if (counting_) {
        retry_deadline_ = QDeadlineTimer(retry_in_ms);
        tick_.start();
    } else {
        tick_.stop();
    }
    refresh();
}

QString ConnectionIndicator::text() const {
    QString base;
    switch (state_) {
        case State::Disconnected:
            base = tr("Disconnected");
            break;
        case State::Connecting:
            base = tr("Connecting…");
            break;
        case State::Authenticating:
            base = tr("Authenticating…");
            break;
        case State::Connected:
            base = tr("Connected as %1").arg(detail_);
            break;
        case State::Reconnecting:
            base = tr("Connection lost");
            break;
        case State::Failed:
            base = tr("Failed: %1").arg(detail_);
            break;
        case State::Replay:
            base = detail_.isEmpty() ? tr("Replay") : tr("Replay: %1").arg(detail_);
            break;
    }
    if (state_ != State::Connected && state_ != State::Failed && state_ != State::Replay &&
        !detail_.isEmpty()) {
        base = tr("%1 (%2)").arg(base, detail_);
    }
    if (counting_) {
        // Round up so "0 s" appears only when the attempt is really due.
        const qint64 ms = std::max<qint64>(0, retry_deadline_.remainingTime());
        const qint64 s = (ms + 999) / 1000;
        base = tr("%1 — reconnecting in %n s", nullptr, static_cast<int>(s)).arg(base);
    }
    return base;
}

QColor ConnectionIndicator::colour() const {
    switch (state_) {
        case State::Disconnected:
            return QColor(128, 128, 128);
        case State::Connecting:
        case State::Authenticating:
            return QColor(230, 180, 0);
        case State::Connected:
            return QColor(0, 170, 0);
        case State::Reconnecting:
            return QColor(255, 120, 0);
        case State::Failed:
            return QColor(210, 0, 0);
        case State::Replay:
            return QColor(0, 110, 220);  // not green: no vehicle answers
    }
    return Qt::gray;
}

QSize ConnectionIndicator::sizeHint() const {
    const QSize label = label_->sizeHint();
    return {label.width() + kDot + 14, std::max(label.height(), kDot) + 4};
}

void ConnectionIndicator::paintEvent(QPaintEvent* event) {
    QWidget::paintEvent(event);
    QPainter painter(this);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setPen(QPen(colour().darker(150), 1));
    painter.setBrush(colour());
    painter.drawEllipse(QRectF(4, (height() - kDot) / 2.0, kDot, kDot));
}

void ConnectionIndicator::changeEvent(QEvent* event) {
    // text() is built from tr() on every refresh, so a refresh is the whole retranslation.
    if (event->type() == QEvent::LanguageChange) refresh();
    QWidget::changeEvent(event);
}

void ConnectionIndicator::refresh() {
    label_->setText(text());
    setToolTip(label_->text());
    update();
}

}  // namespace kestrel::widgets
