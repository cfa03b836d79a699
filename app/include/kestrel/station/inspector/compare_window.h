// CompareWindow: Inspector ▸ Compare inspections… (issue 8 §5). The operator picks the reference
// cloud A (an earlier inspection) and the new cloud B of the same place (PLY, PCD or XYZ — what
// `kestrel-tool diff` reads; a .csv is handed to the tool as a temporary PLY), chooses automatic
// initial alignment or a quick manual one (turn B by yaw about z, then shift it by x, y, z — shown
// applied to B in the view as the numbers change, B in red over A, before anything runs; with
// the view focused, the arrow keys nudge B along the screen's right / up laid on the ground,
// Page Up / Down in height, [ and ] turn it, one box step each, ×10 with Shift) and a
// threshold, and runs the comparison: `kestrel-tool diff … --json --progress` as a child process
// (ToolJob, tool_job.h; the station never links PCL), with a progress bar and Cancel.
//
// Two black-box flight logs (.kbb) instead of clouds: each is previewed as its scans re-projected
// (flight_log_analysis.h), and the tool builds each flight's cloud as postprocess does and casts
// every beam (`diff A.kbb B.kbb`, cloud_diff.h): a change must lie where the other flight's beams
// passed through free space, and a surface the other flight never looked at is "not observed"
// (issue 23 §3), shown in its own colour, listed and marked like the changes but no change. A
// log and a cloud are not compared (the visibility check needs both flights' beams).
//
// The result: A and B aligned onto it in one CloudView, the changed points coloured by kind
// (appeared / disappeared; unchanged points grey; a legend under the view), the alignment found
// (B→A translation, yaw, ICP fitness and its square root as RMS), and a table of the change
// clusters (kind, points, centre, size, and for an object that moved — a disappeared and an
// appeared cluster the tool paired by shape — the other cluster and the distance); selecting a
// row frames that cluster in the view and draws its points (and its partner's) larger, in red.
// Export differences… writes the labelled difference points (PLY or PCD: x y z label, 1
// appeared, 2 disappeared — the tool's own file) and the cluster list as CSV next to it
// (compare_result.h).
//
// A failed, cancelled or refused run changes nothing that was shown: the previous result (its
// view, table and files) stays until a run succeeds; the message says what went wrong. Loading
// another cloud or changing the alignment fields brings the preview back into the view; the last
// result's table and export stay until the next run succeeds.
//
// Colouring: the result is shown in CloudView's Label mode — each point of A and of aligned B
// carries its change kind (ChangeLabel: unchanged, appeared, disappeared, or moved for the points
// of a cluster that is one end of a move; for logs, whose clouds the tool built itself, A and B
// stay unchanged and the tool's change and not-observed points are drawn with their kinds over
// them), the legend names the kinds with their colours, and
// every cluster's centre carries a marker "#n kind" (cloud_markers.h), the selected one
// highlighted. A point's kind is that of the nearest change point within kChangeReachM (the tool
// writes the change points as its own copies of A's and aligned B's points; the reach stays below
// half the threshold, so no unchanged point is taken for a changed one).
//
// Units: metres, degrees; A's frame. GUI thread only.
#pragma once

#include <QColor>
#include <QString>
#include <QStringList>
#include <QWidget>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "kestrel/station/inspector/compare_result.h"

class QButtonGroup;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QRadioButton;
class QTableWidget;
class QTemporaryDir;
class QTimer;

namespace kestrel::widgets {
class CloudLoader;
class CloudView;
class ColourLegend;
}  // namespace kestrel::widgets

namespace kestrel::station {

class ToolJob;

class CompareWindow : public QWidget {
    Q_OBJECT
  public:
    // The view's point labels (CloudView Label mode) and palette order.
    enum ChangeLabel : std::uint8_t {
        kUnchanged = 0,
        kAppeared = 1,
        kDisappeared = 2,
        kMoved = 3,
        kNotObserved = 4  // two flight logs compared: seen by one flight only, no change
    };
    static constexpr int kChangeLabels = 5;
    // How far from a change point a view point takes its kind (see above).
    static constexpr double kChangeReachM = 0.005;
    // The name of the view's marker set holding the clusters' centres.
    static constexpr char kClusterMarkers[] = "clusters";
    // The kinds' colours, indexed by ChangeLabel.
    static QColor labelColour(int label);
    // The preview's colours: A flat, B the overlay's red (CloudView's scan colour).
    static QColor previewColour(bool reference);

    explicit CompareWindow(QWidget* parent = nullptr);
    ~CompareWindow() override;  // a running comparison's child is killed

    // Where kestrel-tool is (default: ToolJob::defaultToolPath()).
    void setToolPath(const QString& path) { tool_path_ = path; }

    // Reads a cloud (widgets/cloud_file.h) as A or B and shows it; false with *error ("FILE:
    // reason") leaves everything as it was.
    bool loadReference(const QString& path, QString* error);
    bool loadNew(const QString& path, QString* error);
    // The same, the file read on a worker thread (widgets::CloudLoader; what Browse… does):
    // returns at once, the status says "Loading…", Run waits; loadEnded() tells the outcome (a
    // failure also in the status, in red). A later load of the same side, sync or not,
    // supersedes one still running (its result is dropped, no signal).
    void startLoad(bool reference, const QString& path);
    bool loading() const;
    // Manual initial alignment on (the x, y, z, yaw boxes apply) or automatic.
    void setManualAlignment(bool on);
    bool manualAlignment() const;
    // The operator's manual guess as in the boxes.
    CompareRequest::Init manualInit() const;
    void setManualInit(const CompareRequest::Init& init);
    void setThreshold(double metres);
    // The request Run would send now.
    CompareRequest request() const;

    // Starts the comparison; false with *error when A or B is not loaded or one already runs.
    // runEnded() tells the outcome.
    bool run(QString* error);
    void cancel();
    bool running() const;
    // The arguments of the last run started (for the operator's log and for tests).
    QStringList lastArguments() const { return last_args_; }

    const std::optional<CompareResult>& result() const { return result_; }
    // The result's change points by kind (A's frame).
    const std::vector<ComparePoint>& appeared() const { return appeared_; }
    const std::vector<ComparePoint>& disappeared() const { return disappeared_; }
    const std::vector<ComparePoint>& notObserved() const { return not_observed_; }
    // Frames cluster `row` of the table (as selecting it does).
    void showCluster(int row);

    // Writes the result's labelled differences to `path` (.ply or .pcd) and the cluster list to
    // the same name with `_clusters.csv`; *written lists both. false with *error when no result
    // is held, the extension is neither, or a file cannot be written (an existing file is
    // replaced only by a complete one).
    bool exportDifferences(const QString& path, QStringList* written, QString* error) const;

    widgets::CloudView* view() const { return view_; }
    QTableWidget* clusterTable() const { return table_; }
    QLabel* alignmentLabel() const { return alignment_label_; }
    QLabel* statusLabel() const { return status_; }
    widgets::ColourLegend* legend() const { return legend_; }
    // The row whose cluster is highlighted (-1: none).
    int shownCluster() const { return shown_cluster_; }
    QProgressBar* progressBar() const { return progress_; }
    QPushButton* runButton() const { return run_button_; }
    QPushButton* cancelButton() const { return cancel_button_; }
    QPushButton* exportButton() const { return export_button_; }

  signals:
    // A run ended: ok (the result is shown), or not, with a sentence for the operator.
    void runEnded(bool ok, const QString& message);
    // A startLoad() ended: ok (the cloud is shown), or not with the reader's "FILE: reason".
    void loadEnded(bool reference, bool ok, const QString& message);

  protected:
    void changeEvent(QEvent* event) override;
    bool eventFilter(QObject* watched, QEvent* event) override;  // the view's nudge keys

  private:
    void retranslateUi();
    // Applies a nudge key to the manual guess; false for a key that is not one.
    bool nudge(int key, Qt::KeyboardModifiers modifiers);
    void browse(bool reference);
    void runClicked();
    void exportDialog();
    void updatePreview();
    void applyLoaded(bool reference, const QString& path, const std::vector<ComparePoint>& pts);
    void showResult();
    void fillTable();
    void updateLegend();
    void updateClusterMarkers();
    // The name of cluster `row`'s kind as the table, markers and legend say it.
    QString clusterKindText(int row) const;
    void onFinished();
    void endRun(bool ok, const QString& message, bool tell);
    void updateButtons();
    void setStatus(const QString& text, bool error);
    QString stageText() const;
    // The tool's input for a loaded cloud: its own file, or (.csv, which the tool does not read)
    // the points written as a PLY into `dir`. Empty with *error when that cannot be written.
    QString toolInput(const QString& path, const std::vector<ComparePoint>& points,
                      const QString& dir, const char* name, QString* error) const;

    widgets::CloudView* view_ = nullptr;
    QLineEdit* a_edit_ = nullptr;
    QLineEdit* b_edit_ = nullptr;
    QPushButton* a_browse_ = nullptr;
    QPushButton* b_browse_ = nullptr;
    QRadioButton* automatic_ = nullptr;
    QRadioButton* manual_ = nullptr;
    QDoubleSpinBox* init_[4] = {};  // x, y, z (m), yaw (deg)
    QDoubleSpinBox* threshold_ = nullptr;
    QPushButton* run_button_ = nullptr;
    QPushButton* cancel_button_ = nullptr;
    QPushButton* export_button_ = nullptr;
    QProgressBar* progress_ = nullptr;
    QLabel* stage_label_ = nullptr;
    QLabel* alignment_label_ = nullptr;
    QLabel* status_ = nullptr;
    widgets::ColourLegend* legend_ = nullptr;
    QTableWidget* table_ = nullptr;
    QTimer* preview_timer_ = nullptr;
    // Labels of the form, kept to retranslate.
    QLabel* form_labels_[8] = {};
    QLabel* nudge_hint_ = nullptr;

    ToolJob* job_ = nullptr;
    widgets::CloudLoader* loaders_[2] = {};  // A, B
    QString tool_path_;
    std::unique_ptr<QTemporaryDir> pending_dir_;  // the running comparison's output
    std::unique_ptr<QTemporaryDir> result_dir_;   // the shown result's files
    QStringList last_args_;
    QString stage_;
    double pending_threshold_ = 0;

    QString a_path_, b_path_;
    std::vector<ComparePoint> a_, b_;
    std::optional<CompareResult> result_;
    double result_threshold_ = 0;
    std::vector<ComparePoint> appeared_, disappeared_, not_observed_;
    const std::vector<ComparePoint>& pointsOfKind(CompareCluster::Kind kind) const;
    int shown_cluster_ = -1;
    bool showing_result_ = false;   // the view holds the result (else the preview of A and B)
    bool preview_holds_a_ = false;  // the cloud layer holds A alone, flat (the preview's)
    QString status_text_;
    bool status_error_ = false;
};

}  // namespace kestrel::station
