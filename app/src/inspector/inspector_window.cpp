#include "kestrel/station/inspector/inspector_window.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenu>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSplitter>
#include <QTemporaryDir>
#include <QVBoxLayout>
#include <cmath>

#include "kestrel/station/inspector/compare_window.h"
#include "kestrel/station/inspector/dose_sources_overlay.h"
#include "kestrel/station/inspector/inspector_feed.h"
#include "kestrel/station/inspector/live_dose_sources.h"
#include "kestrel/station/inspector/tool_job.h"
#include "kestrel/station/logs/flight_log_analysis.h"
#include "kestrel/widgets/cloud_dose.h"
#include "kestrel/widgets/cloud_file.h"
#include "kestrel/widgets/cloud_loader.h"
#include "kestrel/widgets/cloud_view.h"
#include "kestrel/widgets/colour_legend.h"
#include "kestrel/widgets/height_colour_ramp.h"

namespace kestrel::station {

using widgets::CameraPreset;
using widgets::CloudView;

namespace {
// The colour box's items, in order.
constexpr int kColourHeight = 0, kColourFlat = 1, kColourDose = 2;

CloudView::ColourMode colourModeFor(int index) {
    if (index == kColourDose) return CloudView::ColourMode::Dose;
    return index == kColourFlat ? CloudView::ColourMode::Flat : CloudView::ColourMode::Height;
}

// The legend's stops: the views' own ramps sampled at 16 points (both are piecewise linear on
// finer tables; 16 stops redraw them within a grey level).
std::vector<QRgb> rampStops(bool dose) {
    std::vector<QRgb> stops;
    for (int i = 0; i <= 16; ++i) {
        const double t = i / 16.0;
        if (dose) {
            const auto c = widgets::doseRampRgb(t);
            stops.push_back(qRgb(c[0], c[1], c[2]));
        } else {
            stops.push_back(widgets::HeightColourRamp::viridis(t));
        }
    }
    return stops;
}

// The live feed's dose line: the hottest sample so far with its coordinates (issue 8 §4).
QString liveDoseText(const InspectorFeed& feed) {
    const auto hot = feed.hottestDose();
    if (!hot) return InspectorWindow::tr("Live dose rate: no samples on this link.");
    return InspectorWindow::tr("Live dose rate: %1 samples; hottest %2 µSv/h at (%3, %4, %5) m")
        .arg(feed.doseSamples().size())
        .arg(hot->rate, 0, 'f', 2)
        .arg(hot->position.x(), 0, 'f', 2)
        .arg(hot->position.y(), 0, 'f', 2)
        .arg(hot->position.z(), 0, 'f', 2);
}
}  // namespace

InspectorWindow::InspectorWindow(Link& link, QWidget* parent) : QWidget(parent, Qt::Window) {
    setObjectName(QStringLiteral("inspectorWindow"));
    view_ = new CloudView(this);
    feed_ = new InspectorFeed(link, *view_, this);

    preset_label_ = new QLabel(this);
    preset_ = new QComboBox(this);
    preset_->addItems({QString(), QString(), QString()});  // texts in retranslateUi()
    preset_->setCurrentIndex(2);
    colour_label_ = new QLabel(this);
    colour_ = new QComboBox(this);
    colour_->addItems({QString(), QString(), QString()});
    range_label_ = new QLabel(this);
    low_ = new QDoubleSpinBox(this);
    high_ = new QDoubleSpinBox(this);
    for (QDoubleSpinBox* s : {low_, high_}) {
        s->setRange(-500, 500);
        s->setDecimals(1);
        s->setSingleStep(0.5);
        s->setSuffix(QStringLiteral(" m"));
    }
    low_->setValue(view_->heightLow());
    high_->setValue(view_->heightHigh());
    dose_label_ = new QLabel(this);
    dose_low_ = new QDoubleSpinBox(this);
    dose_high_ = new QDoubleSpinBox(this);
    for (QDoubleSpinBox* s : {dose_low_, dose_high_}) {
        s->setRange(0, 1e6);
        s->setDecimals(2);
        s->setSuffix(QStringLiteral(" µSv/h"));
    }
    dose_low_->setValue(view_->doseLow());
    dose_high_->setValue(view_->doseHigh());
    dose_auto_ = new QCheckBox(this);
    dose_auto_->setChecked(true);
    dose_low_->setEnabled(false);  // while automatic
    dose_high_->setEnabled(false);
    size_label_ = new QLabel(this);
    size_ = new QDoubleSpinBox(this);
    size_->setRange(1, 20);
    size_->setDecimals(0);
    size_->setValue(view_->pointSize());
    size_->setSuffix(QStringLiteral(" px"));
    edl_ = new QCheckBox(this);
    edl_->setChecked(view_->eyeDomeLighting());
    export_button_ = new QPushButton(this);
    open_button_ = new QPushButton(this);
    open_log_button_ = new QPushButton(this);
    postprocess_button_ = new QPushButton(this);
    postprocess_button_->setEnabled(false);  // until a flight log is open
    legend_ = new widgets::ColourLegend(this);
    legend_->setNoValue(QColor::fromRgbF(0.45f, 0.45f, 0.45f), QString());
    job_box_ = new QWidget(this);
    job_label_ = new QLabel(job_box_);
    progress_ = new QProgressBar(job_box_);
    cancel_button_ = new QPushButton(job_box_);
    auto* job_layout = new QHBoxLayout(job_box_);
    job_layout->setContentsMargins(0, 0, 0, 0);
    job_layout->addWidget(job_label_);
    job_layout->addWidget(progress_, 1);
    job_layout->addWidget(cancel_button_);
    job_box_->hide();  // while no job runs
    job_ = new ToolJob(this);
    tool_path_ = ToolJob::defaultToolPath();
    file_box_ = new QWidget(this);
    file_label_ = new QLabel(file_box_);
    file_view_ = new CloudView(file_box_);
    auto* file_layout = new QVBoxLayout(file_box_);
    file_layout->setContentsMargins(0, 0, 0, 0);
    file_layout->addWidget(file_label_);
    file_layout->addWidget(file_view_, 1);
    file_box_->hide();  // until a cloud is opened
    sources_ = new DoseSourcesOverlay(file_view_, this);
    readout_ = new QLabel(this);
    readout_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    load_label_ = new QLabel(this);
    load_label_->hide();  // while nothing loads
    loader_ = new widgets::CloudLoader(this);
    connect(loader_, &widgets::CloudLoader::loaded, this,
            [this](const QString& path, const std::vector<widgets::CloudPoint>& pts) {
                load_label_->hide();
                showCloud(path, pts);
                emit cloudLoadEnded(true, tr("%1: %2 points.").arg(path).arg(pts.size()));
            });
    connect(loader_, &widgets::CloudLoader::failed, this,
            [this](const QString&, const QString& error) {
                load_label_->hide();
                emit cloudLoadEnded(false, error);
                if (isVisible()) QMessageBox::warning(this, tr("Open cloud"), error);
            });
    auto* live_dose = new QLabel(this);  // found by name in retranslateUi()
    live_dose->setObjectName(QStringLiteral("liveDose"));
    live_dose->setTextInteractionFlags(Qt::TextSelectableByMouse);
    live_sources_ = new LiveDoseSources(feed_, view_, this);
    live_sources_->setToolPath(tool_path_);
    connect(feed_, &InspectorFeed::doseChanged, live_dose, [this, live_dose] {
        live_dose->setText(liveDoseLines());
        updateHotSpotMarkers();
    });
    connect(live_sources_, &LiveDoseSources::changed, live_dose,
            [this, live_dose] { live_dose->setText(liveDoseLines()); });

    auto* bar = new QHBoxLayout;
    for (QWidget* w : std::initializer_list<QWidget*>{
             preset_label_, preset_, colour_label_, colour_, range_label_, low_, high_, dose_label_,
             dose_low_, dose_high_, dose_auto_, size_label_, size_, edl_})
        bar->addWidget(w);
    bar->addStretch(1);
    bar->addWidget(open_button_);
    bar->addWidget(open_log_button_);
    bar->addWidget(postprocess_button_);
    bar->addWidget(export_button_);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(bar);
    auto* views = new QSplitter(Qt::Horizontal, this);
    views->addWidget(view_);
    views->addWidget(file_box_);
    layout->addWidget(views, 1);
    layout->addWidget(load_label_);
    layout->addWidget(legend_);
    layout->addWidget(job_box_);
    layout->addWidget(live_dose);
    layout->addWidget(readout_);

    connect(preset_, &QComboBox::activated, this,
            [this](int i) { view_->setCameraPreset(static_cast<CameraPreset>(i)); });
    connect(colour_, &QComboBox::currentIndexChanged, this, &InspectorWindow::applyColourMode);
    // A range the view refuses (low ≥ high) snaps the boxes back to the range in force.
    auto apply_range = [this] {
        if (!view_->setHeightRange(low_->value(), high_->value())) {
            const QSignalBlocker bl(low_), bh(high_);
            low_->setValue(view_->heightLow());
            high_->setValue(view_->heightHigh());
        }
        file_view_->setHeightRange(view_->heightLow(), view_->heightHigh());
        updateLegend();
    };
    connect(low_, &QDoubleSpinBox::valueChanged, this, apply_range);
    connect(high_, &QDoubleSpinBox::valueChanged, this, apply_range);
    auto apply_dose_range = [this] {
        if (!view_->setDoseRange(dose_low_->value(), dose_high_->value())) {
            const QSignalBlocker bl(dose_low_), bh(dose_high_);
            dose_low_->setValue(view_->doseLow());
            dose_high_->setValue(view_->doseHigh());
        }
        file_view_->setDoseRange(view_->doseLow(), view_->doseHigh());
        updateLegend();
    };
    connect(dose_low_, &QDoubleSpinBox::valueChanged, this, apply_dose_range);
    connect(dose_high_, &QDoubleSpinBox::valueChanged, this, apply_dose_range);
    connect(dose_auto_, &QCheckBox::toggled, this, [this](bool on) {
        dose_low_->setEnabled(!on);
        dose_high_->setEnabled(!on);
        applyAutoDoseRange();
    });
    // Each new field (live samples or an opened log) re-ranges the colours while automatic.
    connect(view_, &CloudView::doseFieldChanged, this, &InspectorWindow::applyAutoDoseRange);
    connect(file_view_, &CloudView::doseFieldChanged, this, &InspectorWindow::applyAutoDoseRange);
    connect(open_log_button_, &QPushButton::clicked, this, &InspectorWindow::openLogDialog);
    connect(postprocess_button_, &QPushButton::clicked, this, &InspectorWindow::postprocessDialog);
    connect(cancel_button_, &QPushButton::clicked, this, &InspectorWindow::cancelJob);
    connect(job_, &ToolJob::progress, this, [this](qint64 done, qint64 total) {
        progress_->setRange(0, total > 0 ? 100 : 0);
        progress_->setValue(total > 0 ? static_cast<int>(100 * done / total) : 0);
    });
    connect(job_, &ToolJob::stage, this, [this](const QString& name) {
        job_stage_ = name;
        if (name == QLatin1String("filter")) progress_->setRange(0, 0);  // busy: no count
        retranslateUi();
    });
    connect(job_, &ToolJob::finished, this, &InspectorWindow::loadDenseResult);
    connect(sources_, &DoseSourcesOverlay::changed, this, &InspectorWindow::retranslateUi);
    connect(job_, &ToolJob::failed, this, [this](const QString& why) { endJob(false, why); });
    connect(job_, &ToolJob::cancelled, this,
            [this] { endJob(false, tr("Post-processing cancelled."), false); });
    connect(size_, &QDoubleSpinBox::valueChanged, view_, &CloudView::setPointSize);
    connect(edl_, &QCheckBox::toggled, view_, &CloudView::setEyeDomeLighting);
    connect(export_button_, &QPushButton::clicked, this, &InspectorWindow::exportDialog);
    connect(open_button_, &QPushButton::clicked, this, &InspectorWindow::openDialog);
    // The view controls apply to both views.
    connect(preset_, &QComboBox::activated, this,
            [this](int i) { file_view_->setCameraPreset(static_cast<CameraPreset>(i)); });
    connect(size_, &QDoubleSpinBox::valueChanged, file_view_, &CloudView::setPointSize);
    connect(edl_, &QCheckBox::toggled, file_view_, &CloudView::setEyeDomeLighting);
    connect(file_view_, &CloudView::pointPicked, this, &InspectorWindow::onPicked);
    connect(file_view_, &CloudView::measured, this, &InspectorWindow::onMeasured);
    connect(view_, &CloudView::pointPicked, this, &InspectorWindow::onPicked);
    connect(view_, &CloudView::measured, this, &InspectorWindow::onMeasured);
    connect(view_, &CloudView::picksCleared, this, [this] {
        readout_kind_ = Readout::None;
        retranslateUi();
    });

    menu_ = new QMenu(this);
    show_action_ = menu_->addAction(QString(), this, [this] {
        show();
        raise();
        activateWindow();
    });
    export_action_ = menu_->addAction(QString(), this, &InspectorWindow::exportDialog);
    open_action_ = menu_->addAction(QString(), this, &InspectorWindow::openDialog);
    open_log_action_ = menu_->addAction(QString(), this, &InspectorWindow::openLogDialog);
    postprocess_action_ = menu_->addAction(QString(), this, &InspectorWindow::postprocessDialog);
    postprocess_action_->setEnabled(false);
    export_opened_action_ = menu_->addAction(QString(), this, &InspectorWindow::exportOpenedDialog);
    export_opened_action_->setEnabled(false);
    compare_action_ = menu_->addAction(QString(), this, [this] {
        // One comparison window, made on first use; it keeps its inputs and result when closed.
        if (!compare_) {
            compare_ = new CompareWindow(this);
            compare_->setWindowFlag(Qt::Window);
        }
        if (!compare_->running()) compare_->setToolPath(tool_path_);
        compare_->show();
        compare_->raise();
        compare_->activateWindow();
    });
    resize(1100, 750);
    applyColourMode(colour_->currentIndex());
    retranslateUi();
}

InspectorWindow::~InspectorWindow() = default;

void InspectorWindow::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslateUi();
    QWidget::changeEvent(event);
}

void InspectorWindow::retranslateUi() {
    setWindowTitle(tr("Kestrel inspector — 3D map"));
    menu_->setTitle(tr("&Inspector"));
    show_action_->setText(tr("&3D view"));
    export_action_->setText(tr("&Export map…"));
    preset_label_->setText(tr("View"));
    preset_->setItemText(0, tr("Plan"));
    preset_->setItemText(1, tr("Side"));
    preset_->setItemText(2, tr("Perspective"));
    colour_label_->setText(tr("Colour"));
    colour_->setItemText(0, tr("Height"));
    colour_->setItemText(1, tr("Flat"));
    colour_->setItemText(2, tr("Dose rate"));
    range_label_->setText(tr("Height range"));
    dose_label_->setText(tr("Dose range"));
    dose_auto_->setText(tr("Auto"));
    dose_auto_->setToolTip(
        tr("Range the dose colours from 0 to the hottest rate measured, rounded "
           "up; untick to set the range by hand."));
    open_log_button_->setText(tr("Open flight log…"));
    postprocess_button_->setText(tr("Post-process…"));
    open_log_action_->setText(tr("Open &flight log…"));
    postprocess_action_->setText(tr("&Post-process the flight log…"));
    export_opened_action_->setText(tr("Export &opened cloud…"));
    compare_action_->setText(tr("&Compare inspections…"));
    cancel_button_->setText(tr("Cancel"));
    job_label_->setText(job_stage_ == QLatin1String("filter")
                            ? tr("Post-processing: outlier removal and voxel grid…")
                            : tr("Post-processing: re-running SLAM over every sweep…"));
    updateLegend();
    if (auto* live_dose = findChild<QLabel*>(QStringLiteral("liveDose")))
        live_dose->setText(liveDoseLines());
    updateHotSpotMarkers();
    size_label_->setText(tr("Point size"));
    edl_->setText(tr("Depth shading"));
    export_button_->setText(tr("Export…"));
    open_button_->setText(tr("Open cloud…"));
    open_action_->setText(tr("&Open cloud…"));
    switch (file_kind_) {
        case FileKind::Log:
            file_label_->setText(tr("%1: %2 points re-projected from the recorded scans")
                                     .arg(file_name_)
                                     .arg(file_points_));
            break;
        case FileKind::Dense:
            file_label_->setText(
                tr("%1: %2 points, post-processed").arg(file_name_).arg(file_points_));
            break;
        default:
            file_label_->setText(tr("%1: %2 points").arg(file_name_).arg(file_points_));
    }
    if (file_kind_ == FileKind::Log || file_kind_ == FileKind::Dense) {
        file_label_->setText(file_label_->text() + QLatin1Char('\n') +
                             (log_has_dose_ ? tr("Dose rate recorded; hottest: %1").arg(file_note_)
                                            : tr("No dose rate recorded in this flight.")));
        if (!sources_->status().isEmpty())
            file_label_->setText(file_label_->text() + QLatin1Char('\n') + sources_->status());
    }
    if (loader_ && loader_->running())
        load_label_->setText(tr("Loading %1…").arg(QFileInfo(loader_->path()).fileName()));
    switch (readout_kind_) {
        case Readout::None:
            readout_->setText(
                tr("Click a point to read its coordinates; Ctrl+click a second to measure. "
                   "Drag: orbit; Shift+drag: pan; wheel: zoom."));
            break;
        case Readout::Pick:
            readout_->setText(tr("Point: x %1 m, y %2 m, z %3 m")
                                  .arg(pick_[0], 0, 'f', 2)
                                  .arg(pick_[1], 0, 'f', 2)
                                  .arg(pick_[2], 0, 'f', 2));
            break;
        case Readout::Measure:
            readout_->setText(tr("Distance %1 m (horizontal %2 m, vertical %3 m)")
                                  .arg(measure_[0], 0, 'f', 3)
                                  .arg(measure_[1], 0, 'f', 3)
                                  .arg(measure_[2], 0, 'f', 3));
            break;
    }
}

void InspectorWindow::onPicked(double x, double y, double z) {
    pick_[0] = x;
    pick_[1] = y;
    pick_[2] = z;
    readout_kind_ = Readout::Pick;
    retranslateUi();
}

void InspectorWindow::onMeasured(const widgets::Measurement& m) {
    measure_[0] = m.distance_m;
    measure_[1] = m.horizontal_m;
    measure_[2] = m.vertical_m;
    readout_kind_ = Readout::Measure;
    retranslateUi();
}

namespace {

// Writes `pts` in the format `path` names; `empty` is the message for an empty cloud.
bool exportPoints(const std::vector<widgets::CloudPoint>& pts, const QString& path,
                  const QString& empty, QString* error) {
    const auto format = widgets::cloudFormatForPath(path.toStdString());
    if (!format) {
        *error = InspectorWindow::tr("%1: unknown format (use .ply, .pcd, .csv or .xyz)").arg(path);
        return false;
    }
    if (pts.empty()) {
        *error = empty;
        return false;
    }
    std::string why;
    if (!widgets::writeCloud(path.toStdString(), *format, pts, &why)) {
        *error = QString::fromStdString(why);
        return false;
    }
    return true;
}

}  // namespace

bool InspectorWindow::exportMap(const QString& path, QString* error) const {
    return exportPoints(view_->points(), path, tr("The map is empty: nothing to export."), error);
}

void InspectorWindow::exportDialog() {
    const QString path =
        QFileDialog::getSaveFileName(this, tr("Export map"), QStringLiteral("map.ply"),
                                     tr("PLY (*.ply);;PCD (*.pcd);;XYZ CSV (*.csv *.xyz)"));
    if (path.isEmpty()) return;
    QString error;
    if (!exportMap(path, &error)) QMessageBox::warning(this, tr("Export map"), error);
}

}  // namespace kestrel::station

namespace kestrel::station {

bool InspectorWindow::openCloud(const QString& path, QString* error) {
    std::string why;
    const auto pts = widgets::readCloud(path.toStdString(), &why);
    if (!pts) {
        *error = QString::fromStdString(why);
        return false;
    }
    showCloud(path, *pts);
    return true;
}

void InspectorWindow::loadCloud(const QString& path) {
    loader_->start(path);
    load_label_->show();
    retranslateUi();
}

bool InspectorWindow::cloudLoading() const {
    return loader_->running();
}

void InspectorWindow::showCloud(const QString& path, const std::vector<widgets::CloudPoint>& pts) {
    loader_->cancel();  // whatever still loads would replace this
    load_label_->hide();
    file_view_->clearPoints();
    file_view_->clearPath();
    file_view_->setDoseField(widgets::DoseField{});
    file_view_->appendPoints(pts);
    file_view_->setCameraPreset(static_cast<CameraPreset>(preset_->currentIndex()));
    file_name_ = QFileInfo(path).fileName();
    file_points_ = pts.size();
    file_kind_ = FileKind::Cloud;
    log_path_.clear();
    log_has_dose_ = false;
    log_hot_spots_.clear();
    sources_->clear();
    postprocess_button_->setEnabled(false);
    postprocess_action_->setEnabled(false);
    export_opened_action_->setEnabled(true);
    file_box_->show();
    retranslateUi();
}

bool InspectorWindow::exportOpenedCloud(const QString& path, QString* error) const {
    return exportPoints(file_view_->points(), path, tr("No cloud is open: nothing to export."),
                        error);
}

void InspectorWindow::exportOpenedDialog() {
    const QString path =
        QFileDialog::getSaveFileName(this, tr("Export opened cloud"), QStringLiteral("cloud.ply"),
                                     tr("PLY (*.ply);;PCD (*.pcd);;XYZ CSV (*.csv *.xyz)"));
    if (path.isEmpty()) return;
    QString error;
    if (!exportOpenedCloud(path, &error))
        QMessageBox::warning(this, tr("Export opened cloud"), error);
}

void InspectorWindow::setToolPath(const QString& path) {
    tool_path_ = path;
    live_sources_->setToolPath(path);
}

QString InspectorWindow::liveDoseLines() const {
    const QString sources = live_sources_->status();
    return sources.isEmpty() ? liveDoseText(*feed_)
                             : liveDoseText(*feed_) + QLatin1Char('\n') + sources;
}

bool InspectorWindow::openFlightLog(const QString& path, QString* error) {
    if (jobRunning()) {
        *error = tr("A post-processing job is running: cancel it first.");
        return false;
    }
    std::string why;
    const auto analysis = analyseFlightLog(path.toStdString(), AnalysisOptions{}, &why);
    if (!analysis) {
        *error = QString::fromStdString(why);
        return false;
    }
    std::vector<widgets::CloudPoint> pts;
    pts.reserve(analysis->cloud.size());
    for (const CloudPoint& p : analysis->cloud)
        pts.push_back({p.x, p.y, p.z});
    std::vector<widgets::DoseSample> samples;
    samples.reserve(analysis->dose.size());
    for (const DoseSpot& d : analysis->dose)
        samples.push_back({Eigen::Vector3d(d.p.x, d.p.y, d.p.z), d.rate});

    loader_->cancel();  // a cloud still loading would replace the log's
    load_label_->hide();
    file_view_->clearPoints();
    file_view_->clearPath();
    // The field first: the points and path vertices take their rates as they are added.
    file_view_->setDoseField(widgets::DoseField(samples));
    for (const PoseSample& s : analysis->actual)
        file_view_->setVehicle(Eigen::Vector3d(s.p.x, s.p.y, s.p.z), 0.0);
    file_view_->appendPoints(pts);
    file_view_->setCameraPreset(static_cast<CameraPreset>(preset_->currentIndex()));

    log_path_ = path;
    log_has_dose_ = analysis->summary.has_dose && !samples.empty();
    // The sources' estimate runs in the tool, while the operator looks at the flight.
    if (log_has_dose_)
        sources_->start(tool_path_, path);
    else
        sources_->clear();
    QStringList spots;
    for (const DoseSpot& h : analysis->hot_spots)
        spots << tr("%1 µSv/h at (%2, %3, %4) m")
                     .arg(h.rate, 0, 'f', 2)
                     .arg(h.p.x, 0, 'f', 2)
                     .arg(h.p.y, 0, 'f', 2)
                     .arg(h.p.z, 0, 'f', 2);
    file_note_ = spots.join(QStringLiteral("; "));
    log_hot_spots_.clear();
    for (const DoseSpot& h : analysis->hot_spots)
        log_hot_spots_.push_back({Eigen::Vector3d(h.p.x, h.p.y, h.p.z), h.rate});
    // The colour range: while automatic, the new field re-ranged it (doseFieldChanged); a range
    // the operator fixed stays.
    file_name_ = QFileInfo(path).fileName();
    file_points_ = pts.size();
    file_kind_ = FileKind::Log;
    postprocess_button_->setEnabled(true);
    postprocess_action_->setEnabled(true);
    export_opened_action_->setEnabled(true);
    file_box_->show();
    retranslateUi();
    return true;
}

void InspectorWindow::openLogDialog() {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open flight log"), QString(),
                                                      tr("Black-box logs (*.kbb)"));
    if (path.isEmpty()) return;
    QString error;
    if (!openFlightLog(path, &error)) QMessageBox::warning(this, tr("Open flight log"), error);
}

bool InspectorWindow::jobRunning() const {
    return job_->running();
}

bool InspectorWindow::startPostprocess(QString* error) {
    if (log_path_.isEmpty()) {
        *error = tr("Open a flight log first.");
        return false;
    }
    if (jobRunning()) {
        *error = tr("A post-processing job is already running.");
        return false;
    }
    job_dir_ = std::make_unique<QTemporaryDir>();
    if (!job_dir_->isValid()) {
        *error = tr("cannot create a temporary directory: %1").arg(job_dir_->errorString());
        return false;
    }
    job_stage_.clear();
    progress_->setRange(0, 100);
    progress_->setValue(0);
    job_box_->show();
    postprocess_button_->setEnabled(false);
    postprocess_action_->setEnabled(false);
    open_log_button_->setEnabled(false);
    retranslateUi();
    // On failure ToolJob emits failed() at once, which ends the job (endJob) before we return.
    job_->start(tool_path_,
                {QStringLiteral("postprocess"), log_path_, QStringLiteral("-o"),
                 job_dir_->filePath(QStringLiteral("dense.pcd")), QStringLiteral("--progress")});
    return true;
}

void InspectorWindow::postprocessDialog() {
    QString error;
    if (!startPostprocess(&error)) QMessageBox::warning(this, tr("Post-process"), error);
}

void InspectorWindow::cancelJob() {
    job_->cancel();
}

void InspectorWindow::loadDenseResult() {
    std::string why;
    const QString path = job_dir_->filePath(QStringLiteral("dense.pcd"));
    const auto pts = widgets::readCloud(path.toStdString(), &why);
    if (!pts) {
        endJob(false, QString::fromStdString(why));
        return;
    }
    // The log's path and dose field stay; the dense points take their rates from the field.
    file_view_->clearPoints();
    file_view_->appendPoints(*pts);
    file_points_ = pts->size();
    file_kind_ = FileKind::Dense;
    endJob(true, tr("Post-processed: %1 points.").arg(pts->size()));
}

void InspectorWindow::endJob(bool ok, const QString& message, bool tell) {
    job_box_->hide();
    job_dir_.reset();
    const bool log = !log_path_.isEmpty();
    postprocess_button_->setEnabled(log);
    postprocess_action_->setEnabled(log);
    open_log_button_->setEnabled(true);
    retranslateUi();
    emit jobEnded(ok, message);
    if (!ok && tell && isVisible()) QMessageBox::warning(this, tr("Post-process"), message);
}

void InspectorWindow::applyColourMode(int index) {
    const CloudView::ColourMode mode = colourModeFor(index);
    view_->setColourMode(mode);
    file_view_->setColourMode(mode);
    const bool height = index == kColourHeight, dose = index == kColourDose;
    for (QWidget* w : std::initializer_list<QWidget*>{range_label_, low_, high_})
        w->setVisible(height);
    for (QWidget* w : std::initializer_list<QWidget*>{dose_label_, dose_low_, dose_high_})
        w->setVisible(dose);
    updateLegend();
}

void InspectorWindow::updateLegend() {
    if (!legend_) return;
    const int index = colour_->currentIndex();
    legend_->setVisible(index != kColourFlat);
    if (index == kColourDose) {
        legend_->setStops(rampStops(true));
        legend_->setTitle(tr("Dose rate"));
        legend_->setRange(view_->doseLow(), view_->doseHigh(), QStringLiteral("µSv/h"), 2);
        legend_->setNoValue(
            QColor::fromRgbF(0.45f, 0.45f, 0.45f),
            tr("not measured within %1 m").arg(widgets::DoseField::kDefaultReachM, 0, 'f', 1));
    } else {
        legend_->setStops(rampStops(false));
        legend_->setTitle(tr("Height"));
        legend_->setRange(view_->heightLow(), view_->heightHigh(), QStringLiteral("m"), 1);
        legend_->setNoValue(QColor(), QString());
    }
}

void InspectorWindow::setDoseRangeAuto(bool on) {
    dose_auto_->setChecked(on);
}

bool InspectorWindow::doseRangeAuto() const {
    return dose_auto_->isChecked();
}

// Both views share one range (one legend): 0 to the hottest rate either field holds, rounded up.
// Without any sample the range in force stays (nothing is coloured by it).
void InspectorWindow::applyAutoDoseRange() {
    if (!dose_auto_ || !dose_auto_->isChecked()) return;
    const widgets::DoseField& live = view_->doseField();
    const widgets::DoseField& log = file_view_->doseField();
    if (live.empty() && log.empty()) return;
    const double hottest =
        std::max(live.empty() ? 0.0 : live.maxRate(), log.empty() ? 0.0 : log.maxRate());
    const double high = widgets::autoDoseHigh(hottest);
    view_->setDoseRange(0, high);
    file_view_->setDoseRange(0, high);
    const QSignalBlocker bl(dose_low_), bh(dose_high_);
    dose_low_->setValue(0);
    dose_high_->setValue(high);
    updateLegend();
}

namespace {
std::vector<widgets::CloudMarker> hotSpotMarkers(const std::vector<widgets::DoseSample>& spots) {
    std::vector<widgets::CloudMarker> out;
    for (std::size_t i = 0; i < spots.size(); ++i) {
        const widgets::DoseSample& s = spots[i];
        widgets::CloudMarker m;
        m.position = s.position;
        m.colour = QColor(0, 220, 255);  // cyan: apart from every colour of the dose ramp
        m.highlighted = i == 0;          // the hottest
        m.text = InspectorWindow::tr("%1 µSv/h\n(%2, %3, %4) m")
                     .arg(s.rate, 0, 'f', 2)
                     .arg(s.position.x(), 0, 'f', 2)
                     .arg(s.position.y(), 0, 'f', 2)
                     .arg(s.position.z(), 0, 'f', 2);
        out.push_back(std::move(m));
    }
    return out;
}
}  // namespace

void InspectorWindow::updateHotSpotMarkers() {
    view_->setMarkers(QLatin1String(kHotSpotSet),
                      hotSpotMarkers(widgets::hottestSpots(feed_->doseSamples(), kHotSpotMarkers,
                                                           kHotSpotSeparationM)));
    file_view_->setMarkers(QLatin1String(kHotSpotSet), hotSpotMarkers(log_hot_spots_));
}

void InspectorWindow::openDialog() {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open cloud"), QString(),
                                                      tr("Clouds (*.ply *.pcd *.csv *.xyz)"));
    if (path.isEmpty()) return;
    loadCloud(path);  // off the GUI thread; a failure is shown when it ends
}

}  // namespace kestrel::station
