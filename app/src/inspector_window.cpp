#include "kestrel/station/inspector_window.h"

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
#include <QPushButton>
#include <QSplitter>
#include <QVBoxLayout>

#include "kestrel/station/inspector_feed.h"
#include "kestrel/widgets/cloud_file.h"
#include "kestrel/widgets/cloud_view.h"

namespace kestrel::station {

using widgets::CameraPreset;
using widgets::CloudView;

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
    colour_->addItems({QString(), QString()});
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
    file_box_ = new QWidget(this);
    file_label_ = new QLabel(file_box_);
    file_view_ = new CloudView(file_box_);
    auto* file_layout = new QVBoxLayout(file_box_);
    file_layout->setContentsMargins(0, 0, 0, 0);
    file_layout->addWidget(file_label_);
    file_layout->addWidget(file_view_, 1);
    file_box_->hide();  // until a cloud is opened
    readout_ = new QLabel(this);
    readout_->setTextInteractionFlags(Qt::TextSelectableByMouse);

    auto* bar = new QHBoxLayout;
    for (QWidget* w :
         std::initializer_list<QWidget*>{preset_label_, preset_, colour_label_, colour_,
                                         range_label_, low_, high_, size_label_, size_, edl_})
        bar->addWidget(w);
    bar->addStretch(1);
    bar->addWidget(open_button_);
    bar->addWidget(export_button_);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(bar);
    auto* views = new QSplitter(Qt::Horizontal, this);
    views->addWidget(view_);
    views->addWidget(file_box_);
    layout->addWidget(views, 1);
    layout->addWidget(readout_);

    connect(preset_, &QComboBox::activated, this,
            [this](int i) { view_->setCameraPreset(static_cast<CameraPreset>(i)); });
    connect(colour_, &QComboBox::currentIndexChanged, this, [this](int i) {
        view_->setColourMode(i == 0 ? CloudView::ColourMode::Height : CloudView::ColourMode::Flat);
        low_->setEnabled(i == 0);
        high_->setEnabled(i == 0);
    });
    // A range the view refuses (low ≥ high) snaps the boxes back to the range in force.
    auto apply_range = [this] {
        if (!view_->setHeightRange(low_->value(), high_->value())) {
            const QSignalBlocker bl(low_), bh(high_);
            low_->setValue(view_->heightLow());
            high_->setValue(view_->heightHigh());
        }
        file_view_->setHeightRange(view_->heightLow(), view_->heightHigh());
    };
    connect(low_, &QDoubleSpinBox::valueChanged, this, apply_range);
    connect(high_, &QDoubleSpinBox::valueChanged, this, apply_range);
    connect(size_, &QDoubleSpinBox::valueChanged, view_, &CloudView::setPointSize);
    connect(edl_, &QCheckBox::toggled, view_, &CloudView::setEyeDomeLighting);
    connect(export_button_, &QPushButton::clicked, this, &InspectorWindow::exportDialog);
    connect(open_button_, &QPushButton::clicked, this, &InspectorWindow::openDialog);
    // The view controls apply to both views.
    connect(preset_, &QComboBox::activated, this,
            [this](int i) { file_view_->setCameraPreset(static_cast<CameraPreset>(i)); });
    connect(colour_, &QComboBox::currentIndexChanged, this, [this](int i) {
        file_view_->setColourMode(i == 0 ? CloudView::ColourMode::Height
                                         : CloudView::ColourMode::Flat);
    });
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
    resize(1000, 700);
    retranslateUi();
}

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
    range_label_->setText(tr("Height range"));
    size_label_->setText(tr("Point size"));
    edl_->setText(tr("Depth shading"));
    export_button_->setText(tr("Export…"));
    open_button_->setText(tr("Open cloud…"));
    open_action_->setText(tr("&Open cloud…"));
    file_label_->setText(tr("%1: %2 points").arg(file_name_).arg(file_points_));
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

bool InspectorWindow::exportMap(const QString& path, QString* error) const {
    const auto format = widgets::cloudFormatForPath(path.toStdString());
    if (!format) {
        *error = tr("%1: unknown format (use .ply, .pcd, .csv or .xyz)").arg(path);
        return false;
    }
    const auto pts = view_->points();
    if (pts.empty()) {
        *error = tr("The map is empty: nothing to export.");
        return false;
    }
    std::string why;
    if (!widgets::writeCloud(path.toStdString(), *format, pts, &why)) {
        *error = QString::fromStdString(why);
        return false;
    }
    return true;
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
    file_view_->clearPoints();
    file_view_->appendPoints(*pts);
    file_view_->setCameraPreset(static_cast<CameraPreset>(preset_->currentIndex()));
    file_name_ = QFileInfo(path).fileName();
    file_points_ = pts->size();
    file_box_->show();
    retranslateUi();
    return true;
}

void InspectorWindow::openDialog() {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open cloud"), QString(),
                                                      tr("Clouds (*.ply *.pcd *.csv *.xyz)"));
    if (path.isEmpty()) return;
    QString error;
    if (!openCloud(path, &error)) QMessageBox::warning(this, tr("Open cloud"), error);
}

}  // namespace kestrel::station
