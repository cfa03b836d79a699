#include "kestrel/station/telemetry_panel.h"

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
    const std::pair<const char*, QString> rows[] = {
        {"t", tr("Time [s]")},
        {"xyz", tr("Position x y z [m]")},
        {"rpy", tr("Roll pitch yaw [°]")},
        {"target", tr("Target x y z [m]")},
        {"mode", tr("Mode")},
        {"battery", tr("Battery [%]")},
        {"rate", tr("TEL rate [Hz]")},
    };
    for (const auto& [name, label] : rows) {
        auto* v = new QLabel(this);
        v->setTextInteractionFlags(Qt::TextSelectableByMouse);
        form->addRow(label, v);
        values_.emplace_back(QString::fromLatin1(name), v);
    }
    clock_.start();
    clear();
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
