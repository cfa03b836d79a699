#include "kestrel/station/inspector/compare_window.h"

#include <QButtonGroup>
#include <QDir>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QRadioButton>
#include <QSaveFile>
#include <QSplitter>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTimer>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <set>

#include "kestrel/station/inspector/tool_job.h"
#include "kestrel/station/logs/flight_log_analysis.h"
#include "kestrel/widgets/cloud_dose.h"
#include "kestrel/widgets/cloud_file.h"
#include "kestrel/widgets/cloud_loader.h"
#include "kestrel/widgets/cloud_view.h"
#include "kestrel/widgets/colour_legend.h"

namespace kestrel::station {

using widgets::CloudView;

namespace {

enum Column {
    kColIndex,
    kColKind,
    kColPoints,
    kColX,
    kColY,
    kColZ,
    kColSx,
    kColSy,
    kColSz,
    kColMoved,
    kCols
};

// A cloud file, or a flight log's scans re-projected (its preview: the tool builds its own cloud).
std::optional<std::vector<ComparePoint>> readPoints(const QString& path, QString* error) {
    std::string why;
    if (isFlightLog(path)) {
        const auto analysis = analyseFlightLog(path.toStdString(), AnalysisOptions{}, &why);
        if (!analysis) {
            *error = QString::fromStdString(why);
            return std::nullopt;
        }
        std::vector<ComparePoint> pts;
        pts.reserve(analysis->cloud.size());
        for (const CloudPoint& p : analysis->cloud)
            pts.push_back({p.x, p.y, p.z});
        return pts;
    }
    auto pts = widgets::readCloud(path.toStdString(), &why);
    if (!pts) {
        *error = QString::fromStdString(why);
        return std::nullopt;
    }
    return pts;
}

bool writeAll(const QString& path, const QByteArray& data, QString* error) {
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(data) != data.size() || !f.commit()) {
        *error = QStringLiteral("%1: %2").arg(path, f.errorString());
        return false;
    }
    return true;
}

}  // namespace

CompareWindow::CompareWindow(QWidget* parent) : QWidget(parent) {
    view_ = new CloudView(this);
    view_->setFlatColour(previewColour(true));
    {
        std::vector<CloudView::LabelClass> palette;
        for (int k = 0; k < kChangeLabels; ++k)
            palette.push_back({labelColour(k), QString()});  // names: updateLegend()
        view_->setLabelPalette(palette);
    }
    a_edit_ = new QLineEdit(this);
    b_edit_ = new QLineEdit(this);
    for (QLineEdit* e : {a_edit_, b_edit_})
        e->setReadOnly(true);
    a_browse_ = new QPushButton(this);
    b_browse_ = new QPushButton(this);
    automatic_ = new QRadioButton(this);
    manual_ = new QRadioButton(this);
    auto* mode = new QButtonGroup(this);
    mode->addButton(automatic_);
    mode->addButton(manual_);
    automatic_->setChecked(true);
    for (int i = 0; i < 4; ++i) {
        init_[i] = new QDoubleSpinBox(this);
        init_[i]->setDecimals(i < 3 ? 2 : 1);
        init_[i]->setRange(i < 3 ? -1000 : -180, i < 3 ? 1000 : 180);
        init_[i]->setSingleStep(i < 3 ? 0.05 : 1);  // arrow keys and the wheel nudge B
        init_[i]->setSuffix(i < 3 ? QStringLiteral(" m") : QStringLiteral(" °"));
        init_[i]->setEnabled(false);
        init_[i]->setKeyboardTracking(true);
    }
    threshold_ = new QDoubleSpinBox(this);
    threshold_->setDecimals(3);
    threshold_->setRange(0.01, 5);
    threshold_->setSingleStep(0.01);
    threshold_->setValue(0.10);
    threshold_->setSuffix(QStringLiteral(" m"));
    run_button_ = new QPushButton(this);
    cancel_button_ = new QPushButton(this);
    export_button_ = new QPushButton(this);
    progress_ = new QProgressBar(this);
    progress_->setRange(0, 100);
    stage_label_ = new QLabel(this);
    alignment_label_ = new QLabel(this);
    alignment_label_->setWordWrap(true);
    alignment_label_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    status_ = new QLabel(this);
    status_->setWordWrap(true);
    status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    legend_ = new widgets::ColourLegend(this);
    table_ = new QTableWidget(0, kCols, this);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->verticalHeader()->hide();
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    for (QLabel*& l : form_labels_)
        l = new QLabel(this);
    nudge_hint_ = new QLabel(this);
    nudge_hint_->setWordWrap(true);

    auto* form = new QFormLayout;
    auto file_row = [](QLineEdit* e, QPushButton* b) {
        auto* row = new QHBoxLayout;
        row->addWidget(e, 1);
        row->addWidget(b);
        return row;
    };
    form->addRow(form_labels_[0], file_row(a_edit_, a_browse_));
    form->addRow(form_labels_[1], file_row(b_edit_, b_browse_));
    auto* modes = new QHBoxLayout;
    modes->addWidget(automatic_);
    modes->addWidget(manual_);
    modes->addStretch(1);
    form->addRow(form_labels_[2], modes);
    auto* shift = new QHBoxLayout;
    for (int i = 0; i < 3; ++i)
        shift->addWidget(init_[i]);
    form->addRow(form_labels_[3], shift);
    form->addRow(form_labels_[4], init_[3]);
    form->addRow(nudge_hint_);
    form->addRow(form_labels_[5], threshold_);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(run_button_);
    buttons->addWidget(cancel_button_);
    buttons->addStretch(1);
    buttons->addWidget(export_button_);
    auto* side = new QWidget(this);
    auto* side_layout = new QVBoxLayout(side);
    side_layout->addLayout(form);
    side_layout->addLayout(buttons);
    auto* job_row = new QHBoxLayout;
    job_row->addWidget(stage_label_);
    job_row->addWidget(progress_, 1);
    side_layout->addLayout(job_row);
    side_layout->addWidget(form_labels_[6]);
    side_layout->addWidget(alignment_label_);
    side_layout->addWidget(form_labels_[7]);
    side_layout->addWidget(table_, 1);
    side_layout->addWidget(status_);
    auto* right = new QWidget(this);
    auto* right_layout = new QVBoxLayout(right);
    right_layout->setContentsMargins(0, 0, 0, 0);
    right_layout->addWidget(view_, 1);
    right_layout->addWidget(legend_);
    auto* split = new QSplitter(Qt::Horizontal, this);
    split->addWidget(side);
    split->addWidget(right);
    split->setStretchFactor(1, 1);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(split);

    job_ = new ToolJob(this);
    tool_path_ = ToolJob::defaultToolPath();
    for (int side = 0; side < 2; ++side) {
        const bool reference = side == 0;
        loaders_[side] = new widgets::CloudLoader(this);
        connect(loaders_[side], &widgets::CloudLoader::loaded, this,
                [this, reference](const QString& path, const std::vector<ComparePoint>& pts) {
                    applyLoaded(reference, path, pts);
                    emit loadEnded(reference, true, status_text_);
                });
        connect(loaders_[side], &widgets::CloudLoader::failed, this,
                [this, reference](const QString&, const QString& error) {
                    setStatus(error, true);
                    updateButtons();
                    emit loadEnded(reference, false, error);
                    if (isVisible()) QMessageBox::warning(this, tr("Compare inspections"), error);
                });
    }
    preview_timer_ = new QTimer(this);
    preview_timer_->setSingleShot(true);
    preview_timer_->setInterval(100);  // while the operator types or holds an arrow key

    connect(preview_timer_, &QTimer::timeout, this, &CompareWindow::updatePreview);
    view_->installEventFilter(this);
    connect(a_browse_, &QPushButton::clicked, this, [this] { browse(true); });
    connect(b_browse_, &QPushButton::clicked, this, [this] { browse(false); });
    connect(manual_, &QRadioButton::toggled, this, [this](bool on) {
        for (QDoubleSpinBox* s : init_)
            s->setEnabled(on);
        showing_result_ = false;
        preview_timer_->start();
    });
    for (QDoubleSpinBox* s : init_)
        connect(s, &QDoubleSpinBox::valueChanged, this, [this] {
            showing_result_ = false;
            preview_timer_->start();
        });
    connect(run_button_, &QPushButton::clicked, this, &CompareWindow::runClicked);
    connect(cancel_button_, &QPushButton::clicked, this, &CompareWindow::cancel);
    connect(export_button_, &QPushButton::clicked, this, &CompareWindow::exportDialog);
    connect(table_, &QTableWidget::itemSelectionChanged, this, [this] {
        const auto rows = table_->selectionModel()->selectedRows();
        if (!rows.isEmpty()) showCluster(rows.front().row());
    });
    connect(job_, &ToolJob::progress, this, [this](qint64 done, qint64 total) {
        progress_->setValue(total > 0 ? static_cast<int>(100 * done / total) : 0);
    });
    connect(job_, &ToolJob::stage, this, [this](const QString& name) {
        stage_ = name;
        stage_label_->setText(stageText());
    });
    connect(job_, &ToolJob::finished, this, &CompareWindow::onFinished);
    connect(job_, &ToolJob::failed, this, [this](const QString& why) {
        endRun(false, tr("The comparison failed: %1").arg(why), true);
    });
    connect(job_, &ToolJob::cancelled, this,
            [this] { endRun(false, tr("Comparison cancelled; nothing changed."), false); });

    resize(1200, 760);
    retranslateUi();
    updateButtons();
}

CompareWindow::~CompareWindow() = default;

void CompareWindow::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslateUi();
    QWidget::changeEvent(event);
}

void CompareWindow::retranslateUi() {
    setWindowTitle(tr("Kestrel inspector — compare inspections"));
    form_labels_[0]->setText(tr("Reference (A):"));
    form_labels_[1]->setText(tr("New (B):"));
    form_labels_[2]->setText(tr("Initial alignment:"));
    form_labels_[3]->setText(tr("Shift B by x, y, z:"));
    form_labels_[4]->setText(tr("Turn B about z by:"));
    form_labels_[5]->setText(tr("Change threshold:"));
    form_labels_[6]->setText(tr("Alignment (B onto A):"));
    form_labels_[7]->setText(tr("Changes:"));
    nudge_hint_->setText(
        tr("Manual: in the view, the arrow keys shift B along the screen, Page "
           "Up / Down raise or lower it, [ and ] turn it (Shift: ×10)."));
    a_browse_->setText(tr("Browse…"));
    b_browse_->setText(tr("Browse…"));
    automatic_->setText(tr("Automatic"));
    manual_->setText(tr("Manual (then ICP)"));
    run_button_->setText(tr("Run"));
    cancel_button_->setText(tr("Cancel"));
    export_button_->setText(tr("Export differences…"));
    table_->setHorizontalHeaderLabels({tr("#"), tr("Kind"), tr("Points"), tr("Centre x (m)"),
                                       tr("y (m)"), tr("z (m)"), tr("Size x (m)"), tr("y (m)"),
                                       tr("z (m)"), tr("Moved")});
    updateLegend();
    updateClusterMarkers();
    if (result_) {
        const CompareResult& r = *result_;
        const Eigen::Vector3d t = r.translation();
        alignment_label_->setText(
            tr("translation (%1, %2, %3) m, yaw %4°; ICP fitness %5 m² (RMS %6 cm)%7")
                .arg(t.x(), 0, 'f', 3)
                .arg(t.y(), 0, 'f', 3)
                .arg(t.z(), 0, 'f', 3)
                .arg(r.yawDeg(), 0, 'f', 2)
                // Not aligned (--no-align): no fitness, "—" rather than a 0 that reads as perfect.
                .arg(std::isfinite(r.fitness_m2) ? QString::number(r.fitness_m2, 'g', 3)
                                                 : QStringLiteral("—"))
                .arg(std::isfinite(r.fitness_m2)
                         ? QString::number(100 * std::sqrt(std::max(0.0, r.fitness_m2)), 'f', 1)
                         : QStringLiteral("—"))
                .arg(r.converged ? QString() : tr(" — ICP did not converge")));
        for (int row = 0; row < table_->rowCount(); ++row) {
            table_->item(row, kColKind)->setText(clusterKindText(row));
            QString moved;
            if (const CompareMove* m = r.moveOf(row))
                moved = m->from == row
                            ? tr("to #%1, %2 m").arg(m->to + 1).arg(m->shift.norm(), 0, 'f', 2)
                            : tr("from #%1").arg(m->from + 1);
            table_->item(row, kColMoved)->setText(moved);
        }
    } else {
        alignment_label_->setText(tr("not run yet"));
    }
    stage_label_->setText(stageText());
    if (!status_text_.isEmpty()) status_->setText(status_text_);
}

QString CompareWindow::stageText() const {
    if (!running()) return QString();
    if (stage_ == QLatin1String("load")) return tr("Reading the clouds");
    if (stage_ == QLatin1String("align")) return tr("Initial alignment");
    if (stage_ == QLatin1String("refine")) return tr("ICP");
    if (stage_ == QLatin1String("detect")) return tr("Change detection");
    if (stage_ == QLatin1String("cluster")) return tr("Clustering");
    if (stage_ == QLatin1String("write")) return tr("Writing the differences");
    return tr("Starting");
}

void CompareWindow::setStatus(const QString& text, bool error) {
    status_text_ = text;
    status_error_ = error;
    status_->setText(text);
    status_->setStyleSheet(error ? QStringLiteral("color: #d03030") : QString());
}

bool CompareWindow::loadReference(const QString& path, QString* error) {
    const auto pts = readPoints(path, error);
    if (!pts) return false;
    applyLoaded(true, path, *pts);
    return true;
}

bool CompareWindow::loadNew(const QString& path, QString* error) {
    const auto pts = readPoints(path, error);
    if (!pts) return false;
    applyLoaded(false, path, *pts);
    return true;
}

void CompareWindow::applyLoaded(bool reference, const QString& path,
                                const std::vector<ComparePoint>& pts) {
    loaders_[reference ? 0 : 1]->cancel();  // a load of this side still running would replace it
    if (reference) {
        a_ = pts;
        preview_holds_a_ = false;
        a_path_ = path;
        a_edit_->setText(path);
    } else {
        b_ = pts;
        b_path_ = path;
        b_edit_->setText(path);
    }
    showing_result_ = false;
    updatePreview();
    if (reference) view_->setCameraPreset(widgets::CameraPreset::Perspective);
    setStatus(reference ? tr("Reference A: %1 points.").arg(a_.size())
                        : tr("New B: %1 points.").arg(b_.size()),
              false);
    updateButtons();
}

void CompareWindow::startLoad(bool reference, const QString& path) {
    loaders_[reference ? 0 : 1]->start(path);
    setStatus(reference ? tr("Loading reference A: %1…").arg(QFileInfo(path).fileName())
                        : tr("Loading new B: %1…").arg(QFileInfo(path).fileName()),
              false);
    updateButtons();
}

bool CompareWindow::loading() const {
    return loaders_[0]->running() || loaders_[1]->running();
}

void CompareWindow::setManualAlignment(bool on) {
    (on ? manual_ : automatic_)->setChecked(true);
}

bool CompareWindow::manualAlignment() const {
    return manual_->isChecked();
}

CompareRequest::Init CompareWindow::manualInit() const {
    return {init_[0]->value(), init_[1]->value(), init_[2]->value(), init_[3]->value()};
}

void CompareWindow::setManualInit(const CompareRequest::Init& init) {
    const double v[] = {init.x, init.y, init.z, init.yaw_deg};
    for (int i = 0; i < 4; ++i)
        init_[i]->setValue(v[i]);
}

void CompareWindow::setThreshold(double metres) {
    threshold_->setValue(metres);
}

CompareRequest CompareWindow::request() const {
    CompareRequest r;
    r.a = a_path_;
    r.b = b_path_;
    r.threshold_m = threshold_->value();
    if (manualAlignment()) r.init = manualInit();
    return r;
}

void CompareWindow::browse(bool reference) {
    const QString path = QFileDialog::getOpenFileName(
        this, reference ? tr("Reference cloud (A)") : tr("New cloud (B)"), QString(),
        tr("Clouds and flight logs (*.ply *.pcd *.xyz *.csv *.kbb)"));
    if (path.isEmpty()) return;
    if (isFlightLog(path)) {  // its analysis, here: the inspector opens a log the same way
        QString error;
        if (!(reference ? loadReference(path, &error) : loadNew(path, &error))) {
            setStatus(error, true);
            QMessageBox::warning(this, tr("Compare inspections"), error);
        }
        return;
    }
    startLoad(reference, path);  // off the GUI thread; a failure is shown when it ends
}

void CompareWindow::fillTable() {
    table_->clearSelection();
    table_->setRowCount(0);
    if (!result_) return;
    table_->setRowCount(static_cast<int>(result_->clusters.size()));
    for (int row = 0; row < table_->rowCount(); ++row) {
        const CompareCluster& c = result_->clusters[static_cast<std::size_t>(row)];
        auto set = [&](int col, const QString& text) {
            auto* item = new QTableWidgetItem(text);
            if (col != kColKind && col != kColMoved)
                item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            table_->setItem(row, col, item);
        };
        set(kColIndex, QString::number(row + 1));
        set(kColKind, QString());   // retranslateUi() names the kind
        set(kColMoved, QString());  // and the move
        set(kColPoints, QString::number(c.points));
        for (int i = 0; i < 3; ++i) {
            set(kColX + i, QString::number(c.centroid[i], 'f', 2));
            set(kColSx + i, QString::number(c.size[i], 'f', 2));
        }
    }
}

bool CompareWindow::running() const {
    return job_->running();
}

QString CompareWindow::toolInput(const QString& path, const std::vector<ComparePoint>& points,
                                 const QString& dir, const char* name, QString* error) const {
    if (QFileInfo(path).suffix().compare(QLatin1String("csv"), Qt::CaseInsensitive) != 0)
        return path;
    const QString out = QDir(dir).filePath(QLatin1String(name));
    std::string why;
    if (!widgets::writeCloud(out.toStdString(), widgets::CloudFormat::Ply, points, &why)) {
        *error = QString::fromStdString(why);
        return QString();
    }
    return out;
}

bool CompareWindow::run(QString* error) {
    if (running()) {
        *error = tr("A comparison is already running.");
        return false;
    }
    if (loading()) {
        *error = tr("A cloud is still loading: wait for it.");
        return false;
    }
    if (a_path_.isEmpty() || b_path_.isEmpty()) {
        *error = tr("Load the reference cloud (A) and the new cloud (B) first.");
        return false;
    }
    if (isFlightLog(a_path_) != isFlightLog(b_path_)) {
        *error =
            tr("Compare two flight logs or two clouds: the check of what each flight saw "
               "needs both flights' beams.");
        return false;
    }
    auto dir = std::make_unique<QTemporaryDir>();
    if (!dir->isValid()) {
        *error = tr("cannot create a temporary directory: %1").arg(dir->errorString());
        return false;
    }
    CompareRequest req = request();
    req.a = toolInput(req.a, a_, dir->path(), "a.ply", error);
    if (req.a.isEmpty()) return false;
    req.b = toolInput(req.b, b_, dir->path(), "b.ply", error);
    if (req.b.isEmpty()) return false;
    pending_dir_ = std::move(dir);
    pending_threshold_ = req.threshold_m;
    last_args_ = diffArguments(req, pending_dir_->path());
    stage_.clear();
    progress_->setValue(0);
    setStatus(tr("Comparing…"), false);
    // On failure ToolJob emits failed() at once, which ends the run (endRun) before we return.
    if (!job_->start(tool_path_, last_args_)) return true;
    updateButtons();
    stage_label_->setText(stageText());
    return true;
}

void CompareWindow::runClicked() {
    QString error;
    if (!run(&error)) {
        setStatus(error, true);
        if (isVisible()) QMessageBox::warning(this, tr("Compare inspections"), error);
    }
}

void CompareWindow::cancel() {
    job_->cancel();
}

void CompareWindow::onFinished() {
    QString why;
    auto parsed = parseDiffJson(job_->output().toUtf8(), &why);
    if (!parsed) {
        endRun(false, tr("The comparison's result cannot be read: %1").arg(why), true);
        return;
    }
    const QDir dir(pending_dir_->path());
    const auto app = readPoints(dir.filePath(QLatin1String(kAppearedPcd)), &why);
    const auto dis =
        app ? readPoints(dir.filePath(QLatin1String(kDisappearedPcd)), &why) : std::nullopt;
    const bool logs = isFlightLog(a_path_);
    auto unseen = dis && logs ? readPoints(dir.filePath(QLatin1String(kNotObservedPcd)), &why)
                              : std::optional<std::vector<ComparePoint>>(std::in_place);
    if (!app || !dis || !unseen) {
        endRun(false, tr("The comparison's result cannot be read: %1").arg(why), true);
        return;
    }
    if (logs != parsed->visibility_checked ||
        static_cast<qint64>(unseen->size()) != parsed->not_observed_points) {
        endRun(false,
               tr("The comparison's result cannot be read: it says %1 points were seen by one "
                  "flight only, its file holds %2")
                   .arg(parsed->not_observed_points)
                   .arg(unseen->size()),
               true);
        return;
    }
    if (static_cast<qint64>(app->size()) != parsed->appeared_points ||
        static_cast<qint64>(dis->size()) != parsed->disappeared_points) {
        endRun(false,
               tr("The comparison's result cannot be read: its files hold %1 + %2 points, its "
                  "summary %3 + %4")
                   .arg(app->size())
                   .arg(dis->size())
                   .arg(parsed->appeared_points)
                   .arg(parsed->disappeared_points),
               true);
        return;
    }
    result_ = std::move(parsed);
    appeared_ = *app;
    disappeared_ = *dis;
    not_observed_ = std::move(*unseen);
    result_dir_ = std::move(pending_dir_);
    result_threshold_ = pending_threshold_;
    fillTable();
    showResult();
    const auto changes = std::count_if(
        result_->clusters.begin(), result_->clusters.end(),
        [](const CompareCluster& c) { return c.kind != CompareCluster::Kind::NotObserved; });
    QString summary = tr("%1 change clusters, %2 of them a moved object; %3 points appeared, %4 "
                         "disappeared (threshold %5 m).")
                          .arg(changes)
                          .arg(result_->moves.size())
                          .arg(result_->appeared_points)
                          .arg(result_->disappeared_points)
                          .arg(result_threshold_, 0, 'f', 3);
    if (result_->visibility_checked)
        summary +=
            QLatin1Char(' ') + tr("%1 clusters (%2 points) seen by one flight only: not "
                                  "observed by the other, no change.")
                                   .arg(static_cast<qint64>(result_->clusters.size()) - changes)
                                   .arg(result_->not_observed_points);
    endRun(true, summary, false);
}

void CompareWindow::endRun(bool ok, const QString& message, bool tell) {
    pending_dir_.reset();  // a failed or cancelled run's partial output is never read
    stage_.clear();
    setStatus(message, !ok);
    updateButtons();
    retranslateUi();
    emit runEnded(ok, message);
    if (!ok && tell && isVisible()) QMessageBox::warning(this, tr("Compare inspections"), message);
}

void CompareWindow::updateButtons() {
    const bool busy = running();
    run_button_->setEnabled(!busy && !loading() && !a_path_.isEmpty() && !b_path_.isEmpty());
    cancel_button_->setEnabled(busy);
    export_button_->setEnabled(result_.has_value());
    progress_->setVisible(busy);
    stage_label_->setVisible(busy);
    for (QPushButton* b : {a_browse_, b_browse_})
        b->setEnabled(!busy);
}

bool CompareWindow::exportDifferences(const QString& path, QStringList* written,
                                      QString* error) const {
    if (!result_ || !result_dir_) {
        *error = tr("No comparison result to export yet.");
        return false;
    }
    const QString suffix = QFileInfo(path).suffix().toLower();
    const char* source = suffix == QLatin1String("ply")   ? kDifferencesPly
                         : suffix == QLatin1String("pcd") ? kDifferencesPcd
                                                          : nullptr;
    if (!source) {
        *error = tr("%1: the differences are written as .ply or .pcd").arg(path);
        return false;
    }
    QFile in(QDir(result_dir_->path()).filePath(QLatin1String(source)));
    if (!in.open(QIODevice::ReadOnly)) {
        *error = QStringLiteral("%1: %2").arg(in.fileName(), in.errorString());
        return false;
    }
    if (!writeAll(path, in.readAll(), error)) return false;
    const QFileInfo info(path);
    const QString csv =
        info.dir().filePath(info.completeBaseName() + QStringLiteral("_clusters.csv"));
    if (!writeAll(csv, clustersCsv(*result_), error)) return false;
    if (written) *written = {path, csv};
    return true;
}

void CompareWindow::exportDialog() {
    QString path = QFileDialog::getSaveFileName(this, tr("Export differences"), QString(),
                                                tr("Labelled PLY (*.ply);;Labelled PCD (*.pcd)"));
    if (path.isEmpty()) return;
    if (QFileInfo(path).suffix().isEmpty()) path += QStringLiteral(".ply");
    QString error;
    QStringList written;
    if (!exportDifferences(path, &written, &error)) {
        setStatus(error, true);
        QMessageBox::warning(this, tr("Export differences"), error);
        return;
    }
    setStatus(tr("Exported %1 and %2.").arg(written.value(0), written.value(1)), false);
}

}  // namespace kestrel::station
