#include "kestrel/station/logs/flight_log_menu.h"

#include <QAction>
#include <QApplication>
#include <QDesktopServices>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>
#include <QPointer>
#include <QSettings>
#include <QUrl>
#include <QWidget>
#include <utility>

#include <QCoreApplication>
#include <QProcess>
#include <QStandardPaths>

#include "kestrel/station/inspector/tool_job.h"
#include "kestrel/station/link/link.h"
#include "kestrel/station/link/replay_link.h"
#include "kestrel/station/logs/flight_log_analysis.h"
#include "kestrel/station/logs/log_chooser_dialog.h"
#include "kestrel/station/logs/log_download.h"
#include "kestrel/station/logs/mission_report.h"

namespace kestrel::station {

FlightLogMenu::FlightLogMenu(QWidget* window, Link* link)
    : QObject(window),
      window_(window),
      link_(link),
      menu_(new QMenu(window)),
      job_(new ToolJob(this)),
      tool_path_(ToolJob::defaultToolPath()) {
    connect(job_, &ToolJob::finished, this, [this] {
        QString error;
        auto parsed = parseDoseSourcesJson(job_->output().toUtf8(), &error);
        DoseSourcesResult r;
        if (parsed)
            r = std::move(*parsed);
        else
            r.reason =
                QStringLiteral("kestrel-tool dose-sources: unreadable output (%1)").arg(error);
        finishReport(r);
    });
    connect(job_, &ToolJob::failed, this, [this](const QString& why) {
        DoseSourcesResult r;
        r.reason = why;  // the report says the sources were not estimated, and why
        finishReport(r);
    });
    download_action_ = menu_->addAction(QString(), this, &FlightLogMenu::chooseAndDownload);
    // A replay window has no vehicle to download from.
    download_action_->setEnabled(link_ != nullptr && !qobject_cast<ReplayLink*>(link_));
    replay_action_ = menu_->addAction(QString(), this, &FlightLogMenu::chooseAndReplay);
    report_action_ = menu_->addAction(QString(), this, &FlightLogMenu::chooseAndWriteReport);
    if (link_) {
        download_ = new LogDownload(*link_, this);
        connect(download_, &LogDownload::logFinished, this, [this](const QString& path) {
            emit done(true, tr("flight log downloaded and verified: %1").arg(path));
        });
        connect(download_, &LogDownload::failed, this, [this](const QString& reason) {
            emit done(false, tr("log download failed: %1").arg(reason));
        });
    }
    retranslateUi();
}

void FlightLogMenu::chooseAndDownload() {
    if (!download_) return;
    if (qobject_cast<ReplayLink*>(link_)) {
        emit done(false, tr("log download: this window replays a log; there is no vehicle"));
        return;
    }
    if (chooser_) {  // one chooser: bring it back (it may be downloading)
        chooser_->show();
        chooser_->raise();
        chooser_->activateWindow();
        if (!download_->busy()) chooser_->refresh();
        return;
    }
    QSettings settings;
    const QString folder =
        settings
            .value(QStringLiteral("logs/downloadFolder"),
                   QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation) +
                       QStringLiteral("/kestrel-logs"))
            .toString();
    chooser_ = new LogChooserDialog(*download_, folder, window_);
    chooser_->setAttribute(Qt::WA_DeleteOnClose);
    connect(chooser_, &LogChooserDialog::folderChosen, this, [](const QString& dir) {
        QSettings().setValue(QStringLiteral("logs/downloadFolder"), dir);
    });
    // Closing the chooser stops a download in progress (it resumes from what is held).
    connect(chooser_, &QObject::destroyed, download_, &LogDownload::cancel);
    chooser_->show();
}

QString FlightLogMenu::chooseLog(const QString& title) {
    QSettings settings;
    const QString start =
        settings
            .value(QStringLiteral("logs/lastFolder"),
                   QDir::homePath() + QStringLiteral("/.local/share/kestrel/blackbox"))
            .toString();
    const QString log =
        QFileDialog::getOpenFileName(window_, title, start, tr("Kestrel flight logs (*.kbb)"));
    if (!log.isEmpty())
        settings.setValue(QStringLiteral("logs/lastFolder"), QFileInfo(log).absolutePath());
    return log;
}

void FlightLogMenu::chooseAndReplay() {
    const QString log = chooseLog(tr("Replay a flight log"));
    if (log.isEmpty()) return;
    // A window of its own, in its own process: the live window keeps its link and state.
    if (QProcess::startDetached(QCoreApplication::applicationFilePath(),
                                {QStringLiteral("--replay"), log}))
        emit done(true, tr("replaying %1 in a new window").arg(QFileInfo(log).fileName()));
    else
        emit done(false, tr("could not start the replay window"));
}

FlightLogMenu::~FlightLogMenu() = default;

void FlightLogMenu::retranslateUi() {
    menu_->setTitle(tr("&Flight logs"));
    download_action_->setText(tr("&Download…"));
    download_action_->setToolTip(
        tr("Choose the vehicle's black-box logs to fetch over RLLC (the last flight's is "
           "preselected; resumable, verified by SHA-256)"));
    replay_action_->setText(tr("Re&play a log…"));
    replay_action_->setToolTip(tr("Play a flight log through the station's window"));
    report_action_->setText(tr("Mission &report from a log…"));
    report_action_->setToolTip(
        tr("Figures, PDF and the Table 7.1 summary of a black-box log (.kbb)"));
}

bool FlightLogMenu::reportRunning() const {
    return pending_ != nullptr;
}

bool FlightLogMenu::writeReport(const QString& log, const QString& dir) {
    if (pending_) {
        emit done(false, tr("mission report: another report is still being written"));
        return false;
    }
    QApplication::setOverrideCursor(Qt::WaitCursor);
    std::string error;
    std::optional<FlightAnalysis> a =
        analyseFlightLog(log.toStdString(), AnalysisOptions{}, &error);
    QApplication::restoreOverrideCursor();
    if (!a) {
        emit done(false, tr("mission report: %1").arg(QString::fromStdString(error)));
        return false;
    }
    pending_ = std::make_unique<FlightAnalysis>(std::move(*a));
    pending_dir_ = dir;
    if (!pending_->summary.has_dose) return finishReport(std::nullopt);
    // On failure ToolJob emits failed() at once, which writes the report without the sources.
    job_->start(tool_path_, {QStringLiteral("dose-sources"), log, QStringLiteral("--json")});
    return true;
}

bool FlightLogMenu::finishReport(const std::optional<DoseSourcesResult>& sources) {
    ReportOptions options;
    options.dose_sources = sources;
    QString write_error;
    QApplication::setOverrideCursor(Qt::WaitCursor);
    const bool ok = writeMissionReport(*pending_, pending_dir_, options, nullptr, &write_error);
    QApplication::restoreOverrideCursor();
    const std::unique_ptr<FlightAnalysis> a = std::move(pending_);
    const QString dir = pending_dir_;
    const bool ask = std::exchange(ask_open_, false);
    if (!ok) {
        emit done(false, tr("mission report: %1").arg(write_error));
        return false;
    }
    const FlightSummary& s = a->summary;
    emit done(true, tr("mission report of %1 written to %2 (flight %3 s, RMSE from target %4 m)")
                        .arg(QString::fromStdString(s.log_name), dir)
                        .arg(s.flight_time_s, 0, 'f', 1)
                        .arg(s.rmse_target_m, 0, 'f', 2));
    if (ask && QMessageBox::question(window_, tr("Mission report"),
                                     tr("The report is in %1. Open the folder?").arg(dir)) ==
                   QMessageBox::Yes)
        QDesktopServices::openUrl(QUrl::fromLocalFile(dir));
    return true;
}

void FlightLogMenu::chooseAndWriteReport() {
    const QString log = chooseLog(tr("Open a flight log"));
    if (log.isEmpty()) return;
    const QString suggested = QFileInfo(log).absolutePath() + QLatin1Char('/') +
                              QFileInfo(log).completeBaseName() + QStringLiteral("-report");
    const QString dir =
        QFileDialog::getSaveFileName(window_, tr("Folder for the report"), suggested, QString(),
                                     nullptr, QFileDialog::ShowDirsOnly);
    if (dir.isEmpty()) return;
    ask_open_ = true;  // once it is written (finishReport)
    if (!writeReport(log, dir)) ask_open_ = false;
}

}  // namespace kestrel::station
