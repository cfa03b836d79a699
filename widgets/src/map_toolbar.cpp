#include "kestrel/widgets/map_toolbar.h"

#include <QEvent>

#include <QHBoxLayout>
#include <QSignalBlocker>
#include <QToolButton>

#include "kestrel/widgets/map_view.h"

namespace kestrel::widgets {

namespace {
QToolButton* makeButton(QWidget* parent, const QString& text, const QString& tip, bool checkable) {
    auto* b = new QToolButton(parent);
    b->setText(text);
    b->setToolTip(tip);
    b->setCheckable(checkable);
    b->setAutoRaise(true);
    return b;
}
}  // namespace

void MapToolbar::retranslate() {
    north_up_->setText(tr("Rotate North Up"));
    north_up_->setToolTip(tr("On: world +x points up. Off: the vehicle's heading points up."));
    trails_->setText(tr("Disp. Trails"));
    trails_->setToolTip(tr("Show the breadcrumb trail"));
    heading_->setText(tr("Disp. Heading"));
    heading_->setToolTip(tr("Show the heading line"));
    position_->setText(tr("Disp. Position"));
    position_->setToolTip(tr("Show the vehicle's coordinates"));
    follow_->setText(tr("Follow"));
    follow_->setToolTip(tr("Keep the vehicle in the centre"));
    measure_->setText(tr("Measure"));
    measure_->setToolTip(
        tr("Drag (or click twice) to measure a distance; Shift does the same in any mode"));
    zoom_in_->setText(tr("+"));
    zoom_in_->setToolTip(tr("Zoom in"));
    zoom_out_->setText(tr("−"));
    zoom_out_->setToolTip(tr("Zoom out"));
}

void MapToolbar::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslate();
    QWidget::changeEvent(event);
}

MapToolbar::MapToolbar(MapView* view, QWidget* parent) : QWidget(parent), view_(view) {
    auto* row = new QHBoxLayout(this);
    row->setContentsMargins(0, 0, 0, 0);
    row->setSpacing(2);
    north_up_ = makeButton(this, {}, {}, true);
    trails_ = makeButton(this, {}, {}, true);
    heading_ = makeButton(this, {}, {}, true);
    position_ = makeButton(this, {}, {}, true);
    follow_ = makeButton(this, {}, {}, true);
    measure_ = makeButton(this, {}, {}, true);
    zoom_in_ = makeButton(this, {}, {}, false);
    zoom_out_ = makeButton(this, {}, {}, false);
    auto* zoom_in = zoom_in_;
    auto* zoom_out = zoom_out_;
    retranslate();
    for (QToolButton* b :
         {north_up_, trails_, heading_, position_, follow_, measure_, zoom_in, zoom_out}) {
        row->addWidget(b);
    }
    row->addStretch(1);

    connect(north_up_, &QToolButton::toggled, view_, &MapView::setNorthUp);
    connect(trails_, &QToolButton::toggled, view_, &MapView::setDisplayTrails);
    connect(heading_, &QToolButton::toggled, view_, &MapView::setDisplayHeading);
    connect(position_, &QToolButton::toggled, view_, &MapView::setDisplayPosition);
    connect(follow_, &QToolButton::toggled, view_, &MapView::setFollowVehicle);
    connect(measure_, &QToolButton::toggled, view_, [this](bool on) {
        view_->setTool(on ? MapView::Tool::Measure : MapView::Tool::Waypoint);
    });
    connect(zoom_in, &QToolButton::clicked, view_, &MapView::zoomIn);
    connect(zoom_out, &QToolButton::clicked, view_, &MapView::zoomOut);
    connect(view_, &MapView::viewOptionsChanged, this, &MapToolbar::sync);
    sync();
}

void MapToolbar::sync() {
    const std::pair<QToolButton*, bool> states[] = {
        {north_up_, view_->northUp()},       {trails_, view_->displayTrails()},
        {heading_, view_->displayHeading()}, {position_, view_->displayPosition()},
        {follow_, view_->followVehicle()},   {measure_, view_->tool() == MapView::Tool::Measure}};
    for (const auto& [button, on] : states) {
        const QSignalBlocker block(button);
        button->setChecked(on);
    }
}

}  // namespace kestrel::widgets
