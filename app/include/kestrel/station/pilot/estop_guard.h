// EstopGuard: the two-step emergency stop of the station's controls. press() arms it; a second
// press() within the window (3 s) confirms and emits triggered() — the caller then sends
// `ESTOP CONFIRM`. Without the second press the guard disarms itself when the window ends
// (disarmed(true): timed out); cancel() disarms at once. A single press never triggers.
// GUI thread only (a QTimer measures the window).
#pragma once

#include <QObject>
#include <QTimer>

#include <chrono>

namespace kestrel::station {

class EstopGuard : public QObject {
    Q_OBJECT
  public:
    explicit EstopGuard(std::chrono::milliseconds window = std::chrono::seconds(3),
                        QObject* parent = nullptr);

    void press();
    void cancel();
    bool armed() const { return timer_.isActive(); }
    std::chrono::milliseconds window() const { return window_; }

  signals:
    void armedChanged(bool armed);
    void triggered();
    void disarmed(bool timed_out);

  private:
    std::chrono::milliseconds window_;
    QTimer timer_;
};

}  // namespace kestrel::station
