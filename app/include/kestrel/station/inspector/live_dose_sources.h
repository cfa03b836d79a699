// LiveDoseSources: the current estimate of the radiation sources while the vehicle flies (issue
// 23 §2, "the live dose view shows the current estimate"), on the inspector's live view.
// Every `period` (and on estimateNow()), when at least kMinReadings dose samples have arrived and
// more came since the last estimate, the link's samples so far (InspectorFeed: each at the TEL
// position and time it came with) and the live map's points (the SLAM map the view holds, one
// point per 0.1 m voxel: MAP, RLLC.md) are written to a temporary folder and handed to
// `kestrel-tool dose-sources --readings FILE.csv --shield-points FILE.xyz --min-hits 3 --cell 0.1
// --json` — the same fit as a flight log's (onboard/dose), its shield map from the map's points
// instead of the raw returns — by a DoseSourcesOverlay on the live view (markers and 95 %
// ellipsoids). One run at a time; a run still going when new samples arrive finishes first.
// The map's points are coarser than the raw returns, so the transmission through a shield is
// less well identified than from the flight log: an activity behind a shield can read low (the
// sellafield survey, seed 1, flown at --speed 4: source 1 in its drum 239 µSv/h at 1 m live
// against 499 from the log, truth 500; the sources 0.22 and 0.46 m from the truth live, 0.10 and
// 0.26 m from the log). The flight log's estimate is the one to report.
// The fit runs in the tool, on the station's computer: the vehicle's is never loaded by it.
// A new connection (the feed's samples start again) clears the estimate. GUI thread only.
#pragma once

#include <QObject>
#include <QString>
#include <memory>

class QTemporaryDir;
class QTimer;

namespace kestrel::widgets {
class CloudView;
}

namespace kestrel::station {

class DoseSourcesOverlay;
class InspectorFeed;

class LiveDoseSources : public QObject {
    Q_OBJECT
  public:
    static constexpr std::size_t kMinReadings = 30;  // fewer constrain no source
    static constexpr int kDefaultPeriodMs = 20000;
    static constexpr double kMapVoxelM = 0.1;  // the MAP lines' voxel (VehicleStackConfig)
    // Voxels stacked in one 0.1 m plan cell before it is a surface: a face the LiDAR swept over
    // 0.3 m of height, not a stray echo the SLAM map kept floating in free space (with 1, those
    // shielded every reading of the sellafield survey).
    static constexpr int kMinVoxels = 3;

    LiveDoseSources(InspectorFeed* feed, widgets::CloudView* view, QObject* parent = nullptr);
    ~LiveDoseSources() override;

    void setToolPath(const QString& path) { tool_path_ = path; }
    void setPeriodMs(int ms);
    // Starts an estimate now; false with *error when there are too few samples, a run is
    // going, or the input files cannot be written.
    bool estimateNow(QString* error);
    bool running() const;
    // One line for the operator (empty before the first estimate), in the current language.
    QString status() const;
    DoseSourcesOverlay* overlay() const { return overlay_; }
    std::size_t readingsUsed() const { return used_; }  // by the last estimate started

  signals:
    void changed();

  private:
    void onTick();

    InspectorFeed* feed_;
    widgets::CloudView* view_;
    DoseSourcesOverlay* overlay_;
    QTimer* timer_;
    std::unique_ptr<QTemporaryDir> dir_;  // the running estimate's inputs
    QString tool_path_;
    std::size_t used_ = 0;
};

}  // namespace kestrel::station
