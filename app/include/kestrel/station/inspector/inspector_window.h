// InspectorWindow: the inspector's 3D view of the live map, a window of its own (Inspector →
// 3D view) so the piloting layout stays as it is. Holds a CloudView fed by InspectorFeed (the
// navigation map appended update by update, the current scan, the vehicle and its path), view
// controls (camera preset, colour by height or flat, height range, point size, eye-dome lighting),
// the pick / measure readout, and the map's export as PLY, PCD or XYZ CSV (cloud_file.h).
// Open cloud… shows a cloud file (e.g. a post-processed or `kestrel-tool diff` result; PLY, PCD
// or XYZ CSV) in a second view next to the live map; the file is read on a worker thread
// (widgets::CloudLoader) with "Loading…" shown, the window staying responsive, and a file that
// cannot be read is named with the reason in a message box, the view left as it was.
// Compare inspections… opens the comparison of two clouds (compare_window.h).
// Open flight log… shows a black-box log's flight there instead (issue 8 §2, §4): the cloud
// re-projected from its recorded scans (flight_log_analysis.h), its path, and — when the dosimeter
// flew — its dose samples, so both views can be coloured by dose rate (legend under the views;
// the hottest spots listed and marked on the cloud with their coordinates). Post-process… runs the
// dense post-processing of that log
// (`kestrel-tool postprocess --progress` in a ToolJob, tool_job.h) with a progress bar and a
// Cancel button; the dense cloud then replaces the log's cloud in the second view (path and dose
// kept) and Export opened cloud… writes it as PLY, PCD or XYZ CSV. A log with dose readings also
// has its radiation sources estimated (dose_sources_overlay.h): markers with their activity and
// 95 % ellipsoids on its view, the state under its title.
// Dose (issue 8 §4): the live view marks the hottest spots of the link's samples so far
// (widgets::hottestSpots: up to kHotSpotMarkers, ≥ kHotSpotSeparationM apart; the hottest
// highlighted), the flight-log view its log's hot spots; a marker reads "rate µSv/h" and
// "(x, y, z) m"; it also shows the current estimate of the radiation sources from the link's
// samples (live_dose_sources.h: markers, ellipsoids, a line under the view), refreshed while
// samples arrive. The dose colour range is automatic by default — 0 to the hottest rate of both
// views' fields rounded up to a nice number (widgets::autoDoseHigh), following each new field —
// and fixed by hand once "Auto" is unticked (the boxes then set it; ticking Auto again resumes).
// The window and its menu retranslate themselves on a language change. GUI thread only.
#pragma once

#include <QString>
#include <QWidget>
#include <memory>
#include <vector>

#include "kestrel/station/link/link.h"
#include "kestrel/widgets/cloud_dose.h"
#include "kestrel/widgets/cloud_view.h"

class QAction;
class QCheckBox;
class QProgressBar;
class QTemporaryDir;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QMenu;
class QPushButton;

namespace kestrel::widgets {
class CloudLoader;
class CloudView;
class ColourLegend;
struct Measurement;
}  // namespace kestrel::widgets

namespace kestrel::station {

class CompareWindow;
class DoseSourcesOverlay;
class InspectorFeed;
class LiveDoseSources;
class ToolJob;

class InspectorWindow : public QWidget {
    Q_OBJECT
  public:
    static constexpr std::size_t kHotSpotMarkers = 3;
    static constexpr double kHotSpotSeparationM = 1.0;
    // The views' marker set holding the hot spots.
    static constexpr char kHotSpotSet[] = "hotspots";

    explicit InspectorWindow(Link& link, QWidget* parent = nullptr);
    ~InspectorWindow() override;  // a running job's child is killed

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
    // Reads the cloud file on a worker thread, then shows it as openCloud() does; returns at
    // once. cloudLoadEnded() tells the outcome (a later loadCloud(), or an openCloud() or
    // openFlightLog() that succeeds, supersedes a load still running: its result is dropped,
    // no signal).
    void loadCloud(const QString& path);
    bool cloudLoading() const;
    QLabel* loadLabel() const { return load_label_; }
    // Writes the second view's points (an opened cloud, a log's cloud or the post-processed one),
    // like exportMap().
    bool exportOpenedCloud(const QString& path, QString* error) const;

    // Analyses the black-box log and shows its flight in the second view (see above); false with
    // *error (the analysis's reason) otherwise, leaving the view as it was.
    bool openFlightLog(const QString& path, QString* error);
    QString flightLogPath() const { return log_path_; }
    bool flightLogHasDose() const { return log_has_dose_; }
    // Starts the dense post-processing of the opened flight log; false with *error when no log is
    // open or a job already runs. jobEnded() tells the outcome; on success the second view holds
    // the dense cloud.
    bool startPostprocess(QString* error);
    void cancelJob();
    bool jobRunning() const;
    // Where kestrel-tool is (default: ToolJob::defaultToolPath()).
    void setToolPath(const QString& path);
    QProgressBar* progressBar() const { return progress_; }
    QAction* postprocessAction() const { return postprocess_action_; }
    QPushButton* cancelButton() const { return cancel_button_; }
    QComboBox* colourBox() const { return colour_; }
    widgets::ColourLegend* legend() const { return legend_; }
    QLabel* fileLabel() const { return file_label_; }
    // The dose colour range: automatic (see above) or the boxes' (manual).
    void setDoseRangeAuto(bool on);
    bool doseRangeAuto() const;
    QCheckBox* doseAutoBox() const { return dose_auto_; }
    QDoubleSpinBox* doseLowBox() const { return dose_low_; }
    QDoubleSpinBox* doseHighBox() const { return dose_high_; }
    // Compare inspections… (compare_window.h): opens the comparison window (made on first use).
    QAction* compareAction() const { return compare_action_; }
    CompareWindow* compareWindow() const { return compare_; }
    // The radiation sources of the opened flight log (dose_sources_overlay.h), estimated when a
    // log with dose readings opens.
    DoseSourcesOverlay* doseSources() const { return sources_; }
    // The live estimate of the sources from the link's dose samples (live_dose_sources.h).
    LiveDoseSources* liveDoseSources() const { return live_sources_; }

  signals:
    // A post-processing job ended: ok, or not with a sentence for the operator (cancelled, or
    // the tool's error).
    void jobEnded(bool ok, const QString& message);
    // A loadCloud() ended: ok (the cloud is shown), or not with the reader's "FILE: reason".
    void cloudLoadEnded(bool ok, const QString& message);

  protected:
    void changeEvent(QEvent* event) override;

  private:
    void retranslateUi();
    QString liveDoseLines() const;  // the live dose line, and the live sources' under it
    void exportDialog();
    void openDialog();
    void onPicked(double x, double y, double z);
    void onMeasured(const widgets::Measurement& m);
    void openLogDialog();
    void postprocessDialog();
    void exportOpenedDialog();
    void applyColourMode(int index);
    void updateLegend();
    void applyAutoDoseRange();
    void updateHotSpotMarkers();
    // tell: also in a message box (failures; not a cancel the operator asked for).
    void endJob(bool ok, const QString& message, bool tell = true);
    void loadDenseResult();
    void showCloud(const QString& path, const std::vector<widgets::CloudPoint>& points);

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
    QString file_note_;  // e.g. the log's hottest spots, under the label
    enum class FileKind { None, Cloud, Log, Dense } file_kind_ = FileKind::None;
    QString log_path_;
    bool log_has_dose_ = false;
    QAction* open_log_action_ = nullptr;
    QAction* postprocess_action_ = nullptr;
    QAction* export_opened_action_ = nullptr;
    QAction* compare_action_ = nullptr;
    CompareWindow* compare_ = nullptr;
    DoseSourcesOverlay* sources_ = nullptr;
    LiveDoseSources* live_sources_ = nullptr;
    QPushButton* open_log_button_ = nullptr;
    QPushButton* postprocess_button_ = nullptr;
    QLabel* dose_label_ = nullptr;
    QDoubleSpinBox* dose_low_ = nullptr;
    QDoubleSpinBox* dose_high_ = nullptr;
    QCheckBox* dose_auto_ = nullptr;
    std::vector<widgets::DoseSample> log_hot_spots_;  // the opened flight log's, hottest first
    widgets::ColourLegend* legend_ = nullptr;
    QWidget* job_box_ = nullptr;
    QLabel* job_label_ = nullptr;
    QProgressBar* progress_ = nullptr;
    QPushButton* cancel_button_ = nullptr;
    ToolJob* job_ = nullptr;
    QString tool_path_;
    std::unique_ptr<QTemporaryDir> job_dir_;
    QString job_stage_;
    QLabel* preset_label_ = nullptr;
    QLabel* colour_label_ = nullptr;
    QLabel* range_label_ = nullptr;
    QLabel* size_label_ = nullptr;
    QLabel* readout_ = nullptr;
    QLabel* load_label_ = nullptr;  // "Loading NAME…" while the loader reads
    widgets::CloudLoader* loader_ = nullptr;
    QString readout_text_;  // last pick / measurement, rebuilt on language change
    enum class Readout { None, Pick, Measure } readout_kind_ = Readout::None;
    double pick_[3] = {0, 0, 0};
    double measure_[3] = {0, 0, 0};  // distance, horizontal, vertical (m)
};

}  // namespace kestrel::station
