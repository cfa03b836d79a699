#include "kestrel/station/pilot/control_panel.h"

#include <QAction>
#include <QGridLayout>
#include <QToolButton>

namespace kestrel::station {

ControlPanel::ControlPanel(StationControls& controls, QWidget* parent) : QWidget(parent) {
    auto* grid = new QGridLayout(this);
    grid->setContentsMargins(0, 0, 0, 0);
    // Row, column: take-off/land/hold on top, turning and height below, modes and stop last.
    const struct {
        StationControls::Id id;
        int row, column, span;
    } cells[] = {
        {StationControls::TakeOff, 0, 0, 1},       {StationControls::Land, 0, 1, 1},
        {StationControls::Hold, 0, 2, 1},          {StationControls::RotateLeft, 1, 0, 1},
        {StationControls::RotateRight, 1, 1, 1},   {StationControls::HeightUp, 2, 0, 1},
        {StationControls::HeightDown, 2, 1, 1},    {StationControls::VelocityMode, 1, 2, 1},
        {StationControls::EmergencyStop, 3, 0, 3},
    };
    for (const auto& c : cells) {
        auto* b = new QToolButton(this);
        b->setDefaultAction(controls.action(c.id));
        b->setToolButtonStyle(Qt::ToolButtonTextOnly);
        b->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
        // A focused button would swallow the shortcuts' letter keys: clicks only.
        b->setFocusPolicy(Qt::NoFocus);
        grid->addWidget(b, c.row, c.column, 1, c.span);
        buttons_[static_cast<std::size_t>(c.id)] = b;
    }
    grid->setRowStretch(4, 1);
    connect(&controls.estop(), &EstopGuard::armedChanged, this, &ControlPanel::styleEstop);
    styleEstop(false);
}

void ControlPanel::styleEstop(bool armed) {
    button(StationControls::EmergencyStop)
        ->setStyleSheet(armed ? QStringLiteral("QToolButton { background: #ff2020; color: white; "
                                               "font-weight: bold; padding: 6px; }")
                              : QStringLiteral("QToolButton { background: #a00000; color: white; "
                                               "font-weight: bold; padding: 6px; }"));
}

}  // namespace kestrel::station
