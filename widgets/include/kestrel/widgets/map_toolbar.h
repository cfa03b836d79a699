// MapToolbar: the seed's map controls as a row of buttons bound to one MapView — "Rotate North Up",
// "Disp. Trails", "Disp. Heading", "Disp. Position", plus Follow, Measure, zoom in/out. The
// checkable buttons mirror the view's properties both ways (the view can change them itself, e.g.
// a drag switches follow off). GUI thread only; the view must outlive the toolbar or be its
// sibling under one parent.
#pragma once

#include <QWidget>

class QToolButton;

namespace kestrel::widgets {

class MapView;

class MapToolbar : public QWidget {
    Q_OBJECT
  public:
    explicit MapToolbar(MapView* view, QWidget* parent = nullptr);

    QToolButton* northUpButton() const { return north_up_; }
    QToolButton* trailsButton() const { return trails_; }
    QToolButton* headingButton() const { return heading_; }
    QToolButton* positionButton() const { return position_; }
    QToolButton* followButton() const { return follow_; }
    QToolButton* measureButton() const { return measure_; }

  protected:
    void changeEvent(QEvent* event) override;

  private:
    void sync();
    void retranslate();

    MapView* view_;
    QToolButton* zoom_in_ = nullptr;
    QToolButton* zoom_out_ = nullptr;
    QToolButton* north_up_;
    QToolButton* trails_;
    QToolButton* heading_;
    QToolButton* position_;
    QToolButton* follow_;
    QToolButton* measure_;
};

}  // namespace kestrel::widgets
