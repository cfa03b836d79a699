// MainWindow: the station's window (seed Fig. 5.17 layout). Upper half: connection indicator and
// the telemetry panel; lower half: message log and RLLC console side by side in a splitter.
// It shows what the Link reports and sends what the operator types over it verbatim; it does not
// own the Link. Geometry, splitter state and the last connect address persist in QSettings.
// GUI thread only.
#pragma once

#include <QMainWindow>

#include "kestrel/station/link.h"

class QLabel;
class QSplitter;

namespace kestrel::widgets {
class ConnectionIndicator;
class MessageLogView;
class RllcConsole;
}  // namespace kestrel::widgets

namespace kestrel::station {

class TelemetryPanel;

class MainWindow : public QMainWindow {
    Q_OBJECT
  public:
    explicit MainWindow(Link& link, QWidget* parent = nullptr);
    ~MainWindow() override;

    widgets::RllcConsole* console() const { return console_; }
    widgets::MessageLogView* messageLog() const { return log_; }
    widgets::ConnectionIndicator* indicator() const { return indicator_; }
    TelemetryPanel* telemetry() const { return telemetry_; }

    // A station-side event for the message log (source "Station").
    void report(rllc::Level level, const QString& text);

    // Client→server verbs of the protocol, after login (what the console completes).
    static QStringList consoleVerbs();

  protected:
    void closeEvent(QCloseEvent* event) override;

  private:
    void onStatus(const LinkStatus& status);
    void onCommand(const QString& command);
    void connectDialog();
    void updateTitle();

    Link& link_;
    std::optional<rllc::Role> role_;
    widgets::ConnectionIndicator* indicator_ = nullptr;
    TelemetryPanel* telemetry_ = nullptr;
    widgets::MessageLogView* log_ = nullptr;
    widgets::RllcConsole* console_ = nullptr;
    QSplitter* vertical_ = nullptr;
    QSplitter* lower_ = nullptr;
    QLabel* status_label_ = nullptr;
};

}  // namespace kestrel::station
