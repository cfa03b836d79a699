#include "kestrel/station/logs/replay_bar.h"

#include <QAction>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QSlider>
#include <QStyle>

#include <algorithm>
#include <cmath>

#include "kestrel/station/link/replay_link.h"

namespace kestrel::station {

ReplayBar::ReplayBar(ReplayLink& link, QWidget* parent) : QToolBar(parent), link_(link) {
    setObjectName(QStringLiteral("replayBar"));
    setMovable(false);
    play_ = addAction(style()->standardIcon(QStyle::SP_MediaPlay), QString());
    play_->setCheckable(true);
    play_->setShortcut(Qt::Key_Space);
    step_ = addAction(style()->standardIcon(QStyle::SP_MediaSeekForward), QString());
    next_message_ = addAction(style()->standardIcon(QStyle::SP_MediaSkipForward), QString());
    speed_ = new QDoubleSpinBox(this);
    speed_->setRange(ReplayClock::kMinSpeed, ReplayClock::kMaxSpeed);
    speed_->setSingleStep(0.1);
    speed_->setDecimals(1);
    speed_->setSuffix(QStringLiteral(" ×"));
    speed_->setValue(link_.speed());
    addWidget(speed_);
    slider_ = new QSlider(Qt::Horizontal, this);
    slider_->setRange(0, kSliderSteps);
    slider_->setMinimumWidth(300);
    addWidget(slider_);
    label_ = new QLabel(this);
    label_->setMinimumWidth(140);
    addWidget(label_);

    connect(play_, &QAction::toggled, this, [this](bool on) {
        if (on) {
            link_.play();
        } else {
            link_.pause();
        }
        play_->setIcon(
            style()->standardIcon(link_.playing() ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
        if (on != link_.playing()) play_->setChecked(link_.playing());  // at the end: stays off
    });
    connect(step_, &QAction::triggered, this, [this] {
        link_.step();
        play_->setChecked(false);
    });
    connect(next_message_, &QAction::triggered, this, &ReplayBar::nextMessage);
    connect(speed_, &QDoubleSpinBox::valueChanged, this, [this](double v) { link_.setSpeed(v); });
    // Seek while dragging and on clicks beside the handle (valueChanged from the user only).
    connect(slider_, &QSlider::actionTriggered, this,
            [this](int) { link_.seek(sliderToTime(slider_->sliderPosition())); });
    connect(slider_, &QSlider::sliderMoved, this,
            [this](int value) { link_.seek(sliderToTime(value)); });
    connect(&link_, &ReplayLink::positionChanged, this, &ReplayBar::showPosition);
    retranslateUi();
    showPosition(link_.position());
}

double ReplayBar::sliderToTime(int value) const {
    const ReplayTimeline& tl = link_.timeline();
    return tl.start() + (tl.end() - tl.start()) * value / kSliderSteps;
}

int ReplayBar::timeToSlider(double t) const {
    const ReplayTimeline& tl = link_.timeline();
    const double span = tl.end() - tl.start();
    if (!(span > 0)) return 0;
    return std::clamp(static_cast<int>(std::lround((t - tl.start()) / span * kSliderSteps)), 0,
                      kSliderSteps);
}

void ReplayBar::showPosition(double t) {
    if (!slider_->isSliderDown()) {
        const QSignalBlocker block(slider_);
        slider_->setValue(timeToSlider(t));
    }
    label_->setText(tr("%1 / %2 s").arg(t, 0, 'f', 1).arg(link_.timeline().end(), 0, 'f', 1));
    if (play_->isChecked() && !link_.playing()) {  // reached the end
        const QSignalBlocker block(play_);
        play_->setChecked(false);
        play_->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
    }
}

void ReplayBar::nextMessage() {
    // The first MSG line after the current position.
    const ReplayTimeline& tl = link_.timeline();
    const std::vector<std::size_t>& msgs = tl.messages();
    for (std::size_t k = 0; k < msgs.size(); ++k) {
        if (tl.at(msgs[k]).t > link_.position() + 1e-9) {
            link_.jumpToMessage(k);
            return;
        }
    }
}

void ReplayBar::retranslateUi() {
    setWindowTitle(tr("Replay"));
    play_->setText(tr("Play / pause"));
    play_->setToolTip(tr("Play or pause the replay (Space)"));
    step_->setText(tr("Step"));
    step_->setToolTip(tr("Feed the next recorded line and pause"));
    next_message_->setText(tr("Next message"));
    next_message_->setToolTip(tr("Jump to the next message of the flight"));
    speed_->setToolTip(tr("Replay speed (0.1–10 × the flight's time)"));
    slider_->setToolTip(tr("Position in the flight: drag to seek"));
}

}  // namespace kestrel::station
