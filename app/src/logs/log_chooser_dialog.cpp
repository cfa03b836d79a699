#include "kestrel/station/logs/log_chooser_dialog.h"

#include <QDateTime>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QProgressBar>
#include <QPushButton>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <cmath>

#include "kestrel/station/logs/log_download.h"

namespace kestrel::station {
namespace {

constexpr int kNameRole = Qt::UserRole;  // the log's base name, on the Name column

QString seconds(double s) {
    if (s < 60) return LogChooserDialog::tr("%1 s").arg(s, 0, 'f', 1);
    const int whole = static_cast<int>(std::lround(s));
    return LogChooserDialog::tr("%1 min %2 s").arg(whole / 60).arg(whole % 60);
}

}  // namespace

LogChooserDialog::LogChooserDialog(LogDownload& download, const QString& folder, QWidget* parent)
    : QDialog(parent),
      download_(download),
      status_(new QLabel(this)),
      table_(new QTreeWidget(this)),
      folder_(new QLineEdit(folder, this)),
      browse_(new QPushButton(this)),
      bar_(new QProgressBar(this)),
      refresh_(new QPushButton(this)),
      download_button_(new QPushButton(this)),
      cancel_(new QPushButton(this)),
      close_(new QPushButton(this)) {
    table_->setColumnCount(ColumnCount);
    table_->setRootIsDecorated(false);
    table_->setUniformRowHeights(true);
    table_->setSelectionMode(QAbstractItemView::ExtendedSelection);
    table_->header()->setStretchLastSection(true);
    status_->setWordWrap(true);
    bar_->setRange(0, 1);
    bar_->setValue(0);

    auto* folder_row = new QHBoxLayout;
    folder_row->addWidget(folder_, 1);
    folder_row->addWidget(browse_);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(refresh_);
    buttons->addStretch(1);
    buttons->addWidget(download_button_);
    buttons->addWidget(cancel_);
    buttons->addWidget(close_);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(status_);
    layout->addWidget(table_, 1);
    layout->addLayout(folder_row);
    layout->addWidget(bar_);
    layout->addLayout(buttons);
    resize(900, 380);

    connect(refresh_, &QPushButton::clicked, this, &LogChooserDialog::refresh);
    connect(download_button_, &QPushButton::clicked, this, &LogChooserDialog::downloadChecked);
    connect(cancel_, &QPushButton::clicked, &download_, &LogDownload::cancel);
    connect(close_, &QPushButton::clicked, this, &QDialog::close);
    connect(browse_, &QPushButton::clicked, this, &LogChooserDialog::browse);
    // Space toggles the selected rows' check boxes (several at once).
    connect(table_, &QTreeWidget::itemActivated, this, [](QTreeWidgetItem* item, int) {
        item->setCheckState(Name,
                            item->checkState(Name) == Qt::Checked ? Qt::Unchecked : Qt::Checked);
    });

    connect(&download_, &LogDownload::listed, this, [this](const std::vector<RemoteLog>& logs) {
        setBusy(false);
        fill(logs);
    });
    connect(&download_, &LogDownload::overallProgress, this, [this](qint64 bytes, qint64 total) {
        // QProgressBar is int: KiB keeps a multi-GB selection in range.
        bar_->setRange(0, static_cast<int>(std::max<qint64>(1, total / 1024)));
        bar_->setValue(static_cast<int>(bytes / 1024));
    });
    connect(&download_, &LogDownload::progress, this,
            [this](const QString& file, qint64 bytes, qint64 total) {
                status_->setText(tr("Downloading %1: %2 of %3")
                                     .arg(file, QLocale().formattedDataSize(bytes),
                                          QLocale().formattedDataSize(total)));
            });
    connect(&download_, &LogDownload::finished, this, [this](const QStringList& paths) {
        setBusy(false);
        status_->setText(tr("Downloaded and verified (SHA-256): %1").arg(paths.join(tr(", "))));
    });
    connect(&download_, &LogDownload::failed, this, [this](const QString& reason) {
        setBusy(false);
        status_->setText(tr("Failed: %1").arg(reason));
    });
    retranslateUi();
    setBusy(false);
    refresh();
}

void LogChooserDialog::retranslateUi() {
    setWindowTitle(tr("Download flight logs"));
    table_->setHeaderLabels(
        {tr("Log"), tr("Started"), tr("Duration"), tr("Size"), tr("State"), tr("Flight")});
    folder_->setPlaceholderText(tr("Folder to download into"));
    browse_->setText(tr("&Browse…"));
    refresh_->setText(tr("&Refresh"));
    download_button_->setText(tr("&Download"));
    cancel_->setText(tr("&Cancel"));
    close_->setText(tr("C&lose"));
}

void LogChooserDialog::setBusy(bool busy) {
    refresh_->setEnabled(!busy);
    download_button_->setEnabled(!busy);
    cancel_->setEnabled(busy);
    table_->setEnabled(!busy);
}

bool LogChooserDialog::refresh() {
    if (!download_.list()) {
        status_->setText(download_.busy() ? tr("A log download is running.")
                                          : tr("Not connected to a vehicle."));
        return false;
    }
    setBusy(true);
    status_->setText(tr("Asking the vehicle for its logs…"));
    return true;
}

void LogChooserDialog::fill(const std::vector<RemoteLog>& logs) {
    table_->clear();
    const auto pick = preselectLog(logs);
    QTreeWidgetItem* picked = nullptr;
    for (std::size_t i = logs.size(); i-- > 0;) {  // newest first
        const RemoteLog& log = logs[i];
        auto* item = new QTreeWidgetItem(table_);
        const QString name = QString::fromStdString(log.name);
        item->setText(Name, name);
        item->setData(Name, kNameRole, name);
        item->setText(Start, startText(log));
        item->setText(Duration, durationText(log));
        item->setText(Size, QLocale().formattedDataSize(static_cast<qint64>(log.size())));
        item->setText(State, log.recording ? tr("recording") : tr("done"));
        item->setText(Flight, flightText(log));
        item->setFlags(log.complete() ? item->flags() | Qt::ItemIsUserCheckable
                                      : item->flags() & ~Qt::ItemIsEnabled);
        item->setCheckState(Name, pick == i ? Qt::Checked : Qt::Unchecked);
        if (pick == i) picked = item;
    }
    for (int c = 0; c < ColumnCount - 1; ++c)
        table_->resizeColumnToContents(c);
    if (picked) {
        table_->setCurrentItem(picked);
        table_->scrollToItem(picked);
        status_->setText(tr("%n log(s) on the vehicle. The most recent flight's log is checked.",
                            nullptr, static_cast<int>(logs.size())));
    } else if (logs.empty()) {
        status_->setText(tr("The vehicle has no flight log."));
    } else {
        status_->setText(
            tr("%n log(s) on the vehicle; none is known to hold a flight: check the "
               "ones to download.",
               nullptr, static_cast<int>(logs.size())));
    }
}

QStringList LogChooserDialog::checkedLogs() const {
    QStringList out;
    for (int i = table_->topLevelItemCount(); i-- > 0;) {  // rows are newest first
        const QTreeWidgetItem* item = table_->topLevelItem(i);
        if (item->checkState(Name) == Qt::Checked) out << item->data(Name, kNameRole).toString();
    }
    return out;
}

void LogChooserDialog::setChecked(const QString& name, bool checked) {
    for (int i = 0; i < table_->topLevelItemCount(); ++i) {
        QTreeWidgetItem* item = table_->topLevelItem(i);
        if (item->data(Name, kNameRole).toString() == name)
            item->setCheckState(Name, checked ? Qt::Checked : Qt::Unchecked);
    }
}

QString LogChooserDialog::folder() const {
    return folder_->text().trimmed();
}

void LogChooserDialog::setFolder(const QString& folder) {
    folder_->setText(folder);
}

QString LogChooserDialog::statusText() const {
    return status_->text();
}

void LogChooserDialog::browse() {
    const QString dir =
        QFileDialog::getExistingDirectory(this, tr("Download the flight logs into"), folder());
    if (!dir.isEmpty()) folder_->setText(dir);
}

bool LogChooserDialog::downloadChecked() {
    const QStringList names = checkedLogs();
    if (names.isEmpty()) {
        status_->setText(tr("Check at least one log to download."));
        return false;
    }
    if (folder().isEmpty()) {
        status_->setText(tr("Choose a folder to download into."));
        return false;
    }
    const QString before = status_->text();
    if (!download_.download(folder(), names)) {
        // A folder that cannot be created was reported by failed() already.
        if (download_.busy())
            status_->setText(tr("A log download is running."));
        else if (status_->text() == before)
            status_->setText(tr("Not connected to a vehicle."));
        return false;
    }
    emit folderChosen(folder());
    setBusy(true);
    bar_->setRange(0, 1);
    bar_->setValue(0);
    status_->setText(tr("Downloading %n log(s)…", nullptr, static_cast<int>(names.size())));
    return true;
}

QString LogChooserDialog::startText(const RemoteLog& log) {
    if (!std::isfinite(log.start_unix)) return tr("not known");
    return QDateTime::fromMSecsSinceEpoch(static_cast<qint64>(std::llround(log.start_unix * 1e3)))
        .toLocalTime()
        .toString(QStringLiteral("yyyy-MM-dd HH:mm:ss"));
}

QString LogChooserDialog::durationText(const RemoteLog& log) {
    if (!std::isfinite(log.duration_s)) return tr("not known");
    return log.recording ? tr("%1 so far").arg(seconds(log.duration_s)) : seconds(log.duration_s);
}

QString LogChooserDialog::flightText(const RemoteLog& log) {
    if (!log.flight) return tr("not known (the vehicle does not say)");
    if (!*log.flight) return tr("no flight (on the ground only)");
    const QString takeoff = std::isfinite(log.takeoff_t) ? seconds(log.takeoff_t) : tr("?");
    const QString airborne = std::isfinite(log.airborne_s) ? seconds(log.airborne_s) : tr("?");
    QString text =
        log.in_flight == true
            ? tr("in flight now: take-off at %1, %2 airborne so far").arg(takeoff, airborne)
            : tr("flight: take-off at %1, %2 airborne").arg(takeoff, airborne);
    if (log.takeoffs > 1) text += tr(" (%n take-offs)", nullptr, log.takeoffs);
    return text;
}

}  // namespace kestrel::station
