#include "kestrel/widgets/map_toolbar.h"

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

MapToolbar::MapToolbar(MapView* view, QWidget* parent) : QWidget(parent), view_(view) {
    auto* row = new QHBoxLayout(this);
    row->setContentsMargins(0, 0, 0, 0);
    row->setSpacing(2);
    north_up_ =
        makeButton(this, tr("Rotate North Up"),
                   tr("On: world +x points up. Off: the vehicle's heading points up."), true);
    trails_ = makeButton(this, tr("Disp. Trails"), tr("Show the breadcrumb trail"), true);
    heading_ = makeButton(this, tr("Disp. Heading"), tr("Show the heading line"), true);
    position_ = makeButton(this, tr("Disp. Position"), tr("Show the vehicle's coordinates"), true);
    follow_ = makeButton(this, tr("Follow"), tr("Keep the vehicle in the centre"), true);
    measure_ = makeButton(this, tr("Measure"),
                          tr("Drag (or click twice) to measure a distance; Shift does the same "
                             "in any mode"),
                          true);
    auto* zoom_in = makeButton(this, tr("+"), tr("Zoom in"), false);
    auto* zoom_out = makeButton(this, tr("−"), tr("Zoom out"), false);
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
