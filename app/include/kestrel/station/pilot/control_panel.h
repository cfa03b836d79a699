// ControlPanel: the vehicle command buttons of the upper half — one QToolButton per
// StationControls action (so button, menu entry and shortcut are the same action, with the same
// text and tooltip). The emergency stop is red, and bright with "CONFIRM" while armed.
// GUI thread only.
#pragma once

#include <QWidget>

#include "kestrel/station/pilot/station_controls.h"

class QToolButton;

namespace kestrel::station {

class ControlPanel : public QWidget {
    Q_OBJECT
  public:
    ControlPanel(StationControls& controls, QWidget* parent = nullptr);
    QToolButton* button(StationControls::Id id) const {
        return buttons_[static_cast<std::size_t>(id)];
    }

  private:
    void styleEstop(bool armed);

    std::array<QToolButton*, StationControls::ActionCount> buttons_{};
};

}  // namespace kestrel::station
