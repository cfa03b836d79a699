// TelemetryPanel: the latest TEL as plain numbers (t, position, attitude, target, mode, battery)
// and the TEL rate measured over the last second. Plain labels on purpose: the instruments
// (horizon, height slider, lights, map) show the same values graphically. Retranslates itself on
// QEvent::LanguageChange. GUI thread only.
#pragma once

#include <QElapsedTimer>
#include <QWidget>

#include <deque>

#include "kestrel/protocol/telemetry.h"

class QLabel;

namespace kestrel::station {

class TelemetryPanel : public QWidget {
    Q_OBJECT
  public:
    explicit TelemetryPanel(QWidget* parent = nullptr);

    void setTelemetry(const rllc::Telemetry& tel);
    void clear();                                  // no telemetry (disconnected)
    double rateHz() const;                         // TEL lines received in the last second
    QString valueText(const QString& name) const;  // a value label's text, for tests

  protected:
    void changeEvent(QEvent* event) override;

  private:
    QLabel* value(const QString& name);
    void retranslateUi();

    std::vector<QLabel*> labels_;
    QElapsedTimer clock_;
    std::deque<qint64> arrivals_ms_;
    std::vector<std::pair<QString, QLabel*>> values_;
};

}  // namespace kestrel::station
