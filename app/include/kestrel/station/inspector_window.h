// InspectorWindow: the inspector's 3D view of the live map, a window of its own (Inspector →
// 3D view) so the piloting layout stays as it is. Holds a CloudView fed by InspectorFeed (the
// navigation map appended update by update, the current scan, the vehicle and its path), view
// controls (camera preset, colour by height or flat, height range, point size, eye-dome lighting),
// the pick / measure readout, and the map's export as PLY, PCD or XYZ CSV (cloud_file.h).
// Open cloud… shows a cloud file (e.g. a post-processed or `kestrel-tool diff` result; PLY, PCD
// or XYZ CSV) in a second view next to the live map.
// The window and its menu retranslate themselves on a language change. GUI thread only.
#pragma once

#include <QString>
#include <QWidget>

#include "kestrel/station/link.h"

class QAction;
class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QMenu;
class QPushButton;

namespace kestrel::widgets {
class CloudView;
struct Measurement;
}  // namespace kestrel::widgets

namespace kestrel::station {

class InspectorFeed;

class InspectorWindow : public QWidget {
    Q_OBJECT
  public:
    explicit InspectorWindow(Link& link, QWidget* parent = nullptr);

    widgets::CloudView* view() const { return view_; }
    InspectorFeed* feed() const { return feed_; }
    // "Inspector" menu: 3D view (shows and raises this window), Export map… (file dialog).
    QMenu* menu() const { return menu_; }
    QAction* showAction() const { return show_action_; }
    QLabel* readout() const { return readout_; }

    // Writes the live map's points; the format follows the extension (.ply, .pcd, .csv, .xyz).
    // false with *error (a sentence for the operator) when the extension is unknown, the map is
    // empty or the file cannot be written.
    bool exportMap(const QString& path, QString* error) const;
    // Loads a cloud file into the second view and shows it; false with *error (the reader's
    // "FILE: reason") otherwise, leaving the view as it was.
    bool openCloud(const QString& path, QString* error);
    widgets::CloudView* fileView() const { return file_view_; }

  protected:
    void changeEvent(QEvent* event) override;

  private:
    void retranslateUi();
    void exportDialog();
    void openDialog();
    void onPicked(double x, double y, double z);
    void onMeasured(const widgets::Measurement& m);

    widgets::CloudView* view_ = nullptr;
    InspectorFeed* feed_ = nullptr;
    QMenu* menu_ = nullptr;
    QAction* show_action_ = nullptr;
    QAction* export_action_ = nullptr;
    QComboBox* preset_ = nullptr;
    QComboBox* colour_ = nullptr;
    QDoubleSpinBox* low_ = nullptr;
    QDoubleSpinBox* high_ = nullptr;
    QDoubleSpinBox* size_ = nullptr;
    QCheckBox* edl_ = nullptr;
    QPushButton* export_button_ = nullptr;
    QPushButton* open_button_ = nullptr;
    QAction* open_action_ = nullptr;
    widgets::CloudView* file_view_ = nullptr;
    QLabel* file_label_ = nullptr;
    QWidget* file_box_ = nullptr;
    QString file_name_;
    std::size_t file_points_ = 0;
    QLabel* preset_label_ = nullptr;
    QLabel* colour_label_ = nullptr;
    QLabel* range_label_ = nullptr;
    QLabel* size_label_ = nullptr;
    QLabel* readout_ = nullptr;
    QString readout_text_;  // last pick / measurement, rebuilt on language change
    enum class Readout { None, Pick, Measure } readout_kind_ = Readout::None;
    double pick_[3] = {0, 0, 0};
    double measure_[3] = {0, 0, 0};  // distance, horizontal, vertical (m)
};

}  // namespace kestrel::station
