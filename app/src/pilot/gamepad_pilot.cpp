#include "kestrel/station/pilot/gamepad_pilot.h"

#include <algorithm>

#include "kestrel/station/link/rllc_commands.h"

namespace kestrel::station {

GamepadPilot::GamepadPilot(GamepadLimits limits, QObject* parent)
    : QObject(parent), limits_(limits) {
    stream_.setTimerType(Qt::PreciseTimer);
    stream_.setInterval(1000 / std::max(1, limits_.stream_hz));
    connect(&stream_, &QTimer::timeout, this, &GamepadPilot::tick);
}

QString GamepadPilot::velocityLine() const {
    return commands::vel(
        sticks_.left_y * limits_.max_lateral_mps, -sticks_.left_x * limits_.max_lateral_mps,
        sticks_.right_y * limits_.max_climb_mps, -sticks_.right_x * limits_.max_yaw_rate_dps);
}

void GamepadPilot::setSticks(const StickState& sticks) {
    sticks_ = sticks;
    if (!velocity_mode_) return;
    if (sticks_.centred()) {
        if (streaming()) stop();
        return;
    }
    if (!streaming()) {
        stream_.start();
        tick();  // the first line at once, not one period late
    }
}

void GamepadPilot::setVelocityMode(bool velocity) {
    if (velocity == velocity_mode_) return;
    velocity_mode_ = velocity;
    if (!velocity_mode_ && streaming()) stop();
    if (velocity_mode_) setSticks(sticks_);
}

void GamepadPilot::detached() {
    stream_.stop();
    sticks_ = {};
    emit command(commands::hold());
}

void GamepadPilot::tick() {
    emit command(velocityLine());
}

void GamepadPilot::stop() {
    stream_.stop();
    emit command(commands::hold());
}

}  // namespace kestrel::station
