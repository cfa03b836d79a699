#include "kestrel/station/pilot/estop_guard.h"

namespace kestrel::station {

EstopGuard::EstopGuard(std::chrono::milliseconds window, QObject* parent)
    : QObject(parent), window_(window) {
    timer_.setSingleShot(true);
    connect(&timer_, &QTimer::timeout, this, [this] {
        emit armedChanged(false);
        emit disarmed(true);
    });
}

void EstopGuard::press() {
    if (!armed()) {
        timer_.start(window_);
        emit armedChanged(true);
        return;
    }
    timer_.stop();
    emit armedChanged(false);
    emit triggered();
}

void EstopGuard::cancel() {
    if (!armed()) return;
    timer_.stop();
    emit armedChanged(false);
    emit disarmed(false);
}

}  // namespace kestrel::station
