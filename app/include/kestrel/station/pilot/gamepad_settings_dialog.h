// GamepadSettingsDialog: Settings → Gamepad: deadzone and expo of the sticks (stick_shaping.h),
// with the controller's state. The station works without ever opening it (defaults apply).
// The values persist in QSettings (gamepad/deadzone, gamepad/expo) via load/saveShaping().
// GUI thread only.
#pragma once

#include <QDialog>

#include "kestrel/station/pilot/stick_shaping.h"

class QDoubleSpinBox;

namespace kestrel::station {

StickShapingConfig loadShaping();  // QSettings; invalid or missing values give the defaults
void saveShaping(const StickShapingConfig& shaping);

class GamepadSettingsDialog : public QDialog {
    Q_OBJECT
  public:
    GamepadSettingsDialog(const StickShapingConfig& shaping, const QString& state,
                          QWidget* parent = nullptr);
    StickShapingConfig shaping() const;

  private:
    QDoubleSpinBox* deadzone_;
    QDoubleSpinBox* expo_;
};

}  // namespace kestrel::station
