// FlightLogMenu: the station's "Flight logs" menu — what the operator or inspector does with a
// black-box log file (protocol/BLACKBOX.md) after a flight. Today: write its mission report
// (mission_report.h), like `kestrel-station --report LOG -o DIR`, with the result in the message
// log and the folder opened on request.
// GUI thread only. The report is written synchronously (about 2 s for a 90 s flight), with a
// busy cursor.
#pragma once

#include <QObject>
#include <QString>

class QAction;
class QMenu;
class QWidget;

namespace kestrel::station {

class FlightLogMenu : public QObject {
    Q_OBJECT
  public:
    explicit FlightLogMenu(QWidget* window);

    QMenu* menu() const { return menu_; }
    // Writes the report of `log` into `dir`; emits done(). Returns false on failure (also emitted).
    bool writeReport(const QString& log, const QString& dir);
    void retranslateUi();

  signals:
    // ok: the report's folder and a one-line summary; !ok: why it failed.
    void done(bool ok, const QString& text);

  private:
    void chooseAndWriteReport();

    QWidget* window_;
    QMenu* menu_;
    QAction* report_action_;
};

}  // namespace kestrel::station
