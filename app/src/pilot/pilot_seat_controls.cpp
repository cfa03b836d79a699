#include "kestrel/station/pilot/pilot_seat_controls.h"

#include <QAction>
#include <QWidget>

namespace kestrel::station {

namespace {

// A replay's recorded role is no seat: nothing can be asked of its vehicle.
bool connected(const LinkStatus& s) {
    return s.live() && s.role.has_value();
}

}  // namespace

PilotSeatControls::PilotSeatControls(QWidget* window) : QObject(window) {
    for (std::size_t i = 0; i < actions_.size(); ++i) {
        actions_[i] = new QAction(window);
        window->addAction(actions_[i]);
    }
    connect(action(Claim), &QAction::triggered, this,
            [this] { emit command(QStringLiteral("PILOT claim")); });
    connect(action(Request), &QAction::triggered, this,
            [this] { emit command(QStringLiteral("PILOT request")); });
    connect(action(Grant), &QAction::triggered, this, [this] {
        if (status_.seat.requests.isEmpty()) return;
        emit command(QStringLiteral("PILOT grant %1").arg(status_.seat.requests.first()));
    });
    connect(action(Release), &QAction::triggered, this,
            [this] { emit command(QStringLiteral("PILOT release")); });
    retranslateUi();
    updateEnabled();
}

void PilotSeatControls::setStatus(const LinkStatus& status) {
    const LinkStatus before = status_;
    status_ = status;
    updateEnabled();
    if (!connected(status)) return;
    const bool pilot = *status.role == rllc::Role::Pilot;
    if (!connected(before)) {
        if (!pilot)
            emit notice(
                tr("connected as observer: the vehicle obeys only the pilot. To fly, take "
                   "the pilot seat (Vehicle menu)."));
        return;
    }
    if (before.role != status.role) {
        emit notice(pilot ? tr("you are the pilot now")
                          : tr("you are an observer now: the pilot seat went to another station"));
    }
    if (!pilot && status.seat.free && !before.seat.free)
        emit notice(tr("the pilot seat is free: the vehicle has no pilot"));
    if (pilot) {
        for (quint64 id : status.seat.requests)
            if (!before.seat.requests.contains(id))
                emit notice(tr("station %1 asks for the pilot seat (Vehicle ▸ Hand over the "
                               "pilot seat)")
                                .arg(id));
    }
}

void PilotSeatControls::updateEnabled() {
    const bool on = connected(status_);
    const bool pilot = on && *status_.role == rllc::Role::Pilot;
    action(Claim)->setEnabled(on && !pilot);
    action(Request)->setEnabled(on && !pilot && !status_.seat.free);
    action(Grant)->setEnabled(pilot && !status_.seat.requests.isEmpty());
    action(Release)->setEnabled(pilot);
}

void PilotSeatControls::retranslateUi() {
    action(Claim)->setText(tr("Take the pilot seat"));
    action(Claim)->setToolTip(tr("PILOT claim: fly the vehicle (only while nobody else is pilot)"));
    action(Request)->setText(tr("Ask the pilot for the seat"));
    action(Request)->setToolTip(tr("PILOT request: the pilot may hand the seat over"));
    action(Grant)->setText(tr("Hand over the pilot seat"));
    action(Grant)->setToolTip(tr("PILOT grant: give the seat to the station that asked for it"));
    action(Release)->setText(tr("Give up the pilot seat"));
    action(Release)->setToolTip(
        tr("PILOT release: the vehicle has no pilot and follows its link-loss rules"));
}

}  // namespace kestrel::station
