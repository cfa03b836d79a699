#include "kestrel/station/flight_log_menu.h"

#include <QAction>
#include <QApplication>
#include <QDesktopServices>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>
#include <QSettings>
#include <QUrl>
#include <QWidget>

#include "kestrel/station/flight_log_analysis.h"
#include "kestrel/station/mission_report.h"

namespace kestrel::station {

FlightLogMenu::FlightLogMenu(QWidget* window)
    : QObject(window), window_(window), menu_(new QMenu(window)) {
    report_action_ = menu_->addAction(QString(), this, &FlightLogMenu::chooseAndWriteReport);
    retranslateUi();
}

void FlightLogMenu::retranslateUi() {
    menu_->setTitle(tr("&Flight logs"));
    report_action_->setText(tr("Mission &report from a log…"));
    report_action_->setToolTip(
        tr("Figures, PDF and the Table 7.1 summary of a black-box log (.kbb)"));
}

bool FlightLogMenu::writeReport(const QString& log, const QString& dir) {
    QApplication::setOverrideCursor(Qt::WaitCursor);
    std::string error;
    const std::optional<FlightAnalysis> a =
        analyseFlightLog(log.toStdString(), AnalysisOptions{}, &error);
    QString write_error;
    const bool ok = a && writeMissionReport(*a, dir, ReportOptions{}, nullptr, &write_error);
    QApplication::restoreOverrideCursor();
    if (!a) {
        emit done(false, tr("mission report: %1").arg(QString::fromStdString(error)));
        return false;
    }
    if (!ok) {
        emit done(false, tr("mission report: %1").arg(write_error));
        return false;
    }
    const FlightSummary& s = a->summary;
    emit done(true, tr("mission report of %1 written to %2 (flight %3 s, RMSE from target %4 m)")
                        .arg(QString::fromStdString(s.log_name), dir)
                        .arg(s.flight_time_s, 0, 'f', 1)
                        .arg(s.rmse_target_m, 0, 'f', 2));
    return true;
}

void FlightLogMenu::chooseAndWriteReport() {
    QSettings settings;
    const QString start =
        settings
            .value(QStringLiteral("logs/lastFolder"),
                   QDir::homePath() + QStringLiteral("/.local/share/kestrel/blackbox"))
            .toString();
    const QString log = QFileDialog::getOpenFileName(window_, tr("Open a flight log"), start,
                                                     tr("Kestrel flight logs (*.kbb)"));
    if (log.isEmpty()) return;
    settings.setValue(QStringLiteral("logs/lastFolder"), QFileInfo(log).absolutePath());
    const QString suggested = QFileInfo(log).absolutePath() + QLatin1Char('/') +
                              QFileInfo(log).completeBaseName() + QStringLiteral("-report");
    const QString dir =
        QFileDialog::getSaveFileName(window_, tr("Folder for the report"), suggested, QString(),
                                     nullptr, QFileDialog::ShowDirsOnly);
    if (dir.isEmpty()) return;
    if (writeReport(log, dir) &&
        QMessageBox::question(window_, tr("Mission report"),
                              tr("The report is in %1. Open the folder?").arg(dir)) ==
            QMessageBox::Yes)
        QDesktopServices::openUrl(QUrl::fromLocalFile(dir));
}

}  // namespace kestrel::station
