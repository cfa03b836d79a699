#include "kestrel/station/pilot/telemetry_panel.h"

#include <QEvent>
#include <QFormLayout>
#include <QLabel>

namespace kestrel::station {

namespace {
QString num(double v, int decimals) {
    return QString::number(v, 'f', decimals);
}
}  // namespace

TelemetryPanel::TelemetryPanel(QWidget* parent) : QWidget(parent) {
    auto* form = new QFormLayout(this);
    const char* names[] = {"t", "xyz", "rpy", "target", "mode", "battery", "rate"};
    for (const char* name : names) {
        auto* label = new QLabel(this);
        auto* v = new QLabel(this);
        v->setTextInteractionFlags(Qt::TextSelectableByMouse);
        form->addRow(label, v);
        labels_.push_back(label);
        values_.emplace_back(QString::fromLatin1(name), v);
    }
    clock_.start();
    retranslateUi();
    clear();
}

void TelemetryPanel::retranslateUi() {
    const QString texts[] = {
        tr("Time [s]"), tr("Position x y z [m]"), tr("Roll pitch yaw [°]"), tr("Target x y z [m]"),
        tr("Mode"),     tr("Battery [%]"),        tr("TEL rate [Hz]")};
    for (std::size_t i = 0; i < labels_.size(); ++i)
        labels_[i]->setText(texts[i]);
}

void TelemetryPanel::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslateUi();
    QWidget::changeEvent(event);
}

QLabel* TelemetryPanel::value(const QString& name) {
    for (auto& [n, label] : values_) {
        if (n == name) return label;
    }
    return nullptr;
}

QString TelemetryPanel::valueText(const QString& name) const {
    for (const auto& [n, label] : values_) {
        if (n == name) return label->text();
    }
    return {};
}

void TelemetryPanel::setTelemetry(const rllc::Telemetry& tel) {
    const qint64 now = clock_.elapsed();
    arrivals_ms_.push_back(now);
    while (!arrivals_ms_.empty() && arrivals_ms_.front() <= now - 1000)
        arrivals_ms_.pop_front();
    value(QStringLiteral("t"))->setText(num(tel.t, 2));
    value(QStringLiteral("xyz"))
        ->setText(QStringLiteral("%1  %2  %3").arg(num(tel.x, 2), num(tel.y, 2), num(tel.z, 2)));
    value(QStringLiteral("rpy"))
        ->setText(
            QStringLiteral("%1  %2  %3").arg(num(tel.roll, 1), num(tel.pitch, 1), num(tel.yaw, 1)));
    value(QStringLiteral("target"))
        ->setText(QStringLiteral("%1  %2  %3").arg(num(tel.tx, 2), num(tel.ty, 2), num(tel.tz, 2)));
    value(QStringLiteral("mode"))->setText(QString::fromStdString(tel.mode));
    value(QStringLiteral("battery"))->setText(num(tel.battery, 0));
    value(QStringLiteral("rate"))->setText(num(rateHz(), 0));
}

double TelemetryPanel::rateHz() const {
    return static_cast<double>(arrivals_ms_.size());
}

void TelemetryPanel::clear() {
    arrivals_ms_.clear();
    for (auto& [n, label] : values_)
        label->setText(QStringLiteral("—"));
}

}  // namespace kestrel::station
