// LogChooserDialog: Flight logs ▸ Download… — the vehicle's black-box logs in a table (modelled
// on QGroundControl's Log Download page), one row per log, newest first: name, start time,
// duration, size, state (done / recording) and whether it holds a flight (take-off time, time
// airborne), as the daemon's recorder says (LOGFILE facts, protocol/RLLC.md §5.8). The most recent
// log that holds a flight is checked when the list arrives (preselectLog: after a landing that is
// the flight's log, not the next flight's pre-flight log). The operator checks one or several
// and downloads them into a folder (resumable, SHA-256 verified: LogDownload) with a progress bar
// and Cancel; Refresh asks again.
//
// It drives the LogDownload it is given (not owned; the menu's, whose finished/failed signals the
// window reports) and never blocks: list and download run on the event loop. GUI thread only.
#pragma once

#include <QDialog>
#include <QString>
#include <QStringList>

#include <vector>

#include "kestrel/station/logs/log_catalog.h"

class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QTreeWidget;

namespace kestrel::station {

class LogDownload;

class LogChooserDialog : public QDialog {
    Q_OBJECT
  public:
    enum Column { Name, Start, Duration, Size, State, Flight, ColumnCount };

    LogChooserDialog(LogDownload& download, const QString& folder, QWidget* parent = nullptr);

    // Asks the daemon for its list again (also done by the constructor). False when the download
    // is busy or the link is down (the status line says so).
    bool refresh();
    // Downloads the checked logs into folder(); what the Download button does. False (status
    // says why) when none is checked, no folder is set, or the download cannot start.
    bool downloadChecked();

    QStringList checkedLogs() const;  // base names, the daemon's order (oldest first)
    void setChecked(const QString& name, bool checked);
    QString folder() const;
    void setFolder(const QString& folder);
    QTreeWidget* table() const { return table_; }
    QString statusText() const;

    // The row texts, for a log as listed.
    static QString startText(const RemoteLog& log);
    static QString durationText(const RemoteLog& log);
    static QString flightText(const RemoteLog& log);

  signals:
    void folderChosen(const QString& folder);  // a download started into it (to remember)

  private:
    void fill(const std::vector<RemoteLog>& logs);
    void setBusy(bool busy);
    void browse();
    void retranslateUi();

    LogDownload& download_;
    QLabel* status_;
    QTreeWidget* table_;
    QLineEdit* folder_;
    QPushButton* browse_;
    QProgressBar* bar_;
    QPushButton* refresh_;
    QPushButton* download_button_;
    QPushButton* cancel_;
    QPushButton* close_;
};

}  // namespace kestrel::station
