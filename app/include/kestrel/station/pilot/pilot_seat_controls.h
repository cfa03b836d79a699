// PilotSeatControls: the pilot seat (RLLC.md §4.1, §5.7) as the operator's actions.
//
//   action                          enabled when                       line
//   Take the pilot seat             connected as observer              PILOT claim
//   Ask the pilot for the seat      connected as observer              PILOT request
//   Hand over the pilot seat        pilot, and someone asked           PILOT grant <first
//   requester> Give up the pilot seat          pilot                              PILOT release
//
// The server decides: a claim while someone else flies is refused (ERR state, shown in the log
// like every reply), so the station offers both claim and request to an observer instead of
// guessing who holds the seat. notice() tells the operator what they must know: connected as an
// observer (the vehicle only obeys the pilot; a station reconnecting after a radio shadow is an
// observer until it takes the seat again), the seat became free, someone asks for the seat, the
// seat was handed to or taken from this station.
// GUI thread only.
#pragma once

#include <QObject>

#include <array>

#include "kestrel/station/link/link.h"

class QAction;
class QWidget;

namespace kestrel::station {

class PilotSeatControls : public QObject {
    Q_OBJECT
  public:
    enum Id { Claim, Request, Grant, Release, ActionCount };

    explicit PilotSeatControls(QWidget* window);

    QAction* action(Id id) const { return actions_[static_cast<std::size_t>(id)]; }
    // From Link::statusChanged.
    void setStatus(const LinkStatus& status);
    void retranslateUi();

  signals:
    void command(const QString& line);
    void notice(const QString& text);

  private:
    void updateEnabled();

    std::array<QAction*, ActionCount> actions_{};
    LinkStatus status_;
};

}  // namespace kestrel::station
