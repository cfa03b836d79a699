#include "kestrel/station/pilot/gamepad_settings_dialog.h"

#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QSettings>

namespace kestrel::station {

StickShapingConfig loadShaping() {
    QSettings settings;
    StickShapingConfig c;
    c.deadzone = settings.value(QStringLiteral("gamepad/deadzone"), c.deadzone).toDouble();
    c.expo = settings.value(QStringLiteral("gamepad/expo"), c.expo).toDouble();
    if (validate(c)) return StickShapingConfig{};
    return c;
}

void saveShaping(const StickShapingConfig& shaping) {
    QSettings settings;
    settings.setValue(QStringLiteral("gamepad/deadzone"), shaping.deadzone);
    settings.setValue(QStringLiteral("gamepad/expo"), shaping.expo);
}

GamepadSettingsDialog::GamepadSettingsDialog(const StickShapingConfig& shaping,
                                             const QString& state, QWidget* parent)
    : QDialog(parent) {
    setWindowTitle(tr("Gamepad settings"));
    deadzone_ = new QDoubleSpinBox(this);
    deadzone_->setRange(0.0, 0.5);
    deadzone_->setSingleStep(0.01);
    deadzone_->setDecimals(2);
    deadzone_->setValue(shaping.deadzone);
    deadzone_->setToolTip(tr("Deflection (fraction of full travel) that still counts as centred"));
    expo_ = new QDoubleSpinBox(this);
    expo_->setRange(0.0, 1.0);
    expo_->setSingleStep(0.05);
    expo_->setDecimals(2);
    expo_->setValue(shaping.expo);
    expo_->setToolTip(tr("0 = linear, 1 = cubic: finer control near the centre"));
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* form = new QFormLayout(this);
    form->addRow(tr("Controller"), new QLabel(state, this));
    form->addRow(tr("Deadzone"), deadzone_);
    form->addRow(tr("Expo"), expo_);
    form->addRow(buttons);
}

StickShapingConfig GamepadSettingsDialog::shaping() const {
    return StickShapingConfig{deadzone_->value(), expo_->value()};
}

}  // namespace kestrel::station
