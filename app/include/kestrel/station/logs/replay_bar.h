// ReplayBar: the timeline of a replayed black-box log (issue 7 §3) as a tool bar under the
// station's window — play/pause, step (one line), next message, speed 0.1–10×, a position slider
// in seconds of the flight (drag or click to seek; a backwards seek rebuilds map and trail, see
// ReplayLink) and the position as "t / end s". Everything goes through ReplayLink; the window
// above runs its live code on what the link feeds.
// GUI thread only.
#pragma once

#include <QToolBar>

class QAction;
class QDoubleSpinBox;
class QLabel;
class QSlider;

namespace kestrel::station {

class ReplayLink;

class ReplayBar : public QToolBar {
    Q_OBJECT
  public:
    static constexpr int kSliderSteps = 1000;  // slider resolution over the whole timeline

    explicit ReplayBar(ReplayLink& link, QWidget* parent = nullptr);

    QAction* playAction() const { return play_; }
    QAction* stepAction() const { return step_; }
    QAction* nextMessageAction() const { return next_message_; }
    QDoubleSpinBox* speedBox() const { return speed_; }
    QSlider* slider() const { return slider_; }
    QLabel* positionLabel() const { return label_; }

    void retranslateUi();

  private:
    void showPosition(double t);
    void nextMessage();
    double sliderToTime(int value) const;
    int timeToSlider(double t) const;

    ReplayLink& link_;
    QAction* play_;
    QAction* step_;
    QAction* next_message_;
    QDoubleSpinBox* speed_;
    QSlider* slider_;
    QLabel* label_;
};

}  // namespace kestrel::station
