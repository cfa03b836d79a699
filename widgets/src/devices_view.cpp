#include "kestrel/widgets/devices_view.h"

#include <QEvent>
#include <QHeaderView>
#include <QLabel>
#include <QTableView>
#include <QVBoxLayout>

#include "kestrel/widgets/device_table_model.h"

namespace kestrel::widgets {

namespace {

QString colouredStyle(const QColor& c) {
    return c.isValid() ? QStringLiteral("color: %1;").arg(c.name()) : QString();
}

}  // namespace

DevicesView::DevicesView(QWidget* parent) : QWidget(parent) {
    model_ = new DeviceTableModel(this);
    status_ = new QLabel(this);
    status_->setObjectName(QStringLiteral("devicesStatus"));
    status_->setWordWrap(true);
    table_ = new QTableView(this);
    table_->setObjectName(QStringLiteral("devicesTable"));
    table_->setModel(model_);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->verticalHeader()->hide();
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->setWordWrap(false);
    hint_ = new QLabel(this);
    hint_->setObjectName(QStringLiteral("devicesHint"));
    hint_->setWordWrap(true);
    hint_->setAlignment(Qt::AlignCenter);
    actuator_ = new QLabel(this);
    actuator_->setObjectName(QStringLiteral("devicesActuator"));
    actuator_->setWordWrap(true);

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addWidget(status_);
    layout->addWidget(table_, 1);
    layout->addWidget(hint_);
    layout->addWidget(actuator_);

    connect(model_, &DeviceTableModel::summaryChanged, this, &DevicesView::refresh);
    connect(model_, &QAbstractItemModel::modelReset, this, [this] {
        refresh();
        // New devices: fit the columns once, not at every refresh (the operator may resize).
        table_->resizeColumnsToContents();
    });
    refresh();
}

QString DevicesView::statusText() const {
    return status_->text();
}

QString DevicesView::hintText() const {
    return hint_->isHidden() ? QString() : hint_->text();
}

QString DevicesView::actuatorText() const {
    return actuator_->isHidden() ? QString() : actuator_->text();
}

bool DevicesView::hintVisible() const {
    return !hint_->isHidden();
}

void DevicesView::refresh() {
    const int n = model_->rowCount();
    const bool live = model_->freshness() == DeviceFreshness::Live;
    QString status;
    QColor status_colour;
    switch (model_->freshness()) {
        case DeviceFreshness::Live:
            status = tr("%n device(s), updated every second while this panel is open", nullptr, n);
            break;
        case DeviceFreshness::Waiting:
            status = tr("Waiting for the vehicle's report…");
            status_colour = QColor::fromRgba(kDeviceGreyColour);
            break;
        case DeviceFreshness::Stale:
            status = tr("No report for %1 s: the values shown are old").arg(model_->ageMs() / 1000);
            status_colour = QColor::fromRgba(kDeviceAmberColour);
            break;
        case DeviceFreshness::Disconnected:
            status = n > 0 ? tr("Not connected: the values shown are from the last connection")
                           : tr("Not connected");
            status_colour = QColor::fromRgba(kDeviceGreyColour);
            break;
    }
    if (!model_->note().isEmpty()) {
        status += QStringLiteral(" — ") + model_->note();
        status_colour = QColor::fromRgba(kDeviceAmberColour);
    }
    status_->setText(status);
    status_->setStyleSheet(colouredStyle(status_colour));

    const bool empty_live = live && n == 0;
    hint_->setText(empty_live ? tr("No devices: this vehicle reports none. The simulator in "
                                   "process (kestrel-onboard --sim) has no device components.")
                              : QString());
    hint_->setVisible(empty_live);

    const std::optional<ActuatorInfo>& a = model_->actuator();
    if (!a) {
        actuator_->clear();
        actuator_->hide();
        return;
    }
    QString text = tr("Actuator %1: %2")
                       .arg(a->name.isEmpty() ? tr("(unnamed)") : a->name,
                            a->state.isEmpty() ? tr("(no state)") : a->state);
    if (!a->detail.isEmpty()) text += QStringLiteral(" — ") + a->detail;
    actuator_->setText(text);
    actuator_->setStyleSheet(colouredStyle(live ? DeviceTableModel::stateColour(a->state)
                                                : QColor::fromRgba(kDeviceGreyColour)));
    actuator_->show();
}

void DevicesView::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        model_->retranslate();
        refresh();
    }
    QWidget::changeEvent(event);
}

}  // namespace kestrel::widgets
