#include "kestrel/station/pilot/station_controls.h"

#include <QAction>
#include <QWidget>

#include "kestrel/station/link/rllc_commands.h"

namespace kestrel::station {

StationControls::StationControls(QWidget* window, std::chrono::milliseconds estop_window)
    : QObject(window), estop_(estop_window, this) {
    const QKeySequence keys[ActionCount] = {
        QKeySequence(Qt::Key_T),        QKeySequence(Qt::Key_L), QKeySequence(Qt::Key_H),
        QKeySequence(Qt::Key_Q),        QKeySequence(Qt::Key_E), QKeySequence(Qt::Key_PageUp),
        QKeySequence(Qt::Key_PageDown), QKeySequence(Qt::Key_V), QKeySequence(Qt::Key_F12)};
    for (int i = 0; i < ActionCount; ++i) {
        auto* a = new QAction(window);
        a->setShortcut(keys[i]);
        a->setShortcutContext(Qt::WindowShortcut);
        a->setObjectName(QStringLiteral("control%1").arg(i));
        const auto id = static_cast<Id>(i);
        connect(a, &QAction::triggered, this, [this, id] { trigger(id); });
        window->addAction(a);
        actions_[static_cast<std::size_t>(i)] = a;
    }
    action(VelocityMode)->setCheckable(true);
    action(VelocityMode)->setChecked(true);
    connect(action(VelocityMode), &QAction::toggled, this, &StationControls::velocityModeChanged);
    connect(&estop_, &EstopGuard::triggered, this, [this] { emit command(commands::estop()); });
    connect(&estop_, &EstopGuard::armedChanged, this, [this](bool armed) {
        retranslateUi();
        if (armed) {
            emit notice(tr("Emergency stop armed: press again within %n s to stop the motors",
                           nullptr, static_cast<int>(estop_.window().count() / 1000)));
        }
    });
    connect(&estop_, &EstopGuard::disarmed, this, [this](bool timed_out) {
        if (timed_out) emit notice(tr("Emergency stop disarmed (not confirmed in time)"));
    });
    retranslateUi();
}

void StationControls::retranslateUi() {
    const QString texts[ActionCount] = {
        tr("Take off"),
        tr("Land"),
        tr("Hold"),
        tr("Rotate left 90°"),
        tr("Rotate right 90°"),
        tr("Height +0.25 m"),
        tr("Height −0.25 m"),
        tr("Velocity control"),
        estop_.armed() ? tr("CONFIRM emergency stop") : tr("Emergency stop")};
    const QString tips[ActionCount] = {
        tr("Take off to the height slider's target (1.0 m if none)"),
        tr("Descend and land where the vehicle is"),
        tr("Stop and hold the current position"),
        tr("Turn 90° anticlockwise"),
        tr("Turn 90° clockwise"),
        tr("Raise the target by 0.25 m"),
        tr("Lower the target by 0.25 m"),
        tr("On: the gamepad's sticks fly the vehicle by velocity. Off: position control, sticks "
           "ignored"),
        tr("Motors off now. Press twice within 3 s: the first press arms, the second confirms")};
    for (int i = 0; i < ActionCount; ++i) {
        QAction* a = actions_[static_cast<std::size_t>(i)];
        a->setText(texts[i]);
        a->setToolTip(QStringLiteral("%1 (%2)").arg(
            tips[i], a->shortcut().toString(QKeySequence::NativeText)));
    }
}

void StationControls::trigger(Id id) {
    switch (id) {
        case TakeOff:
            emit command(commands::takeoff(takeoff_height_));
            break;
        case Land:
            emit command(commands::land());
            break;
        case Hold:
            emit command(commands::hold());
            break;
        case RotateLeft:
            emit command(commands::rotate(kRotateStep));
            break;
        case RotateRight:
            emit command(commands::rotate(-kRotateStep));
            break;
        case HeightUp:
            emit command(commands::move(0, 0, kHeightStep));
            break;
        case HeightDown:
            emit command(commands::move(0, 0, -kHeightStep));
            break;
        case VelocityMode:
            break;  // checkable: toggled() carries it
        case EmergencyStop:
            estop_.press();
            break;
        case ActionCount:
            break;
    }
}

void StationControls::setTelemetry(const rllc::Telemetry& tel) {
    tel_ = tel;
}

void StationControls::clearTelemetry() {
    tel_.reset();
}

bool StationControls::velocityMode() const {
    return action(VelocityMode)->isChecked();
}

void StationControls::setVelocityMode(bool velocity) {
    action(VelocityMode)->setChecked(velocity);
}

void StationControls::goToPoint(double x_m, double y_m) {
    // The current target height: a map click moves laterally only. The route there is planned
    // first (route_planner_feed.h).
    if (tel_) {
        emit routeRequested(x_m, y_m, tel_->tz);
    } else {
        emit notice(tr("No telemetry yet: the current target height is unknown"));
    }
}

void StationControls::goToHeight(double h_m) {
    if (tel_) {
        emit command(commands::goTo(tel_->tx, tel_->ty, h_m));
    } else {
        emit notice(tr("No telemetry yet: the target height cannot be set"));
    }
}

}  // namespace kestrel::station
