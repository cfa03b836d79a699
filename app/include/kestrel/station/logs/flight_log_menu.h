// FlightLogMenu: the station's "Flight logs" menu — black-box logs (protocol/BLACKBOX.md):
//   Download…                     LogChooserDialog: the vehicle's logs, the last flight's
//                                 preselected; LogDownload over the link (resumable, verified)
//   Replay a log…                 a second station window on the log (`--replay LOG`)
//   Mission report from a log…    mission_report.h, like `kestrel-station --report LOG -o DIR`
// Results go to done() (the window puts them in the message log).
// GUI thread only. The log is analysed synchronously (about 2 s for a 90 s flight), with a busy
// cursor; a flight with dose readings then has its radiation sources estimated as --report does
// (`kestrel-tool dose-sources LOG --json`, dose_sources_result.h) — in a ToolJob, the window
// responsive for the fit's seconds — and the report is written when it ends (without the
// sources, and saying why, when the tool is missing or fails).
#pragma once

#include <QObject>
#include <QPointer>
#include <QString>
#include <memory>
#include <optional>

#include "kestrel/station/logs/dose_sources_result.h"

class QAction;
class QMenu;
class QWidget;

namespace kestrel::station {

struct FlightAnalysis;
class Link;
class LogChooserDialog;
class LogDownload;
class ToolJob;

class FlightLogMenu : public QObject {
    Q_OBJECT
  public:
    // `link`: the live link logs are downloaded over (nullptr: no download).
    FlightLogMenu(QWidget* window, Link* link);
    ~FlightLogMenu() override;

    QMenu* menu() const { return menu_; }
    // Writes the report of `log` into `dir`; emits done() when it is written (at once without
    // dose readings, after the sources' estimate with them). Returns false on a failure found at
    // once (also emitted): the log unreadable, a report still being written.
    bool writeReport(const QString& log, const QString& dir);
    bool reportRunning() const;
    void setToolPath(const QString& path) { tool_path_ = path; }  // kestrel-tool
    void retranslateUi();

  signals:
    // ok: the report's folder and a one-line summary; !ok: why it failed.
    void done(bool ok, const QString& text);

  private:
    // Writes the pending report (with `sources` when estimated) and emits done().
    bool finishReport(const std::optional<DoseSourcesResult>& sources);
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
    ToolJob* job_;
    QString tool_path_;
    std::unique_ptr<FlightAnalysis> pending_;  // the report waiting for its sources
    QString pending_dir_;
    bool ask_open_ = false;  // the menu's report: offer to open its folder once written
};

}  // namespace kestrel::station
