// FlightLogMenu: the station's "Flight logs" menu — black-box logs (protocol/BLACKBOX.md):
//   Download…                     LogChooserDialog: the vehicle's logs, the last flight's
//                                 preselected; LogDownload over the link (resumable, verified)
//   Replay a log…                 a second station window on the log (`--replay LOG`)
//   Mission report from a log…    mission_report.h, like `kestrel-station --report LOG -o DIR`
// Results go to done() (the window puts them in the message log).
// GUI thread only. The report is written synchronously (about 2 s for a 90 s flight), with a
// busy cursor.
#pragma once

#include <QObject>
#include <QPointer>
#include <QString>

class QAction;
class QMenu;
class QWidget;

namespace kestrel::station {

class Link;
class LogChooserDialog;
class LogDownload;

class FlightLogMenu : public QObject {
    Q_OBJECT
  public:
    // `link`: the live link logs are downloaded over (nullptr: no download).
    FlightLogMenu(QWidget* window, Link* link);

    QMenu* menu() const { return menu_; }
    // Writes the report of `log` into `dir`; emits done(). Returns false on failure (also emitted).
    bool writeReport(const QString& log, const QString& dir);
    void retranslateUi();

  signals:
    // ok: the report's folder and a one-line summary; !ok: why it failed.
    void done(bool ok, const QString& text);

  private:
    // A .kbb file chosen by the user, starting in the last folder used (remembered); "" if none.
    QString chooseLog(const QString& title);
    void chooseAndWriteReport();
    void chooseAndReplay();
    void chooseAndDownload();

    QWidget* window_;
    Link* link_;
    LogDownload* download_ = nullptr;
    QPointer<LogChooserDialog> chooser_;  // the open chooser (deletes itself on close)
    QMenu* menu_;
    QAction* download_action_;
    QAction* replay_action_;
    QAction* report_action_;
};

}  // namespace kestrel::station
